/* newton.c: Newton + line search + load continuation (newton.h).
 *
 * One load: x <- x + s d with J(x) d = -F(x), s from the line search, until
 * |F|_2 < max(tol, rtol |F(x0)|_2) and then `polish` more steps (or until no
 * s decreases |F|_2, the normal end near round-off).  Norms are summed in
 * index order so the same input gives the same iterates bit for bit.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/clock.h"
#include "base/err.h"
#include "design/krylov.h"
#include "design/newton.h"
#include "design/sparse.h"

/* GMRES tolerance of a tangent: the predictor's error then lies far below
 * the corrector's first step. */
#define MV_TANGENT_ETA 1e-6

typedef struct {
	const mv_newton_fn *f;
	const mv_newton_opts *o;
	mv_sparse *J;
	mv_newton_result *r;
	long n;
	double *F, *d, *xt, *Ft, *xs, *Fs;   /* n each */
	double eta;      /* GMRES tolerance of the next step */
	mv_krylov *k;    /* GMRES workspace (o->krylov > 0) */
	int refactor;    /* the next direction factors anew */
	int inexact;     /* the last direction came from GMRES */
	int near;        /* close to convergence: solves refine iteratively */
	double fact_p;   /* the load of the last factorization */
} work;

void
mv_newton_defaults(mv_newton_opts *o)
{
	memset(o, 0, sizeof *o);
	o->tol = 1e-3;
	o->rtol = 0;
	o->polish = 10;
	o->maxit = 100;
	o->maxhalve = 20;
	o->line = MV_LINE_FIRST;
	o->maxcont = 20;
	o->p_easy = 0;
	o->krylov_eta = 1e-2;
	o->track_maxit = 6;
}

double
mv_newton_norm(const double *v, long n)
{
	double s = 0;
	long i;

	for (i = 0; i < n; i++)
		s += v[i] * v[i];
	return sqrt(s);
}

static void
swap(double **a, double **b)
{
	double *t = *a;

	*a = *b;
	*b = t;
}

/* |F(x + s d)|_2 into *res, F and the point in w->Ft, w->xt. */
static int
trial(work *w, const double *x, double p, double s, double *res, mv_err *e)
{
	long i;

	for (i = 0; i < w->n; i++)
		w->xt[i] = x[i] + s * w->d[i];
	if (w->f->residual(w->f->ctx, w->xt, p, w->Ft, e))
		return 1;
	*res = mv_newton_norm(w->Ft, w->n);
	return 0;
}

/* The line search: s = 1, 1/2, ... until |F| < err (the recipe); with
 * MV_LINE_BEST, keep halving while |F| keeps falling.  The accepted point
 * is left in w->xs, w->Fs.  Returns 0 with *s = 0 when nothing decreases. */
static int
line_search(work *w, const double *x, double p, double err, double *s, double *res, mv_err *e)
{
	double t = 1, rt;
	int h, found = 0;

	*s = 0;
	for (h = 0; h <= w->o->maxhalve; h++, t *= 0.5) {
		if (trial(w, x, p, t, &rt, e))
			return 1;
		if (found && !(rt < *res))
			break;
		if (rt < (found ? *res : err)) {
			found = 1;
			*s = t;
			*res = rt;
			swap(&w->xs, &w->xt);
			swap(&w->Fs, &w->Ft);
			if (w->o->line == MV_LINE_FIRST)
				break;
		}
	}
	return 0;
}

/* d by GMRES on the new J with the old factors; 0 with w->inexact set
 * when it converged. */
static int
krylov_direction(work *w, mv_err *e)
{
	long its;
	int ok;

	if (mv_krylov_solve(w->k, w->J, w->Ft, w->eta, w->d, &its, &ok, e))
		return 1;
	w->r->krylov_its += its;
	w->inexact = ok;
	w->refactor = !ok || 2 * its > w->o->krylov;
	return 0;
}

/* Eisenstat and Walker's second choice of the GMRES tolerance, from the
 * last reduction of |F|: loose while far, tightening with the quadratic
 * convergence, so the inexact steps keep Newton's rate. */
static void
forcing(work *w, double ratio)
{
	w->eta = fmax(1e-12, fmin(w->o->krylov_eta, 0.9 * ratio * ratio));
}

/* d = -J(x)^-1 F: by GMRES when allowed and it converges, else by a new
 * factorization. */
