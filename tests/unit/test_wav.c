/* test_wav: the bytes of a small WAV file. */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mv.h"
#include "t.h"

static long
le(const unsigned char *b, int n)
{
	long v = 0;
	int i;

	for (i = n - 1; i >= 0; i--)
		v = v * 256 + b[i];
	return v;
}

int
main(void)
{
	double x[4] = {0, 0.5, -1.5, 1};
	char path[] = "/tmp/test_wav_XXXXXX";
	unsigned char b[64];
	mv_err e = {""};
	size_t n = 0;
	FILE *f;
	int fd = mkstemp(path);

	if (fd >= 0)
		close(fd);
	CHECK(!mv_wav_write(path, x, 4, 44100, &e), "written: %s", e.msg);
	if ((f = fopen(path, "rb"))) {
		n = fread(b, 1, sizeof b, f);
		fclose(f);
	}
	remove(path);
	CHECK(n == 52, "44-byte header + 4 samples: %zu bytes", n);
	CHECK(!memcmp(b, "RIFF", 4) && !memcmp(b + 8, "WAVEfmt ", 8) && !memcmp(b + 36, "data", 4),
	      "chunk ids");
	CHECK(le(b + 4, 4) == 44 && le(b + 40, 4) == 8, "chunk sizes %ld %ld", le(b + 4, 4), le(b + 40, 4));
	CHECK(le(b + 20, 2) == 1 && le(b + 22, 2) == 1 && le(b + 34, 2) == 16, "PCM mono 16-bit");
	CHECK(le(b + 24, 4) == 44100 && le(b + 28, 4) == 88200 && le(b + 32, 2) == 2, "rate and frame");
	CHECK(le(b + 44, 2) == 0 && le(b + 46, 2) == 16384, "0 and 0.5 -> 16384 (%ld)", le(b + 46, 2));
	CHECK(le(b + 48, 2) == 65536 - 32767 && le(b + 50, 2) == 32767, "clipped to -32767, 1 -> 32767");
	CHECK(mv_wav_write("/nonexistent/dir/x.wav", x, 4, 44100, &e) == 1 && strstr(e.msg, "/nonexistent"),
	      "unwritable path: %s", e.msg);
	return t_done();
}
