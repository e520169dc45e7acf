/* flux.h: the flow through the mitral ring, judged as the paper does
 * (section "Results -- variations in driving pressures", its flow table;
 * appendix "Reynolds number").
 *
 * A flow series has columns named t, dp and Q: time (s, strictly
 * increasing), the driving pressure difference dp = p_atrial -
 * p_ventricular (mmHg) and the flow through the ring Q (ml/s, positive
 * atrium to ventricle).  It is read as piecewise linear in t, and every
 * integral below is the exact integral of that interpolant (the trapezoid
 * rule, split where Q or dp changes sign).
 */
#ifndef MV_FLUX_H
#define MV_FLUX_H

#include "base/err.h"
#include "design/ring.h"
#include "stream/stream.h"

/* A flow series as read: n samples of t, dp and Q. */
typedef struct {
	long n;
	double *t, *dp, *q;
} mv_flux_samples;

/* One beat [t0, t1]: cumulative flows in ml, times in s, flows in ml/s. */
typedef struct {
	double t0, t1, duration;
	double total, positive, negative, systolic;  /* systolic: while dp < 0 */
	double forward_time;                         /* time with Q > 0 */
	double qmax;
	int complete;                                /* covers a whole period */
} mv_flux_beat;

/* Geometry and fluid of the Reynolds numbers Re = rho (Q/A) 2 rbar / mu. */
typedef struct {
	double area;     /* ring area A, cm^2 */
	double rbar;     /* mean distance of the ring to the origin, cm */
	double rho;      /* g/cm^3 */
	double mu;       /* Poise */
} mv_flux_ring;

/* Reads a flow series (path NULL or "-": stdin).  The columns are those
 * the header names: the last '#' line before the first row whose words
 * are all names (a letter or '_', then letters, digits, '_', and perhaps
 * a unit in brackets: "t[s]"); other '#' lines and text after a '#' are
 * comments.  t, dp and Q are found by name, once each, in any order among
 * other columns; a unit given must be s, mmHg and ml/s (or cm^3/s).
 * Every row has one finite number per named column.  0, or 1 with e
 * naming the line: no header, a column missing, a short or long row, a
 * non-number, a time that does not increase, fewer than two rows. */
int mv_flux_read(mv_flux_samples *s, const char *path, mv_err *e);
void mv_flux_free(mv_flux_samples *s);

/* Splits the series into beats [t_first + k period, t_first + (k+1)
 * period]; a last beat cut short is returned with complete = 0.  *out is
 * allocated (free it).  0, or 1 with e.  Sums that overflow come out
 * inf: the caller checks what it writes. */
int mv_flux_beats(const mv_flux_samples *s, double period, mv_flux_beat **out, long *nbeats, mv_err *e);
/* The complete beats from the first (second if skip_first) on, averaged
 * per beat (qmax: the largest), into *sum; *used gets their number.  A
 * series of no such beat (one shorter than a beat, or one beat and a
 * partial one with skip_first) has *used = 0 and sum all zeros, qmax NaN:
 * its table is its beats alone. */
void mv_flux_summary(const mv_flux_beat *b, long nb, int skip_first, mv_flux_beat *sum, long *used);
/* The volume (ml) through the ring in each slice [t0 + j width, t0 + (j + 1)
 * width] of every beat (the last slice ends with the beat): *nslice slices
 * a beat, v[k * *nslice + j] for beat k of b[0..nb-1], and in row nb their
 * mean over the beats mv_flux_summary averages (the complete ones, from
 * the second if skip_first; NaN when there is none).  A slice a partial
 * beat does not reach is NaN.  *v allocated.  0, or 1 with e: width not
 * in (0, period], or more than MV_FLUX_MAXSLICES slices a beat. */
#define MV_FLUX_MAXSLICES 10000
int mv_flux_slices(const mv_flux_samples *s, const mv_flux_beat *b, long nb, int skip_first,
                   double period, double width, double **v, long *nslice, mv_err *e);
/* Mean flow (L/min) and the mean flow while Q > 0 (ml/s) of a beat. */
double mv_flux_mean_lpm(const mv_flux_beat *b);
double mv_flux_forward_mean(const mv_flux_beat *b);

/* rho (q / A) 2 rbar / mu. */
double mv_flux_reynolds(const mv_flux_ring *g, double q);
/* The paper's geometry: A = pi r^2 (1 - dip/2 + 3 dip^2/16) (10.99 cm^2 for
 * the default ring), rbar = r (1 - dip/4) (1.778 cm). */
void mv_flux_ring_paper(double radius, double dip, mv_flux_ring *g);
/* The continuous ring of mv-ring: A = r^2 (pi - 4 dip/3), rbar the mean
 * of |X(theta)| over theta. */
void mv_flux_ring_exact(const mv_ring_opts *o, mv_flux_ring *g);
/* A ring stream: the polygon of its vertices of region ring, in stream
 * order: its area and its mean distance to the origin by arc length
 * (1.8706 cm for the fine default ring, 0.15% below the mean over theta). */
int mv_flux_ring_stream(const mv_stream *s, mv_flux_ring *g, mv_err *e);

/* Running integral of Q from the first sample, ml, into cum[0..n-1] (the
 * plot's right axis). */
void mv_flux_cumulative(const mv_flux_samples *s, double *cum);
/* The S1 sound as the paper made it: Q through a natural cubic spline,
 * sampled at rate (44100) over the whole series, kept where dp < 0 and
 * zero elsewhere, scaled so the largest |sample| is 1.  *x allocated. */
int mv_flux_sound(const mv_flux_samples *s, long rate, double **x, long *n, mv_err *e);

#endif
