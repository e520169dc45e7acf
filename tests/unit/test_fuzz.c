/* test_fuzz: every text reader against mutated copies of a good input
 * (scene files, parameter files, pressure points, drive series in both
 * forms, flow series, mv streams, checkpoints).  A reader must answer 0 or
 * 1, with a message when it says 1, and never crash; under SANITIZE=1 any
 * out-of-bounds access or undefined behaviour stops the test.  The
 * mutations are deterministic (a fixed-seed generator): bytes flipped,
 * deleted, inserted; lines cut, doubled, swapped, made very long; numbers
 * replaced by extremes.  MV_FUZZ_CASES sets the cases per reader (default
 * 300; make fuzz runs more). */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mv.h"
#include "t.h"

static uint64_t rng = 88172645463325252u;

static uint64_t
next(void)
{
	rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
	return rng;
}

static long
pick(long n)
{
	return n > 0 ? (long)(next() % (uint64_t)n) : 0;
}

typedef struct {
	char *b;
	size_t n, cap;
} buf;

static int
reserve(buf *x, size_t more)
{
	char *p;

	if (x->n + more + 1 <= x->cap)
		return 0;
	x->cap = 2 * (x->n + more + 1);
	if (!(p = realloc(x->b, x->cap)))
		return 1;
	x->b = p;
	return 0;
}

/* A line start at or before byte i. */
static size_t
line_start(const buf *x, size_t i)
{
	while (i > 0 && x->b[i - 1] != '\n')
		i--;
	return i;
}

static void
insert(buf *x, size_t at, const char *s, size_t len)
{
	if (reserve(x, len))
		return;
	memmove(x->b + at + len, x->b + at, x->n - at);
	memcpy(x->b + at, s, len);
	x->n += len;
}

static void
erase(buf *x, size_t at, size_t len)
{
	if (at + len > x->n)
		len = x->n - at;
	memmove(x->b + at, x->b + at + len, x->n - at - len);
	x->n -= len;
}

static void
mutate_once(buf *x)
{
	static const char *const words[] = {"1e308", "-1e308", "nan", "inf", "-0", "0", "1e-320",
	                                    "4611686018427387904", "-1", "end", "#", "\t", "\0",
	                                    "vertices 3 x y z", "targets 1 vertex k eta", "\xff\xfe"};
	size_t at = x->n ? (size_t)pick((long)x->n) : 0, ls = line_start(x, at), le = at;
	char c, line[4096];

	while (le < x->n && x->b[le] != '\n')
		le++;
	switch (pick(8)) {
	case 0:   /* a byte flipped */
		if (x->n)
			x->b[at] = (char)(x->b[at] ^ (1 << pick(8)));
		break;
	case 1:   /* bytes deleted */
		erase(x, at, (size_t)pick(16) + 1);
		break;
	case 2:   /* a random byte inserted */
		c = (char)pick(256);
		insert(x, at, &c, 1);
		break;
	case 3: { /* a word */
		const char *w = words[pick(sizeof words / sizeof *words)];
		insert(x, at, w, *w ? strlen(w) : 1);
		break;
	}
	case 4:   /* a line doubled */
		if (le - ls < sizeof line - 1) {
			memcpy(line, x->b + ls, le - ls);
			line[le - ls] = '\n';
			insert(x, ls, line, le - ls + 1);
		}
		break;
	case 5:   /* a line cut */
		erase(x, ls, le - ls + (le < x->n));
		break;
	case 6: { /* a very long line */
		size_t n = 1000 + (size_t)pick(3000);
		char *pad = malloc(n);
		if (pad) {
			memset(pad, 'x', n);
			insert(x, ls, pad, n);
			free(pad);
		}
		break;
	}
	default:  /* the file cut short */
		x->n = at;
		break;
	}
}

static int
write_file(const char *path, const buf *x)
{
	FILE *f = fopen(path, "wb");
	int bad;

	if (!f)
		return 1;
	bad = fwrite(x->b, 1, x->n, f) != x->n;
	return fclose(f) || bad;
}

static int
read_file(const char *path, buf *x)
{
	FILE *f = fopen(path, "rb");
	char chunk[65536];
	size_t got;

	x->n = 0;
	if (!f)
		return 1;
	while ((got = fread(chunk, 1, sizeof chunk, f)) > 0)
		if (!reserve(x, got))
			memcpy(x->b + x->n, chunk, got), x->n += got;
	fclose(f);
	return 0;
}

typedef int (*reader)(const char *path, mv_err *e);

static int
scene_reader(const char *path, mv_err *e)
{
	mv_scene sc;
	return mv_scene_load(&sc, path, e) || mv_scene_check(&sc, e);
}

static int
params_reader(const char *path, mv_err *e)
{
	mv_params p;
	return mv_params_defaults(&p, e) || mv_params_read(&p, path, 0, e);
}

