/* fitopt.c: the optimizer of fit.h: NLopt's gradient methods with bound
 * constraints over s, each evaluation one warm equilibrium solve and one
 * adjoint back-substitution.  NLopt, not GSL's multimin: multimin has no
 * bounds (a bounded coefficient would need a change of variables that
 * flattens the objective near the bound). */
#include <math.h>
#include <nlopt.h>
#include <string.h>

#include "base/clock.h"
#include "base/err.h"
#include "design/fit.h"
#include "design/fitimpl.h"

#define MV_FIT_STEP0 0.05
#define MV_FIT_FOLD 1e3

typedef struct {
	mv_fit *f;
	nlopt_opt opt;
	void (*report)(void *ctx, const mv_fit_step *st);
	void *ctx;
	double prev[MV_FIT_MAXVARY];
	double scale;   /* the optimizer sees scale Phi */
	double last_grad[MV_FIT_MAXVARY];
	long first;     /* evaluations before the run */
	int failed;
	mv_err *e;
} run;

/* The three coefficients furthest from the start, relatively. */
static void
movers(const mv_fit *f, const double *s, int moved[3])
{
	int i, k, taken[MV_FIT_MAXVARY] = {0};

	for (k = 0; k < 3; k++) {
		moved[k] = -1;
		for (i = 0; i < f->m; i++)
			if (!taken[i] && s[i] != 1 &&
			    (moved[k] < 0 || fabs(log(s[i])) > fabs(log(s[moved[k]]))))
				moved[k] = i;
		if (moved[k] >= 0)
			taken[moved[k]] = 1;
	}
}

/* A point past a fold gets a value far above the start's and the last
 * gradient: the line search steps back. */
static double
no_equilibrium(run *r, double *grad, unsigned n)
{
	unsigned i;

	for (i = 0; grad && i < n; i++)
		grad[i] = r->last_grad[i];
	return MV_FIT_FOLD * r->f->r.phi0;
}

static double
objective(unsigned n, const double *s, double *grad, void *data)
{
	run *r = data;
	mv_fit_step st;
	double phi = 0, g2 = 0;
	unsigned i;
	int rc = r->failed ? 1 : mv_fit_eval(r->f, s, &phi, grad, r->e);

	if (rc == 1) {
		r->failed = 1;
		nlopt_force_stop(r->opt);
		return HUGE_VAL;
	}
	st.no_equilibrium = rc == 2;
	if (rc == 2)
		phi = no_equilibrium(r, grad, n);
	st.eval = r->f->r.evals + r->f->r.failed_solves - r->first;
	st.phi = phi;
	st.step = 0;
	st.has_grad = grad != NULL;
	for (i = 0; i < n; i++) {
		g2 += grad ? grad[i] * grad[i] : 0;
		st.step = st.eval > 1 ? fmax(st.step, fabs(s[i] - r->prev[i])) : 0;
		r->prev[i] = s[i];
		if (grad && rc == 0)
			r->last_grad[i] = grad[i];
	}
	st.gnorm = sqrt(g2);
	st.s = s;
	movers(r->f, s, st.moved);
	if (r->report)
		r->report(r->ctx, &st);
	for (i = 0; grad && i < n; i++)
		grad[i] *= r->scale;
	return r->scale * phi;
}

static nlopt_algorithm
algorithm(int code)
{
	return code == MV_FIT_LBFGS ? NLOPT_LD_LBFGS : code == MV_FIT_MMA ? NLOPT_LD_MMA : NLOPT_LD_SLSQP;
}

static int
configure(run *r, const mv_fit *f)
{
	return nlopt_set_lower_bounds(r->opt, f->lo) < 0 || nlopt_set_upper_bounds(r->opt, f->hi) < 0 ||
	       nlopt_set_min_objective(r->opt, objective, r) < 0 ||
	       nlopt_set_xtol_rel(r->opt, f->o.xtol_rel) < 0 ||
	       nlopt_set_ftol_rel(r->opt, f->o.ftol_rel) < 0 ||
	       nlopt_set_maxeval(r->opt, (int)f->o.maxeval) < 0;
}

int
mv_fit_run(mv_fit *f, double *s, void (*report)(void *ctx, const mv_fit_step *st), void *ctx,
           mv_fit_result *res, mv_err *e)
{
	run r;
	double t0 = mv_clock_now(), phi, grad[MV_FIT_MAXVARY], gmax = 0;
	nlopt_result code;
	int i;

	memset(&r, 0, sizeof r);
	r.f = f, r.report = report, r.ctx = ctx, r.e = e;
	if (mv_fit_eval(f, s, &f->r.phi0, grad, e))
		return 1;
	memcpy(r.last_grad, grad, (size_t)f->m * sizeof *grad);
	/* the first quasi-Newton step is along the gradient: scaled, it moves
	 * no coefficient by more than 5 % (a longer one may leave the
	 * equilibrium's branch) */
	for (i = 0; i < f->m; i++)
		gmax = fmax(gmax, fabs(grad[i]));
	r.scale = gmax > 0 ? MV_FIT_STEP0 / gmax : 1;
	r.first = f->r.evals + f->r.failed_solves;
	if (!(r.opt = nlopt_create(algorithm(f->o.algorithm), (unsigned)f->m)) || configure(&r, f)) {
		nlopt_destroy(r.opt);
		return mv_err_set(e, "NLopt: cannot set up the optimizer");
	}
	code = nlopt_optimize(r.opt, s, &phi);
	nlopt_destroy(r.opt);
	if (r.failed)
		return mv_err_prefix(e, "evaluation %ld", f->r.evals);
	if (code < 0 && code != NLOPT_ROUNDOFF_LIMITED)
		return mv_err_set(e, "NLopt: %s after %ld evaluations", nlopt_result_to_string(code),
		                  f->r.evals);
	/* the state at the best s, for the Hessian and the stream */
	if (mv_fit_eval(f, s, &f->r.phi, grad, e))
		return 1;
	f->r.gnorm = 0;
	for (i = 0; i < f->m; i++)
		f->r.gnorm += grad[i] * grad[i];
	f->r.gnorm = sqrt(f->r.gnorm);
	f->r.status = code;
	f->r.why = nlopt_result_to_string(code);
	f->r.t_total = mv_clock_now() - t0;
	*res = f->r;
	return 0;
}