static int
newton_direction(work *w, const double *x, double p, mv_err *e)
{
	double t0 = mv_clock_now();
	long i;
	int retry = w->refactor;

	if (w->f->jacobian(w->f->ctx, x, p, w->J, e) || mv_sparse_finish(w->J, e))
		return 1;
	w->r->t_assemble += mv_clock_now() - t0;
	for (i = 0; i < w->n; i++)
		w->Ft[i] = -w->F[i];
	w->inexact = 0;
	/* factors of another load precondition badly: the tangent step's at
	 * the design pressure took GMRES to its limit at p = 0 */
	if (w->k && !retry && mv_sparse_has_factor(w->J) && w->fact_p == p && krylov_direction(w, e))
		return 1;
	if (w->inexact)
		return 0;
	w->refactor = 0;
	w->r->factorizations++;
	w->fact_p = p;
	if (mv_sparse_factor(w->J, e))
		return 1;
	/* far from the solution a step does not need the last digits of d:
	 * iterative refinement only within 1e3 of the tolerance, where the
	 * steps reach the round-off floor */
	return w->near ? mv_sparse_solve(w->J, w->Ft, w->d, e)
	               : mv_sparse_solve_factor(w->J, w->Ft, w->d, e);
}

/* A direction and its line search; a GMRES direction that finds no
 * decrease is replaced by an exact one. */
static int
newton_step(work *w, const double *x, double p, double err, double *s, double *res, mv_err *e)
{
	double tl;

	for (;;) {
		if (newton_direction(w, x, p, e))
			return 1;
		*res = err;
		tl = mv_clock_now();
		if (line_search(w, x, p, err, s, res, e))
			return 1;
		w->r->t_line += mv_clock_now() - tl;
		if (*s > 0 || !w->inexact)
			return 0;
		w->refactor = 1;
	}
}

/* Reports a step (t0 >= 0) or the start of a load (t0 < 0). */
static void
report(work *w, double p, double res, double s, double t0)
{
	mv_newton_step st;

	if (t0 >= 0)
		w->r->iterations++;
	if (!w->o->report)
		return;
	st.iter = w->r->iterations;
	st.p = p;
	st.res = res;
	st.s = s;
	st.start = t0 < 0;
	st.sec = st.start ? 0 : mv_clock_now() - t0;
	w->o->report(w->o->rctx, &st);
}

/* One load p from x (overwritten).  0 converged; 1 with e. */
static int
solve_at(work *w, double *x, double p, mv_err *e)
{
	double err, thresh, s, res, t0;
	long it, extra = 0;
	int converged = 0;

	if (w->f->residual(w->f->ctx, x, p, w->F, e))
		return 1;
	err = mv_newton_norm(w->F, w->n);
	if (!isfinite(err))
		return mv_err_set(e, "p = %.6g: residual not finite at the start", p);
	thresh = fmax(w->o->tol, w->o->rtol * err);
	report(w, p, err, 0, -1);
	w->eta = w->o->krylov_eta;
	for (it = 0;; it++) {
		if (err < thresh) {
			converged = 1;
			if (extra++ == w->o->polish)
				break;
		}
		if (it == w->o->maxit && converged)
			break;
		if (it == w->o->maxit)
			return mv_err_set(e, "step %ld, p = %.6g: no convergence in %ld steps (|F| %.6e)",
			                  w->r->iterations, p, w->o->maxit, err);
		t0 = mv_clock_now();
		w->near = err < 1e3 * thresh;
		if (newton_step(w, x, p, err, &s, &res, e))
			return mv_err_prefix(e, "step %ld, p = %.6g", w->r->iterations + 1, p);
		if (s == 0) {
			if (converged)
				break;
			return mv_err_set(e,
			                  "step %ld, p = %.6g: line search failed: no s >= 2^-%d "
			                  "decreases |F| = %.6e",
			                  w->r->iterations + 1, p, w->o->maxhalve, err);
		}
		memcpy(x, w->xs, (size_t)w->n * sizeof *x);
		memcpy(w->F, w->Fs, (size_t)w->n * sizeof *x);
		report(w, p, res, s, t0);
		forcing(w, res / err);
		if (converged && w->o->stall > 0 && res * w->o->stall > err) {
			err = res;
			break;
		}
		err = res;
	}
	w->r->res = err;
	w->r->p = p;
	return 0;
}

/* Continuation after a failure at the goal (newton.h). */
static int
continuation(work *w, double *x, const double *x0, double p_goal, mv_err *e)
{
	mv_err first = *e;
	double p_last, inc, p_try;
	double *xl = mv_alloc((size_t)w->n, sizeof *xl);
	long c;
	int rc = 1;

	if (!xl)
		return mv_err_set(e, "out of memory");
	memcpy(x, x0, (size_t)w->n * sizeof *x);
	w->r->continuations++;
	if (solve_at(w, x, w->o->p_easy, e)) {
		mv_err_prefix(e, "continuation: the start p = %.6g failed too", w->o->p_easy);
		mv_err_prefix(e, "%s; then", first.msg);
		goto done;
	}
	memcpy(xl, x, (size_t)w->n * sizeof *x);
	p_last = w->o->p_easy;
	inc = p_goal - p_last;
	for (c = 0; c < w->o->maxcont; c++) {
		p_try = (inc > 0 ? p_last + inc >= p_goal : p_last + inc <= p_goal) ? p_goal
		                                                                    : p_last + inc;
		w->r->continuations++;
		if (!solve_at(w, x, p_try, e)) {
			p_last = p_try;
			memcpy(xl, x, (size_t)w->n * sizeof *x);
			if (p_try == p_goal) {
				rc = 0;
				goto done;
			}
		} else {
			inc /= 4;
			memcpy(x, xl, (size_t)w->n * sizeof *x);
		}
	}
	mv_err_prefix(e, "continuation: gave up after %ld solves (last passed p = %.6g)", c, p_last);
done:
	free(xl);
	return rc;
}

