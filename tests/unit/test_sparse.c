/* test_sparse.c: the UMFPACK wrapper: duplicates summed, a known solve,
 * the product, pattern reuse (one symbolic analysis per pattern) and a
 * singular matrix reported as a failure; the Cholesky path: taken for
 * symmetric definite matrices of either sign, the LU otherwise, the same
 * solution as the LU, a failed Cholesky falling back to it. */
#include <omp.h>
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

/* The 2D five-point Laplacian on an m x m grid (Dirichlet), times sign,
 * plus shift on the diagonal, plus skew (i, j) - (j, i) couplings when
 * skew != 0 (unsymmetric). */
static int
grid_matrix(mv_sparse *A, long m, double sign, double shift, double skew)
{
	long i, j;

	mv_sparse_begin(A);
	for (i = 0; i < m; i++)
		for (j = 0; j < m; j++) {
			long r = i * m + j;
			if (mv_sparse_add(A, r, r, sign * (4 + shift)))
				return 1;
			if (j + 1 < m && (mv_sparse_add(A, r, r + 1, -sign + skew) ||
			                  mv_sparse_add(A, r + 1, r, -sign - skew)))
				return 1;
			if (i + 1 < m && (mv_sparse_add(A, r, r + m, -sign) || mv_sparse_add(A, r + m, r, -sign)))
				return 1;
		}
	return 0;
}

/* Max |x - y| after solving A x = b for b = A y, y_i = cos(i). */
static double
solve_error(mv_sparse *A, long n, int refine_too)
{
	double y[400], b[400], x[400], err = 0;
	mv_err e;
	long i;

	for (i = 0; i < n; i++)
		y[i] = cos((double)i);
	mv_sparse_mul(A, y, b);
	if ((refine_too ? mv_sparse_solve(A, b, x, &e) : mv_sparse_solve_factor(A, b, x, &e)))
		return INFINITY;
	for (i = 0; i < n; i++)
		err = fmax(err, fabs(x[i] - y[i]));
	return err;
}

