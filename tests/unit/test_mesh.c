/* test_mesh: counts, invariants, coefficients and initial guess of the
 * design problem against mv-model(7) sections 2-5. */
#include <stdlib.h>
#include <string.h>

#include "mv.h"
#include "t.h"

static mv_params P;

static mv_stream *
mesh(long N, mv_err *e)
{
	mv_ring_opts o;
	mv_stream *r, *s = NULL;

	mv_ring_defaults(&o);
	o.N = N;
	if (mv_ring_build(&o, &r, e))
		return NULL;
	if (mv_mesh_build(r, &P, &s, e))
		s = NULL;
	mv_stream_free(r);
	return s;
}

static long
count(const mv_table *t, const char *col, const char *word)
{
	const mv_col *c = mv_table_word(t, col);
	long i, n = 0;

	for (i = 0; i < t->n; i++)
		n += !strcmp(mv_col_str(c, i), word);
	return n;
}

static void
check_counts(void)
{
	static const struct {
		long N, leaflet, circ, radial;
	} want[] = {{32, 176, 162, 176},     {64, 608, 578, 608},       {128, 2372, 2312, 2372},
	            {256, 9368, -1, 9368},   {512, 37232, -1, 37232}};
	size_t i;
	mv_err e;

	for (i = 0; i < sizeof want / sizeof want[0]; i++) {
		long N = want[i].N;
		mv_stream *s = mesh(N, &e);
		mv_table *v = mv_stream_table(s, "vertices"), *l = mv_stream_table(s, "links");
		CHECK(count(v, "region", "anterior") + count(v, "region", "posterior") == want[i].leaflet,
		      "N = %ld: %ld internal leaflet points", N, want[i].leaflet);
		CHECK(count(v, "region", "ring") == N, "N = %ld: N ring points", N);
		CHECK(count(v, "region", "chordae") == N - 8, "N = %ld: N - 8 free tree nodes", N);
		CHECK(count(v, "region", "papillary") == 8, "N = %ld: 8 papillary roots", N);
		CHECK(3 * (want[i].leaflet + N - 8) == 3 * (v->n - N - 8), "N = %ld: unknowns %ld", N,
		      3 * (want[i].leaflet + N - 8));
		if (want[i].circ > 0)
			CHECK(count(l, "kind", "circ") == want[i].circ, "N = %ld: %ld circumferential links", N,
			      want[i].circ);
		CHECK(count(l, "kind", "radial") == want[i].radial, "N = %ld: %ld radial links", N,
		      want[i].radial);
		CHECK(count(l, "kind", "leaf") == N, "N = %ld: N leaf links", N);
		CHECK(count(l, "kind", "tree") == N - 8, "N = %ld: N - 8 tree links", N);
		mv_stream_free(s);
	}
}

/* mv-model(7) section 2: links per family. */
static void
check_families(void)
{
	static const struct {
		long N, ac, pc, hc, ec, ar, ahr, pr, phr, er;
	} want[] = {{32, 64, 64, 32, 2, 72, 16, 72, 16, 0},
	            {64, 256, 256, 64, 2, 272, 32, 272, 32, 0},
	            {128, 1025, 1025, 256, 6, 1056, 128, 1056, 128, 4}};
	size_t i;
	mv_err e;

	for (i = 0; i < sizeof want / sizeof want[0]; i++) {
		mv_stream *s = mesh(want[i].N, &e);
		mv_table *l = mv_stream_table(s, "links");
		long got[9] = {count(l, "region", "ant_circ"),     count(l, "region", "post_circ"),
		               count(l, "region", "hoop_circ"),    count(l, "region", "edge_circ"),
		               count(l, "region", "ant_rad"),      count(l, "region", "ant_hoop_rad"),
		               count(l, "region", "post_rad"),     count(l, "region", "post_hoop_rad"),
		               count(l, "region", "edge_rad")};
		const long *w = &want[i].ac;
		int k, same = 1;
		for (k = 0; k < 9; k++)
			same &= got[k] == w[k];
		CHECK(same, "N = %ld families %ld/%ld/%ld/%ld; %ld+%ld, %ld+%ld, %ld", want[i].N, got[0],
		      got[1], got[2], got[3], got[4], got[5], got[6], got[7], got[8]);
		mv_stream_free(s);
	}
}

