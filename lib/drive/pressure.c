/* pressure.c: driving pressure waveforms (paper: "Driving pressures",
 * appendix "Driving pressures"; mv-model(7) section 8): points files, the
 * periodic piecewise-linear interpolant, its convolution with the cos^2
 * bump in closed form, and the truncated Fourier series. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/data.h"
#include "base/err.h"
#include "drive/fourier.h"
#include "drive/pressure.h"
#include "stream/stream.h"
#include "base/text.h"

void
mv_pressure_defaults(mv_pressure_opts *o)
{
	o->tau = 0.05;
	o->harmonics = 600;
	o->samples = 65536;
}

/* ---- points files --------------------------------------------------- */

/* Checks one curve: points within [0, T] (increasing is checked on reading). */
static int
check_curve(const mv_pressure_curve *c, const char *what, double T, const char *path, mv_err *e)
{
	int i;

	if (c->n < 1)
		return mv_err_set(e, "%s: no %s points", path, what);
	for (i = 0; i < c->n; i++) {
		if (c->t[i] < 0 || c->t[i] > T)
			return mv_err_set(e, "%s: %s point t = %g is outside [0, period = %g]", path, what,
			                  c->t[i], T);
	}
	return 0;
}

/* One line of a points file: a keyword or a point of the current curve. */
static int
points_line(mv_pressure_points *w, mv_text *r, char *line, mv_pressure_curve **cur, mv_err *e)
{
	char word[32];
	double v[2];
	int n;

	if (sscanf(line, " %31[a-z]", word) == 1) {
		char *rest = line + strspn(line, " \t") + strlen(word);

		if (!strcmp(word, "atrial") || !strcmp(word, "ventricular")) {
			*cur = word[0] == 'a' ? &w->atrial : &w->ventricular;
			if ((*cur)->n)
				return mv_err_set(e, "%s:%ld: second '%s' block", r->name, r->line, word);
			/* a point on this line would be dropped unread */
			if (mv_text_numbers(r, rest, v, 0, e))
				return mv_err_set(e, "%s:%ld: expected '%s' alone on its line, its points below",
				                  r->name, r->line, word);
			return 0;
		}
		if (strcmp(word, "period"))
			return mv_err_set(e, "%s:%ld: expected 'period T', 'atrial', 'ventricular' or 't p', got '%s'",
			                  r->name, r->line, word);
		if (w->period > 0)   /* as a second block: one of the two would be ignored */
			return mv_err_set(e, "%s:%ld: second 'period' line", r->name, r->line);
		if (mv_text_numbers(r, rest, v, 1, e) != 1 || !(v[0] > 0))
			return mv_err_set(e, "%s:%ld: expected 'period T' with T > 0 (s)", r->name, r->line);
		w->period = v[0];
		return 0;
	}
	if ((n = mv_text_numbers(r, line, v, 2, e)) < 0)
		return 1;
	if (n != 2)
		return mv_err_set(e, "%s:%ld: expected 't p' (s, mmHg)", r->name, r->line);
	if (!*cur)
		return mv_err_set(e, "%s:%ld: point before an 'atrial' or 'ventricular' line", r->name, r->line);
	if (!(fabs(v[1]) <= MV_PRESSURE_MAXP))
		return mv_err_set(e, "%s:%ld: pressure %g: expected a number in [-%g, %g] (mmHg)", r->name,
		                  r->line, v[1], MV_PRESSURE_MAXP, MV_PRESSURE_MAXP);
	if ((*cur)->n == MV_PRESSURE_MAXPTS)
		return mv_err_set(e, "%s:%ld: more than %d points", r->name, r->line, MV_PRESSURE_MAXPTS);
	if ((*cur)->n && v[0] <= (*cur)->t[(*cur)->n - 1])
		return mv_err_set(e, "%s:%ld: time %g does not follow %g: times must increase", r->name,
		                  r->line, v[0], (*cur)->t[(*cur)->n - 1]);
	(*cur)->t[(*cur)->n] = v[0];
	(*cur)->p[(*cur)->n++] = v[1];
	return 0;
}

