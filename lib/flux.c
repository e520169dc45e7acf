/* flux.c: flow tables and Reynolds numbers (paper: flow table of section
 * "Results -- variations in driving pressures"; appendix "Reynolds
 * number"), the S1 sound and the flow plot. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"

/* ---- reading ------------------------------------------------------------ */

void
mv_flux_free(mv_flux_series *s)
{
	free(s->t);
	free(s->dp);
	free(s->q);
	memset(s, 0, sizeof *s);
}

/* Appends one row, growing the arrays. */
static int
push(mv_flux_series *s, long *cap, const double v[3], mv_err *e)
{
	if (s->n == *cap) {
		long ncap = *cap ? 2 * *cap : 1024;
		double **a[3] = {&s->t, &s->dp, &s->q};
		int k;

		for (k = 0; k < 3; k++) {
			double *p = mv_grow(*a[k], (size_t)ncap, sizeof *p);
			if (!p)
				return mv_err_set(e, "out of memory after %ld rows", s->n);
			*a[k] = p;
		}
		*cap = ncap;
	}
	s->t[s->n] = v[0];
	s->dp[s->n] = v[1];
	s->q[s->n++] = v[2];
	return 0;
}

/* One row: at least three numbers, the time after the last one. */
static int
row(mv_flux_series *s, mv_text *r, char *line, long *cap, mv_err *e)
{
	double v[64];
	int n = mv_text_numbers(r, line, v, 64, e);

	if (n < 0)
		return 1;
	if (n < 3)
		return mv_err_set(e, "%s:%ld: expected 't[s] dp[mmHg] Q[ml/s]', got %d column%s", r->name,
		                  r->line, n, n == 1 ? "" : "s");
	if (s->n && !(v[0] > s->t[s->n - 1]))
		return mv_err_set(e, "%s:%ld: time %.17g does not follow %.17g: times must increase",
		                  r->name, r->line, v[0], s->t[s->n - 1]);
	return push(s, cap, v, e);
}

int
mv_flux_read(mv_flux_series *s, const char *path, mv_err *e)
{
	mv_text r;
	char *line;
	long cap = 0;
	int got, rc = 0;

	memset(s, 0, sizeof *s);
	if (mv_text_open(&r, path, e))
		return 1;
	while (!rc && (got = mv_text_next(&r, &line, e)) == 1)
		rc = row(s, &r, line, &cap, e);
	if (!rc && got)
		rc = 1;
	if (!rc && s->n < 2)
		rc = mv_err_set(e, "%s: %ld rows: a flow series needs at least two", r.name, s->n);
	mv_text_close(&r);
	if (rc)
		mv_flux_free(s);
	return rc;
}

/* ---- integrals over beats ---------------------------------------------- */

/* Adds the piece [0, h] on which Q and dp run linearly from (qa, da) to
 * (qb, db): exact integrals of Q, of its positive and negative parts and
 * of Q where dp < 0, and the time with Q > 0. */
static void
add_piece(mv_flux_beat *b, double h, double qa, double qb, double da, double db)
{
	double whole = (qa + qb) / 2 * h;

	b->total += whole;
	if (qa >= 0 && qb >= 0) {
		b->positive += whole;
		b->forward_time += qa > 0 || qb > 0 ? h : 0;
	} else if (qa <= 0 && qb <= 0) {
		b->negative += whole;
	} else {
		double r = qa / (qa - qb) * h, first = qa * r / 2, second = qb * (h - r) / 2;

		b->positive += qa > 0 ? first : second;
		b->negative += qa > 0 ? second : first;
		b->forward_time += qa > 0 ? r : h - r;
	}
	if (da < 0 && db < 0) {
		b->systolic += whole;
	} else if ((da < 0) != (db < 0)) {
		double r = da / (da - db) * h, qr = qa + (qb - qa) * r / h;

		b->systolic += da < 0 ? (qa + qr) / 2 * r : (qr + qb) / 2 * (h - r);
	}
	b->qmax = fmax(b->qmax, fmax(qa, qb));
}

/* Linear interpolation of y between samples i and i + 1 at t. */
static double
lerp(const mv_flux_series *s, const double *y, long i, double t)
{
	return y[i] + (y[i + 1] - y[i]) * (t - s->t[i]) / (s->t[i + 1] - s->t[i]);
}

/* Integrates the beat [b->t0, b->t1], starting from sample interval *i. */
static void
integrate_beat(const mv_flux_series *s, mv_flux_beat *b, long *i)
{
	b->qmax = -INFINITY;
	while (*i + 1 < s->n && s->t[*i + 1] <= b->t0)
		(*i)++;
	for (; *i + 1 < s->n && s->t[*i] < b->t1; (*i)++) {
		double lo = fmax(s->t[*i], b->t0), hi = fmin(s->t[*i + 1], b->t1);

		if (hi > lo)
			add_piece(b, hi - lo, lerp(s, s->q, *i, lo), lerp(s, s->q, *i, hi),
			          lerp(s, s->dp, *i, lo), lerp(s, s->dp, *i, hi));
		if (s->t[*i + 1] > b->t1)
			break;
	}
}

