/* checkpoint.c: fluid state files (checkpoint.h). */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "mv.h"

/* Everything the state's meaning depends on, as one line. */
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
		snprintf(buf + len, size - len, " rho %.17g mu %.17g dt %.17g convect %d visc %d exact %d",
		         fl->rho, fl->mu, fl->dt, fl->convect, fl->visc, fl->exact);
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

int
mv_checkpoint_write(const mv_fluid *fl, const char *path, mv_err *e)
{
	char fp[1024], tmp[1100];
	double *a[7];
	long len[7];
	int n = arrays(fl, a, len), i, bad = 0;
	FILE *f;

	fingerprint(fl, fp, sizeof fp);
	if (snprintf(tmp, sizeof tmp, "%s.tmp", path) >= (int)sizeof tmp)
		return mv_err_set(e, "checkpoint path too long");
	if (!(f = fopen(tmp, "wb")))
		return mv_err_set(e, "%s: %s", tmp, strerror(errno));
	fprintf(f, "mv-checkpoint %d\nfluid %s\nstep %ld have_old %d doubles %ld\n",
	        MV_CHECKPOINT_VERSION, fp, fl->step, fl->have_old, total(len, n));
	for (i = 0; i < n; i++)
		bad |= fwrite(a[i], sizeof(double), (size_t)len[i], f) != (size_t)len[i];
	fprintf(f, "\nend\n");
	bad |= ferror(f);
	if (fclose(f) || bad) {
		remove(tmp);
		return mv_err_set(e, "%s: write failed", tmp);
	}
	if (rename(tmp, path))
		return mv_err_set(e, "%s: %s", path, strerror(errno));
	return 0;
}

int
mv_checkpoint_read(mv_fluid *fl, const char *path, mv_err *e)
{
	char line[1200], fp[1024], want[1100];
	double *a[7];
	long len[7], step, count;
	int n = arrays(fl, a, len), i, version, have_old, ok = 1;
	FILE *f = fopen(path, "rb");

	if (!f)
		return mv_err_set(e, "%s: %s", path, strerror(errno));
	fingerprint(fl, fp, sizeof fp);
	snprintf(want, sizeof want, "fluid %s\n", fp);
	if (!fgets(line, sizeof line, f) || sscanf(line, "mv-checkpoint %d", &version) != 1) {
		fclose(f);
		return mv_err_set(e, "%s: not an mv-ibsim checkpoint", path);
	}
	if (version != MV_CHECKPOINT_VERSION) {
		fclose(f);
		return mv_err_set(e, "%s: checkpoint version %d, this program reads %d", path, version,
		                  MV_CHECKPOINT_VERSION);
	}
	if (!fgets(line, sizeof line, f) || strcmp(line, want)) {
		fclose(f);
		line[strcspn(line, "\n")] = 0;
		return mv_err_set(e, "%s: checkpoint of another fluid setup: has '%.300s', the scene gives '%.300s'",
		                  path, line + (strncmp(line, "fluid ", 6) ? 0 : 6), fp);
	}
	if (!fgets(line, sizeof line, f) ||
	    sscanf(line, "step %ld have_old %d doubles %ld", &step, &have_old, &count) != 3 ||
	    count != total(len, n) || step < 0) {
		fclose(f);
		return mv_err_set(e, "%s: bad step line or array size", path);
	}
	for (i = 0; i < n && ok; i++)
		ok = fread(a[i], sizeof(double), (size_t)len[i], f) == (size_t)len[i];
	ok = ok && fgets(line, sizeof line, f) && !strcmp(line, "\n") && fgets(line, sizeof line, f) &&
	     !strcmp(line, "end\n");
	fclose(f);
	if (!ok)
		return mv_err_set(e, "%s: truncated checkpoint", path);
	fl->step = step;
	fl->have_old = have_old;
	return 0;
}