/* J(x, p) assembled and factored. */
static int
factor_at(work *w, const double *x, double p, mv_err *e)
{
	double t0 = mv_clock_now();

	if (w->f->jacobian(w->f->ctx, x, p, w->J, e) || mv_sparse_finish(w->J, e))
		return 1;
	w->r->t_assemble += mv_clock_now() - t0;
	w->r->factorizations++;
	w->fact_p = p;
	return mv_sparse_factor(w->J, e);
}

/* The first tangent with inexact Newton: J(x, p) t = rhs by GMRES on the
 * factors of J(x, p + h), the step's target load.  At p = 0 in
 * mv-constitute those are a Cholesky, and the target's symmetric Jacobian
 * preconditions the loaded one to 1e-6 in 9 iterations: an LU (and its
 * analysis) saved.  The predictor moves x far from where they were made,
 * so the corrector factors anew.  *ok 0: no convergence. */
static int
tangent_krylov(work *w, const double *x, double p, double h, double *t, int *ok, mv_err *e)
{
	long its;

	if (factor_at(w, x, p + h, e))
		return 1;
	if (w->f->jacobian(w->f->ctx, x, p, w->J, e) || mv_sparse_finish(w->J, e))
		return 1;
	if (mv_krylov_solve(w->k, w->J, w->Ft, MV_TANGENT_ETA, t, &its, ok, e))
		return 1;
	w->r->krylov_its += its;
	w->refactor = *ok;
	return 0;
}

/* t = dx/dp at (x, p): J t = -(F(x, p + h) - F(x, p)) / h with the
 * current factors; when there are none yet, by tangent_krylov, else
 * (or when that fails) factored at x. */
static int
tangent(work *w, const double *x, double p, double h, double *t, mv_err *e)
{
	long i;
	int ok = 0, fresh = !mv_sparse_has_factor(w->J);

	if (w->f->residual(w->f->ctx, x, p, w->Ft, e) || w->f->residual(w->f->ctx, x, p + h, w->Fs, e))
		return 1;
	for (i = 0; i < w->n; i++)
		w->Ft[i] = -(w->Fs[i] - w->Ft[i]) / h;
	if (fresh && w->k && tangent_krylov(w, x, p, h, t, &ok, e))
		return 1;
	if (ok)
		return 0;
	if (fresh && factor_at(w, x, p, e))
		return 1;
	return mv_sparse_solve(w->J, w->Ft, t, e);
}

/* One predictor-corrector load step from (x, p) to p_try; 0 when the
 * corrector converged (x updated), 1 with e (x restored). */
static int
track_step(work *w, double *x, double *t, double *xl, double p, double p_try, mv_err *e)
{
	long i;

	if (tangent(w, x, p, p_try - p, t, e))
		return 1;
	memcpy(xl, x, (size_t)w->n * sizeof *x);
	for (i = 0; i < w->n; i++)
		x[i] += (p_try - p) * t[i];
	if (!solve_at(w, x, p_try, e))
		return 0;
	memcpy(x, xl, (size_t)w->n * sizeof *x);
	return 1;
}

/* The next pressure step after an attempt: halved after a failure,
 * doubled after an easy corrector (at most 3 steps) that did not follow a
 * failure (so the step does not swing between the two). */
static double
next_step(double dp, int failed, int failed_before, long steps)
{
	if (failed)
		return dp / 2;
	return !failed_before && steps <= 3 ? 2 * dp : dp;
}

/* The tangent continuation from o->p_from to p_goal (newton.h); gives up
 * after maxcont + 1 failed steps in a row or when the step has shrunk to
 * nothing. */
