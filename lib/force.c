/* force.c: link laws read from the stream and the net link force on each
 * vertex, F_a = sum over links a-b of T(|X_b - X_a|) (X_b - X_a)/|X_b - X_a|
 * (MODEL.md section 5, the tension terms; section 6 for the collagen law). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"

double
mv_force_length(const mv_table *v, const mv_table *l, long r)
{
	const double *x = mv_table_num(v, "x"), *y = mv_table_num(v, "y"), *z = mv_table_num(v, "z");
	const double *a = mv_table_num(l, "a"), *b = mv_table_num(l, "b");
	long i = (long)a[r], j = (long)b[r];

	return sqrt((x[j] - x[i]) * (x[j] - x[i]) + (y[j] - y[i]) * (y[j] - y[i]) +
	            (z[j] - z[i]) * (z[j] - z[i]));
}

/* The two columns a law reads. */
static void
law_columns(int law, const char **k, const char **len)
{
	*k = law == MV_LAW_DECREASING ? "tmax" : "kappa";
	*len = law == MV_LAW_DECREASING ? "lscale" : "rest";
}

static int
collagen_meta(const mv_stream *s, double *lambda, double *estar, mv_err *e)
{
	if (mv_meta_double(s, "lambda", lambda, e) || mv_meta_double(s, "estar", estar, e))
		return mv_err_prefix(e, "collagen law");
	return 0;
}

/* cm[0..1] holds lambda and estar once read (cm[2] != 0). */
static int
link_law(const mv_stream *s, const mv_table *l, long r, mv_law *w, double cm[3], mv_err *e)
{
	const mv_col *law = mv_table_word(l, "law");
	const char *kname, *lname;
	const double *k, *len;

	w->law = mv_law_code(mv_col_str(law, r));
	if (w->law < 0)
		return mv_err_set(e, "links: row %ld: unknown law '%s'", r, mv_col_str(law, r));
	law_columns(w->law, &kname, &lname);
	if (!(k = mv_table_num(l, kname)) || !(len = mv_table_num(l, lname)))
		return mv_err_set(e, "links: law %s needs columns %s and %s", mv_law_name(w->law), kname,
		                  lname);
	w->k = k[r];
	w->len = len[r];
	w->lambda = w->estar = 0;
	if (w->law == MV_LAW_COLLAGEN) {
		if (!cm[2] && collagen_meta(s, &cm[0], &cm[1], e))
			return 1;
		cm[2] = 1;
		w->lambda = cm[0];
		w->estar = cm[1];
	}
	if (w->law != MV_LAW_LINEAR && !(w->len > 0))
		return mv_err_set(e, "links: row %ld: %s %.17g: expected > 0", r, lname, w->len);
	return 0;
}

int
mv_force_laws(const mv_stream *s, mv_law **out, mv_err *e)
{
	const mv_table *l = mv_stream_table(s, "links");
	double cm[3] = {0, 0, 0};
	mv_law *w;
	long r;

	*out = NULL;
	if (!l)
		return mv_err_set(e, "no links section");
	if (!mv_table_word(l, "law"))
		return mv_err_set(e, "links: no law column");
	if (!(w = mv_alloc((size_t)l->n + 1, sizeof *w)))
		return mv_err_set(e, "out of memory");
	for (r = 0; r < l->n; r++)
		if (link_law(s, l, r, &w[r], cm, e)) {
			free(w);
			return 1;
		}
	*out = w;
	return 0;
}

