/* test_krylov.c: GMRES on the last LU factors: one iteration with the
 * matrix's own factors, a few with a nearby matrix's (the Newton-Krylov
 * case), the requested residual reached, and an honest "not converged"
 * when the iterations run out. */
#include <string.h>

#include "mv.h"
#include "t.h"

enum { n = 200 };

/* A nonsymmetric tridiagonal [-1 - c, d, -1 + c] (convection-diffusion). */
static int
assemble(mv_sparse *A, double d, double c)
{
	long i;

	mv_sparse_begin(A);
	for (i = 0; i < n; i++) {
		if (mv_sparse_add(A, i, i, d + 0.01 * sin((double)i)))
			return 1;
		if (i > 0 && mv_sparse_add(A, i, i - 1, -1 - c))
			return 1;
		if (i + 1 < n && mv_sparse_add(A, i, i + 1, -1 + c))
			return 1;
	}
	return 0;
}

/* |A x - b| / |b| with the assembled A. */
static double
relres(const mv_sparse *A, const double *x, const double *b)
{
	double r[n];
	long i;

	mv_sparse_mul(A, x, r);
	for (i = 0; i < n; i++)
		r[i] -= b[i];
	return mv_newton_norm(r, n) / mv_newton_norm(b, n);
}

int
main(void)
{
	double b[n], x[n];
	mv_sparse *A = mv_sparse_new(n, MV_ORDER_AMD, MV_STRAT_AUTO);
	mv_krylov *k = mv_krylov_new(n, 30), *k2 = mv_krylov_new(n, 2);
	mv_err e;
	long i, its;
	int ok;

	for (i = 0; i < n; i++)
		b[i] = cos(0.1 * (double)i);
	CHECK(A && k && k2 && !assemble(A, 2.5, 0.3) && !mv_sparse_finish(A, &e) &&
	          !mv_sparse_factor(A, &e),
	      "factored");
	CHECK(mv_sparse_has_factor(A), "has_factor after a factorization");
	CHECK(!mv_krylov_solve(k, A, b, 1e-12, x, &its, &ok, &e) && ok && its <= 2,
	      "own factors: converged in %ld iteration(s) (<= 2)", its);
	CHECK(relres(A, x, b) < 1e-12, "own factors: |Ax - b|/|b| = %.2e < 1e-12", relres(A, x, b));
	/* new values, old factors: the Newton-Krylov situation */
	CHECK(!assemble(A, 2.4, 0.35) && !mv_sparse_finish(A, &e), "reassembled, factors kept");
	CHECK(!mv_krylov_solve(k, A, b, 1e-10, x, &its, &ok, &e) && ok && its > 1 && its <= 15,
	      "nearby factors: converged in %ld iterations (2 .. 15)", its);
	CHECK(relres(A, x, b) < 1e-10 && relres(A, x, b) > 0,
	      "nearby factors: |Ax - b|/|b| = %.2e < 1e-10 (the new matrix)", relres(A, x, b));
	CHECK(!mv_sparse_solve_factor(A, b, x, &e) && relres(A, x, b) > 1e-4,
	      "the old factors alone solve the new matrix only to %.2e", relres(A, x, b));
	CHECK(!mv_krylov_solve(k2, A, b, 1e-14, x, &its, &ok, &e) && !ok && its == 2,
	      "2 iterations for 1e-14: reported not converged (%ld)", its);
	memset(b, 0, sizeof b);
	CHECK(!mv_krylov_solve(k, A, b, 1e-10, x, &its, &ok, &e) && ok && its == 0 && x[0] == 0,
	      "b = 0: x = 0 at once");
	mv_krylov_free(k);
	mv_krylov_free(k2);
	mv_sparse_free(A);
	return t_done();
}
