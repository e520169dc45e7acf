/* tune: what the warm start of mv-tune saves.  One coefficient changed in
 * a converged design, solved from the previous solution as mv-tune's
 * server does (mv_tune_change, the time it measures), against the same
 * design solved from the mesh's guess (mv_tune_new, mv-tune's first
 * solve) with mv-tune's options and with the recipe of mv-equilibrium.
 *
 *   tune N REPS
 *
 * prints one row per change: N, the change, the median and the largest
 * warm time (s), its Newton steps and stages; the median cold time with
 * mv-tune's options and its steps, with the recipe of mv-equilibrium and
 * its steps; the two cold times over the warm one.  Each repeat starts from the base design (undo:
 * no solve). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "base/opt.h"
#include "stream/stream.h"
#include "design/params.h"
#include "design/sparse.h"
#include "design/newton.h"
#include "design/equil.h"
#include "design/solve.h"
#include "tune/tune.h"

#define MAXREPS 64

typedef struct {
	const char *key;   /* a coefficient, "pressure" or "N" */
	double factor;
} change;

static const change changes[] = {
	{"alpha_ant", 1.05}, {"alpha_ant", 0.95}, {"b_post", 1.05},
	{"pressure", 0.95}, {"N", 2},
};

static int
cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

static double
median(double *v, int n)
{
	qsort(v, (size_t)n, sizeof *v, cmp);
	return v[n / 2];
}

static void
changed(const mv_tune_design *base, const change *c, mv_tune_design *d)
{
	mv_param *p;

	*d = *base;
	if (!strcmp(c->key, "pressure"))
		d->p *= c->factor;
	else if (!strcmp(c->key, "N"))
		d->N = (long)(d->N * c->factor);
	else if ((p = (mv_param *)mv_params_find(&d->par, c->key)))
		p->v[0] *= c->factor;
}

/* One row: reps warm changes (undone after each) and reps cold solves. */
/* The seconds and Newton steps of d solved from the mesh with so. */
static int
solve_cold(const mv_tune_design *d, const mv_solve *so, double *sec, long *steps, mv_err *e)
{
	mv_tune *c;

	if (mv_tune_new(&c, d, so, e))
		return 1;
	*sec = mv_tune_last(c)->seconds;
	*steps = mv_tune_last(c)->iterations;
	mv_tune_free(c);
	return 0;
}

static int
row(mv_tune *t, const mv_solve *so, const mv_solve *recipe, const change *c, int reps,
    mv_err *e)
{
	char what[64];
	double warm[MAXREPS], cold[MAXREPS], slow[MAXREPS], wmax = 0;
	long wsteps = 0, wstages = 0, csteps = 0, rsteps = 0;
	mv_tune_design d;
	int r;

	changed(mv_tune_current(t), c, &d);
	if (d.N > MV_TUNE_MAXN)
		return 0;
	for (r = 0; r < reps; r++) {
		if (mv_tune_change(t, &d, e))
			return 1;
		warm[r] = mv_tune_last(t)->seconds;
		wmax = warm[r] > wmax ? warm[r] : wmax;
		wsteps = mv_tune_last(t)->iterations;
		wstages = mv_tune_last(t)->stages;
		if (mv_tune_undo(t, e) || solve_cold(&d, so, &cold[r], &csteps, e) ||
		    solve_cold(&d, recipe, &slow[r], &rsteps, e))
			return 1;
	}
	snprintf(what, sizeof what, "%s x%g", c->key, c->factor);
	printf("%5ld %-18s %8.4f %8.4f %5ld %6ld %8.4f %5ld %8.4f %5ld %6.1f %6.1f\n",
	       mv_tune_current(t)->N, what, median(warm, reps), wmax, wsteps, wstages,
	       median(cold, reps), csteps, median(slow, reps), rsteps,
	       median(cold, reps) / median(warm, reps), median(slow, reps) / median(warm, reps));
	return 0;
}

int
main(int argc, char **argv)
{
	mv_tune_design d;
	mv_solve so, recipe;
	mv_tune *t = NULL;
	mv_err e;
	long N = argc > 1 ? atol(argv[1]) : 64;
	int reps = argc > 2 ? atoi(argv[2]) : 5, i, rc = 0;

	if (reps < 1 || reps > MAXREPS)
		reps = 5;
	mv_tune_defaults(&so);
	mv_solve_defaults(&recipe, 20, 0);
	d.N = N;
	d.p = 100 * MV_MMHG;
	if (mv_params_defaults(&d.par, &e) || mv_tune_new(&t, &d, &so, &e)) {
		fprintf(stderr, "tune: %s\n", e.msg);
		return 1;
	}
	for (i = 0; !rc && i < (int)(sizeof changes / sizeof *changes); i++)
		rc = row(t, &so, &recipe, &changes[i], reps, &e);
	mv_tune_free(t);
	if (rc)
		fprintf(stderr, "tune: %s\n", e.msg);
	return rc;
}