int
mv_pressure_read(mv_pressure_points *w, const char *path, mv_err *e)
{
	mv_pressure_curve *cur = NULL;
	mv_text r;
	char *line;
	int got;

	memset(w, 0, sizeof *w);
	if (mv_text_open(&r, path, e))
		return 1;
	while ((got = mv_text_next(&r, &line, e)) == 1)
		if (points_line(w, &r, line, &cur, e))
			break;
	mv_text_close(&r);
	if (got)
		return 1;
	if (!(w->period > 0))
		return mv_err_set(e, "%s: no 'period T' line", path);
	return check_curve(&w->atrial, "atrial", w->period, path, e) ||
	       check_curve(&w->ventricular, "ventricular", w->period, path, e);
}

int
mv_pressure_scenario(mv_pressure_points *w, const char *name, mv_err *e)
{
	char rel[128], path[4096];

	if (!mv_word_ok(name) && strcmp(name, "no-atrial-systole"))
		return mv_err_set(e, "scenario '%s': expected normal, low, high or no-atrial-systole", name);
	snprintf(rel, sizeof rel, "pressure/%.100s.txt", name);
	if (mv_data_path(rel, path, sizeof path, e))
		return mv_err_prefix(e, "scenario '%s'", name);
	return mv_pressure_read(w, path, e);
}

/* ---- the interpolant and its convolution ------------------------------ */

/* Segment i of the periodic interpolant: from (a, pa) to (b, pb); the last
 * one wraps to the first point one period on.  0 if it is empty. */
static int
segment(const mv_pressure_curve *c, double T, int i, double *a, double *b, double *pa, double *pb)
{
	int k = i + 1 < c->n ? i + 1 : 0;

	*a = c->t[i];
	*pa = c->p[i];
	*b = c->t[k] + (k ? 0 : T);
	*pb = c->p[k];
	return *b > *a;
}

/* t reduced into [t_1, t_1 + T). */
static double
reduce(const mv_pressure_curve *c, double T, double t)
{
	double r = t - c->t[0];

	r -= T * floor(r / T);
	return c->t[0] + (r < T ? r : 0);
}

double
mv_pressure_linear(const mv_pressure_curve *c, double period, double t)
{
	double a, b, pa, pb;
	int i;

	t = reduce(c, period, t);
	for (i = 0; i < c->n; i++)
		if (segment(c, period, i, &a, &b, &pa, &pb) && t < b)
			return pa + (pb - pa) * (t - a) / (b - a);
	return c->p[c->n - 1];
}

/* F0(u) = int_{-tau}^u phi and F1(u) = int_{-tau}^u v phi(v) dv, with
 * phi(v) = (1 + cos(pi v / tau)) / (2 tau). */
static void
bump_moments(double u, double tau, double *F0, double *F1)
{
	double w = M_PI / tau, s = sin(w * u), c = cos(w * u);

	*F0 = (u + tau + s / w) / (2 * tau);
	*F1 = ((u * u - tau * tau) / 2 + u * s / w + (c + 1) / (w * w)) / (2 * tau);
}

/* int p(t - u) phi(u) du over the part of segment [a, b] under the bump:
 * there p(t - u) = c - slope u, so the integral is c dF0 - slope dF1. */
static double
segment_conv(double a, double b, double pa, double pb, double t, double tau)
{
	double u1 = fmax(t - b, -tau), u2 = fmin(t - a, tau), slope, c, F0a, F1a, F0b, F1b;

	if (u2 <= u1)
		return 0;
	slope = (pb - pa) / (b - a);
	c = pa + slope * (t - a);
	bump_moments(u1, tau, &F0a, &F1a);
	bump_moments(u2, tau, &F0b, &F1b);
	return c * (F0b - F0a) - slope * (F1b - F1a);
}

double
mv_pressure_smooth(const mv_pressure_curve *c, double period, double tau, double t)
{
	double a, b, pa, pb, sum = 0;
	int i, k;

	if (tau <= 0)
		return mv_pressure_linear(c, period, t);
	t = reduce(c, period, t);
	/* tau <= T/2: the shifts -T, 0, T cover [t - tau, t + tau]. */
	for (k = -1; k <= 1; k++)
		for (i = 0; i < c->n; i++)
			if (segment(c, period, i, &a, &b, &pa, &pb))
				sum += segment_conv(a + k * period, b + k * period, pa, pb, t, tau);
	return sum;
}

