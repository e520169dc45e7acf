/* test_remesh: mv-model(7) section 7.1 invariants on a collagen fixture: pieces
 * shorter than 2 ds, total rest length and forces at the original vertices
 * unchanged, new vertices in equilibrium, a second pass changes nothing. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fixture.h"
#include "t.h"

static double
max_abs(const double *v, long n)
{
	double m = 0;
	long i;

	for (i = 0; i < n; i++)
		m = fabs(v[i]) > m ? fabs(v[i]) : m;
	return m;
}

static double
sum_col(const mv_stream *s, const char *name)
{
	const mv_table *l = mv_stream_table(s, "links");
	const double *c = mv_table_num(l, name);
	double sum = 0;
	long r;

	for (r = 0; r < l->n; r++)
		sum += c[r];
	return sum;
}

/* The collagen fixture reproduces the design tension of every link. */
static void
test_fixture_law(void)
{
	mv_stream *d = fx_design(32), *c = fx_collagen(32);
	long n = mv_stream_table(d, "links")->n, r;
	double *Td = calloc((size_t)n, sizeof *Td), *Tc = calloc((size_t)n, sizeof *Tc), worst = 0;
	double *Fd = fx_forces(d, Td), *Fc = fx_forces(c, Tc);

	for (r = 0; r < n; r++)
		worst = fmax(worst, fabs(Tc[r] - Td[r]) / Td[r]);
	CHECK(worst < 1e-12, "collagen fixture: tau(E0) = design tension, worst rel %.3g", worst);
	free(Fd), free(Fc), free(Td), free(Tc);
	mv_stream_free(d), mv_stream_free(c);
}

/* Expected pieces from the lengths, counted here independently. */
static void
expected_counts(const mv_stream *s, double ds, long *split, long *added)
{
	const mv_table *v = mv_stream_table(s, "vertices"), *l = mv_stream_table(s, "links");
	long r;

	*split = *added = 0;
	for (r = 0; r < l->n; r++) {
		long n = (long)(mv_force_length(v, l, r) / ds);
		if (n >= 2)
			(*split)++, *added += n - 1;
	}
}

static void
check_pieces(const mv_stream *s, double ds, const char *what)
{
	const mv_table *v = mv_stream_table(s, "vertices"), *l = mv_stream_table(s, "links");
	const double *rest = mv_table_num(l, "rest"), *strain = mv_table_num(l, "strain");
	double longest = 0, dE = 0;
	long r;

	for (r = 0; r < l->n; r++) {
		double L = mv_force_length(v, l, r);
		longest = fmax(longest, L);
		dE = fmax(dE, fabs(L / rest[r] - 1 - strain[r]));
	}
	CHECK(longest < 2 * ds, "%s: longest link %.6g < 2 ds = %.6g", what, longest, 2 * ds);
	CHECK(dE < 1e-12, "%s: every piece keeps the strain of its link (worst %.3g)", what, dE);
}

static void
test_remesh(long N, double ds)
{
	mv_stream *s = fx_collagen(N);
	long nv = mv_stream_table(s, "vertices")->n, nl = mv_stream_table(s, "links")->n, split, added;
	double rest0 = sum_col(s, "rest"), *F0 = fx_forces(s, NULL), *F1, fmax0 = max_abs(F0, 3 * nv);
	double dF = 0, fnew;
	char what[64];
	mv_remesh_stats st;
	mv_err e;
	long i;

	snprintf(what, sizeof what, "N %ld ds %.4g", N, ds);
	if (ds <= 0)
		mv_remesh_default_ds(s, &ds, &e);
	expected_counts(s, ds, &split, &added);
	CHECK(!mv_remesh_split(s, ds, &st, &e), "%s: remesh runs", what);
	CHECK(st.split == split && st.added == added && split > 0,
	      "%s: %ld links split (want %ld), %ld new vertices (want %ld)", what, st.split, split, st.added, added);
	CHECK(mv_stream_table(s, "vertices")->n == nv + added && mv_stream_table(s, "links")->n == nl + added,
	      "%s: vertices %ld + %ld, links %ld + %ld", what, nv, added, nl, added);
	CHECK_REL(sum_col(s, "rest"), rest0, 1e-13, "total rest length unchanged");
	check_pieces(s, ds, what);
	F1 = fx_forces(s, NULL);
	for (i = 0; i < 3 * nv; i++)
		dF = fmax(dF, fabs(F1[i] - F0[i]));
	fnew = max_abs(F1 + 3 * nv, 3 * added);
	CHECK(dF <= 1e-12 * fmax0, "%s: forces at the original vertices unchanged (%.3g of %.3g dyn)", what, dF, fmax0);
	CHECK(fnew <= 1e-12 * fmax0, "%s: new vertices in equilibrium (%.3g dyn)", what, fnew);
	CHECK(!mv_remesh_split(s, ds, &st, &e) && st.split == 0 && st.added == 0,
	      "%s: a second pass splits nothing (%ld)", what, st.split);
	free(F0), free(F1);
	mv_stream_free(s);
}

