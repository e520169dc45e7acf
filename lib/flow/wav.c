/* wav.c: the canonical 44-byte RIFF/WAVE header and 16-bit little-endian
 * PCM samples, written byte by byte so the file is the same on any host. */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "base/err.h"
#include "flow/wav.h"

static void
put16(unsigned char *b, unsigned v)
{
	b[0] = (unsigned char)(v & 0xff);
	b[1] = (unsigned char)((v >> 8) & 0xff);
}

static void
put32(unsigned char *b, uint32_t v)
{
	put16(b, (unsigned)(v & 0xffff));
	put16(b + 2, (unsigned)(v >> 16));
}

/* The header of a mono 16-bit PCM file of n samples. */
static void
header(unsigned char h[44], long n, long rate)
{
	memcpy(h, "RIFF", 4);
	put32(h + 4, (uint32_t)(36 + 2 * n));
	memcpy(h + 8, "WAVEfmt ", 8);
	put32(h + 16, 16);                     /* fmt chunk size */
	put16(h + 20, 1);                      /* PCM */
	put16(h + 22, 1);                      /* mono */
	put32(h + 24, (uint32_t)rate);
	put32(h + 28, (uint32_t)(2 * rate));   /* bytes per second */
	put16(h + 32, 2);                      /* bytes per frame */
	put16(h + 34, 16);                     /* bits per sample */
	memcpy(h + 36, "data", 4);
	put32(h + 40, (uint32_t)(2 * n));
}

int
mv_wav_write(const char *path, const double *x, long n, long rate, mv_err *e)
{
	unsigned char h[44], b[2];
	FILE *f;
	long i;

	if (n < 0 || n > (0x7fffffffL - 36) / 2 || rate < 1 || rate > 1000000)
		return mv_err_set(e, "%s: cannot write %ld samples at %ld Hz", path, n, rate);
	if (!(f = fopen(path, "wb")))
		return mv_err_set(e, "%s: %s", path, strerror(errno));
	header(h, n, rate);
	fwrite(h, 1, sizeof h, f);
	for (i = 0; i < n; i++) {
		double v = fmax(-1, fmin(1, x[i]));
		long s = lrint(v * 32767);

		put16(b, (unsigned)(s & 0xffff));
		fwrite(b, 1, 2, f);
	}
	if (ferror(f) | fclose(f))
		return mv_err_set(e, "%s: write error", path);
	return 0;
}