int
mv_flux_beats(const mv_flux_series *s, double period, mv_flux_beat **out, long *nbeats, mv_err *e)
{
	double first = s->t[0], last = s->t[s->n - 1], tol = 1e-6 * period;
	long nb, k, i = 0;
	mv_flux_beat *b;

	if (!(period > 0))
		return mv_err_set(e, "period %g: expected > 0", period);
	nb = (long)ceil((last - first - tol) / period);
	if (nb < 1)
		nb = 1;
	if (nb > 10000000 || !(b = mv_alloc((size_t)nb, sizeof *b)))
		return mv_err_set(e, "%ld beats of %g s: too many", nb, period);
	for (k = 0; k < nb; k++) {
		b[k].t0 = first + (double)k * period;
		b[k].t1 = fmin(b[k].t0 + period, last);
		b[k].complete = b[k].t0 + period <= last + tol;
		b[k].duration = b[k].t1 - b[k].t0;
		integrate_beat(s, &b[k], &i);
	}
	*out = b;
	*nbeats = nb;
	return 0;
}

int
mv_flux_summary(const mv_flux_beat *b, long nb, int skip_first, mv_flux_beat *sum, long *used,
                mv_err *e)
{
	long k, n = 0;

	memset(sum, 0, sizeof *sum);
	sum->qmax = -INFINITY;
	for (k = skip_first ? 1 : 0; k < nb; k++) {
		if (!b[k].complete)
			continue;
		if (!n++)
			sum->t0 = b[k].t0;
		sum->t1 = b[k].t1;
		sum->duration += b[k].duration;
		sum->total += b[k].total;
		sum->positive += b[k].positive;
		sum->negative += b[k].negative;
		sum->systolic += b[k].systolic;
		sum->forward_time += b[k].forward_time;
		sum->qmax = fmax(sum->qmax, b[k].qmax);
	}
	if (!n)
		return mv_err_set(e, "no complete beat%s to summarise", skip_first ? " after the first" : "");
	sum->duration /= (double)n;
	sum->total /= (double)n;
	sum->positive /= (double)n;
	sum->negative /= (double)n;
	sum->systolic /= (double)n;
	sum->forward_time /= (double)n;
	sum->complete = 1;
	*used = n;
	return 0;
}

double
mv_flux_mean_lpm(const mv_flux_beat *b)
{
	return b->duration > 0 ? b->total / b->duration * 60 / 1000 : 0;
}

double
mv_flux_forward_mean(const mv_flux_beat *b)
{
	return b->forward_time > 0 ? b->positive / b->forward_time : 0;
}

/* ---- ring geometry and Reynolds numbers ---------------------------------- */

double
mv_flux_reynolds(const mv_flux_ring *g, double q)
{
	return g->rho * (q / g->area) * 2 * g->rbar / g->mu;
}

void
mv_flux_ring_paper(double radius, double dip, mv_flux_ring *g)
{
	g->area = M_PI * radius * radius * (1 - dip / 2 + 3 * dip * dip / 16);
	g->rbar = radius * (1 - dip / 4);
}

void
mv_flux_ring_exact(const mv_ring_opts *o, mv_flux_ring *g)
{
	const long m = 1L << 16;
	double sum = 0, X[3];
	long k;

	/* Midpoint rule over theta; |X| is C^1, so the error is O(1/m^2). */
	for (k = 0; k < m; k++) {
		mv_ring_point(o, 2 * M_PI * ((double)k + 0.5) / (double)m - M_PI, X);
		sum += hypot(X[0], X[1]);
	}
	g->area = mv_ring_area_exact(o);
	g->rbar = sum / (double)m;
}

/* Mean distance to the origin along the closed polygon, by arc length
 * (trapezoid on each edge). */
static double
polygon_mean_distance(const double *x, const double *y, long n)
{
	double len = 0, sum = 0;
	long i;

	for (i = 0; i < n; i++) {
		long k = (i + 1) % n;
		double l = hypot(x[k] - x[i], y[k] - y[i]);

		len += l;
		sum += l * (hypot(x[i], y[i]) + hypot(x[k], y[k])) / 2;
	}
	return len > 0 ? sum / len : 0;
}

int
mv_flux_ring_stream(const mv_stream *s, mv_flux_ring *g, mv_err *e)
{
	mv_table *v = mv_stream_table(s, "vertices");
	double *x, *y, *px, *py;
	mv_col *region;
	long i, n = 0;

	if (!v || !(x = mv_table_num(v, "x")) || !(y = mv_table_num(v, "y")) ||
	    !(region = mv_table_word(v, "region")))
		return mv_err_set(e, "ring: expected vertices with columns x y region");
	px = mv_alloc((size_t)v->n, sizeof *px);
	py = mv_alloc((size_t)v->n, sizeof *py);
	if (!px || !py) {
		free(px);
		free(py);
		return mv_err_set(e, "ring: out of memory");
	}
	for (i = 0; i < v->n; i++)
		if (!strcmp(mv_col_str(region, i), "ring")) {
			px[n] = x[i];
			py[n++] = y[i];
		}
	if (n >= 3) {
		g->area = mv_polygon_area(px, py, n);
		g->rbar = polygon_mean_distance(px, py, n);
	}
	free(px);
	free(py);
	return n < 3 ? mv_err_set(e, "ring: %ld vertices of region ring, need at least 3", n) : 0;
}

