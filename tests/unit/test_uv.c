/* test_uv.c: interpolation between meshes: exact on a field linear in
 * (theta, d), the identity on the same mesh, strict versus clamped. */
#include <stdlib.h>
#include <string.h>

#include "mv.h"
#include "t.h"
#include "fixture.h"

/* x = theta of the column (unwrapped from -anterior/2), y = d, z = theta d. */
static void
linear_field(mv_stream *s, long N)
{
	mv_table *v = mv_stream_table(s, "vertices");
	double *x = mv_table_num(v, "x"), *y = mv_table_num(v, "y"), *z = mv_table_num(v, "z");
	const double *j = mv_table_num(v, "j"), *k = mv_table_num(v, "k");
	mv_ring_opts ro;
	mv_layout L;
	long i;

	mv_ring_defaults(&ro);
	ro.N = N;
	mv_layout_init(&L, N, 0);
	for (i = 0; i < v->n; i++)
		if (j[i] >= 1) {
			x[i] = mv_ring_theta(&ro, (long)j[i] - 1);
			y[i] = ((double)L.kR - k[i]) / (double)N;
			z[i] = x[i] * y[i];
		}
}

int
main(void)
{
	mv_stream *c = fx_design(32), *f = fx_design(64);
	const mv_table *cv = mv_stream_table(c, "vertices");
	double *X = malloc(3 * (size_t)cv->n * sizeof *X), ex = 0, ey = 0;
	char *ok = malloc((size_t)cv->n);
	const double *cx, *cy;
	long i, n = 0, nclamp = 0, leaf = 0;
	mv_err e;

	CHECK(!mv_uv_interp(c, c, 1, X, ok, &e), "self interpolation runs");
	cx = mv_table_num(cv, "x"), cy = mv_table_num(cv, "y");
	for (i = 0; i < cv->n; i++)
		if (mv_table_num(cv, "j")[i] >= 1) {
			leaf++;
			n += ok[i];
			ex = fmax(ex, fabs(X[3 * i] - cx[i]) + fabs(X[3 * i + 1] - cy[i]));
		}
	CHECK(n == leaf && ex == 0, "same mesh: identity at all %ld leaflet points (%ld, err %g)", leaf,
	      n, ex);
	linear_field(c, 32);
	linear_field(f, 64);
	CHECK(!mv_uv_interp(f, c, 1, X, ok, &e), "fine to coarse runs");
	n = 0, ex = 0;
	for (i = 0; i < cv->n; i++)
		if (ok[i]) {
			n++;
			ex = fmax(ex, fabs(X[3 * i] - cx[i]));
			ey = fmax(ey, fabs(X[3 * i + 1] - cy[i]));
		}
	CHECK(ex < 1e-14 && ey < 1e-15, "linear field reproduced at %ld points (theta %.1e, d %.1e)", n,
	      ex, ey);
	CHECK(n > 0.8 * (double)leaf && n < leaf, "strict skips free-edge points only (%ld of %ld)",
	      leaf - n, leaf);
	CHECK(!mv_uv_interp(f, c, 0, X, ok, &e), "clamped interpolation runs");
	for (i = 0; i < cv->n; i++)
		nclamp += ok[i];
	CHECK(nclamp == leaf, "clamped: every leaflet point gets a value (%ld)", nclamp);
	free(X);
	free(ok);
	mv_stream_free(c);
	mv_stream_free(f);
	return t_done();
}
