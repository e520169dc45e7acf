/* test_newton.c: Newton + line search + continuation on small problems
 * with known answers: quadratic convergence, the line search, the
 * continuation path, and explicit failures. */
#include <string.h>

#include "mv.h"
#include "t.h"

/* F_i = atan(x_i) - p c_i: root tan(p c_i); full Newton steps diverge from
 * |x| > 1.39, so the line search is needed. */
static int
res_atan(void *ctx, const double *x, double p, double *F, mv_err *e)
{
	const double *c = ctx;
	int i;

	(void)e;
	for (i = 0; i < 3; i++)
		F[i] = atan(x[i]) - p * c[i];
	return 0;
}

static int
jac_atan(void *ctx, const double *x, double p, mv_sparse *J, mv_err *e)
{
	int i;

	(void)ctx, (void)p;
	mv_sparse_begin(J);
	for (i = 0; i < 3; i++)
		if (mv_sparse_add(J, i, i, 1 / (1 + x[i] * x[i])))
			return mv_err_set(e, "out of memory");
	return 0;
}

/* F = x^2 + 1 - p: no real root for p < 1; J singular at x = 0. */
static int
res_noroot(void *ctx, const double *x, double p, double *F, mv_err *e)
{
	(void)ctx, (void)e;
	F[0] = x[0] * x[0] + 1 - p;
	return 0;
}

static int
jac_noroot(void *ctx, const double *x, double p, mv_sparse *J, mv_err *e)
{
	(void)ctx, (void)p, (void)e;
	mv_sparse_begin(J);
	return mv_sparse_add(J, 0, 0, 2 * x[0]);
}

typedef struct {
	long n;
	double res[64];
} trace;

static void
record(void *ctx, const mv_newton_step *st)
{
	trace *t = ctx;

	if (!st->start && t->n < 64)
		t->res[t->n++] = st->res;
}

static void
atan_problem(void)
{
	double c[3] = {0.5, -0.9, 1.2}, x[3] = {3, -2, 0.5}, x0[3];
	mv_newton_fn f = {3, res_atan, jac_atan, c};
	mv_sparse *J = mv_sparse_new(3, MV_ORDER_AMD, MV_STRAT_AUTO);
	mv_newton_opts o;
	mv_newton_result r;
	trace t;
	mv_err e;
	int i, quad = 0;

	memcpy(x0, x, sizeof x);
	mv_newton_defaults(&o);
	memset(&t, 0, sizeof t);
	o.report = record, o.rctx = &t;
	CHECK(!mv_newton_solve(&f, x, 1.0, &o, J, &r, &e), "atan: converges from |x| = 3");
	for (i = 0; i < 3; i++)
		CHECK_NEAR(x[i], tan(c[i]), 1e-14, "atan: root tan(c)");
	for (i = 1; i + 1 < t.n; i++)   /* e_{k+1} <= C e_k^2 once small */
		if (t.res[i] < 1e-2 && t.res[i] > 1e-12 && t.res[i + 1] < 10 * t.res[i] * t.res[i])
			quad++;
	CHECK(quad >= 1, "atan: quadratic steps seen (%d)", quad);
	CHECK(r.res < 1e-15 && r.continuations == 0, "atan: |F| %.2e, no continuation", r.res);
	/* at most 2 steps: fails, and x is left at the start */
	memcpy(x, x0, sizeof x);
	o.maxit = 2, o.maxcont = 0, o.report = NULL;
	CHECK(mv_newton_solve(&f, x, 1.0, &o, J, &r, &e) == 1 && strstr(e.msg, "no convergence") &&
	          strstr(e.msg, "p = 1") && strstr(e.msg, "step"),
	      "maxit: explicit failure naming step and load: %s", e.msg);
	CHECK(x[0] == x0[0] && x[1] == x0[1], "failure leaves x at the start");
	/* continuation: the root tan(1.5) = 14.1 is too far for 5 steps from
	 * x = 0; from p_easy = 0 in increments it is reached */
	o.maxit = 5, o.maxcont = 20;
	c[2] = 1.5;
	x[0] = x[1] = x[2] = 0;
	CHECK(!mv_newton_solve(&f, x, 1.0, &o, J, &r, &e) && r.continuations >= 2,
	      "continuation reaches the goal (%ld solves)", r.continuations);
	CHECK_NEAR(atan(x[2]), 1.5, 1e-3, "continuation: converged at the goal (tol 1e-3)");
	mv_sparse_free(J);
}

static void
no_root(void)
{
	double x[1] = {0.7};
	mv_newton_fn f = {1, res_noroot, jac_noroot, NULL};
	mv_sparse *J = mv_sparse_new(1, MV_ORDER_AMD, MV_STRAT_AUTO);
	mv_newton_opts o;
	mv_newton_result r;
	mv_err e;

	mv_newton_defaults(&o);
	o.p_easy = 5;   /* x^2 = 4 solvable; the goal p = 0 is not */
	o.maxcont = 6;
	CHECK(mv_newton_solve(&f, x, 0.0, &o, J, &r, &e) == 1 && strstr(e.msg, "continuation"),
	      "no root: the continuation gives up: %s", e.msg);
	CHECK(r.continuations == 7, "no root: 1 + 6 continuation solves (%ld)", r.continuations);
	x[0] = 0;   /* J = 0 */
	o.maxcont = 0;
	CHECK(mv_newton_solve(&f, x, 2.0, &o, J, &r, &e) == 1 && strstr(e.msg, "singular"),
	      "singular Jacobian reported: %s", e.msg);
	mv_sparse_free(J);
}

