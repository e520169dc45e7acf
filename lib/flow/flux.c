/* flux.c: flow tables and Reynolds numbers (paper: flow table of section
 * "Results -- variations in driving pressures"; appendix "Reynolds
 * number") and the S1 sound.  The plot is the program's (it runs gnuplot). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "flow/flux.h"
#include "base/opt.h"
#include "design/ring.h"
#include "flow/spline.h"
#include "stream/stream.h"
#include "base/text.h"

/* ---- reading ------------------------------------------------------------ */

#define BLANKS " \t\r\n"
#define NAMECHARS "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ_0123456789"

/* The columns read, by name, and the units a header may give them. */
static const char *const want[3] = {"t", "dp", "Q"};
static const char *const units[3][2] = {{"s", NULL}, {"mmHg", NULL}, {"ml/s", "cm^3/s"}};

/* The reading state: the column-name header (the last '#' line of names
 * before the first row) and where t, dp and Q sit in it. */
typedef struct {
	mv_text r;            /* for the stream and its name */
	long line;
	char *buf;
	size_t bufcap;
	char *hdr, **name;    /* the header's words, NUL-terminated in hdr */
	int ncol;
	long hline;           /* the header's line; 0: none seen */
	int col[3];           /* where t, dp and Q are */
	double *v;            /* one row; allocated at the first */
	long cap;             /* of the series */
} reader;

void
mv_flux_free(mv_flux_samples *s)
{
	free(s->t);
	free(s->dp);
	free(s->q);
	memset(s, 0, sizeof *s);
}

/* Appends one row, growing the arrays. */
static int
push(mv_flux_samples *s, long *cap, const double v[3], mv_err *e)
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

/* A column name: a letter or '_', then letters, digits and '_', and
 * perhaps a unit in brackets: "dp", "Q_plane", "t[s]". */
static int
is_name(const char *w)
{
	size_t n = strspn(w, NAMECHARS), u;

	if (!n || (w[0] >= '0' && w[0] <= '9'))
		return 0;
	if (!w[n])
		return 1;
	if (w[n] != '[')
		return 0;
	u = strcspn(w + n + 1, "[]");
	return u > 0 && w[n + 1 + u] == ']' && !w[n + 2 + u];
}

/* Whether header word w names column c, with or without a unit. */
static int
names(const char *w, const char *c)
{
	size_t n = strcspn(w, "[");

	return n == strlen(c) && !strncmp(w, c, n);
}

/* A '#' line before the first row: when its words are all names it is the
 * header so far (a later one replaces it), else a free comment. */
static int
header_line(reader *rd, const char *text, mv_err *e)
{
	/* At most one word in two characters. */
	char *dup = mv_strdup(text), **name = mv_alloc(strlen(text) / 2 + 1, sizeof *name), *tok, *save;
	int n = 0;

	if (!dup || !name) {
		free(dup);
		free(name);
		return mv_err_set(e, "%s:%ld: out of memory", rd->r.name, rd->line);
	}
	for (tok = strtok_r(dup, BLANKS, &save); tok && is_name(tok); tok = strtok_r(NULL, BLANKS, &save))
		name[n++] = tok;
	if (tok || !n) {
		free(dup);
		free(name);
		return 0;
	}
	free(rd->hdr);
	free(rd->name);
	rd->hdr = dup;
	rd->name = name;
	rd->ncol = n;
	rd->hline = rd->line;
	return 0;
}

/* The header's names, blank-separated, cut to fit buf. */
static const char *
header_text(const reader *rd, char *buf, size_t size)
{
	size_t len = 0;
	int j;

	buf[0] = 0;
	for (j = 0; j < rd->ncol && len < size; j++)
		len += (size_t)snprintf(buf + len, size - len, "%s%s", j ? " " : "", rd->name[j]);
	return buf;
}

/* Where column c is in the header, in *at (-1: not named); 1 when the
 * header names it twice. */
static int
find(const reader *rd, int c, int *at, mv_err *e)
{
	int j;

	*at = -1;
	for (j = 0; j < rd->ncol; j++) {
		if (!names(rd->name[j], want[c]))
			continue;
		if (*at >= 0)
			return mv_err_set(e, "%s:%ld: header names column '%s' twice (columns %d and %d)",
			                  rd->r.name, rd->hline, want[c], *at + 1, j + 1);
		*at = j;
	}
	return 0;
}

/* A unit in the header must be the one mv-flux reads. */
static int
check_unit(const reader *rd, int c, mv_err *e)
{
	const char *w = rd->name[rd->col[c]], *u = strchr(w, '[');
	size_t n;
	int k;

	if (!u)
		return 0;
	n = strlen(++u) - 1;    /* without the ']' */
	for (k = 0; k < 2 && units[c][k]; k++)
		if (n == strlen(units[c][k]) && !strncmp(u, units[c][k], n))
			return 0;
	return mv_err_set(e, "%s:%ld: header gives '%s': %s is read in %s", rd->r.name, rd->hline, w, want[c],
	                  units[c][0]);
}

