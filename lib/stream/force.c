/* force.c: link laws read from the stream and the net link force on each
 * vertex, F_a = sum over links a-b of T(|X_b - X_a|) (X_b - X_a)/|X_b - X_a|
 * (mv-model(7) section 5, the tension terms; section 6 for the collagen law),
 * and the target points with the periodic motion of the moving ones
 * (mv-model(7) section 7.4-7.5). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "stream/force.h"
#include "stream/law.h"
#include "stream/stream.h"

double
mv_force_length(const mv_table *v, const mv_table *l, long r)
{
	const double *x = mv_table_num(v, "x"), *y = mv_table_num(v, "y"), *z = mv_table_num(v, "z");
	const double *a = mv_table_num(l, "a"), *b = mv_table_num(l, "b");
	long i = (long)a[r], j = (long)b[r];

	return sqrt((x[j] - x[i]) * (x[j] - x[i]) + (y[j] - y[i]) * (y[j] - y[i]) +
	            (z[j] - z[i]) * (z[j] - z[i]));
}

/* Column c of t, or an error naming the law that needs it. */
static const double *
need(const mv_table *t, const char *c, const char *law, mv_err *e)
{
	const double *v = mv_table_num(t, c);

	if (!v)
		mv_err_set(e, "links: law %s needs a number column %s", law, c);
	return v;
}

/* The law of links row i, named name. */
static int
link_law(mv_law *w, const mv_table *t, long i, const char *name, double lambda, double estar,
         mv_err *e)
{
	const double *k, *len;
	char row[96];
	int decr;

	memset(w, 0, sizeof *w);
	if ((w->law = mv_law_code(name)) < 0)
		return mv_err_set(e, "%s: unknown law '%s'", mv_table_row(t, i, row, sizeof row), name);
	decr = w->law == MV_LAW_DECREASING;
	if (!(k = need(t, decr ? "tmax" : "kappa", name, e)) ||
	    !(len = need(t, decr ? "lscale" : "rest", name, e)))
		return 1;
	w->k = k[i], w->len = len[i];
	if (w->law == MV_LAW_COLLAGEN)
		w->lambda = lambda, w->estar = estar;
	/* a linear spring may have rest length 0; the other laws divide by it */
	/* a negative stiffness pushes where it should pull: no valve */
	if (!(w->len > 0 || (w->law == MV_LAW_LINEAR && w->len == 0)) || !(w->k > 0) ||
	    !isfinite(w->k) || !isfinite(w->len))
		return mv_err_set(e, "%s: law %s needs a finite positive %s (got %.17g) and a positive "
		                  "%s (got %.17g)", mv_table_row(t, i, row, sizeof row), name,
		                  decr ? "tmax" : "kappa", w->k, decr ? "lscale" : "rest", w->len);
	return 0;
}

int
mv_force_laws(const mv_stream *s, mv_law **out, mv_err *e)
{
	const mv_table *l = mv_stream_table(s, "links");
	const mv_col *law;
	double lambda = 0, estar = 0;
	int have_meta = 0;
	mv_law *w;
	long r;

	*out = NULL;
	if (!l)
		return mv_err_set(e, "no links section");
	if (!(law = mv_table_word(l, "law")))
		return mv_err_set(e, "links: no law column");
	if (!(w = mv_alloc((size_t)l->n, sizeof *w)))
		return mv_err_set(e, "out of memory");
	for (r = 0; r < l->n; r++) {
		const char *name = mv_col_str(law, r);
		/* the metadata are read where a link needs them */
		if (!have_meta && mv_law_code(name) == MV_LAW_COLLAGEN) {
			if (mv_meta_double_or(s, "lambda", MV_COLLAGEN_LAMBDA, &lambda, e) ||
			    mv_meta_double_or(s, "estar", MV_COLLAGEN_ESTAR, &estar, e)) {
				free(w);
				return mv_err_prefix(e, "collagen law");
			}
			have_meta = 1;
		}
		if (link_law(&w[r], l, r, name, lambda, estar, e)) {
			free(w);
			return 1;
		}
	}
	*out = w;
	return 0;
}