/* ---- Fourier series ---------------------------------------------------- */

static int
series_alloc(mv_pressure_harmonics *s, double period, int n, mv_err *e)
{
	s->period = period;
	s->n = n;
	s->a0 = 0;
	s->a = mv_alloc((size_t)n, sizeof *s->a);
	s->b = mv_alloc((size_t)n, sizeof *s->b);
	if (!s->a || !s->b) {
		mv_pressure_harmonics_free(s);
		return mv_err_set(e, "out of memory for %d harmonics", n);
	}
	return 0;
}

void
mv_pressure_harmonics_free(mv_pressure_harmonics *s)
{
	if (!s)
		return;
	free(s->a);
	free(s->b);
	s->a = s->b = NULL;
	s->n = 0;
}

static int
check_opts(const mv_pressure_opts *o, double period, mv_err *e)
{
	if (!(o->tau >= 0 && o->tau <= period / 2))
		return mv_err_set(e, "smoothing tau = %g s: expected 0 <= tau <= period/2 = %g", o->tau,
		                  period / 2);
	if (o->harmonics < 0 || o->samples < 4 || o->harmonics >= o->samples / 2)
		return mv_err_set(e, "%d harmonics need more than %ld samples per period", o->harmonics,
		                  2L * o->harmonics);
	return 0;
}

int
mv_pressure_fourier(const mv_pressure_curve *c, double period, const mv_pressure_opts *o,
                    mv_pressure_harmonics *s, mv_err *e)
{
	double *x, *re, *im;
	long k, m = o->samples;
	int j, rc;

	if (check_opts(o, period, e) || series_alloc(s, period, o->harmonics, e))
		return 1;
	x = mv_alloc((size_t)m, sizeof *x);
	re = mv_alloc((size_t)o->harmonics + 1, sizeof *re);
	im = mv_alloc((size_t)o->harmonics + 1, sizeof *im);
	rc = !x || !re || !im ? mv_err_set(e, "out of memory for %ld samples", m) : 0;
	for (k = 0; !rc && k < m; k++)
		x[k] = mv_pressure_smooth(c, period, o->tau, period * (double)k / (double)m);
	if (!rc)
		rc = mv_fourier_coeffs(x, m, o->harmonics, re, im, e);
	for (j = 1; !rc && j <= o->harmonics; j++) {
		s->a[j - 1] = 2 * re[j];
		s->b[j - 1] = -2 * im[j];
	}
	s->a0 = rc ? 0 : re[0];
	free(x);
	free(re);
	free(im);
	if (rc)
		mv_pressure_harmonics_free(s);
	return rc;
}

int
mv_pressure_drive(const mv_pressure_points *w, const mv_pressure_opts *o,
                  mv_pressure_harmonics *dp, mv_pressure_harmonics *atrial,
                  mv_pressure_harmonics *ventricular, mv_err *e)
{
	mv_pressure_harmonics pa, pv;
	int j;

	if (mv_pressure_fourier(&w->atrial, w->period, o, &pa, e))
		return mv_err_prefix(e, "atrial");
	if (mv_pressure_fourier(&w->ventricular, w->period, o, &pv, e)) {
		mv_pressure_harmonics_free(&pa);
		return mv_err_prefix(e, "ventricular");
	}
	if (dp && series_alloc(dp, w->period, o->harmonics, e)) {
		mv_pressure_harmonics_free(&pa);
		mv_pressure_harmonics_free(&pv);
		return 1;
	}
	if (dp) {
		dp->a0 = pa.a0 - pv.a0;
		for (j = 0; j < o->harmonics; j++) {
			dp->a[j] = pa.a[j] - pv.a[j];
			dp->b[j] = pa.b[j] - pv.b[j];
		}
	}
	if (atrial)
		*atrial = pa;
	else
		mv_pressure_harmonics_free(&pa);
	if (ventricular)
		*ventricular = pv;
	else
		mv_pressure_harmonics_free(&pv);
	return 0;
}

