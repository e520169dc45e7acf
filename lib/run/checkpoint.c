/* checkpoint.c: run state files (checkpoint.h). */
#include <errno.h>
#include <inttypes.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/afile.h"
#include "run/checkpoint.h"
#include "base/err.h"
#include "fluid/fluid.h"
#include "fluid/grid.h"
#include "stream/stream.h"

/* Everything the fluid state's meaning depends on, but dt (a restart may
 * change it), as one line. */
static void
fingerprint(const mv_fluid *fl, char *buf, size_t size)
{
	const mv_grid *g = &fl->g;
	size_t len;
	int d;

	len = (size_t)snprintf(buf, size, "dim %d", g->dim);
	for (d = 0; d < g->dim && len < size; d++)
		len += (size_t)snprintf(buf + len, size - len, " n%d %d h%d %.17g lo%d %.17g bc%d %d", d,
		                        g->n[d], d, g->h[d], d, g->lo[d], d, g->bc[d]);
	if (len < size)
		snprintf(buf + len, size - len, " rho %.17g mu %.17g convect %d visc %d exact %d", fl->rho,
		         fl->mu, fl->convect, fl->visc, fl->exact);
}

/* The state arrays in file order; returns their count. */
static int
arrays(const mv_fluid *fl, double **a, long *len)
{
	int c, n = 0;

	for (c = 0; c < fl->g.dim; c++)
		a[n] = fl->u[c], len[n++] = fl->g.u[c].size;
	a[n] = fl->p, len[n++] = fl->g.p.size;
	for (c = 0; c < fl->g.dim; c++)
		a[n] = fl->eold[c], len[n++] = fl->g.u[c].size;
	return n;
}

static long
total(const long *len, int n)
{
	long t = 0;
	int i;

	for (i = 0; i < n; i++)
		t += len[i];
	return t;
}

/* FNV-1a, 64 bits: cheap, and any changed byte changes it. */
uint64_t
mv_checkpoint_hash(uint64_t h, const void *p, size_t n)
{
	const unsigned char *b = p;
	size_t i;

	for (i = 0; i < n; i++)
		h = (h ^ b[i]) * 1099511628211u;
	return h;
}
#define fnv mv_checkpoint_hash
#define FNV_START MV_CHECKPOINT_HASH_START

typedef struct {
	FILE *f;
	uint64_t h;
	int bad;
} sink;

static void
put(sink *k, const void *p, size_t n)
{
	k->h = fnv(k->h, p, n);
	k->bad |= fwrite(p, 1, n, k->f) != n;
}

