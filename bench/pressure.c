/* bench/pressure: truncation error of the driving-pressure series against
 * the number of harmonics, and the cost of evaluating it at every step of
 * one beat at paper resolution (dt = 1.5e-6 s: 533,334 steps) three ways:
 * a sin and cos per harmonic, the angle-addition recurrence, and a cubic
 * Hermite table.  Usage: pressure [steps]. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "mv.h"

static double
now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Max |series - smoothed waveform| over 8000 times of one period. */
static double
truncation(const mv_pressure_points *w, const mv_pressure_harmonics *s, double tau)
{
	double err = 0;
	int k;

	for (k = 0; k < 8000; k++) {
		double t = w->period * (k + 0.5) / 8000;
		double ex = mv_pressure_smooth(&w->atrial, w->period, tau, t) -
		            mv_pressure_smooth(&w->ventricular, w->period, tau, t);
		err = fmax(err, fabs(mv_pressure_eval(s, t, NULL) - ex));
	}
	return err;
}

/* Seconds per recurrence evaluation, timed over n evaluations. */
static double
per_eval(const mv_pressure_harmonics *s, long n, double *sink)
{
	double t0 = now();
	long k;

	for (k = 0; k < n; k++)
		*sink += mv_pressure_eval(s, 1.5e-6 * (double)k, NULL);
	return (now() - t0) / (double)n;
}

static int
harmonics_study(const mv_pressure_points *w, double *sink)
{
	static const int ns[] = {25, 50, 100, 150, 200, 300, 400, 600, 800, 1200, 1600};
	mv_pressure_opts o;
	mv_pressure_harmonics s;
	mv_err e;
	size_t i;

	mv_pressure_defaults(&o);
	printf("# harmonics  max|error|[mmHg]  ns/eval(recurrence)\n");
	for (i = 0; i < sizeof ns / sizeof ns[0]; i++) {
		o.harmonics = ns[i];
		if (mv_pressure_drive(w, &o, &s, NULL, NULL, &e)) {
			fprintf(stderr, "pressure: %s\n", e.msg);
			return 1;
		}
		printf("%5d  %.3e  %8.1f\n", ns[i], truncation(w, &s, o.tau), 1e9 * per_eval(&s, 200000, sink));
		mv_pressure_harmonics_free(&s);
	}
	return 0;
}

/* One beat of steps evaluated three ways; the differences between them. */
static int
steps_study(const mv_pressure_points *w, long steps, double *sink)
{
	mv_pressure_opts o;
	mv_pressure_harmonics s;
	mv_pressure_table tab;
	double *ref = malloc((size_t)steps * sizeof *ref), t0, tn, tr, tb, tbuild, dr = 0, dt = 0;
	mv_err e;
	long k;

	mv_pressure_defaults(&o);
	if (!ref || mv_pressure_drive(w, &o, &s, NULL, NULL, &e))
		return 1;
	t0 = now();
	for (k = 0; k < steps; k++)
		ref[k] = mv_pressure_eval_naive(&s, 1.5e-6 * (double)k);
	tn = now() - t0;
	t0 = now();
	for (k = 0; k < steps; k++) {
		double p = mv_pressure_eval(&s, 1.5e-6 * (double)k, NULL);
		dr = fmax(dr, fabs(p - ref[k]));
	}
	tr = now() - t0;
	t0 = now();
	if (mv_pressure_table_build(&s, 65536, &tab, &e))
		return 1;
	tbuild = now() - t0;
	t0 = now();
	for (k = 0; k < steps; k++) {
		double p = mv_pressure_table_eval(&tab, 1.5e-6 * (double)k);
		dt = fmax(dt, fabs(p - ref[k]));
	}
	tb = now() - t0;
	printf("\n# %ld steps of dt = 1.5e-6 s, 600 harmonics\n"
	       "# method            total[s]  ns/step  max|P - naive|[mmHg]\n"
	       "naive_sin_cos      %8.3f  %7.1f  0\n"
	       "recurrence         %8.3f  %7.1f  %.2e\n"
	       "hermite_table      %8.3f  %7.1f  %.2e   (65536 intervals, built in %.3f s)\n"
	       "# speed-up over naive: recurrence %.1fx, table %.1fx (table incl. build %.1fx)\n",
	       steps, tn, 1e9 * tn / steps, tr, 1e9 * tr / steps, dr, tb, 1e9 * tb / steps, dt, tbuild,
	       tn / tr, tn / tb, tn / (tb + tbuild));
	*sink += ref[steps / 2];
	mv_pressure_table_free(&tab);
	mv_pressure_harmonics_free(&s);
	free(ref);
	return 0;
}

int
main(int argc, char **argv)
{
	mv_pressure_points w;
	double sink = 0;
	long steps = argc > 1 ? atol(argv[1]) : 533334;
	mv_err e;

	if (steps < 1 || mv_pressure_scenario(&w, "normal", &e)) {
		fprintf(stderr, "pressure: %s\n", steps < 1 ? "usage: pressure [steps]" : e.msg);
		return 1;
	}
	if (harmonics_study(&w, &sink) || steps_study(&w, steps, &sink))
		return 1;
	fprintf(stderr, "(checksum %g)\n", sink);
	return 0;
}