static int
fixed(const mv_col *reg, long v)
{
	const char *r = mv_col_str(reg, v);

	return !strcmp(r, "ring") || !strcmp(r, "papillary");
}

static void
check_invariants(long N)
{
	mv_err e;
	mv_stream *s = mesh(N, &e);
	mv_table *v = mv_stream_table(s, "vertices"), *l = mv_stream_table(s, "links");
	const double *a = mv_table_num(l, "a"), *b = mv_table_num(l, "b");
	const double *vj = mv_table_num(v, "j"), *vk = mv_table_num(v, "k"), *gen = mv_table_num(l, "gen");
	const double *ltree = mv_table_num(l, "tree");
	const mv_col *vreg = mv_table_word(v, "region"), *kind = mv_table_word(l, "kind");
	long *deg = calloc((size_t)v->n, sizeof *deg), *leaves = calloc((size_t)N + 1, sizeof *leaves);
	long i, both_fixed = 0, self = 0, bad_att = 0, bad_deg = 0, bad_cols = 0, gens_bad = 0;
	mv_layout L;
	mv_tree_info tr[MV_NTREES];
	int t;

	mv_layout_init(&L, N, 0);
	mv_mesh_trees(N, tr);
	for (i = 0; i < l->n; i++) {
		long va = (long)a[i], vb = (long)b[i];
		deg[va]++;
		deg[vb]++;
		both_fixed += fixed(vreg, va) && fixed(vreg, vb);
		self += va == vb;
		if (!strcmp(mv_col_str(kind, i), "leaf")) {
			long j = (long)vj[va];
			leaves[j]++;
			bad_att += (long)vk[va] != mv_layout_katt(&L, j) || strcmp(mv_col_str(vreg, vb), "chordae");
		}
	}
	for (i = 1; i <= N; i++)
		bad_cols += leaves[i] != 1;
	for (i = 0; i < v->n; i++)
		bad_deg += !strcmp(mv_col_str(vreg, i), "chordae") && deg[i] != 3;
	for (t = 0; t < MV_NTREES; t++) {
		long l2 = (long)round(log2((double)tr[t].leaves)), maxgen = -1, k;
		char seen[64] = {0};
		for (k = 0; k < l->n; k++)
			if ((long)ltree[k] == t + 1 && !strcmp(mv_col_str(kind, k), "tree")) {
				seen[(long)gen[k]] = 1;
				maxgen = (long)gen[k] > maxgen ? (long)gen[k] : maxgen;
			}
		for (k = 1; k <= l2; k++)
			gens_bad += !seen[k];
		gens_bad += maxgen != l2;   /* + the leaf generation 0: log2(n) + 1 */
	}
	CHECK(bad_cols == 0, "N = %ld: every column's attachment point has exactly one leaf link", N);
	CHECK(bad_att == 0, "N = %ld: leaf links start at (j, katt(j)) and end at a tree node", N);
	CHECK(bad_deg == 0, "N = %ld: every internal tree node has exactly three links", N);
	CHECK(gens_bad == 0, "N = %ld: every tree has log2(leaves) + 1 generations", N);
	CHECK(both_fixed == 0, "N = %ld: no link joins two fixed vertices (%ld)", N, both_fixed);
	CHECK(self == 0, "N = %ld: no link joins a vertex to itself", N);
	free(deg);
	free(leaves);
	mv_stream_free(s);
}

/* Tension of link i of tree t and generation g (first one found). */
static double
tree_tmax(const mv_table *l, int t, long g, const char *kind, double *lscale)
{
	const double *tr = mv_table_num(l, "tree"), *gen = mv_table_num(l, "gen");
	const mv_col *k = mv_table_word(l, "kind");
	long i;

	for (i = 0; i < l->n; i++)
		if ((long)tr[i] == t && (long)gen[i] == g && !strcmp(mv_col_str(k, i), kind)) {
			*lscale = mv_table_num(l, "lscale")[i];
			return mv_table_num(l, "tmax")[i];
		}
	return NAN;
}