static void
putf(sink *k, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static void
putf(sink *k, const char *fmt, ...)
{
	char buf[2048];
	va_list ap;
	int n;

	va_start(ap, fmt);
	n = vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	if (n < 0 || n >= (int)sizeof buf)
		k->bad = 1;
	else
		put(k, buf, (size_t)n);
}

/* The structure as mv stream text in memory (*text malloc'ed). */
static int
stream_text(const mv_stream *s, char **text, size_t *len, mv_err *e)
{
	FILE *m = open_memstream(text, len);
	int rc;

	if (!m)
		return mv_err_set(e, "checkpoint: out of memory for the structure");
	rc = mv_stream_write(s, m, NULL, e);   /* no provenance: a restart writes the same bytes */
	if (fclose(m) && !rc)
		rc = mv_err_set(e, "checkpoint: out of memory for the structure");
	if (rc)
		free(*text), *text = NULL;
	return rc;
}

static void
write_body(sink *k, const mv_fluid *fl, const char *run, const double *state, int nstate,
           const char *text, size_t tlen)
{
	char fp[1024];
	double *a[7];
	long len[7];
	int n = arrays(fl, a, len), i;

	fingerprint(fl, fp, sizeof fp);
	putf(k, "mv-checkpoint %d\nfluid %s\n", MV_CHECKPOINT_VERSION, fp);
	putf(k, "step %ld have_old %d doubles %ld dt %a t_base %a step_base %ld\n", fl->step,
	     fl->have_old, total(len, n), fl->dt, fl->t_base, fl->step_base);
	for (i = 0; i < n; i++)
		put(k, a[i], (size_t)len[i] * sizeof(double));
	putf(k, "\nrun %s\nstate %d", run ? run : "", nstate);
	for (i = 0; i < nstate; i++)
		putf(k, " %a", state[i]);
	putf(k, "\nstructure %zu\n", tlen);
	if (tlen)
		put(k, text, tlen);
}

int
mv_checkpoint_write(const mv_fluid *fl, const char *run, const double *state, int nstate,
                    const mv_stream *structure, const char *path, mv_err *e)
{
	char *text = NULL;
	size_t tlen = 0;
	sink k = {.h = FNV_START};
	mv_afile a;

	if (nstate < 0 || nstate > MV_CHECKPOINT_MAXSTATE || (run && strchr(run, '\n')))
		return mv_err_set(e, "checkpoint: bad run state");
	if (structure && stream_text(structure, &text, &tlen, e))
		return 1;
	if (mv_afile_open(&a, path, e)) {
		free(text);
		return mv_err_prefix(e, "checkpoint");
	}
	k.f = a.f;
	write_body(&k, fl, run, state, nstate, text, tlen);
	free(text);
	k.bad |= fprintf(k.f, "checksum %016" PRIx64 "\nend\n", k.h) < 0;
	if (k.bad) {
		mv_afile_drop(&a);
		return mv_err_set(e, "checkpoint %s.tmp: write failed (disk full?)", path);
	}
	return mv_afile_commit(&a, 0, e) ? mv_err_prefix(e, "checkpoint") : 0;
}

static int
slurp(const char *path, char **buf, size_t *len, mv_err *e)
{
	FILE *f = fopen(path, "rb");
	size_t cap = 1 << 16, n = 0, got;
	char *b = NULL, *nb;

	if (!f)
		return mv_err_set(e, "--restart %s: %s", path, strerror(errno));
	do {
		if (n == cap || !b) {
			cap = b ? 2 * cap : cap;
			if (!(nb = realloc(b, cap + 1))) {
				free(b), fclose(f);
				return mv_err_set(e, "--restart %s: out of memory", path);
			}
			b = nb;
		}
		got = fread(b + n, 1, cap - n, f);
		n += got;
	} while (got);
	if (ferror(f)) {
		free(b), fclose(f);
		return mv_err_set(e, "--restart %s: %s", path, strerror(errno));
	}
	fclose(f);
	b[n] = 0;
	*buf = b, *len = n;
	return 0;
}

/* The next line of ck->buf from *at (without its newline) into line. */
static int
next_line(const mv_checkpoint *ck, size_t *at, char *line, size_t size)
{
	const char *p = ck->buf + *at, *nl = memchr(p, '\n', ck->len - *at);
	size_t n;

	if (*at >= ck->len || !nl || (n = (size_t)(nl - p)) >= size)
		return 1;
	memcpy(line, p, n);
	line[n] = 0;
	*at += n + 1;
	return 0;
}

/* "checksum HEX\nend\n" closes the file; every byte before it is summed. */
static int
check_sum(mv_checkpoint *ck, mv_err *e)
{
	static const char tail[] = "\nend\n";
	size_t tl = sizeof tail - 1, at;
	const char *cs;
	uint64_t want;

	if (ck->len < tl + 26 || memcmp(ck->buf + ck->len - tl, tail, tl))
		return mv_err_set(e, "--restart %s: truncated checkpoint, or something appended to it "
		                  "(it does not end with its end line)", ck->path);
	at = ck->len - tl - 25;
	cs = ck->buf + at;
	if (memcmp(cs, "checksum ", 9) || sscanf(cs + 9, "%16" SCNx64, &want) != 1)
		return mv_err_set(e, "--restart %s: truncated checkpoint (no checksum line)", ck->path);
	if (fnv(FNV_START, ck->buf, at) != want)
		return mv_err_set(e, "--restart %s: checksum mismatch: the file was changed or damaged "
		                  "after it was written", ck->path);
	ck->len = at;   /* the body */
	return 0;
}

static int
parse_state(mv_checkpoint *ck, const char *line, mv_err *e)
{
	const char *p = line + 6;
	char *end;
	long n = strtol(p, &end, 10);
	int i;

	if (strncmp(line, "state ", 6) || end == p || n < 0 || n > MV_CHECKPOINT_MAXSTATE)
		return mv_err_set(e, "--restart %s: bad state line", ck->path);
	ck->nstate = (int)n;
	for (i = 0, p = end; i < ck->nstate; i++, p = end) {
		ck->state[i] = strtod(p, &end);
		if (end == p)
			return mv_err_set(e, "--restart %s: bad state line", ck->path);
	}
	return 0;
}

static int
parse_structure(mv_checkpoint *ck, size_t at, mv_err *e)
{
	char line[64];
	size_t bytes;
	FILE *m;
	int rc;

	if (next_line(ck, &at, line, sizeof line) || sscanf(line, "structure %zu", &bytes) != 1 ||
	    bytes != ck->len - at)
		return mv_err_set(e, "--restart %s: bad structure line", ck->path);
	if (!bytes)
		return 0;
	if (!(m = fmemopen(ck->buf + at, bytes, "r")))
		return mv_err_set(e, "--restart %s: out of memory", ck->path);
	rc = mv_stream_read(&ck->structure, m, ck->path, e);
	fclose(m);
	return rc ? mv_err_prefix(e, "--restart: structure") : 0;
}

static int
parse(mv_checkpoint *ck, mv_err *e)
{
	char line[2100];
	size_t at = 0;
	int version;

	if (next_line(ck, &at, line, sizeof line) || sscanf(line, "mv-checkpoint %d", &version) != 1)
		return mv_err_set(e, "--restart %s: not an mv-ibsim checkpoint", ck->path);
	if (version != MV_CHECKPOINT_VERSION)
		return mv_err_set(e, "--restart %s: checkpoint version %d, this program reads %d",
		                  ck->path, version, MV_CHECKPOINT_VERSION);
	if (check_sum(ck, e))
		return 1;
	if (next_line(ck, &at, line, sizeof line) || strncmp(line, "fluid ", 6) ||
	    strlen(line + 6) >= sizeof ck->fluid)
		return mv_err_set(e, "--restart %s: bad fluid line", ck->path);
	strcpy(ck->fluid, line + 6);
	if (next_line(ck, &at, line, sizeof line) ||
	    sscanf(line, "step %ld have_old %d doubles %ld dt %la t_base %la step_base %ld", &ck->step,
	           &ck->have_old, &ck->doubles, &ck->dt, &ck->t_base, &ck->step_base) != 6 ||
	    ck->step < 0 || ck->doubles < 0 || !(ck->dt > 0))
		return mv_err_set(e, "--restart %s: bad step line", ck->path);
	ck->fluid_at = at;
	if ((size_t)ck->doubles > (ck->len - at) / sizeof(double))
		return mv_err_set(e, "--restart %s: truncated checkpoint", ck->path);
	at += (size_t)ck->doubles * sizeof(double);
	if (next_line(ck, &at, line, sizeof line) || line[0] ||
	    next_line(ck, &at, line, sizeof line) || strncmp(line, "run ", 4) ||
	    strlen(line + 4) >= sizeof ck->run)
		return mv_err_set(e, "--restart %s: bad run line", ck->path);
	strcpy(ck->run, line + 4);
	if (next_line(ck, &at, line, sizeof line) || parse_state(ck, line, e))
		return mv_err_set(e, "--restart %s: bad state line", ck->path);
	return parse_structure(ck, at, e);
}

int
mv_checkpoint_open(mv_checkpoint *ck, const char *path, mv_err *e)
{
	*ck = (mv_checkpoint){0};
	if (snprintf(ck->path, sizeof ck->path, "%s", path) >= (int)sizeof ck->path)
		return mv_err_set(e, "--restart: path too long");
	if (slurp(path, &ck->buf, &ck->len, e) || parse(ck, e)) {
		mv_checkpoint_close(ck);
		return 1;
	}
	return 0;
}

int
mv_checkpoint_load(const mv_checkpoint *ck, mv_fluid *fl, mv_err *e)
{
	char fp[1024];
	double *a[7];
	long len[7];
	int n = arrays(fl, a, len), i;
	size_t at = ck->fluid_at;

	fingerprint(fl, fp, sizeof fp);
	if (strcmp(fp, ck->fluid))
		return mv_err_set(e, "--restart %s: checkpoint of another fluid setup: has '%.300s', the "
		                  "scene gives '%.300s'", ck->path, ck->fluid, fp);
	if (ck->doubles != total(len, n))
		return mv_err_set(e, "--restart %s: %ld doubles, the scene's fluid has %ld", ck->path,
		                  ck->doubles, total(len, n));
	for (i = 0; i < n; i++) {
		memcpy(a[i], ck->buf + at, (size_t)len[i] * sizeof(double));
		at += (size_t)len[i] * sizeof(double);
	}
	fl->step = ck->step;
	if (fl->dt == ck->dt) {
		fl->have_old = ck->have_old, fl->t_base = ck->t_base, fl->step_base = ck->step_base;
	} else {
		/* a new dt: the time goes on from here; AB2's old terms belong to the old dt */
		fl->have_old = 0;
		fl->t_base = ck->t_base + (double)(ck->step - ck->step_base) * ck->dt;
		fl->step_base = ck->step;
	}
	return 0;
}

void
mv_checkpoint_close(mv_checkpoint *ck)
{
	free(ck->buf);
	mv_stream_free(ck->structure);
	*ck = (mv_checkpoint){0};
}