/* 2 pi t / T with t reduced to one period first, so that the angle stays
 * accurate at large t. */
static double
phase(const mv_pressure_harmonics *s, double t)
{
	double r = t - s->period * floor(t / s->period);

	return 2 * M_PI * r / s->period;
}

/* sum_j a_j cos(jx) + b_j sin(jx) by four interleaved angle-addition
 * recurrences (harmonics r + 1, r + 5, ... for r = 0..3, each rotated by
 * 4x), so that the four chains run in parallel in the processor. */
static double
sum_fast(const mv_pressure_harmonics *s, double x)
{
	double c[4], sn[4], p[4] = {0, 0, 0, 0}, c4 = cos(4 * x), s4 = sin(4 * x), tmp;
	int j, r;

	c[0] = cos(x);
	sn[0] = sin(x);
	for (r = 1; r < 4; r++) {
		c[r] = c[r - 1] * c[0] - sn[r - 1] * sn[0];
		sn[r] = sn[r - 1] * c[0] + c[r - 1] * sn[0];
	}
	for (j = 0; j + 4 <= s->n; j += 4)
		for (r = 0; r < 4; r++) {
			p[r] += s->a[j + r] * c[r] + s->b[j + r] * sn[r];
			tmp = c[r] * c4 - sn[r] * s4;
			sn[r] = sn[r] * c4 + c[r] * s4;
			c[r] = tmp;
		}
	for (r = 0; j + r < s->n; r++)
		p[r] += s->a[j + r] * c[r] + s->b[j + r] * sn[r];
	return (p[0] + p[1]) + (p[2] + p[3]);
}

double
mv_pressure_eval(const mv_pressure_harmonics *s, double t, double *dPdt)
{
	double x = phase(s, t), c1, s1, c, sn, p = s->a0, d = 0, tmp;
	int j;

	if (!dPdt)
		return s->a0 + sum_fast(s, x);
	c = c1 = cos(x);
	sn = s1 = sin(x);
	for (j = 0; j < s->n; j++) {
		p += s->a[j] * c + s->b[j] * sn;
		d += (j + 1) * (s->b[j] * c - s->a[j] * sn);
		/* (c, sn) = (cos, sin)((j + 2) x) by angle addition. */
		tmp = c * c1 - sn * s1;
		sn = sn * c1 + c * s1;
		c = tmp;
	}
	*dPdt = d * 2 * M_PI / s->period;
	return p;
}

double
mv_pressure_eval_naive(const mv_pressure_harmonics *s, double t)
{
	double x = phase(s, t), p = s->a0;
	int j;

	for (j = 0; j < s->n; j++)
		p += s->a[j] * cos((j + 1) * x) + s->b[j] * sin((j + 1) * x);
	return p;
}

/* ---- series files ------------------------------------------------------ */

int
mv_pressure_harmonics_write(const mv_pressure_harmonics *s, FILE *f, mv_err *e)
{
	int j;

	fprintf(f, "# P(t) = a0 + sum_{j=1}^{%d} a_j cos(2 pi j t/T) + b_j sin(2 pi j t/T); t s, P mmHg\n"
	           "# period T\n%.17g\n# a0\n%.17g\n# a_j b_j, j = 1..%d\n",
	        s->n, s->period, s->a0, s->n);
	for (j = 0; j < s->n; j++)
		fprintf(f, "%.17g %.17g\n", s->a[j], s->b[j]);
	if (ferror(f))
		return mv_err_set(e, "write error");
	return 0;
}

/* Appends the pair (a, b) to s, growing its arrays. */
static int
series_push(mv_pressure_harmonics *s, int *cap, double a, double b, mv_err *e)
{
	if (s->n == *cap) {
		int ncap = *cap ? 2 * *cap : 64;
		double *na = mv_grow(s->a, (size_t)ncap, sizeof *na), *nb;

		if (na)
			s->a = na;
		nb = na ? mv_grow(s->b, (size_t)ncap, sizeof *nb) : NULL;
		if (!nb)
			return mv_err_set(e, "out of memory");
		s->b = nb;
		*cap = ncap;
	}
	s->a[s->n] = a;
	s->b[s->n++] = b;
	return 0;
}