int
mv_force_links(const mv_stream *s, const mv_law *w, double *F, double *T, double *L, mv_err *e)
{
	const mv_table *v = mv_stream_table(s, "vertices"), *l = mv_stream_table(s, "links");
	const double *x = mv_table_num(v, "x"), *y = mv_table_num(v, "y"), *z = mv_table_num(v, "z");
	double *X = mv_alloc(3 * (size_t)v->n, sizeof *X);
	long i;
	int rc;

	if (!X)
		return mv_err_set(e, "out of memory");
	for (i = 0; i < v->n; i++)
		X[3 * i] = x[i], X[3 * i + 1] = y[i], X[3 * i + 2] = z[i];
	rc = mv_force_links_at(l, w, v->n, X, F, T, L, e);
	free(X);
	return rc;
}

/* Tension *t and length *len of link r (ends i, j) at X; 1 when its ends
 * coincide and its law needs a direction. */
static inline int
link_at(const mv_law *w, long r, const double *X, long i, long j, double *t, double *len)
{
	const double *xi = X + 3 * i, *xj = X + 3 * j;
	double d[3] = {xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2]};

	*len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), *t = 0;
	if (*len > 0)
		*t = mv_law_tension(&w[r], *len, NULL);
	else if (w[r].law != MV_LAW_LINEAR || w[r].len != 0)
		return 1;
	return 0;
}

/* F = sum of t d/len over the links, in link order (the serial sum). */
static void
links_sum(const mv_table *l, long nv, const double *X, const double *T, const double *L, double *F)
{
	const double *a = mv_table_num(l, "a"), *b = mv_table_num(l, "b");
	long r;

	memset(F, 0, 3 * (size_t)nv * sizeof *F);
	for (r = 0; r < l->n; r++) {
		long i = (long)a[r], j = (long)b[r];
		const double *xi = X + 3 * i, *xj = X + 3 * j;
		double ratio = L[r] > 0 ? T[r] / L[r] : 0;
		for (int c = 0; c < 3; c++) {
			double dc = xj[c] - xi[c];
			F[3 * i + c] += ratio * dc;
			F[3 * j + c] -= ratio * dc;
		}
	}
}

int
mv_force_links_at(const mv_table *l, const mv_law *w, long nv, const double *X, double *F,
                  double *T, double *L, mv_err *e)
{
	const double *a = mv_table_num(l, "a"), *b = mv_table_num(l, "b");
	double *tl = NULL;
	long r, n = l->n;
	int bad = 0;

	if (!T || !L) {   /* a buffer for what the caller does not keep */
		if (!(tl = malloc(2 * ((size_t)n + 1) * sizeof *tl)))
			return mv_err_set(e, "links: out of memory");
		T = T ? T : tl, L = L ? L : tl + n + 1;
	}
	/* the tensions (laws, square roots) in parallel; the sum into F, whose
	 * rows many links share, serial in link order: the same bits */
#pragma omp parallel for schedule(static) reduction(| : bad)
	for (r = 0; r < n; r++)
		bad |= link_at(w, r, X, (long)a[r], (long)b[r], &T[r], &L[r]);
	for (r = 0; bad && r < n; r++)
		if (link_at(w, r, X, (long)a[r], (long)b[r], &T[r], &L[r])) {
			char row[80];
			free(tl);
			return mv_err_set(e, "%s: vertices %ld and %ld coincide",
			                  mv_table_row(l, r, row, sizeof row), (long)a[r], (long)b[r]);
		}
	links_sum(l, nv, X, T, L, F);
	free(tl);
	return 0;
}

double
mv_force_link_block(const mv_law *w, const double d[3], int convex, double B[9])
{
	double L = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), dT = 0, T, g, h;
	int r, c;

	T = L > 0 ? mv_law_tension(w, L, &dT) : 0;
	h = L > 0 ? T / L : w->law == MV_LAW_LINEAR && w->len == 0 ? w->k : 0;
	if (convex)
		dT = fmax(dT, 0), h = fmax(h, 0);
	for (r = 0; r < 3; r++)
		for (c = 0; c < 3; c++) {
			g = L > 0 ? d[r] * d[c] / (L * L) : 0;
			B[3 * r + c] = dT * g + h * ((r == c) - g);
		}
	return L;
}