/* At the first row: t, dp and Q found by name in the header. */
static int
columns(reader *rd, mv_err *e)
{
	char missing[64] = "", cols[512];
	int c;

	if (!rd->hline)
		return mv_err_set(e, "%s:%ld: no header names the columns: expected a line '# t dp Q' "
		                  "before the first row (among other names, in any order)", rd->r.name, rd->line);
	for (c = 0; c < 3; c++) {
		if (find(rd, c, &rd->col[c], e))
			return 1;
		if (rd->col[c] < 0)
			snprintf(missing + strlen(missing), sizeof missing - strlen(missing), "%s'%s'",
			         *missing ? " or " : "", want[c]);
	}
	if (*missing)
		return mv_err_set(e, "%s:%ld: header names no column %s (columns: %s)", rd->r.name, rd->hline,
		                  missing, header_text(rd, cols, sizeof cols));
	for (c = 0; c < 3; c++)
		if (check_unit(rd, c, e))
			return 1;
	if (!(rd->v = mv_alloc((size_t)rd->ncol, sizeof *rd->v)))
		return mv_err_set(e, "%s:%ld: out of memory", rd->r.name, rd->line);
	return 0;
}

/* One row: a finite number in each column the header names, the time
 * after the last one. */
static int
data_row(reader *rd, mv_flux_samples *s, char *line, mv_err *e)
{
	char *tok, *save, cols[512];
	double v[3];
	int n = 0;

	for (tok = strtok_r(line, BLANKS, &save); tok; tok = strtok_r(NULL, BLANKS, &save), n++)
		if (n < rd->ncol && mv_opt_double(tok, &rd->v[n]))
			return mv_err_set(e, "%s:%ld: column %d (%s): expected a finite number, got '%s'",
			                  rd->r.name, rd->line, n + 1, rd->name[n], tok);
	if (n != rd->ncol)
		return mv_err_set(e, "%s:%ld: expected %d columns as the header of line %ld names (%s), got %d",
		                  rd->r.name, rd->line, rd->ncol, rd->hline,
		                  header_text(rd, cols, sizeof cols), n);
	v[0] = rd->v[rd->col[0]];
	v[1] = rd->v[rd->col[1]];
	v[2] = rd->v[rd->col[2]];
	/* %.10g: the digits mv-ibsim writes, not 0.0089660820790000005 */
	if (s->n && !(v[0] > s->t[s->n - 1]))
		return mv_err_set(e, "%s:%ld: time %.10g does not follow %.10g: times must increase",
		                  rd->r.name, rd->line, v[0], s->t[s->n - 1]);
	return push(s, &rd->cap, v, e);
}

/* Every line: '#' lines before the first row may be the header, later
 * ones and any text after a '#' are comments; blank lines are skipped. */
static int
read_lines(reader *rd, mv_flux_samples *s, mv_err *e)
{
	int rc = 0;

	while (!rc && getline(&rd->buf, &rd->bufcap, rd->r.f) >= 0) {
		char *p = rd->buf + strspn(rd->buf, BLANKS), *hash = strchr(p, '#');

		rd->line++;
		if (hash == p) {
			rc = rd->v ? 0 : header_line(rd, p + 1, e);
			continue;
		}
		if (hash)
			*hash = 0;
		if (!*p)
			continue;
		rc = (!rd->v && columns(rd, e)) || data_row(rd, s, p, e);
	}
	if (!rc && ferror(rd->r.f))
		rc = mv_err_set(e, "%s:%ld: read error: %s", rd->r.name, rd->line + 1, strerror(errno));
	return rc;
}

int
mv_flux_read(mv_flux_samples *s, const char *path, mv_err *e)
{
	reader rd;
	int rc;

	memset(s, 0, sizeof *s);
	memset(&rd, 0, sizeof rd);
	if (mv_text_open(&rd.r, path, e))
		return 1;
	rc = read_lines(&rd, s, e);
	if (!rc && s->n < 2)
		rc = mv_err_set(e, "%s: %ld rows: a flow series needs at least two", rd.r.name, s->n);
	mv_text_close(&rd.r);
	free(rd.buf);
	free(rd.hdr);
	free(rd.name);
	free(rd.v);
	if (rc)
		mv_flux_free(s);
	return rc;
}

/* ---- integrals over beats ---------------------------------------------- */