/* A waveform within +-MAXP has |a0| <= MAXP and |a_j|, |b_j| <= 2 MAXP:
 * one bound for all; 1e308 would be taken, and the drive's sum overflow
 * mid-run. */
static int
coefficients_fit(const double *v, int n)
{
	int i;

	for (i = 0; i < n; i++)
		if (!(fabs(v[i]) <= 2 * MV_PRESSURE_MAXP))
			return 0;
	return 1;
}

int
mv_pressure_harmonics_read(mv_pressure_harmonics *s, const char *path, mv_err *e)
{
	static const char *const want[] = {"the period T (s)", "a0 (mmHg)", "a_j b_j"};
	double v[3];
	mv_text r;
	char *line;
	int got, n, cap = 0, row = 0, rc = 0;

	memset(s, 0, sizeof *s);
	if (mv_text_open(&r, path, e))
		return 1;
	while (!rc && (got = mv_text_next(&r, &line, e)) == 1) {
		int k = row < 2 ? row : 2;

		if ((n = mv_text_numbers(&r, line, v, 3, e)) < 0)
			rc = 1;
		else if (n != (k < 2 ? 1 : 2) || (k == 0 && !(v[0] > 0)))
			rc = mv_err_set(e, "%s:%ld: expected %s", r.name, r.line, want[k]);
		else if (k > 0 && !coefficients_fit(v, n))
			rc = mv_err_set(e, "%s:%ld: expected %s of at most %g mmHg in magnitude "
			                "(a waveform within the points' bound %g mmHg)",
			                r.name, r.line, want[k], 2 * MV_PRESSURE_MAXP, MV_PRESSURE_MAXP);
		else if (k == 0)
			s->period = v[0];
		else if (k == 1)
			s->a0 = v[0];
		else
			rc = series_push(s, &cap, v[0], v[1], e);
		row++;
	}
	if (!rc && got)
		rc = 1;
	if (!rc && row < 2)
		rc = mv_err_set(e, "%s: expected the period and a0", r.name);
	mv_text_close(&r);
	if (rc)
		mv_pressure_harmonics_free(s);
	return rc;
}

/* ---- the Hermite table ------------------------------------------------- */

int
mv_pressure_table_build(const mv_pressure_harmonics *s, long m, mv_pressure_table *tab, mv_err *e)
{
	long i;

	memset(tab, 0, sizeof *tab);
	if (m < 2)
		return mv_err_set(e, "table of %ld intervals: expected at least 2", m);
	tab->p = mv_alloc((size_t)m + 1, sizeof *tab->p);
	tab->d = mv_alloc((size_t)m + 1, sizeof *tab->d);
	if (!tab->p || !tab->d) {
		mv_pressure_table_free(tab);
		return mv_err_set(e, "out of memory for a table of %ld points", m + 1);
	}
	tab->period = s->period;
	tab->m = m;
	tab->h = s->period / (double)m;
	for (i = 0; i < m; i++)
		tab->p[i] = mv_pressure_eval(s, s->period * (double)i / (double)m, &tab->d[i]);
	tab->p[m] = tab->p[0];
	tab->d[m] = tab->d[0];
	return 0;
}

double
mv_pressure_table_eval(const mv_pressure_table *tab, double t)
{
	double x = t / tab->h, u, u2, u3;
	long i;

	x -= (double)tab->m * floor(x / (double)tab->m);
	i = (long)x;
	if (i >= tab->m)
		i = tab->m - 1;
	u = x - (double)i;
	u2 = u * u;
	u3 = u2 * u;
	return (2 * u3 - 3 * u2 + 1) * tab->p[i] + (u3 - 2 * u2 + u) * tab->h * tab->d[i] +
	       (3 * u2 - 2 * u3) * tab->p[i + 1] + (u3 - u2) * tab->h * tab->d[i + 1];
}

void
mv_pressure_table_free(mv_pressure_table *tab)
{
	free(tab->p);
	free(tab->d);
	tab->p = tab->d = NULL;
	tab->m = 0;
}