double
mv_force_energy(const mv_table *l, const mv_law *w, const double *X)
{
	const double *a = mv_table_num(l, "a"), *b = mv_table_num(l, "b");
	double sum = 0;
	long r;

	for (r = 0; r < l->n; r++) {
		const double *xi = X + 3 * (long)a[r], *xj = X + 3 * (long)b[r];
		double d0 = xj[0] - xi[0], d1 = xj[1] - xi[1], d2 = xj[2] - xi[2];
		sum += mv_law_energy(&w[r], sqrt(d0 * d0 + d1 * d1 + d2 * d2));
	}
	return sum;
}

/* Optional target column: its values, or NULL. */
static int
target_columns(const mv_table *t, const char *const *names, const double *col[3])
{
	int d, have = 0;

	for (d = 0; d < 3; d++)
		have += (col[d] = mv_table_num(t, names[d])) != NULL;
	return have;
}

/* ---- the periodic motion (mv-model(7) section 7.5) ------------------- */

void
mv_force_motion_free(mv_motion *m)
{
	free(m->t);
	free(m->d);
	*m = (mv_motion){0};
}

static int
motion_alloc(mv_motion *m, long n)
{
	m->n = n;
	m->t = mv_alloc((size_t)n, sizeof *m->t);
	m->d = mv_alloc(3 * (size_t)n, sizeof *m->d);
	return !m->t || !m->d;
}

int
mv_force_motion_check(const mv_motion *m, mv_err *e)
{
	const double *d0 = m->d, *dn;
	long j;

	if (m->n < 2)
		return mv_err_set(e, "motion: %ld rows: expected at least 2 (a period)", m->n);
	if (m->t[0] != 0)
		return mv_err_set(e, "motion row 1: t %.17g: expected 0", m->t[0]);
	for (j = 0; j < m->n; j++) {
		const double *d = m->d + 3 * j;
		if (j > 0 && !(m->t[j] > m->t[j - 1]))
			return mv_err_set(e, "motion row %ld: t %.17g: expected > %.17g, row %ld's "
			                  "(t strictly increasing)", j + 1, m->t[j], m->t[j - 1], j);
		if (!isfinite(m->t[j]) || !isfinite(d[0]) || !isfinite(d[1]) || !isfinite(d[2]))
			return mv_err_set(e, "motion row %ld: expected finite t dx dy dz", j + 1);
	}
	dn = m->d + 3 * (m->n - 1);
	if (dn[0] != d0[0] || dn[1] != d0[1] || dn[2] != d0[2])
		return mv_err_set(e, "motion row %ld: d (%.17g, %.17g, %.17g): expected row 1's "
		                  "(%.17g, %.17g, %.17g) (the motion is periodic)", m->n, dn[0],
		                  dn[1], dn[2], d0[0], d0[1], d0[2]);
	return 0;
}

/* The interval [t_j, t_{j+1}) holding tp, 0 <= tp <= P (P, which the wrap
 * can round to, falls in the last one). */
static long
knot_interval(const mv_motion *m, double tp)
{
	long lo = 0, hi = m->n - 1;

	while (hi - lo > 1) {
		long mid = lo + (hi - lo) / 2;
		if (m->t[mid] <= tp)
			lo = mid;
		else
			hi = mid;
	}
	return lo;
}

void
mv_force_motion_at(const mv_motion *m, double time, double d[3], double u[3])
{
	double P, tp, h, f;
	long j;
	int c;

	if (m->n < 2) {
		d[0] = d[1] = d[2] = u[0] = u[1] = u[2] = 0;
		return;
	}
	P = m->t[m->n - 1];
	tp = fmod(time, P);
	if (tp < 0)   /* before t = 0: the same cycle */
		tp += P;
	j = knot_interval(m, tp);
	h = m->t[j + 1] - m->t[j];
	f = (tp - m->t[j]) / h;
	for (c = 0; c < 3; c++) {
		double a = m->d[3 * j + c], b = m->d[3 * j + 3 + c];
		d[c] = a + f * (b - a);
		u[c] = (b - a) / h;
	}
}

