/* pressure.h: the driving pressures (paper: "Driving pressures", main text
 * and appendix; mv-model(7) section 8).
 *
 * A waveform is given by points (t_i, p_i), 0 <= t_1 < ... < t_n <= T.
 * Its periodic piecewise-linear interpolant runs linearly between points
 * and from (t_n, p_n) to (t_1 + T, p_1); when t_1 = 0 and t_n = T that
 * last piece is empty and the interpolant jumps from p_n to p_1 at T.  It
 * is smoothed by the periodic convolution with the bump
 *     phi(t) = (1/tau) cos^2(pi t / (2 tau)) on |t| < tau, 0 elsewhere,
 * computed in closed form, and represented by its Fourier series
 *     p(t) = a0 + sum_{j=1}^{n} a_j cos(2 pi j t/T) + b_j sin(2 pi j t/T)
 * with coefficients from an FFT of closely spaced samples.  Pressures are
 * in mmHg (multiply by MV_MMHG for dyn/cm^2), times in s.
 */
#ifndef MV_PRESSURE_H
#define MV_PRESSURE_H

#include <stdio.h>

#include "base/err.h"

#define MV_PRESSURE_MAXPTS 1024
/* |p| of a point, mmHg: far beyond any heart (300), far below overflow
 * in the smoothing and the series (1e308 made a table of nan) */
#define MV_PRESSURE_MAXP 1e5

typedef struct {
	int n;
	double t[MV_PRESSURE_MAXPTS], p[MV_PRESSURE_MAXPTS];
} mv_pressure_curve;

typedef struct {
	double period;                /* T, s */
	mv_pressure_curve atrial, ventricular;
} mv_pressure_points;

typedef struct {
	double tau;                   /* smoothing half-width, s; 0: none */
	int harmonics;                /* n, 600 */
	long samples;                 /* FFT samples per period, 65536 */
} mv_pressure_opts;

/* A pressure difference as its harmonics, P(t) = a0 + sum_j a_j
 * cos(2 pi j t / T) + b_j sin(2 pi j t / T) (mmHg; a run's drive of
 * either kind is drive.h's mv_drive). */
typedef struct {
	double period;                /* T, s */
	int n;                        /* harmonics */
	double a0;                    /* mean */
	double *a, *b;                /* a[j-1], b[j-1] for j = 1..n */
} mv_pressure_harmonics;

/* Hermite table of a series over one period: m intervals of width h. */
typedef struct {
	double period, h;
	long m;
	double *p, *d;                /* P and dP/dt at t = i h, i = 0..m */
} mv_pressure_table;

void mv_pressure_defaults(mv_pressure_opts *o);

/* Reads a points file (see data/pressure/normal.txt): "period T", then
 * "atrial" and "ventricular" each followed by lines "t p". */
int mv_pressure_read(mv_pressure_points *w, const char *path, mv_err *e);
/* Reads data/pressure/<name>.txt (normal, low, high, no-atrial-systole). */
int mv_pressure_scenario(mv_pressure_points *w, const char *name, mv_err *e);

/* The periodic piecewise-linear interpolant at any t. */
double mv_pressure_linear(const mv_pressure_curve *c, double period, double t);
/* Its periodic convolution with phi (tau <= T/2; tau = 0: the interpolant),
 * in closed form. */
double mv_pressure_smooth(const mv_pressure_curve *c, double period, double tau, double t);

/* Series of the smoothed curve: o->samples samples, FFTW, o->harmonics
 * terms.  s is allocated; free with mv_pressure_harmonics_free. */
int mv_pressure_fourier(const mv_pressure_curve *c, double period, const mv_pressure_opts *o,
                        mv_pressure_harmonics *s, mv_err *e);
/* Series of P = p_atrial - p_ventricular and of both pressures (any of
 * the three outputs may be NULL). */
int mv_pressure_drive(const mv_pressure_points *w, const mv_pressure_opts *o,
                      mv_pressure_harmonics *dp, mv_pressure_harmonics *atrial,
                      mv_pressure_harmonics *ventricular, mv_err *e);
void mv_pressure_harmonics_free(mv_pressure_harmonics *s);

/* P(t) at any t by the angle-addition recurrence: two sin/cos pairs per
 * call and 6 multiplies per harmonic (four interleaved chains); with dPdt
 * not NULL, one chain that also sums P'(t) into *dPdt. */
double mv_pressure_eval(const mv_pressure_harmonics *s, double t, double *dPdt);
/* P(t) with a sin and a cos per harmonic: the plain sum the tests and
 * bench/pressure.c hold mv_pressure_eval to. */
double mv_pressure_eval_naive(const mv_pressure_harmonics *s, double t);

/* The series file: comments '#', then T, then a0, then n lines "a_j b_j". */
int mv_pressure_harmonics_write(const mv_pressure_harmonics *s, FILE *f, mv_err *e);
int mv_pressure_harmonics_read(mv_pressure_harmonics *s, const char *path, mv_err *e);

/* Tabulates P and P' at m + 1 points over one period; evaluation is then
 * a cubic Hermite interpolation, O(1) per call. */
int mv_pressure_table_build(const mv_pressure_harmonics *s, long m, mv_pressure_table *tab, mv_err *e);
double mv_pressure_table_eval(const mv_pressure_table *tab, double t);
void mv_pressure_table_free(mv_pressure_table *tab);

#endif