/* ---- cumulative flow, sound, plot ---------------------------------------- */

void
mv_flux_cumulative(const mv_flux_series *s, double *cum)
{
	long i;

	cum[0] = 0;
	for (i = 1; i < s->n; i++)
		cum[i] = cum[i - 1] + (s->q[i - 1] + s->q[i]) / 2 * (s->t[i] - s->t[i - 1]);
}

/* Samples Q (spline) where dp < 0 (linear) at t_0 + k / rate into x. */
static int
sound_samples(const mv_flux_series *s, mv_spline *sp, long rate, double *x, long n, mv_err *e)
{
	long k, i = 0;

	for (k = 0; k < n; k++) {
		double t = fmin(s->t[0] + (double)k / (double)rate, s->t[s->n - 1]);

		while (i + 2 < s->n && s->t[i + 1] <= t)
			i++;
		x[k] = 0;
		if (lerp(s, s->dp, i, t) < 0 && mv_spline_eval(sp, t, &x[k], e))
			return 1;
	}
	return 0;
}

int
mv_flux_sound(const mv_flux_series *s, long rate, double **x, long *n, mv_err *e)
{
	double span = s->t[s->n - 1] - s->t[0], peak = 0;
	mv_spline *sp;
	long k, m;
	int rc;

	if (rate < 1 || span * (double)rate > 1e9)
		return mv_err_set(e, "sound: %g s at %ld Hz is too long", span, rate);
	m = (long)floor(span * (double)rate) + 1;
	if (!(*x = mv_alloc((size_t)m, sizeof **x)))
		return mv_err_set(e, "sound: out of memory for %ld samples", m);
	rc = mv_spline_new(&sp, s->t, s->q, s->n, MV_SPLINE_NATURAL, e) ||
	     sound_samples(s, sp, rate, *x, m, e);
	mv_spline_free(sp);
	for (k = 0; !rc && k < m; k++)
		peak = fmax(peak, fabs((*x)[k]));
	if (!rc && !(peak > 0))
		rc = mv_err_set(e, "sound: no flow while dp < 0 (no systole in the series)");
	for (k = 0; !rc && k < m; k++)
		(*x)[k] /= peak;
	if (rc) {
		free(*x);
		*x = NULL;
		return 1;
	}
	*n = m;
	return 0;
}

/* Writes the rows "t Q cumulative" for the plot.  Long series are cut to
 * 4096 buckets, each giving its lowest and highest Q in time order: the
 * picture keeps every spike and gnuplot draws in a second. */
static void
plot_points(FILE *gp, const mv_flux_series *s, const double *cum)
{
	const long nb = 4096;
	long b, i;

	if (s->n <= 4 * nb) {
		for (i = 0; i < s->n; i++)
			fprintf(gp, "%.9g %.9g %.9g\n", s->t[i], s->q[i], cum[i]);
		return;
	}
	for (b = 0; b < nb; b++) {
		long lo = b * s->n / nb, hi = (b + 1) * s->n / nb, imin = lo, imax = lo, k;

		for (i = lo; i < hi; i++) {
			imin = s->q[i] < s->q[imin] ? i : imin;
			imax = s->q[i] > s->q[imax] ? i : imax;
		}
		for (k = 0; k < 2; k++) {
			i = (k == 0) == (imin < imax) ? imin : imax;
			fprintf(gp, "%.9g %.9g %.9g\n", s->t[i], s->q[i], cum[i]);
		}
	}
}

int
mv_flux_plot(const mv_flux_series *s, const char *png, mv_err *e)
{
	double *cum;
	FILE *gp;
	int st;

	if (strpbrk(png, "\"\\\n"))
		return mv_err_set(e, "plot: file name '%s' holds a quote, backslash or newline", png);
	if (!(cum = mv_alloc((size_t)s->n, sizeof *cum)))
		return mv_err_set(e, "plot: out of memory");
	mv_flux_cumulative(s, cum);
	if (!(gp = popen("gnuplot", "w"))) {
		free(cum);
		return mv_err_set(e, "plot: cannot run gnuplot");
	}
	fprintf(gp, "set terminal pngcairo size 1000,600\nset output \"%s\"\n"
	            "set xlabel 't (s)'\nset ylabel 'flow (ml/s)'\nset y2label 'cumulative flow (ml)'\n"
	            "set ytics nomirror\nset y2tics\nset grid\nset key top left\n$d << EOD\n", png);
	plot_points(gp, s, cum);
	fprintf(gp, "EOD\nplot $d using 1:2 with lines title 'flow', "
	            "$d using 1:3 axes x1y2 with lines title 'cumulative flow'\n");
	free(cum);
	st = pclose(gp);
	if (st != 0)
		return mv_err_set(e, "plot: gnuplot failed writing %s (status %d)", png, st);
	return 0;
}