int
mv_force_motion_paper(const double shift[3], const double times[5], mv_motion *m, mv_err *e)
{
	static const int up[5] = {0, 1, 1, 0, 0};   /* d = shift at T1 and T2, else 0 */
	long j, lead;
	int c;

	*m = (mv_motion){0};
	if (!(times[0] >= 0))
		return mv_err_set(e, "papillary times: T0 %.17g: expected >= 0", times[0]);
	for (j = 1; j < 5; j++)
		if (!(times[j] > times[j - 1]))
			return mv_err_set(e, "papillary times: T%ld %.17g: expected > T%ld %.17g (increasing)",
			                  j, times[j], j - 1, times[j - 1]);
	lead = times[0] > 0;   /* a knot at t = 0: d = 0 until the diastole starts */
	if (motion_alloc(m, 5 + lead)) {
		mv_force_motion_free(m);
		return mv_err_set(e, "papillary motion: out of memory");
	}
	for (j = 0; j < 5; j++) {
		m->t[lead + j] = times[j];
		for (c = 0; c < 3; c++)   /* 0, not 0 * shift: no "-0" in the stream */
			m->d[3 * (lead + j) + c] = up[j] ? shift[c] : 0;
	}
	if (mv_force_motion_check(m, e)) {
		mv_force_motion_free(m);
		return mv_err_prefix(e, "papillary motion");
	}
	return 0;
}

/* The stream's motion section, checked; none: m->n = 0. */
static int
read_motion(const mv_stream *s, mv_motion *m, mv_err *e)
{
	const mv_table *mt = mv_stream_table(s, "motion");
	const double *t, *d[3];
	long j;
	int c;

	if (!mt)
		return 0;
	t = mv_table_num(mt, "t");
	d[0] = mv_table_num(mt, "dx"), d[1] = mv_table_num(mt, "dy"), d[2] = mv_table_num(mt, "dz");
	if (!t || !d[0] || !d[1] || !d[2])
		return mv_err_set(e, "motion: need number columns t dx dy dz");
	if (motion_alloc(m, mt->n))
		return mv_err_set(e, "motion: out of memory");
	for (j = 0; j < mt->n; j++) {
		m->t[j] = t[j];
		for (c = 0; c < 3; c++)
			m->d[3 * j + c] = d[c][j];
	}
	return mv_force_motion_check(m, e);
}

/* The optional moving column (0 or 1 per target; needs a motion). */
static int
read_moving(const mv_table *tt, mv_targets *t, mv_err *e)
{
	const mv_col *w = mv_table_word(tt, "moving");
	const double *mv = mv_table_num(tt, "moving");
	long i, any = 0;
	char row[80];

	if (w && tt->n)
		return mv_err_set(e, "%s: moving '%s': expected 0 or 1", mv_table_row(tt, 0, row, sizeof row),
		                  mv_col_str(w, 0));
	if (!w && !mv)
		return 0;
	if (!t->motion.n)
		return mv_err_set(e, "targets: column moving: expected a motion section for it");
	for (i = 0; i < t->n; i++) {
		if (mv[i] != 0 && mv[i] != 1)
			return mv_err_set(e, "%s: moving %.17g: expected 0 or 1",
			                  mv_table_row(tt, i, row, sizeof row), mv[i]);
		any += mv[i] == 1;
	}
	if (!any)   /* none moves: the force loop need not look */
		return 0;
	if (!(t->moving = mv_alloc((size_t)t->n, sizeof *t->moving)))
		return mv_err_set(e, "targets: out of memory");
	for (i = 0; i < t->n; i++)
		t->moving[i] = mv[i] == 1;
	return 0;
}

