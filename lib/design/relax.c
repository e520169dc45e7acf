/* relax.c: the structure's static equilibrium with its target springs
 * (relax.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/clock.h"
#include "base/err.h"
#include "stream/force.h"
#include "stream/law.h"
#include "design/newton.h"
#include "design/relax.h"
#include "design/sparse.h"
#include "stream/stream.h"

typedef struct {
	const mv_table *l;
	const mv_law *w;
	const mv_targets *tg;
	double t;
	long nv, nu;       /* vertices; vertices solved for */
	long *uid;         /* vertex -> unknown point, -1: not solved for */
	long *vid;         /* unknown point -> vertex */
	double *X, *F;     /* 3 nv: all positions, the force */
	mv_relax_result *r;
} relax;

/* Vertices with a link or a target are the unknowns. */
static int
unknowns(relax *q, mv_err *e)
{
	const double *a = q->l ? mv_table_num(q->l, "a") : NULL, *b = q->l ? mv_table_num(q->l, "b") : NULL;
	long i, n = q->l ? q->l->n : 0;

	q->uid = mv_alloc((size_t)q->nv, sizeof *q->uid);
	q->vid = mv_alloc((size_t)q->nv, sizeof *q->vid);
	if (!q->uid || !q->vid)
		return mv_err_set(e, "out of memory");
	for (i = 0; i < n; i++)
		q->uid[(long)a[i]] = q->uid[(long)b[i]] = 1;
	for (i = 0; i < q->tg->n; i++)
		q->uid[q->tg->v[i]] = 1;
	for (i = 0; i < q->nv; i++)
		if (q->uid[i]) {
			q->vid[q->nu] = i;
			q->uid[i] = q->nu++;
		} else {
			q->uid[i] = -1;
		}
	return 0;
}

static void
scatter(relax *q, const double *x)
{
	for (long u = 0; u < q->nu; u++)
		memcpy(q->X + 3 * q->vid[u], x + 3 * u, 3 * sizeof *x);
}

/* F at x: the links' and the springs' force on each unknown point (dyn). */
static int
residual(relax *q, const double *x, double *F, mv_err *e)
{
	scatter(q, x);
	if (q->l && mv_force_links_at(q->l, q->w, q->nv, q->X, q->F, NULL, NULL, e))
		return 1;
	if (!q->l)
		memset(q->F, 0, 3 * (size_t)q->nv * sizeof *q->F);
	mv_force_targets_add(q->tg, q->X, NULL, q->t, q->F);
	for (long u = 0; u < q->nu; u++)
		memcpy(F + 3 * u, q->F + 3 * q->vid[u], 3 * sizeof *F);
	return 0;
}

/* K = -dF/dX with each link's block made positive semi-definite
 * (force.h), plus k I per target: symmetric, and positive definite where
 * the targets hold the structure, so K^-1 F descends the energy. */
static int
link_blocks(relax *q, const double *x, mv_sparse *K)
{
	const double *a = mv_table_num(q->l, "a"), *b = mv_table_num(q->l, "b");
	double B[9], d[3];

	for (long r = 0; r < q->l->n; r++) {
		long ua = q->uid[(long)a[r]], ub = q->uid[(long)b[r]];
		for (int c = 0; c < 3; c++)
			d[c] = x[3 * ub + c] - x[3 * ua + c];
		mv_force_link_block(&q->w[r], d, 1, B);
		if (mv_sparse_add_block(K, 3 * ua, 3 * ua, B, 1) ||
		    mv_sparse_add_block(K, 3 * ua, 3 * ub, B, -1) ||
		    mv_sparse_add_block(K, 3 * ub, 3 * ub, B, 1) || mv_sparse_add_block(K, 3 * ub, 3 * ua, B, -1))
			return 1;
	}
	return 0;
}

static int
stiffness(relax *q, const double *x, mv_sparse *K, mv_err *e)
{
	mv_sparse_begin(K);
	if (q->l && link_blocks(q, x, K))
		return mv_err_set(e, "stiffness: out of memory");
	for (long i = 0; i < q->tg->n; i++) {
		long u = q->uid[q->tg->v[i]];
		for (int c = 0; c < 3; c++)
			if (mv_sparse_add(K, 3 * u + c, 3 * u + c, q->tg->k[i]))
				return mv_err_set(e, "stiffness: out of memory");
	}
	return mv_sparse_finish(K, e) || mv_sparse_factor(K, e);
}

/* The energy of links and springs at x (erg). */
static double
energy(relax *q, const double *x)
{
	scatter(q, x);
	return (q->l ? mv_force_energy(q->l, q->w, q->X) : 0) + mv_force_targets_energy(q->tg, q->X, q->t);
}

/* The largest displacement and the largest force left at a vertex. */
static void
measure(relax *q, const double *x0, const double *x, const double *F)
{
	mv_relax_result *r = q->r;

	for (long u = 0; u < q->nu; u++) {
		double dx = 0, f = 0;
		for (int c = 0; c < 3; c++) {
			dx += (x[3 * u + c] - x0[3 * u + c]) * (x[3 * u + c] - x0[3 * u + c]);
			f += F[3 * u + c] * F[3 * u + c];
		}
		if (sqrt(dx) > r->move)
			r->move = sqrt(dx), r->move_vertex = q->vid[u];
		r->fmax = fmax(r->fmax, sqrt(f));
	}
}

