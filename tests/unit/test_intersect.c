/* test_intersect: triangle pairs that must and must not meet, and the
 * leaflet test on hand-made quads and on the mv-mesh initial guess. */
#include <stdlib.h>
#include <string.h>

#include "fixture.h"
#include "t.h"

static void
test_triangles(void)
{
	double a0[3] = {0, 0, 0}, a1[3] = {1, 0, 0}, a2[3] = {0, 1, 0};
	double b0[3] = {0.2, 0.2, -1}, b1[3] = {0.2, 0.2, 1}, b2[3] = {0.3, 0.6, 1};
	double c0[3] = {0.7, 0.7, -1}, c1[3] = {0.7, 0.7, 1}, c2[3] = {0.9, 0.6, 1};
	double d0[3] = {0, 0, 1e-9}, d1[3] = {1, 0, 1}, d2[3] = {0, 1, 1};
	const double *A[3] = {a0, a1, a2}, *B[3] = {b0, b1, b2}, *C[3] = {c0, c1, c2}, *D[3] = {d0, d1, d2};

	CHECK(mv_intersect_triangles(A, B) && mv_intersect_triangles(B, A), "piercing triangles meet");
	CHECK(!mv_intersect_triangles(A, C), "a triangle beyond the hypotenuse misses");
	CHECK(!mv_intersect_triangles(A, D), "a triangle just above a vertex misses");
	d0[2] = 0;
	CHECK(mv_intersect_triangles(A, D), "touching at a vertex counts");
}

/* Two quads per leaflet on columns j = 1, 2 (anterior) and 3, 4
 * (posterior); the posterior quad stands in y = 0.25 across the anterior
 * quad's triangle below its diagonal (x0 = 0.6) or beside it (x0 = 1.1). */
static mv_stream *
two_quads(double x0)
{
	static const double P[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
	                               {0, 0.25, -1}, {0.3, 0.25, -1}, {0.3, 0.25, 1}, {0, 0.25, 1}};
	static const int jk[8][2] = {{1, 1}, {2, 1}, {2, 2}, {1, 2}, {3, 1}, {4, 1}, {4, 2}, {3, 2}};
	mv_stream *s = mv_stream_new();
	mv_table *v = mv_stream_add_table(s, "vertices", 0);
	int i;

	mv_table_add_num(v, "x"), mv_table_add_num(v, "y"), mv_table_add_num(v, "z");
	mv_table_add_word(v, "region"), mv_table_add_num(v, "j"), mv_table_add_num(v, "k");
	mv_table_resize(v, 8);
	for (i = 0; i < 8; i++) {
		mv_table_num(v, "x")[i] = P[i][0] + (i >= 4 ? x0 : 0);
		mv_table_num(v, "y")[i] = P[i][1];
		mv_table_num(v, "z")[i] = P[i][2];
		mv_table_num(v, "j")[i] = jk[i][0];
		mv_table_num(v, "k")[i] = jk[i][1];
		mv_col_set(mv_table_word(v, "region"), i, i < 4 ? "anterior" : "posterior");
	}
	return s;
}

static void
test_quads(void)
{
	mv_stream *s = two_quads(0.6);
	mv_intersect x;
	mv_err e;

	CHECK(!mv_intersect_leaflets(s, &x, &e) && x.tri_ant == 2 && x.tri_post == 2,
	      "one quad each side, the quad across the commissure skipped (%ld, %ld)", x.tri_ant, x.tri_post);
	CHECK(x.pairs == 2, "crossing quads: both posterior triangles meet one anterior one (%ld)", x.pairs);
	mv_stream_free(s);
	s = two_quads(1.1);
	CHECK(!mv_intersect_leaflets(s, &x, &e) && x.pairs == 0, "quads side by side: no crossing (%ld)", x.pairs);
	mv_stream_free(s);
}

/* The initial guess hangs the leaflets as two separate sheets; shifted
 * by 2.6 cm toward -x the anterior sheet passes through the posterior.
 * `brute` is the count of the same test over all triangle pairs (one
 * bucket), computed once: the buckets must not lose a pair. */
static void
test_mesh(long N, long brute)
{
	mv_stream *s = fx_design(N);
	mv_table *v = mv_stream_table(s, "vertices");
	const mv_col *reg = mv_table_word(v, "region");
	mv_intersect x;
	mv_err e;
	long i;

	CHECK(!mv_intersect_leaflets(s, &x, &e) && x.pairs == 0, "N %ld initial guess: leaflets apart", N);
	CHECK(x.tri_ant > 0 && x.tri_post > 0, "N %ld: %ld + %ld leaflet triangles", N, x.tri_ant, x.tri_post);
	for (i = 0; i < v->n; i++)
		if (!strcmp(mv_col_str(reg, i), "anterior"))
			mv_table_num(v, "x")[i] -= 2.6;
	CHECK(!mv_intersect_leaflets(s, &x, &e) && x.pairs == brute,
	      "N %ld shifted: leaflets cross, %ld pairs (all-pairs count without buckets: %ld)", N, x.pairs, brute);
	mv_stream_free(s);
}

int
main(void)
{
	test_triangles();
	test_quads();
	test_mesh(32, 88);
	test_mesh(128, 366);
	return t_done();
}
