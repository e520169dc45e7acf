/* test_sparse.c: the UMFPACK wrapper: duplicates summed, a known solve,
 * the product, pattern reuse (one symbolic analysis per pattern) and a
 * singular matrix reported as a failure. */
#include <string.h>

#include "mv.h"
#include "t.h"

/* The tridiagonal [-1 2 -1] of order n, the diagonal added in two halves. */
static int
laplacian(mv_sparse *A, long n, double diag)
{
	long i;

	mv_sparse_begin(A);
	for (i = 0; i < n; i++) {
		if (mv_sparse_add(A, i, i, diag / 2) || mv_sparse_add(A, i, i, diag / 2))
			return 1;
		if (i > 0 && mv_sparse_add(A, i, i - 1, -1))
			return 1;
		if (i + 1 < n && mv_sparse_add(A, i, i + 1, -1))
			return 1;
	}
	return 0;
}

int
main(void)
{
	enum { n = 50 };
	double x[n], b[n], y[n], err = 0;
	mv_sparse *A = mv_sparse_new(n, MV_ORDER_AMD, MV_STRAT_AUTO);
	mv_sparse_stats st;
	mv_err e;
	long i;

	/* b = A x for x_i = sin(i): solve must return x */
	for (i = 0; i < n; i++)
		x[i] = sin((double)i);
	CHECK(!laplacian(A, n, 2) && !mv_sparse_finish(A, &e), "assembled");
	mv_sparse_mul(A, x, b);
	CHECK_NEAR(b[3], 2 * x[3] - x[2] - x[4], 1e-15, "product row 3");
	CHECK(!mv_sparse_factor(A, &e) && !mv_sparse_solve(A, b, y, &e), "factor and solve");
	for (i = 0; i < n; i++)
		err = fmax(err, fabs(y[i] - x[i]));
	CHECK(err < 1e-12, "solve recovers x (max error %.2e)", err);
	mv_sparse_get_stats(A, &st);
	CHECK(st.nnz == 3 * n - 2, "duplicates merged: nnz %ld (want %d)", st.nnz, 3 * n - 2);
	CHECK(st.ntrip == 4 * n - 2, "triplets %ld", st.ntrip);
	/* same pattern, new values: no new symbolic analysis */
	CHECK(!laplacian(A, n, 3) && !mv_sparse_finish(A, &e) && !mv_sparse_factor(A, &e),
	      "refactor");
	mv_sparse_get_stats(A, &st);
	CHECK(st.nsymbolic == 1 && st.nnumeric == 2, "pattern reused: %ld symbolic, %ld numeric",
	      st.nsymbolic, st.nnumeric);
	CHECK(st.rcond > 0.1 && st.rcond <= 1, "rcond of a diagonally dominant matrix: %.3g",
	      st.rcond);
	/* a changed pattern is detected */
	mv_sparse_begin(A);
	for (i = 0; i < n; i++)
		mv_sparse_add(A, i, i, 1.0 + (double)i);
	CHECK(!mv_sparse_finish(A, &e) && !mv_sparse_factor(A, &e), "diagonal matrix factored");
	mv_sparse_get_stats(A, &st);
	CHECK(st.nsymbolic == 2 && st.nnz == n, "new pattern: %ld symbolic, nnz %ld", st.nsymbolic,
	      st.nnz);
	/* the singular [-1 2 -1] with a zero row */
	laplacian(A, n, 2);
	mv_sparse_begin(A);
	for (i = 0; i < n; i++)
		mv_sparse_add(A, i, i, i == 7 ? 0 : 1);
	mv_sparse_finish(A, &e);
	CHECK(mv_sparse_factor(A, &e) == 1 && strstr(e.msg, "singular"),
	      "singular matrix is a failure: %s", e.msg);
	mv_sparse_begin(A);
	for (i = 0; i < n; i++)
		mv_sparse_add(A, i, i, i == 3 ? NAN : 1);
	mv_sparse_finish(A, &e);
	CHECK(mv_sparse_factor(A, &e) == 1 && strstr(e.msg, "non-finite"),
	      "NaN entry is a failure: %s", e.msg);
	CHECK(mv_sparse_add(A, n, 0, 1) == 1, "out-of-range entry refused");
	CHECK(mv_sparse_ordering_code("metis") == MV_ORDER_METIS &&
	          mv_sparse_strategy_code("symmetric") == MV_STRAT_SYMMETRIC &&
	          mv_sparse_ordering_code("colamd") == -1,
	      "option words");
	mv_sparse_free(A);
	return t_done();
}