static void
log_step(mv_relax_result *r, double res, double s, double t0)
{
	mv_newton_step st = {++r->iterations, 0, res, s, mv_clock_now() - t0, 0};

	if (r->nlog < MV_RELAX_LOG)
		r->log[r->nlog++] = st;
}

/* The line search along d from x (energy E, force F, |F| res): s = 1,
 * 1/2, ... until the energy falls by Armijo's rule or, where the energy's
 * change is lost in its rounding near the solution, |F| halves.  The
 * point taken in xt, its force in Ft; *s = 0 when none. */
static int
line_search(relax *q, const double *x, const double *d, const double *F, double E, double res,
            double *xt, double *Ft, double *s, double *rt, double *Et, mv_err *e)
{
	long n = 3 * q->nu, i;
	double slope = 0;

	for (i = 0; i < n; i++)
		slope += F[i] * d[i];   /* -dE/ds at s = 0, > 0 */
	for (*s = 1; *s > 0x1p-30; *s /= 2) {
		for (i = 0; i < n; i++)
			xt[i] = x[i] + *s * d[i];
		if (residual(q, xt, Ft, e))
			return 1;
		*rt = mv_newton_norm(Ft, n), *Et = energy(q, xt);
		if (isfinite(*Et) && (*Et <= E - 1e-4 * *s * slope || *rt <= 0.5 * res))
			return 0;
	}
	*s = 0;
	return 0;
}

/* Newton on the energy: d = K^-1 F, the line search, until |F| < 1e-12
 * |F_0|, then polished while each step still halves |F| (at most 10). */
static int
newton(relax *q, double *x, double *F, double *buf, mv_sparse *K, mv_err *e)
{
	long n = 3 * q->nu, extra = 0;
	double *d = buf, *xt = buf + n, *Ft = buf + 2 * n, res, E, s, rt, Et, thresh;
	mv_relax_result *r = q->r;

	if (residual(q, x, F, e))
		return 1;
	r->res0 = res = mv_newton_norm(F, n), E = energy(q, x);
	thresh = 1e-12 * res;
	while (res > 0 && extra <= 10) {
		double t0 = mv_clock_now();
		if (r->iterations == 100)
			return mv_err_set(e, "no equilibrium near the given positions: no convergence in "
			                  "100 Newton steps (|F| %.6e dyn)", res);
		if (stiffness(q, x, K, e) || mv_sparse_solve(K, F, d, e) ||
		    line_search(q, x, d, F, E, res, xt, Ft, &s, &rt, &Et, e))
			return mv_err_prefix(e, "Newton step %ld", r->iterations + 1);
		if (s == 0 && res < thresh)
			break;
		if (s == 0)
			return mv_err_set(e, "Newton step %ld: the line search found no lower energy "
			                  "(|F| %.6e dyn)", r->iterations + 1, res);
		r->factorizations++;
		log_step(r, rt, s, t0);
		memcpy(x, xt, (size_t)n * sizeof *x), memcpy(F, Ft, (size_t)n * sizeof *F);
		if (res < thresh && rt > 0.5 * res)
			extra = 10;   /* the rounding floor: this step was the last */
		extra += rt < thresh;
		res = rt, E = Et;
	}
	r->res = res;
	return 0;
}

static int
solve(relax *q, double *x, mv_err *e)
{
	long n = 3 * q->nu;
	mv_sparse *K = mv_sparse_new(n, MV_ORDER_AUTO, MV_STRAT_AUTO);
	double *x0 = mv_alloc((size_t)n, sizeof *x0), *F = mv_alloc((size_t)n, sizeof *F);
	double *buf = mv_alloc(3 * (size_t)n, sizeof *buf);
	int rc = 1;

	if (!K || !x0 || !F || !buf) {
		rc = mv_err_set(e, "out of memory");
		goto out;
	}
	memcpy(x0, x, (size_t)n * sizeof *x);
	if (newton(q, x, F, buf, K, e))
		goto out;
	measure(q, x0, x, F);
	rc = 0;
out:
	mv_sparse_free(K), free(x0), free(F), free(buf);
	return rc;
}

int
mv_relax(const mv_table *l, const mv_law *w, long nv, const mv_targets *tg, double t, double *X,
         mv_relax_result *r, mv_err *e)
{
	relax q = {l && l->n ? l : NULL, w, tg, t, nv, 0, NULL, NULL, NULL, NULL, r};
	double t0 = mv_clock_now(), *x = NULL;
	int rc = 1;

	memset(r, 0, sizeof *r);
	r->move_vertex = -1;
	if (unknowns(&q, e))
		goto out;
	q.X = mv_alloc(3 * (size_t)nv, sizeof *q.X);
	q.F = mv_alloc(3 * (size_t)nv, sizeof *q.F);
	x = mv_alloc(3 * (size_t)q.nu, sizeof *x);
	if (!q.X || !q.F || !x) {
		rc = mv_err_set(e, "out of memory");
		goto out;
	}
	memcpy(q.X, X, 3 * (size_t)nv * sizeof *X);
	for (long u = 0; u < q.nu; u++)
		memcpy(x + 3 * u, X + 3 * q.vid[u], 3 * sizeof *x);
	r->unknowns = 3 * q.nu;
	if (q.nu && solve(&q, x, e))
		goto out;
	scatter(&q, x);
	memcpy(X, q.X, 3 * (size_t)nv * sizeof *X);
	rc = 0;
out:
	r->sec = mv_clock_now() - t0;
	free(q.uid), free(q.vid), free(q.X), free(q.F), free(x);
	return rc;
}