static void
check_coefficients(void)
{
	mv_err e;
	mv_stream *s = mesh(32, &e);
	mv_table *l = mv_stream_table(s, "links");
	double tau = 2.4240430545454545e6, c0, c1, g0, g1, c3;

	CHECK_REL(mv_mesh_tau(&P), tau, 1e-15, "tau = 100 mmHg / 0.055 cm");
	g0 = tree_tmax(l, 1, 0, "leaf", &c0);
	g1 = tree_tmax(l, 1, 1, "tree", &c1);
	CHECK_REL(g0, 1.49987664e5, 1e-8, "tree 1 gamma_0");
	CHECK_REL(g1 / g0, 1.677915025, 1e-9, "tree 1 generation multiplier m");
	CHECK_REL(c0, 0.14375, 1e-14, "tree 1 c_0 = ell/N");
	CHECK_REL(c1 / c0, 0.5, 1e-14, "tree 1 q");
	CHECK_REL(tree_tmax(l, 1, 3, "tree", &c3), 0.29230 * tau, 1e-4, "tree 1 gamma_root = 0.29230 tau");
	CHECK_REL(c3, 4.6 / 256, 1e-14, "tree 1 c_root = ell/256");
	g0 = tree_tmax(l, 3, 0, "leaf", &c0);
	g1 = tree_tmax(l, 3, 1, "tree", &c1);
	CHECK_REL(g0, 1.3635242182e5, 1e-10, "tree 3 gamma_0");
	CHECK_REL(g1 / g0, 1.181, 1e-12, "tree 3 m");
	CHECK_REL(c1 / c0, 0.125, 1e-14, "tree 3 q");
	g0 = tree_tmax(l, 5, 0, "leaf", &c0);
	g1 = tree_tmax(l, 5, 1, "tree", &c1);
	CHECK_REL(g0, 1.0908193745e5, 1e-10, "tree 5 gamma_0");
	CHECK_REL(g1 / g0, 1.5368799563, 1e-10, "tree 5 m");
	CHECK_REL(c1 / c0, 0.35355339059, 1e-10, "tree 5 q");
	{
		static const struct {
			const char *region;
			double alpha, a;
		} w[] = {{"ant_circ", 1.75, 2.5},  {"ant_rad", 1.10, 1.5},     {"post_circ", 1.0, 1.0},
		         {"post_rad", 1.0, 1.5},   {"hoop_circ", 0.5, 2.0},    {"ant_hoop_rad", 1.10, 0.5},
		         {"post_hoop_rad", 1.0, 0.5}, {"edge_circ", 1.0, 2.0}};
		const mv_col *reg = mv_table_word(l, "region");
		size_t k;
		long i;
		for (k = 0; k < sizeof w / sizeof w[0]; k++) {
			for (i = 0; i < l->n && strcmp(mv_col_str(reg, i), w[k].region); i++)
				;
			CHECK(i < l->n && fabs(mv_table_num(l, "tmax")[i] - w[k].alpha * tau / 32) <= 1e-9 * tau &&
			          fabs(mv_table_num(l, "lscale")[i] - w[k].a * 4.6 / 32) <= 1e-15,
			      "%s: max tension %.2f tau du, length %.1f ell du", w[k].region, w[k].alpha, w[k].a);
		}
	}
	mv_stream_free(s);
	s = mesh(128, &e);
	l = mv_stream_table(s, "links");
	{
		const mv_col *reg = mv_table_word(l, "region");
		long i;
		for (i = 0; i < l->n && strcmp(mv_col_str(reg, i), "edge_rad"); i++)
			;
		CHECK(i < l->n && fabs(mv_table_num(l, "tmax")[i] - 0.01 * tau / 128) < 1e-9 * tau &&
		          fabs(mv_table_num(l, "lscale")[i] - 2.0 * 4.6 / 128) < 1e-15,
		      "N = 128 edge_rad: 0.01 tau du, 2.0 ell du");
	}
	mv_stream_free(s);
}

