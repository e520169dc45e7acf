/* bench/interact: cost per Lagrangian point of IB spreading and
 * interpolation (lib/ib/interact.c), against a straight loop.
 *   interact DIM N NP THREADS REPS [sheet]
 * one row: ns per point of the weights (prepare: kernel weights, wall
 * images, sorting and binning), the serial loop (one thread, the
 * points in row order) of spread and of interpolation, and the binned spread
 * (slabs of one parity in parallel) and interpolation; grid N^DIM, periodic in 2D, the paper's walls (x, y) in
 * 3D, IB_5, np points at random or (sheet) on a plane z = const. */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"

static uint64_t seed = 7;

static double
rnd(void)
{
	return mv_num_uniform(&seed);
}

typedef double (*timed)(mv_interact *it, const double *F, double *const *f, double *U);

static double
t_spread_serial(mv_interact *it, const double *F, double *const *f, double *U)
{
	double t0 = mv_clock_now();
	(void)U;
	mv_interact_spread_serial(it, F, f);
	return mv_clock_now() - t0;
}

static double
t_spread(mv_interact *it, const double *F, double *const *f, double *U)
{
	double t0 = mv_clock_now();
	(void)U;
	mv_interact_spread(it, F, f);
	return mv_clock_now() - t0;
}

static double
t_interp(mv_interact *it, const double *F, double *const *f, double *U)
{
	double t0 = mv_clock_now();
	(void)F;
	mv_interact_interp(it, f, U);
	return mv_clock_now() - t0;
}

/* Best of reps, in ns per point. */
static double
best(timed fn, mv_interact *it, const double *F, double *const *f, double *U, int reps)
{
	double b = INFINITY;
	int r;

	for (r = 0; r < reps; r++)
		b = fmin(b, fn(it, F, f, U));
	return b * 1e9 / it->np;
}

int
main(int argc, char **argv)
{
	mv_grid g;
	mv_interact it;
	mv_err e;
	int dim, n[3], bc[3], d, c, th, reps, sheet;
	long np, p;
	double h[3], lo[3] = {0, 0, 0}, *X, *F, *U, *f[3] = {NULL, NULL, NULL}, tprep = INFINITY;
	double straight[2];

	if (argc < 6)
		return fprintf(stderr, "usage: interact DIM N NP THREADS REPS [sheet]\n"), 2;
	dim = atoi(argv[1]), np = atol(argv[3]), th = atoi(argv[4]), reps = atoi(argv[5]);
	sheet = argc > 6 && !strcmp(argv[6], "sheet");
	for (d = 0; d < 3; d++) {
		n[d] = atoi(argv[2]), h[d] = 1.0 / n[d];
		bc[d] = dim == 3 && d < 2 ? MV_BC_NOSLIP : MV_BC_PERIODIC;
	}
	if (mv_grid_init(&g, dim, n, h, lo, bc, &e) || mv_interact_init(&it, &g, MV_KERNEL_IB5, &e))
		return fprintf(stderr, "interact: %s\n", e.msg), 1;
	X = calloc(3 * (size_t)np, sizeof *X), F = calloc(3 * (size_t)np, sizeof *F);
	U = calloc(3 * (size_t)np, sizeof *U);
	for (p = 0; p < np; p++)
		for (d = 0; d < dim; d++) {
			X[3 * p + d] = 0.05 + 0.9 * rnd();
			if (sheet && d == dim - 1)
				X[3 * p + d] = 0.5 + 0.01 * rnd();
			F[3 * p + d] = rnd() - 0.5;
		}
	for (c = 0; c < dim; c++)
		f[c] = mv_grid_alloc(&g.u[c]);
	if (mv_interact_prepare(&it, np, X, &e))
		return fprintf(stderr, "interact: %s\n", e.msg), 1;
	omp_set_num_threads(1);
	straight[0] = best(t_spread_serial, &it, F, f, U, reps);
	straight[1] = best(t_interp, &it, F, f, U, reps);
	omp_set_num_threads(th);
	for (int r = 0; r < reps; r++) {
		double t0 = mv_clock_now();
		if (mv_interact_prepare(&it, np, X, &e))
			return fprintf(stderr, "interact: %s\n", e.msg), 1;
		tprep = fmin(tprep, mv_clock_now() - t0);
	}
	printf("%dD %-5d %-8ld %-5s %-7d %9.1f %9.1f %9.1f %9.1f %9.1f\n", dim, n[0], np,
	       sheet ? "sheet" : "box", th, tprep * 1e9 / np, straight[0], straight[1],
	       best(t_spread, &it, F, f, U, reps), best(t_interp, &it, F, f, U, reps));
	for (c = 0; c < dim; c++)
		mv_fft_free(f[c]);
	free(X), free(F), free(U);
	mv_interact_free(&it);
	mv_grid_free(&g);
	return 0;
}
