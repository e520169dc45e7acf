/* bench/fluid: cost of the Navier-Stokes step against the FFTW transforms
 * it needs, and Taylor-Green work-precision.
 *   fluid speed NX NY NZ THREADS STEPS   one row: ns/cell/step of the
 *       implicit and explicit-viscosity steps (paper's box: walls in x, y,
 *       periodic z, convection on), of their transforms, of one Poisson solve;
 *       each the best of REPS interleaved repetitions
 *   fluid tg N DT CONVECT                  one row: wall time, max error
 *   fluid count MODE NX NY NZ STEPS        STEPS of MODE (impl, expl: steps;
 *       fft: the transforms of one implicit step; poisson: solves) inside
 *       counted(), after one uncounted warm-up, for
 *       valgrind --tool=callgrind --toggle-collect=counted */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"

static int
fluid(mv_fluid *fl, const int *n, int visc, mv_err *e)
{
	mv_fluid_opts o = {.dim = 3, .bc = {MV_BC_NOSLIP, MV_BC_NOSLIP, MV_BC_PERIODIC}, .rho = 1,
	                   .mu = 0.04, .dt = 1e-4, .convect = 1, .visc = visc};
	int d;

	for (d = 0; d < 3; d++)
		o.n[d] = n[d], o.h[d] = 6.0 / n[0];
	if (mv_fluid_init(fl, &o, e))
		return 1;
	fl->force[2] = 100;
	return 0;
}

/* Seconds per step over steps steps after one warm-up step. */
static double
time_steps(mv_fluid *fl, int steps, mv_err *e)
{
	double t0;
	int s;

	if (mv_fluid_step(fl, e))
		return -1;
	t0 = mv_clock_now();
	for (s = 0; s < steps; s++)
		if (mv_fluid_step(fl, e))
			return -1;
	return (mv_clock_now() - t0) / steps;
}

/* The transforms one implicit step does: forward and backward of each
 * velocity component and of the pressure. */
static int
transforms(mv_fluid *fl, mv_err *e)
{
	const mv_grid *g = &fl->g;
	int c;

	for (c = 0; c <= 3; c++) {
		const mv_stag *s = c < 3 ? &g->u[c] : &g->p;
		double *x = c < 3 ? fl->w[c] : fl->phi;
		if (mv_stokes_transform(g, s, x, 1, e) || mv_stokes_transform(g, s, x, 0, e))
			return 1;
	}
	return 0;
}

/* Seconds for those transforms, and for one Poisson solve. */
static int
time_transforms(mv_fluid *fl, int reps, double *fft, double *poisson, mv_err *e)
{
	double t0;
	int r;

	t0 = mv_clock_now();
	for (r = 0; r < reps; r++)
		if (transforms(fl, e))
			return 1;
	*fft = (mv_clock_now() - t0) / reps;
	t0 = mv_clock_now();
	for (r = 0; r < reps; r++)
		if (mv_stokes_solve(&fl->g, &fl->g.p, fl->phi, 0, -1, e))
			return 1;
	*poisson = (mv_clock_now() - t0) / reps;
	return 0;
}

/* Repetitions per measurement: the best one is kept, since the cores are
 * shared and interference only ever adds time. */
enum { REPS = 5 };

static int
speed(char **argv, mv_err *e)
{
	int n[3] = {atoi(argv[0]), atoi(argv[1]), atoi(argv[2])}, threads = atoi(argv[3]);
	int steps = atoi(argv[4]), r;
	double cells = (double)n[0] * n[1] * n[2], impl = INFINITY, expl = INFINITY;
	double fft = INFINITY, poisson = INFINITY, t, f, p;
	mv_fluid fi, fe;

	if (mv_fft_setup(threads, 0, e) || fluid(&fi, n, MV_VISC_IMPLICIT, e) ||
	    fluid(&fe, n, MV_VISC_EXPLICIT, e))
		return 1;
	/* interleaved, so a busy spell on the machine hits every column alike */
	for (r = 0; r < REPS; r++) {
		if ((t = time_steps(&fi, steps, e)) < 0)
			return 1;
		impl = fmin(impl, t);
		if (time_transforms(&fi, steps, &f, &p, e))
			return 1;
		fft = fmin(fft, f), poisson = fmin(poisson, p);
		if ((t = time_steps(&fe, steps, e)) < 0)
			return 1;
		expl = fmin(expl, t);
	}
	mv_fluid_free(&fi);
	mv_fluid_free(&fe);
	printf("%dx%dx%d %d %.1f %.1f %.2f %.1f %.1f %.2f\n", n[0], n[1], n[2], threads,
	       1e9 * impl / cells, 1e9 * fft / cells, impl / fft, 1e9 * expl / cells,
	       1e9 * poisson / cells, expl / poisson);
	return 0;
}