/* Adds the piece [0, h] on which Q and dp run linearly from (qa, da) to
 * (qb, db): exact integrals of Q, of its positive and negative parts and
 * of Q where dp < 0, and the time with Q > 0.  Halves are added and zeros
 * found from ratios so that no step overflows before the result does
 * (qa + qb or qa - qb near DBL_MAX). */
static void
add_piece(mv_flux_beat *b, double h, double qa, double qb, double da, double db)
{
	double whole = (qa / 2 + qb / 2) * h;

	b->total += whole;
	if (qa >= 0 && qb >= 0) {
		b->positive += whole;
		b->forward_time += qa > 0 || qb > 0 ? h : 0;
	} else if (qa <= 0 && qb <= 0) {
		b->negative += whole;
	} else {
		double r = h / (1 - qb / qa), first = qa / 2 * r, second = qb / 2 * (h - r);

		b->positive += qa > 0 ? first : second;
		b->negative += qa > 0 ? second : first;
		b->forward_time += qa > 0 ? r : h - r;
	}
	if (da < 0 && db < 0) {
		b->systolic += whole;
	} else if ((da < 0) != (db < 0)) {
		double r = h / (1 - db / da), qr = qa * (1 - r / h) + qb * (r / h);

		b->systolic += da < 0 ? (qa / 2 + qr / 2) * r : (qr / 2 + qb / 2) * (h - r);
	}
	b->qmax = fmax(b->qmax, fmax(qa, qb));
}

/* Linear interpolation of y between samples i and i + 1 at t (weights,
 * so that y[i + 1] - y[i] cannot overflow). */
static double
lerp(const mv_flux_samples *s, const double *y, long i, double t)
{
	double w = (t - s->t[i]) / (s->t[i + 1] - s->t[i]);

	return y[i] * (1 - w) + y[i + 1] * w;
}