static int
points_reader(const char *path, mv_err *e)
{
	mv_pressure_points w;
	return mv_pressure_read(&w, path, e);
}

static int
series_reader(const char *path, mv_err *e)
{
	mv_drive s = {0};
	int rc = mv_drive_read(&s, path, e);
	mv_drive_free(&s);
	return rc;
}

static int
flow_reader(const char *path, mv_err *e)
{
	mv_flux_samples s = {0};
	int rc = mv_flux_read(&s, path, e);
	mv_flux_free(&s);
	return rc;
}

static int
stream_reader(const char *path, mv_err *e)
{
	mv_stream *s = NULL;
	int rc = mv_stream_read_path(&s, path, e);
	mv_stream_free(s);
	return rc;
}

static int
checkpoint_reader(const char *path, mv_err *e)
{
	mv_checkpoint ck;
	int rc = mv_checkpoint_open(&ck, path, e);
	if (!rc)
		mv_checkpoint_close(&ck);
	return rc;
}

/* cases mutated copies of good, each through r: 0 or 1, a message with 1. */
static void
fuzz(const char *name, const char *good, reader r, long cases, const char *dir)
{
	buf orig = {0}, x = {0};
	char path[600];
	long i, fails = 0, refused = 0, silent = 0;
	mv_err e;

	if (read_file(good, &orig) || !orig.n) {
		CHECK(0, "fuzz %s: cannot read %s", name, good);
		return;
	}
	snprintf(path, sizeof path, "%s/fuzz-%s", dir, name);
	e.msg[0] = 0;
	CHECK(write_file(path, &orig) == 0 && r(path, &e) == 0, "fuzz %s: the good input reads (%s)",
	      name, e.msg);
	for (i = 0; i < cases; i++) {
		int k, m = 1 + (int)pick(4), rc;
		x.n = 0;
		if (reserve(&x, orig.n))
			break;
		memcpy(x.b, orig.b, orig.n), x.n = orig.n;
		for (k = 0; k < m; k++)
			mutate_once(&x);
		if (write_file(path, &x))
			break;
		e.msg[0] = 0;
		rc = r(path, &e);
		fails += rc != 0 && rc != 1;
		refused += rc == 1;
		silent += rc == 1 && !e.msg[0];
	}
	CHECK(i == cases && fails == 0 && silent == 0,
	      "fuzz %s: %ld mutated inputs, %ld refused with a message, none crashed or answered "
	      "other than 0 or 1 (%ld), none refused silently (%ld)", name, i, refused, fails, silent);
	remove(path);
	free(orig.b), free(x.b);
}

/* A small valid checkpoint, written by the library itself. */
static int
make_checkpoint(const char *path)
{
	mv_scene sc;
	mv_ibsim s;
	mv_err e;
	int rc;

	if (mv_scene_load(&sc, "taylor-green", &e) || mv_scene_set(&sc, "n=8,8", &e))
		return 1;
	rc = mv_ibsim_init(&s, &sc, &e) || mv_ibsim_step(&s, &e) || mv_ibsim_checkpoint(&s, path, &e);
	mv_ibsim_free(&s);
	return rc;
}

int
main(void)
{
	const char *env = getenv("MV_FUZZ_CASES");
	long cases = env ? atol(env) : 300;
	char dir[] = "/tmp/mv-fuzz-XXXXXX", ck[600], scene[600];
	mv_err e;

	if (!mkdtemp(dir)) {
		CHECK(0, "a temporary directory");
		return t_done();
	}
	if (mv_data_path("scenes/chamber.scene", scene, sizeof scene, &e)) {
		CHECK(0, "chamber.scene: %s", e.msg);
		return t_done();
	}
	if (mv_fft_setup(1, 0, &e)) {
		CHECK(0, "fft: %s", e.msg);
		return t_done();
	}
	fuzz("scene", scene, scene_reader, cases, dir);
	fuzz("params", "data/params/default.txt", params_reader, cases, dir);
	fuzz("points", "data/pressure/normal.txt", points_reader, cases, dir);
	fuzz("drive-table", "tests/unit/fuzz/drive-table.txt", series_reader, cases, dir);
	fuzz("drive-series", "tests/unit/fuzz/drive-series.txt", series_reader, cases, dir);
	fuzz("flow", "tests/unit/fuzz/flow.txt", flow_reader, cases, dir);
	fuzz("stream", "tests/unit/fuzz/small.mv", stream_reader, cases, dir);
	fuzz("mesh", "tests/unit/fuzz/mesh.mv", stream_reader, cases / 3, dir);
	snprintf(ck, sizeof ck, "%s/good.ckpt", dir);
	CHECK(make_checkpoint(ck) == 0, "a checkpoint to fuzz");
	fuzz("checkpoint", ck, checkpoint_reader, cases / 3, dir);
	remove(ck);
	mv_fft_cleanup();
	rmdir(dir);
	return t_done();
}