static int
track(work *w, double *x, double p_goal, mv_err *e)
{
	const mv_newton_opts *full = w->o;
	mv_newton_opts mid = *full;
	double p = full->p_from, dp = (p_goal - p) / (double)full->track, p_try = p_goal;
	double *t = mv_alloc(2 * (size_t)w->n, sizeof *t);
	long fails = 0, before;
	int rc = 1, last, failed;

	if (!t)
		return mv_err_set(e, "out of memory");
	/* on the way, a point good to 1e-4 of its predictor's error will do */
	mid.polish = 0, mid.stall = 0, mid.maxit = full->track_maxit;
	mid.rtol = fmax(full->rtol, 1e-4);
	/* the step may shrink in cycles of failures: stop it at 1e-12 of the way */
	while (fails <= full->maxcont && fabs(dp) >= 1e-12 * fabs(p_goal - full->p_from)) {
		last = fabs(p_goal - p) <= fabs(dp) * (1 + 1e-9);
		p_try = last ? p_goal : p + dp;
		w->o = last ? full : &mid;
		before = w->r->iterations;
		if (p_try == p) {
			rc = solve_at(w, x, p, e);
			break;
		}
		failed = track_step(w, x, t, t + w->n, p, p_try, e);
		dp = next_step(dp, failed, fails > 0, w->r->iterations - before);
		w->r->continuations += failed;
		fails = failed ? fails + 1 : 0;
		if (!failed && (w->r->loads++, p = p_try, last)) {
			rc = 0;
			break;
		}
	}
	if (rc && p_try != p)   /* ran out of tries, not a solve at the start */
		mv_err_prefix(e, "tangent continuation: gave up after %ld failed steps in a row "
		              "(last passed p = %.6g, step %.3g)", fails, p, dp);
	w->o = full;
	free(t);
	return rc;
}

int
mv_newton_solve(const mv_newton_fn *f, double *x, double p_goal, const mv_newton_opts *o,
                mv_sparse *J, mv_newton_result *r, mv_err *e)
{
	double t0 = mv_clock_now(), *buf, *x0;
	work w;
	long n = f->n;
	int rc;

	memset(r, 0, sizeof *r);
	memset(&w, 0, sizeof w);
	if (!(buf = mv_alloc(7 * (size_t)n, sizeof *buf)))
		return mv_err_set(e, "out of memory");
	w.f = f, w.o = o, w.J = J, w.r = r, w.n = n;
	w.F = buf, w.d = buf + n, w.xt = buf + 2 * n, w.Ft = buf + 3 * n;
	w.xs = buf + 4 * n, w.Fs = buf + 5 * n, x0 = buf + 6 * n;
	memcpy(x0, x, (size_t)n * sizeof *x);
	rc = f->residual(f->ctx, x, p_goal, w.F, e);
	r->res0 = rc ? NAN : mv_newton_norm(w.F, n);
	if (!rc && o->krylov > 0 && !(w.k = mv_krylov_new(n, o->krylov)))
		rc = mv_err_set(e, "out of memory");
	if (!rc && o->track > 0)
		rc = track(&w, x, p_goal, e);
	else if (!rc && (rc = solve_at(&w, x, p_goal, e)) && o->maxcont >= 0)
		rc = continuation(&w, x, x0, p_goal, e);
	mv_krylov_free(w.k);
	if (rc)
		memcpy(x, x0, (size_t)n * sizeof *x);
	r->t_total = mv_clock_now() - t0;
	free(buf);
	return rc;
}

void
mv_newton_random(double *psi, long n, unsigned long seed)
{
	unsigned long long z = seed;
	long i;

	for (i = 0; i < n; i++) {
		/* splitmix64: a fixed, portable sequence */
		z += 0x9e3779b97f4a7c15ULL;
		unsigned long long t = z;
		t = (t ^ (t >> 30)) * 0xbf58476d1ce4e5b9ULL;
		t = (t ^ (t >> 27)) * 0x94d049bb133111ebULL;
		t ^= t >> 31;
		psi[i] = 2.0 * (double)(t >> 11) / 9007199254740992.0 - 1.0;
	}
}

int
mv_newton_taylor(const mv_newton_fn *f, const double *x, double p, const double *psi,
                 int neps, const double *eps, double *err, mv_sparse *J, mv_err *e)
{
	long n = f->n, k;
	double *buf = mv_alloc(4 * (size_t)n, sizeof *buf), *F0, *Jp, *xt, *Ft;
	int i, rc = 1;

	if (!buf)
		return mv_err_set(e, "out of memory");
	F0 = buf, Jp = buf + n, xt = buf + 2 * n, Ft = buf + 3 * n;
	if (f->residual(f->ctx, x, p, F0, e) || f->jacobian(f->ctx, x, p, J, e) ||
	    mv_sparse_finish(J, e))
		goto done;
	mv_sparse_mul(J, psi, Jp);
	for (i = 0; i < neps; i++) {
		for (k = 0; k < n; k++)
			xt[k] = x[k] + eps[i] * psi[k];
		if (f->residual(f->ctx, xt, p, Ft, e))
			goto done;
		for (k = 0; k < n; k++)
			Ft[k] -= F0[k] + eps[i] * Jp[k];
		err[i] = mv_newton_norm(Ft, n);
	}
	rc = 0;
done:
	free(buf);
	return rc;
}