/* Integrates the beat [b->t0, b->t1], starting from sample interval *i. */
static void
integrate_beat(const mv_flux_samples *s, mv_flux_beat *b, long *i)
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
mv_flux_beats(const mv_flux_samples *s, double period, mv_flux_beat **out, long *nbeats, mv_err *e)
{
	double first = s->t[0], last = s->t[s->n - 1], tol = 1e-6 * period, beats;

	/* a simulation's rows fall on its steps, not on the beat's end: half a
	 * sample interval (at most 1e-3 of a beat) either side of it is the end */
	if (s->n > 1 && isfinite(last - s->t[s->n - 2]))
		tol = fmax(tol, fmin(0.5 * (last - s->t[s->n - 2]), 1e-3 * period));
	long nb, k, i = 0;
	mv_flux_beat *b;

	if (!(period > 0))
		return mv_err_set(e, "period %g: expected > 0", period);
	if (!isfinite(last - first))
		return mv_err_set(e, "times %g to %g s: a span beyond the range of doubles", first, last);
	beats = ceil((last - first - tol) / period);    /* checked before it is made a long */
	if (beats > 1e7)
		return mv_err_set(e, "%.0f beats of %g s: too many", beats, period);
	nb = beats < 1 ? 1 : (long)beats;
	if (!(b = mv_alloc((size_t)nb, sizeof *b)))
		return mv_err_set(e, "%ld beats of %g s: out of memory", nb, period);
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

/* Whether beat k is one the summary averages: complete, and not the first
 * when skip_first. */
static int
summarised(const mv_flux_beat *b, long k, int skip_first)
{
	return b[k].complete && (k > 0 || !skip_first);
}

/* Slices a beat: ceil(period / width), a last sliver under 1e-9 of a
 * width not counted. */
static long
slice_count(double period, double width)
{
	return (long)ceil(period / width - 1e-9);
}

/* The volumes of beat bk's slices into v[0..ns-1], from sample interval *i. */
static void
slice_beat(const mv_flux_samples *s, const mv_flux_beat *bk, double width, long ns, double *v, long *i)
{
	long j;

	for (j = 0; j < ns; j++) {
		mv_flux_beat piece = {0};

		piece.t0 = bk->t0 + (double)j * width;
		piece.t1 = j + 1 < ns ? fmin(piece.t0 + width, bk->t1) : bk->t1;
		if (piece.t0 >= bk->t1) {
			v[j] = NAN;
			continue;
		}
		integrate_beat(s, &piece, i);
		v[j] = piece.total;
	}
}

int
mv_flux_slices(const mv_flux_samples *s, const mv_flux_beat *b, long nb, int skip_first,
               double period, double width, double **v, long *nslice, mv_err *e)
{
	long ns, k, j, used = 0, i = 0;
	double *out;

	if (!(width > 0) || !(width <= period))
		return mv_err_set(e, "slice width %g s: expected > 0 and at most the period %g s", width, period);
	if (!(period / width <= MV_FLUX_MAXSLICES))
		return mv_err_set(e, "slice width %g s: %.3g slices a beat of %g s, at most %d", width,
		                  period / width, period, MV_FLUX_MAXSLICES);
	ns = slice_count(period, width);
	if (!(out = mv_alloc((size_t)((nb + 1) * ns), sizeof *out)))
		return mv_err_set(e, "%ld slices of %ld beats: out of memory", ns, nb);
	for (k = 0; k < nb; k++)
		slice_beat(s, &b[k], width, ns, out + k * ns, &i);
	for (j = 0; j < ns; j++)
		out[nb * ns + j] = 0;
	for (k = 0; k < nb; k++) {
		if (!summarised(b, k, skip_first))
			continue;
		used++;
		for (j = 0; j < ns; j++)
			out[nb * ns + j] += out[k * ns + j];
	}
	for (j = 0; j < ns; j++)   /* no beat to average: nan */
		out[nb * ns + j] = used ? out[nb * ns + j] / (double)used : NAN;
	*v = out;
	*nslice = ns;
	return 0;
}

void
mv_flux_summary(const mv_flux_beat *b, long nb, int skip_first, mv_flux_beat *sum, long *used)
{
	long k, n = 0;

	memset(sum, 0, sizeof *sum);
	sum->qmax = -INFINITY;
	for (k = 0; k < nb; k++) {
		if (!summarised(b, k, skip_first))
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
	*used = n;
	if (!n) {   /* nothing to average: zeros, and no Qmax */
		sum->qmax = NAN;
		return;
	}
	sum->duration /= (double)n;
	sum->total /= (double)n;
	sum->positive /= (double)n;
	sum->negative /= (double)n;
	sum->systolic /= (double)n;
	sum->forward_time /= (double)n;
	sum->complete = 1;
}

/* ml/s to L/min in one factor, so that no step overflows before the result. */
double
mv_flux_mean_lpm(const mv_flux_beat *b)
{
	return b->duration > 0 ? b->total / b->duration * (60.0 / 1000) : 0;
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
		if (!strcmp(mv_col_str(region, i), MV_REGION_RING)) {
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

/* ---- cumulative flow, sound ---------------------------------------------- */

void
mv_flux_cumulative(const mv_flux_samples *s, double *cum)
{
	long i;

	cum[0] = 0;
	for (i = 1; i < s->n; i++)
		cum[i] = cum[i - 1] + (s->q[i - 1] / 2 + s->q[i] / 2) * (s->t[i] - s->t[i - 1]);
}

/* Samples Q (spline) where dp < 0 (linear) at t_0 + k / rate into x. */
static int
sound_samples(const mv_flux_samples *s, mv_spline *sp, long rate, double *x, long n, mv_err *e)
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

/* Scales the n samples x (at rate from t_0) so the largest |x| is 1; an
 * overflowed sample is an error, never a silent NaN in the file. */
static int
normalise(const mv_flux_samples *s, long rate, double *x, long n, mv_err *e)
{
	double peak = 0;
	long k;

	for (k = 0; k < n; k++) {
		if (!isfinite(x[k]))
			return mv_err_set(e, "sound: the spline of Q is not finite at t = %.9g s (flows too large)",
			                  s->t[0] + (double)k / (double)rate);
		peak = fmax(peak, fabs(x[k]));
	}
	if (!(peak > 0))
		return mv_err_set(e, "sound: no flow while dp < 0 (no systole in the series)");
	for (k = 0; k < n; k++)
		x[k] /= peak;
	return 0;
}

int
mv_flux_sound(const mv_flux_samples *s, long rate, double **x, long *n, mv_err *e)
{
	double span = s->t[s->n - 1] - s->t[0];
	mv_spline *sp;
	long m;
	int rc;

	if (s->n < 3)   /* the spline's own message named knots, not rows */
		return mv_err_set(e, "sound: %ld rows of flow: expected at least 3 (a cubic spline through them)",
		                  s->n);
	if (rate < 1 || span * (double)rate > 1e9)
		return mv_err_set(e, "sound: %g s at %ld Hz is too long", span, rate);
	m = (long)floor(span * (double)rate) + 1;
	if (!(*x = mv_alloc((size_t)m, sizeof **x)))
		return mv_err_set(e, "sound: out of memory for %ld samples", m);
	rc = mv_spline_new(&sp, s->t, s->q, s->n, MV_SPLINE_NATURAL, e) ||
	     sound_samples(s, sp, rate, *x, m, e);
	mv_spline_free(sp);
	rc = rc || normalise(s, rate, *x, m, e);
	if (rc) {
		free(*x);
		*x = NULL;
		return 1;
	}
	*n = m;
	return 0;
}