/* One of count's units of work, the same as the timed ones. */
static int
unit(mv_fluid *fl, const char *mode, mv_err *e)
{
	if (!strcmp(mode, "fft"))
		return transforms(fl, e);
	if (!strcmp(mode, "poisson"))
		return mv_stokes_solve(&fl->g, &fl->g.p, fl->phi, 0, -1, e);
	return mv_fluid_step(fl, e);
}

/* The instructions callgrind counts: reps units (noinline, so named). */
__attribute__((noinline)) static int
counted(mv_fluid *fl, const char *mode, int reps, mv_err *e)
{
	int r;

	for (r = 0; r < reps; r++)
		if (unit(fl, mode, e))
			return 1;
	return 0;
}

static int
count(char **argv, mv_err *e)
{
	int n[3] = {atoi(argv[1]), atoi(argv[2]), atoi(argv[3])}, steps = atoi(argv[4]);
	mv_fluid fl;

	if (mv_fft_setup(1, 0, e) ||
	    fluid(&fl, n, strcmp(argv[0], "expl") ? MV_VISC_IMPLICIT : MV_VISC_EXPLICIT, e))
		return 1;
	if (unit(&fl, argv[0], e) || counted(&fl, argv[0], steps, e))
		return 1;
	mv_fluid_free(&fl);
	return 0;
}

static int
tg(char **argv, mv_err *e)
{
	int n = atoi(argv[0]), convect = atoi(argv[2]);
	double dt = atof(argv[1]), L = 1, nu = 0.01, k = 2 * M_PI, t0, wall;
	mv_fluid_opts o = {.dim = 2, .n = {n, n}, .h = {L / n, L / n}, .rho = 1, .mu = nu, .dt = dt,
	                   .convect = convect, .visc = MV_VISC_AUTO, .explicit_limit = 0.01};
	mv_fluid fl;
	long s, steps = lround(0.5 / dt);

	if (mv_fft_setup(1, 0, e) || mv_fluid_init(&fl, &o, e))
		return 1;
	mv_flow_taylor_green(&fl.g, 0, 1, 1, k, nu, 0, fl.u);
	t0 = mv_clock_now();
	for (s = 0; s < steps; s++)
		if (mv_fluid_step(&fl, e))
			return 1;
	wall = mv_clock_now() - t0;
	printf("%d %g %ld %.4g %.4g %s %s\n", n, dt, steps, wall,
	       mv_flow_taylor_green_error(&fl.g, 0, 1, 1, k, nu, mv_fluid_time(&fl), fl.u),
	       fl.visc == MV_VISC_EXPLICIT ? "explicit" : "implicit", convect ? "on" : "off");
	mv_fluid_free(&fl);
	return 0;
}

int
main(int argc, char **argv)
{
	mv_err e;
	int rc;

	if (argc == 7 && !strcmp(argv[1], "speed"))
		rc = speed(argv + 2, &e);
	else if (argc == 5 && !strcmp(argv[1], "tg"))
		rc = tg(argv + 2, &e);
	else if (argc == 7 && !strcmp(argv[1], "count"))
		rc = count(argv + 2, &e);
	else {
		fprintf(stderr, "usage: fluid speed NX NY NZ THREADS STEPS | fluid tg N DT CONVECT | "
		                "fluid count MODE NX NY NZ STEPS\n");
		return 2;
	}
	if (rc)
		fprintf(stderr, "fluid: %s\n", e.msg);
	return rc;
}