/* One link 0 -> 1 of length 1 split with ds = 0.3: 3 pieces, new points
 * at 1/3 and 2/3 in the direction a -> b, region of a, rest R/3. */
static void
test_direction(void)
{
	mv_stream *s = mv_stream_new();
	mv_table *v = mv_stream_add_table(s, "vertices", 0), *l = mv_stream_add_table(s, "links", 0);
	mv_remesh_stats st;
	mv_err e;

	mv_table_add_num(v, "x"), mv_table_add_num(v, "y"), mv_table_add_num(v, "z");
	mv_table_add_word(v, "region"), mv_table_add_num(v, "j");
	mv_table_resize(v, 2);
	mv_table_num(v, "x")[0] = 1, mv_table_num(v, "x")[1] = 0;
	mv_table_num(v, "j")[0] = 7, mv_table_num(v, "j")[1] = 8;
	mv_col_set(mv_table_word(v, "region"), 0, "anterior");
	mv_col_set(mv_table_word(v, "region"), 1, "posterior");
	mv_table_add_num(l, "a"), mv_table_add_num(l, "b"), mv_table_add_word(l, "region");
	mv_table_add_word(l, "law"), mv_table_add_num(l, "kappa"), mv_table_add_num(l, "rest");
	mv_table_add_num(l, "length");
	mv_table_resize(l, 1);
	mv_table_num(l, "length")[0] = 1;
	mv_table_num(l, "a")[0] = 0, mv_table_num(l, "b")[0] = 1;
	mv_table_num(l, "kappa")[0] = 5, mv_table_num(l, "rest")[0] = 0.9;
	mv_col_set(mv_table_word(l, "region"), 0, "ant_circ");
	mv_col_set(mv_table_word(l, "law"), 0, "collagen_run");
	CHECK(!mv_remesh_split(s, 0.3, &st, &e) && st.added == 2, "one link: 3 pieces");
	CHECK_NEAR(mv_table_num(v, "x")[2], 2.0 / 3, 1e-15, "first new point at X_a + (X_b - X_a)/3");
	CHECK_NEAR(mv_table_num(v, "x")[3], 1.0 / 3, 1e-15, "second new point at 2/3");
	CHECK(mv_table_num(l, "a")[0] == 0 && mv_table_num(l, "b")[0] == 2 && mv_table_num(l, "a")[1] == 2 &&
	      mv_table_num(l, "b")[1] == 3 && mv_table_num(l, "a")[2] == 3 && mv_table_num(l, "b")[2] == 1,
	      "sub-links in series from a: 0-2, 2-3, 3-1");
	CHECK_NEAR(mv_table_num(l, "rest")[1], 0.3, 1e-15, "sub-link rest R/n");
	CHECK_NEAR(mv_table_num(l, "length")[2], 1.0 / 3, 1e-15, "sub-link length column L/n");
	CHECK(mv_table_num(l, "kappa")[2] == 5, "sub-link kappa unchanged");
	CHECK(!strcmp(mv_col_str(mv_table_word(v, "region"), 3), "anterior") && mv_table_num(v, "j")[3] == 0,
	      "new vertices: region of a, index columns 0");
	mv_col_set(mv_table_word(l, "law"), 1, "decreasing");
	CHECK(mv_remesh_split(s, 0.01, &st, &e) && strstr(e.msg, "only collagen"),
	      "a long non-collagen link is refused: %s", e.msg);
	mv_stream_free(s);
}

int
main(void)
{
	test_fixture_law();
	test_direction();
	test_remesh(32, 0);
	test_remesh(64, 0);
	test_remesh(32, 0.05);
	return t_done();
}