/* Which factorization each kind of matrix gets, and its solution. */
static void
cholesky_cases(void)
{
	enum { m = 20, n = m * m };
	mv_sparse *A = mv_sparse_new(n, MV_ORDER_AUTO, MV_STRAT_AUTO);
	mv_sparse *B = mv_sparse_new(n, MV_ORDER_AUTO, MV_STRAT_AUTO);
	double y[n], b[n], x[n], xl[n], d = 0;
	mv_sparse_stats st;
	mv_err e;
	long i;

	int levels = omp_get_max_active_levels();

	/* negative definite (a force Jacobian): Cholesky of -A */
	CHECK(!grid_matrix(A, m, -1, 0.5, 0) && !mv_sparse_finish(A, &e) && !mv_sparse_factor(A, &e),
	      "negative definite matrix factored");
	CHECK(omp_get_max_active_levels() == levels, "OpenMP's active levels restored (%d)", levels);
	mv_sparse_get_stats(A, &st);
	CHECK(st.ncholesky == 1 && st.nnumeric == 1, "negative definite: Cholesky (%ld of %ld)",
	      st.ncholesky, st.nnumeric);
	CHECK(solve_error(A, n, 0) < 1e-13, "negative definite: solve to %.2e", solve_error(A, n, 0));
	CHECK(solve_error(A, n, 1) < 1e-13, "negative definite: refined solve to %.2e",
	      solve_error(A, n, 1));
	CHECK(st.lu_nnz > n && st.rcond > 0 && st.rcond <= 1, "Cholesky stats: nnz %.0f rcond %.3g",
	      st.lu_nnz, st.rcond);
	/* the same matrix by LU: the same solution to round-off */
	mv_sparse_set_factor(B, MV_FACTOR_LU);
	CHECK(!grid_matrix(B, m, -1, 0.5, 0) && !mv_sparse_finish(B, &e) && !mv_sparse_factor(B, &e),
	      "--factor lu: factored");
	mv_sparse_get_stats(B, &st);
	CHECK(st.ncholesky == 0, "--factor lu: no Cholesky (%ld)", st.ncholesky);
	for (i = 0; i < n; i++)
		b[i] = sin(0.3 * (double)i);
	CHECK(!mv_sparse_solve_factor(A, b, x, &e) && !mv_sparse_solve_factor(B, b, xl, &e),
	      "both solved");
	for (i = 0; i < n; i++)
		d = fmax(d, fabs(x[i] - xl[i]) / fabs(xl[i]));
	CHECK(d < 1e-12, "Cholesky and LU agree to %.2e relative", d);
	/* the factors precondition new values: solve_factor still inverts the old matrix */
	CHECK(!grid_matrix(A, m, -1, 3, 0) && !mv_sparse_finish(A, &e) && mv_sparse_has_factor(A),
	      "new values keep the factors");
	CHECK(!mv_sparse_solve_factor(A, b, y, &e), "solved with the old factors");
	for (i = 0, d = 0; i < n; i++)
		d = fmax(d, fabs(y[i] - x[i]));
	CHECK(d == 0, "old factors give the old solution (difference %.2e)", d);
	/* positive definite: Cholesky of A, the analysis reused */
	CHECK(!grid_matrix(A, m, 1, 0.5, 0) && !mv_sparse_finish(A, &e) && !mv_sparse_factor(A, &e),
	      "positive definite matrix factored");
	mv_sparse_get_stats(A, &st);
	CHECK(st.ncholesky == 2 && st.nsymbolic == 1, "positive definite: Cholesky, %ld analysis",
	      st.nsymbolic);
	CHECK(solve_error(A, n, 1) < 1e-13, "positive definite: solve to %.2e", solve_error(A, n, 1));
	/* unsymmetric values: the LU */
	CHECK(!grid_matrix(A, m, 1, 0.5, 0.25) && !mv_sparse_finish(A, &e) && !mv_sparse_factor(A, &e),
	      "unsymmetric matrix factored");
	mv_sparse_get_stats(A, &st);
	CHECK(st.ncholesky == 2 && st.nnumeric == 3, "unsymmetric: LU (%ld Cholesky of %ld)",
	      st.ncholesky, st.nnumeric);
	CHECK(solve_error(A, n, 1) < 1e-13, "unsymmetric: solve to %.2e", solve_error(A, n, 1));
	/* symmetric, positive diagonal, indefinite (shift -3.9 puts eigenvalues below 0):
	 * the Cholesky fails, the LU solves it, and the pattern is not tried again */
	CHECK(!grid_matrix(A, m, 1, -3.9, 0) && !mv_sparse_finish(A, &e) && !mv_sparse_factor(A, &e),
	      "indefinite matrix factored");
	mv_sparse_get_stats(A, &st);
	CHECK(st.ncholesky == 2 && st.nnumeric == 4, "indefinite: LU after the failed Cholesky (%ld of %ld)",
	      st.ncholesky, st.nnumeric);
	CHECK(solve_error(A, n, 1) < 1e-10, "indefinite: solve to %.2e", solve_error(A, n, 1));
	CHECK(!grid_matrix(A, m, 1, 0.5, 0) && !mv_sparse_finish(A, &e) && !mv_sparse_factor(A, &e),
	      "definite again");
	mv_sparse_get_stats(A, &st);
	CHECK(st.ncholesky == 2, "after a failure the pattern stays with the LU (%ld Cholesky)",
	      st.ncholesky);
	mv_sparse_free(A);
	mv_sparse_free(B);
}

/* Max |x - y| after solving A^T x = b for b = A^T y (y_i = cos(i)), A the
 * unsymmetric grid matrix of skew; factored at skew0 first, so that skew
 * != skew0 solves with older factors and refinement against the values. */
static double
transpose_error(long m, double skew0, double skew)
{
	long n = m * m, i, j;
	double y[100], b[100], x[100], u[100], Au[100], err = 0;
	mv_sparse *A = mv_sparse_new(n, MV_ORDER_AMD, MV_STRAT_AUTO);
	mv_err e;

	if (!A || grid_matrix(A, m, 1, 0.5, skew0) || mv_sparse_finish(A, &e) ||
	    mv_sparse_factor(A, &e) || grid_matrix(A, m, 1, 0.5, skew) || mv_sparse_finish(A, &e)) {
		mv_sparse_free(A);
		return INFINITY;
	}
	for (i = 0; i < n; i++)
		y[i] = cos((double)i);
	for (j = 0; j < n; j++) {   /* (A^T y)_j = y . A e_j */
		memset(u, 0, sizeof u);
		u[j] = 1;
		mv_sparse_mul(A, u, Au);
		for (i = 0, b[j] = 0; i < n; i++)
			b[j] += y[i] * Au[i];
	}
	if (mv_sparse_solve_transpose(A, b, x, &e))
		err = INFINITY;
	for (i = 0; i < n; i++)
		err = fmax(err, fabs(x[i] - y[i]));
	mv_sparse_free(A);
	return err;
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

	err = transpose_error(10, 0.3, 0.3);
	CHECK(err < 1e-12, "transposed solve of an unsymmetric matrix (max error %.2e)", err);
	err = transpose_error(10, 0.3, 0.301);
	CHECK(err < 1e-9, "transposed solve with the factors of a nearby matrix, refined (%.2e)",
	      err);
	err = 0;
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
	cholesky_cases();
	return t_done();
}