static void
check_initial_guess(void)
{
	static const struct {
		long N;
		double h;
		long roots[8];
	} w[] = {{32, 0.1092505710, {208, 216, 224, 226, 228, 232, 236, 238}},
	         {64, 0.0559188111, {672, 688, 704, 708, 712, 720, 728, 732}},
	         {128, 0.0283943886, {0}}};
	size_t i;
	mv_err e;

	for (i = 0; i < sizeof w / sizeof w[0]; i++) {
		mv_stream *s = mesh(w[i].N, &e);
		mv_table *v = mv_stream_table(s, "vertices");
		const double *z = mv_table_num(v, "z"), *vk = mv_table_num(v, "k"), *vj = mv_table_num(v, "j");
		const mv_col *reg = mv_table_word(v, "region");
		mv_layout L;
		long k, bad = 0, badroot = 0;
		mv_layout_init(&L, w[i].N, 0);
		for (k = 0; k < v->n; k++)
			if (vj[k] > 0)
				bad += fabs(z[k] + (double)(L.kR - (long)vk[k]) * w[i].h) > 1e-9;
		CHECK(bad == 0, "N = %ld: leaflet initial guess steps h = %.10f down from the ring", w[i].N, w[i].h);
		for (k = 0; k < 8 && w[i].roots[0]; k++)
			badroot += strcmp(mv_col_str(reg, w[i].roots[k]), "papillary") ||
			           mv_table_num(v, "tree")[w[i].roots[k]] != (double)(k + 1);
		if (w[i].roots[0])
			CHECK(badroot == 0, "N = %ld: root vertices at the indices of mv-model(7) section 7.5", w[i].N);
		mv_stream_free(s);
	}
}

/* C_1 of tree 1 = C_root/2 + (X(leaf 1) + X(leaf n))/4. */
static void
check_tree_guess(void)
{
	mv_err e;
	mv_stream *s = mesh(32, &e);
	mv_table *v = mv_stream_table(s, "vertices"), *l = mv_stream_table(s, "links");
	const double *x = mv_table_num(v, "x"), *a = mv_table_num(l, "a"), *b = mv_table_num(l, "b");
	long root = 208, c1 = 209, first = -1, last = -1, i;

	/* leaf links of tree 1's columns 1 and 8 */
	for (i = 0; i < l->n; i++)
		if (!strcmp(mv_col_str(mv_table_word(l, "kind"), i), "leaf") &&
		    mv_table_num(l, "tree")[i] == 1) {
			long p = (long)a[i], j = (long)mv_table_num(v, "j")[p];
			(void)b;
			if (j == 1)
				first = p;
			if (j == 8)
				last = p;
		}
	CHECK(first >= 0 && last >= 0 &&
	          fabs(x[c1] - (0.5 * x[root] + 0.25 * x[first] + 0.25 * x[last])) < 1e-15,
	      "tree node 1 initial guess: half the root plus a quarter of each extreme leaf");
	mv_stream_free(s);
}

static void
check_errors(void)
{
	mv_ring_opts o;
	mv_stream *r, *s;
	mv_err e;
	mv_params q = P;

	mv_ring_defaults(&o);
	o.N = 48;
	mv_ring_build(&o, &r, &e);
	CHECK(mv_mesh_build(r, &P, &s, &e) == 1 && strstr(e.msg, "power of two"), "N = 48 rejected: %s", e.msg);
	mv_stream_free(r);
	o.N = 16;
	mv_ring_build(&o, &r, &e);
	CHECK(mv_mesh_build(r, &P, &s, &e) == 1 && strstr(e.msg, ">= 32"), "N = 16 rejected: %s", e.msg);
	mv_stream_free(r);
	CHECK(mv_params_set(&q, "nonsense=1", &e) == 1 && strstr(e.msg, "unknown parameter"),
	      "unknown parameter rejected: %s", e.msg);
	CHECK(mv_params_set(&q, "root1=1,2", &e) == 1 && strstr(e.msg, "takes 3 values"),
	      "wrong value count rejected: %s", e.msg);
	CHECK(mv_params_set(&q, "alpha_ant=2", &e) == 0 && mv_params_get(&q, "alpha_ant") == 2,
	      "--param alpha_ant=2 overrides");
}

int
main(void)
{
	mv_err e;
	long N;

	if (mv_params_defaults(&P, &e)) {
		CHECK(0, "default parameters: %s", e.msg);
		return t_done();
	}
	check_counts();
	check_families();
	for (N = 32; N <= 512; N *= 2)
		check_invariants(N);
	check_coefficients();
	check_initial_guess();
	check_tree_guess();
	check_errors();
	return t_done();
}