static int
targets_read(const mv_stream *s, mv_targets *t, mv_err *e)
{
	static const char *const pos[3] = {"tx", "ty", "tz"}, *const vel[3] = {"vx", "vy", "vz"};
	const mv_table *tt = mv_stream_table(s, "targets"), *v = mv_stream_table(s, "vertices");
	const double *vx, *k, *eta, *p[3], *u[3], *xyz[3];
	char row[80];
	long i;
	int d, hp, hv;

	if (read_motion(s, &t->motion, e))
		return 1;
	if (!tt)
		return 0;
	vx = mv_table_num(tt, "vertex"), k = mv_table_num(tt, "k"), eta = mv_table_num(tt, "eta");
	if (!vx || !k || !eta)
		return mv_err_set(e, "targets: need columns vertex, k and eta");
	hp = target_columns(tt, pos, p), hv = target_columns(tt, vel, u);
	if ((hp && hp != 3) || (hv && hv != 3))
		return mv_err_set(e, "targets: give all of tx ty tz (and vx vy vz) or none");
	xyz[0] = mv_table_num(v, "x"), xyz[1] = mv_table_num(v, "y"), xyz[2] = mv_table_num(v, "z");
	t->n = tt->n;
	t->v = mv_alloc((size_t)t->n, sizeof *t->v);
	t->k = mv_alloc((size_t)t->n, sizeof *t->k);
	t->eta = mv_alloc((size_t)t->n, sizeof *t->eta);
	t->X0 = mv_alloc(3 * (size_t)t->n, sizeof *t->X0);
	t->V = mv_alloc(3 * (size_t)t->n, sizeof *t->V);
	if (!t->v || !t->k || !t->eta || !t->X0 || !t->V)
		return mv_err_set(e, "targets: out of memory");
	for (i = 0; i < t->n; i++) {
		long vi = (long)vx[i];
		if (vx[i] != vi || vi < 0 || vi >= v->n || !(k[i] >= 0) || !(eta[i] >= 0))
			return mv_err_set(e, "%s: need a vertex in 0..%ld and k, eta >= 0",
			                  mv_table_row(tt, i, row, sizeof row), v->n - 1);
		t->v[i] = vi, t->k[i] = k[i], t->eta[i] = eta[i];
		for (d = 0; d < 3; d++) {
			t->X0[3 * i + d] = hp ? p[d][i] : xyz[d][vi];
			t->V[3 * i + d] = hv ? u[d][i] : 0;
		}
	}
	return read_moving(tt, t, e);
}

int
mv_force_targets_read(const mv_stream *s, mv_targets *t, mv_err *e)
{
	*t = (mv_targets){0};
	if (targets_read(s, t, e)) {
		mv_force_targets_free(t);
		return 1;
	}
	return 0;
}

void
mv_force_targets_free(mv_targets *t)
{
	free(t->v);
	free(t->k);
	free(t->eta);
	free(t->X0);
	free(t->V);
	free(t->moving);
	mv_force_motion_free(&t->motion);
	*t = (mv_targets){0};
}

/* Target i's anchor and its velocity, the motion's d and u at this time
 * given. */
static inline void
anchor(const mv_targets *t, long i, double time, const double dm[3], const double um[3],
       double a[3], double ua[3])
{
	const double *x0 = t->X0 + 3 * i, *v0 = t->V + 3 * i;
	int c;

	for (c = 0; c < 3; c++)
		a[c] = x0[c] + time * v0[c], ua[c] = v0[c];
	if (t->moving && t->moving[i] == 1)
		for (c = 0; c < 3; c++)
			a[c] += dm[c], ua[c] += um[c];
}

void
mv_force_target_at(const mv_targets *t, long i, double time, double X[3], double U[3])
{
	double dm[3], um[3];

	mv_force_motion_at(&t->motion, time, dm, um);
	anchor(t, i, time, dm, um, X, U);
}

/* F[3v + d] += the Kelvin-Voigt force of target i; dm, um: the motion's
 * displacement and velocity for a moving target, NULL for a fixed one
 * (inlined with a constant NULL, the fixed targets' loop is the plain
 * one).  The anchor is computed as anchor() does, to the bit. */
static inline void
kelvin_voigt(const mv_targets *t, long i, const double *X, const double *U, double time,
             const double *dm, const double *um, double *F)
{
	long v = t->v[i];
	double r[3], dv = 0, r2 = 0, c;
	int d;

	for (d = 0; d < 3; d++) {
		double a = t->X0[3 * i + d] + time * t->V[3 * i + d], ua = t->V[3 * i + d];
		if (dm)
			a += dm[d], ua += um[d];
		r[d] = a - X[3 * v + d];
		r2 += r[d] * r[d];
		if (U)
			dv += r[d] * (ua - U[3 * v + d]);
	}
	c = t->k[i] + (r2 > 0 ? t->eta[i] * dv / r2 : 0);
	for (d = 0; d < 3; d++)
		F[3 * v + d] += c * r[d];
}