/* F = A x - p b with A = [[3, 1], [1, 2]] + 0.1 x_0^2 e_0 e_0^T: nearly
 * linear, so the tangent predictor is close and the corrector short. */
static int
res_lin(void *ctx, const double *x, double p, double *F, mv_err *e)
{
	(void)ctx, (void)e;
	F[0] = 3 * x[0] + x[1] + 0.1 * x[0] * x[0] * x[0] - p;
	F[1] = x[0] + 2 * x[1] - 2 * p;
	return 0;
}

static int
jac_lin(void *ctx, const double *x, double p, mv_sparse *J, mv_err *e)
{
	(void)ctx, (void)p;
	mv_sparse_begin(J);
	if (mv_sparse_add(J, 0, 0, 3 + 0.3 * x[0] * x[0]) || mv_sparse_add(J, 0, 1, 1) ||
	    mv_sparse_add(J, 1, 0, 1) || mv_sparse_add(J, 1, 1, 2))
		return mv_err_set(e, "out of memory");
	return 0;
}

/* Tangent continuation: from the root at p_from to the root at the goal;
 * the same answer as Newton's from the same start, in fewer steps; for the
 * exactly linear case the predictor lands on the root. */
static void
tangent(void)
{
	double c[3] = {0.5, -0.9, 1.2}, x[3], y[3];
	mv_newton_fn f = {3, res_atan, jac_atan, c}, g = {2, res_lin, jac_lin, NULL};
	mv_sparse *J = mv_sparse_new(3, MV_ORDER_AMD, MV_STRAT_AUTO);
	mv_sparse *K = mv_sparse_new(2, MV_ORDER_AMD, MV_STRAT_AUTO);
	mv_newton_opts o;
	mv_newton_result r, rt;
	mv_err e;
	int i;

	mv_newton_defaults(&o);
	o.polish = 0, o.tol = 1e-14;
	for (i = 0; i < 3; i++)   /* the root at p = 1.2 */
		x[i] = y[i] = tan(1.2 * c[i]);
	CHECK(!mv_newton_solve(&f, y, 0.2, &o, J, &r, &e), "atan: plain Newton from the p = 1.2 root");
	o.track = 1, o.p_from = 1.2;
	CHECK(!mv_newton_solve(&f, x, 0.2, &o, J, &rt, &e) && rt.loads == 1,
	      "atan: one tangent step to p = 0.2 (%ld loads)", rt.loads);
	for (i = 0; i < 3; i++)
		CHECK_NEAR(x[i], tan(0.2 * c[i]), 1e-12, "atan: tangent continuation's root");
	CHECK(rt.iterations < r.iterations, "atan: tangent %ld steps < plain %ld",
	      rt.iterations, r.iterations);
	o.track = 4;
	for (i = 0; i < 3; i++)
		x[i] = tan(1.2 * c[i]);
	CHECK(!mv_newton_solve(&f, x, 0.2, &o, J, &rt, &e) && rt.loads >= 2 && rt.loads <= 4,
	      "atan: 4 steps at first, grown: %ld loads", rt.loads);
	CHECK_NEAR(x[2], tan(0.2 * c[2]), 1e-12, "atan: 4-step continuation's root");
	/* one corrector step on the way is too few: steps fail and halve */
	o.track = 2, o.track_maxit = 1;
	for (i = 0; i < 3; i++)
		x[i] = tan(1.2 * c[i]);
	CHECK(!mv_newton_solve(&f, x, 0.2, &o, J, &rt, &e) && rt.continuations >= 1,
	      "atan: failed pressure steps halved (%ld), goal reached", rt.continuations);
	CHECK_NEAR(x[2], tan(0.2 * c[2]), 1e-12, "atan: after halvings, the root");
	o.maxcont = 0;
	for (i = 0; i < 3; i++)
		x[i] = tan(1.2 * c[i]);
	CHECK(mv_newton_solve(&f, x, 0.2, &o, J, &rt, &e) == 1 &&
	          strstr(e.msg, "tangent continuation: gave up after 1 failed steps in a row") &&
	          x[2] == tan(1.2 * c[2]),
	      "atan: no halving allowed: explicit failure, x at the start: %s", e.msg);
	o.maxcont = 20, o.track_maxit = 6;
	/* the linear part: x(p) = p A^-1 (1, 2) up to the cubic term */
	x[0] = 0, x[1] = 0;
	o.track = 1, o.p_from = 0, o.tol = 1e-13;
	CHECK(!mv_newton_solve(&g, x, 1e-3, &o, K, &rt, &e) && rt.iterations <= 1,
	      "nearly linear: the predictor is (almost) the root: %ld corrector steps",
	      rt.iterations);
	CHECK_NEAR(x[1], (2e-3 - x[0]) / 2, 1e-15, "nearly linear: second equation holds");
	mv_sparse_free(J);
	mv_sparse_free(K);
}

int
main(void)
{
	double v[4] = {3, 4, 0, 0}, psi[1000];
	int i, in = 1;

	CHECK_NEAR(mv_newton_norm(v, 4), 5, 0, "2-norm");
	mv_newton_random(psi, 1000, 7);
	for (i = 0; i < 1000; i++)
		in &= psi[i] >= -1 && psi[i] <= 1;
	CHECK(in && psi[0] != psi[1], "random direction in [-1, 1]");
	atan_problem();
	no_root();
	tangent();
	return t_done();
}
