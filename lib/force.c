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
	const double *a = mv_table_num(l, "a"), *b = mv_table_num(l, "b");
	long r;

	memset(F, 0, 3 * (size_t)v->n * sizeof *F);
	for (r = 0; r < l->n; r++) {
		long i = (long)a[r], j = (long)b[r];
		double d[3] = {x[j] - x[i], y[j] - y[i], z[j] - z[i]};
		double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), t;
		int c;
		if (!(len > 0))
			return mv_err_set(e, "links: row %ld: vertices %ld and %ld coincide", r, i, j);
		t = mv_law_tension(&w[r], len, NULL);
		for (c = 0; c < 3; c++) {
			F[3 * i + c] += t * d[c] / len;
			F[3 * j + c] -= t * d[c] / len;
		}
		if (T)
			T[r] = t;
		if (L)
			L[r] = len;
	}
	return 0;
}