int
mv_force_links(const mv_stream *s, const mv_law *w, double *F, double *T, double *L, mv_err *e)
{
	const mv_table *v = mv_stream_table(s, "vertices"), *l = mv_stream_table(s, "links");
	const double *x = mv_table_num(v, "x"), *y = mv_table_num(v, "y"), *z = mv_table_num(v, "z");
	double *X = mv_alloc(3 * (size_t)v->n + 1, sizeof *X);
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

int
mv_force_links_at(const mv_table *l, const mv_law *w, long nv, const double *X, double *F,
                  double *T, double *L, mv_err *e)
{
	const double *a = mv_table_num(l, "a"), *b = mv_table_num(l, "b");
	long r;

	memset(F, 0, 3 * (size_t)nv * sizeof *F);
	for (r = 0; r < l->n; r++) {
		long i = (long)a[r], j = (long)b[r];
		const double *xi = X + 3 * i, *xj = X + 3 * j;
		double d[3] = {xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2]};
		double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), t = 0, ratio = 0;
		int c;
		if (len > 0) {
			t = mv_law_tension(&w[r], len, NULL);
			ratio = t / len;
		} else if (w[r].law != MV_LAW_LINEAR || w[r].len != 0) {
			return mv_err_set(e, "links: row %ld: vertices %ld and %ld coincide", r, i, j);
		}
		for (c = 0; c < 3; c++) {
			F[3 * i + c] += ratio * d[c];
			F[3 * j + c] -= ratio * d[c];
		}
		if (T)
			T[r] = t;
		if (L)
			L[r] = len;
	}
	return 0;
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

int
mv_force_targets_read(const mv_stream *s, mv_targets *t, mv_err *e)
{
	static const char *const pos[3] = {"tx", "ty", "tz"}, *const vel[3] = {"vx", "vy", "vz"};
	const mv_table *tt = mv_stream_table(s, "targets"), *v = mv_stream_table(s, "vertices");
	const double *vx, *k, *eta, *p[3], *u[3], *xyz[3];
	long i;
	int d, hp, hv;

	*t = (mv_targets){0};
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
	t->v = mv_alloc((size_t)t->n + 1, sizeof *t->v);
	t->k = mv_alloc((size_t)t->n + 1, sizeof *t->k);
	t->eta = mv_alloc((size_t)t->n + 1, sizeof *t->eta);
	t->X0 = mv_alloc(3 * (size_t)t->n + 1, sizeof *t->X0);
	t->V = mv_alloc(3 * (size_t)t->n + 1, sizeof *t->V);
	if (!t->v || !t->k || !t->eta || !t->X0 || !t->V)
		return mv_err_set(e, "targets: out of memory");
	for (i = 0; i < t->n; i++) {
		long vi = (long)vx[i];
		if (vx[i] != vi || vi < 0 || vi >= v->n || !(k[i] >= 0) || !(eta[i] >= 0))
			return mv_err_set(e, "targets: row %ld: need a vertex in 0..%ld and k, eta >= 0", i,
			                  v->n - 1);
		t->v[i] = vi, t->k[i] = k[i], t->eta[i] = eta[i];
		for (d = 0; d < 3; d++) {
			t->X0[3 * i + d] = hp ? p[d][i] : xyz[d][vi];
			t->V[3 * i + d] = hv ? u[d][i] : 0;
		}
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
	*t = (mv_targets){0};
}

void
mv_force_targets_add(const mv_targets *t, const double *X, const double *U, double time, double *F)
{
	long i;
	int d;

	for (i = 0; i < t->n; i++) {
		long v = t->v[i];
		double r[3], dv = 0, r2 = 0, c;
		for (d = 0; d < 3; d++) {
			r[d] = t->X0[3 * i + d] + time * t->V[3 * i + d] - X[3 * v + d];
			r2 += r[d] * r[d];
			if (U)
				dv += r[d] * (t->V[3 * i + d] - U[3 * v + d]);
		}
		c = t->k[i] + (r2 > 0 ? t->eta[i] * dv / r2 : 0);
		for (d = 0; d < 3; d++)
			F[3 * v + d] += c * r[d];
	}
}

double
mv_force_targets_energy(const mv_targets *t, const double *X, double time)
{
	double sum = 0;
	long i;
	int d;

	for (i = 0; i < t->n; i++)
		for (d = 0; d < 3; d++) {
			double r = t->X0[3 * i + d] + time * t->V[3 * i + d] - X[3 * t->v[i] + d];
			sum += 0.5 * t->k[i] * r * r;
		}
	return sum;
}
