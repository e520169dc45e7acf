/* krylov.c: right-preconditioned GMRES (krylov.h).
 *
 * Flexible form: the preconditioned vectors z_j = M^-1 v_j are kept, so
 * the answer x = Z y needs no further solve.  Arnoldi by modified
 * Gram-Schmidt, the least-squares problem by Givens rotations; all sums in
 * index order, so the iterates are deterministic.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "design/krylov.h"
#include "design/sparse.h"

struct mv_krylov {
	long n, m;
	double *V;    /* (m + 1) n: orthonormal basis */
	double *Z;    /* m n: M^-1 v_j */
	double *H;    /* (m + 1) m, column j at H + j (m + 1) */
	double *g, *cs, *sn, *y;
};

mv_krylov *
mv_krylov_new(long n, long m)
{
	mv_krylov *k;

	if (n < 1 || m < 1 || !(k = mv_alloc(1, sizeof *k)))
		return NULL;
	k->n = n, k->m = m;
	k->V = mv_alloc((size_t)(m + 1) * (size_t)n, sizeof *k->V);
	k->Z = mv_alloc((size_t)m * (size_t)n, sizeof *k->Z);
	k->H = mv_alloc((size_t)(m + 1) * (size_t)m, sizeof *k->H);
	k->g = mv_alloc(4 * (size_t)(m + 1), sizeof *k->g);
	if (!k->V || !k->Z || !k->H || !k->g) {
		mv_krylov_free(k);
		return NULL;
	}
	k->cs = k->g + (m + 1), k->sn = k->cs + (m + 1), k->y = k->sn + (m + 1);
	return k;
}

void
mv_krylov_free(mv_krylov *k)
{
	if (!k)
		return;
	free(k->V);
	free(k->Z);
	free(k->H);
	free(k->g);
	free(k);
}

static double
dot(const double *a, const double *b, long n)
{
	double s = 0;
	long i;

	for (i = 0; i < n; i++)
		s += a[i] * b[i];
	return s;
}

/* Orthogonalizes v_{j+1} (already A z_j) against v_0..v_j into column j
 * of H; returns its norm H[j+1][j], v_{j+1} normalized unless zero. */
static double
arnoldi(mv_krylov *k, long j)
{
	double *h = k->H + j * (k->m + 1), *u = k->V + (j + 1) * k->n, nu;
	long i, t;

	for (i = 0; i <= j; i++) {
		const double *v = k->V + i * k->n;

		h[i] = dot(u, v, k->n);
		for (t = 0; t < k->n; t++)
			u[t] -= h[i] * v[t];
	}
	nu = sqrt(dot(u, u, k->n));
	h[j + 1] = nu;
	if (nu > 0)
		for (t = 0; t < k->n; t++)
			u[t] /= nu;
	return nu;
}

/* Applies the old rotations to column j, makes rotation j, updates g;
 * returns the new least-squares residual |g[j+1]|. */
static double
givens(mv_krylov *k, long j)
{
	double *h = k->H + j * (k->m + 1), a, b, r;
	long i;

	for (i = 0; i < j; i++) {
		a = h[i], b = h[i + 1];
		h[i] = k->cs[i] * a + k->sn[i] * b;
		h[i + 1] = -k->sn[i] * a + k->cs[i] * b;
	}
	a = h[j], b = h[j + 1];
	r = hypot(a, b);
	k->cs[j] = r > 0 ? a / r : 1;
	k->sn[j] = r > 0 ? b / r : 0;
	h[j] = r, h[j + 1] = 0;
	k->g[j + 1] = -k->sn[j] * k->g[j];
	k->g[j] = k->cs[j] * k->g[j];
	return fabs(k->g[j + 1]);
}

/* x = Z y with R y = g over the first m columns. */
static void
combine(mv_krylov *k, long m, double *x)
{
	long i, j, t;

	for (i = m - 1; i >= 0; i--) {
		double s = k->g[i];

		for (j = i + 1; j < m; j++)
			s -= k->H[j * (k->m + 1) + i] * k->y[j];
		k->y[i] = s / k->H[i * (k->m + 1) + i];
	}
	memset(x, 0, (size_t)k->n * sizeof *x);
	for (j = 0; j < m; j++)
		for (t = 0; t < k->n; t++)
			x[t] += k->y[j] * k->Z[j * k->n + t];
}

int
mv_krylov_solve(mv_krylov *k, mv_sparse *A, const double *b, double eta, double *x,
                long *its, int *ok, mv_err *e)
{
	double beta = sqrt(dot(b, b, k->n)), res = beta;
	long j, t;

	*its = 0, *ok = 1;
	memset(x, 0, (size_t)k->n * sizeof *x);
	if (beta == 0)
		return 0;
	for (t = 0; t < k->n; t++)
		k->V[t] = b[t] / beta;
	k->g[0] = beta;
	for (j = 0; j < k->m && res > eta * beta; j++) {
		if (mv_sparse_solve_factor(A, k->V + j * k->n, k->Z + j * k->n, e))
			return 1;
		mv_sparse_mul(A, k->Z + j * k->n, k->V + (j + 1) * k->n);
		if (arnoldi(k, j) == 0) {   /* breakdown: the space holds the solution */
			givens(k, j);
			res = 0;
			j++;
			break;
		}
		res = givens(k, j);
	}
	*its = j;
	*ok = res <= eta * beta && isfinite(res);
	if (j > 0)
		combine(k, j, x);
	return 0;
}