void
mv_force_targets_add(const mv_targets *t, const double *X, const double *U, double time, double *F)
{
	const unsigned char *mv = t->moving;
	double dm[3], um[3];
	long i;

	if (mv)
		mv_force_motion_at(&t->motion, time, dm, um);   /* once: one motion for all */
	for (i = 0; i < t->n;) {
		/* the run of fixed targets up to the next moving one, found by
		 * memchr, takes the plain loop: no flag test per target */
		const unsigned char *next = mv ? memchr(mv + i, 1, (size_t)(t->n - i)) : NULL;
		long end = next ? next - mv : t->n;
		for (; i < end; i++)
			kelvin_voigt(t, i, X, U, time, NULL, NULL, F);
		if (i < t->n)
			kelvin_voigt(t, i++, X, U, time, dm, um, F);
	}
}

double
mv_force_targets_energy(const mv_targets *t, const double *X, double time)
{
	double dm[3], um[3], sum = 0;
	long i;
	int d;

	mv_force_motion_at(&t->motion, time, dm, um);
	for (i = 0; i < t->n; i++) {
		double a[3], ua[3];
		anchor(t, i, time, dm, um, a, ua);
		for (d = 0; d < 3; d++) {
			double r = a[d] - X[3 * t->v[i] + d];
			sum += 0.5 * t->k[i] * r * r;
		}
	}
	return sum;
}

/* Removes column name from t.  stream.h has no column remover: the column
 * is handed to a scratch table, whose free releases what it owns. */
static int
drop_column(mv_table *t, const char *name)
{
	int c = mv_table_col(t, name);
	mv_stream *bin;
	mv_table *b;

	if (c < 0)
		return 0;
	if (!(bin = mv_stream_new()) || !(b = mv_stream_add_table(bin, "bin", 0)) ||
	    !(b->col = mv_alloc(1, sizeof *b->col))) {
		mv_stream_free(bin);
		return 1;
	}
	b->col[0] = t->col[c];
	b->ncol = 1;
	memmove(&t->col[c], &t->col[c + 1], (size_t)(t->ncol - c - 1) * sizeof *t->col);
	t->ncol--;
	mv_stream_free(bin);
	return 0;
}

static int
write_knots(const mv_motion *m, mv_stream *s)
{
	mv_table *mt = mv_stream_add_table(s, "motion", 0);
	long j;

	if (!mt || mv_table_add_num(mt, "t") < 0 || mv_table_add_num(mt, "dx") < 0 ||
	    mv_table_add_num(mt, "dy") < 0 || mv_table_add_num(mt, "dz") < 0 ||
	    mv_table_resize(mt, m->n))
		return 1;
	for (j = 0; j < m->n; j++) {
		mv_table_num(mt, "t")[j] = m->t[j];
		mv_table_num(mt, "dx")[j] = m->d[3 * j];
		mv_table_num(mt, "dy")[j] = m->d[3 * j + 1];
		mv_table_num(mt, "dz")[j] = m->d[3 * j + 2];
	}
	return 0;
}

int
mv_force_targets_write_motion(const mv_targets *t, mv_stream *s, mv_err *e)
{
	mv_table *tt = mv_stream_table(s, "targets");
	double *mv;
	long i;

	if (t->n && (!tt || tt->n != t->n))
		return mv_err_set(e, "targets: %ld targets, %ld rows in the stream: expected the same",
		                  t->n, tt ? tt->n : 0);
	if (t->motion.n && mv_force_motion_check(&t->motion, e))
		return 1;
	mv_stream_remove_table(s, "motion");
	if (tt && drop_column(tt, "moving"))
		return mv_err_set(e, "targets: out of memory");
	if (!t->motion.n)
		return 0;
	if (write_knots(&t->motion, s) || (tt && mv_table_add_num(tt, "moving") < 0))
		return mv_err_set(e, "motion: out of memory");
	if (tt && (mv = mv_table_num(tt, "moving")))
		for (i = 0; i < tt->n; i++)
			mv[i] = t->moving && t->moving[i];
	return 0;
}
