/* fit.c: the fitting problem of fit.h: coefficients to link laws, the
 * equilibrium solve, the objective, its adjoint gradient. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/clock.h"
#include "design/equil.h"
#include "base/err.h"
#include "design/fit.h"
#include "design/fitimpl.h"
#include "design/mesh.h"
#include "design/newton.h"
#include "design/params.h"
#include "design/sparse.h"
#include "stream/stream.h"

/* Steps of the laws a failed solve is retried in: past 5 halvings the
 * point is taken to lie past a fold (no equilibrium on this branch). */
#define MV_FIT_HALVINGS 5

/* Region names of --vary and their coefficients. */
static const struct {
	const char *name, *keys;
} regions[] = {
	{MV_REGION_ANTERIOR, "alpha_ant,a_ant,beta_ant,b_ant"},
	{MV_REGION_POSTERIOR, "alpha_post,a_post,beta_post,b_post"},
	{"hoops", "alpha_hoops,a_hoops,b_hoops"},
	{"edge", "alpha_edge,a_edge,beta_edge,b_edge"},
	{MV_REGION_CHORDAE, "tree_scale,root_ratio,mult_ant,mult_comm,mult_post,leaf_length,root_div"},
};

void
mv_fit_defaults(mv_fit_opts *o)
{
	memset(o, 0, sizeof *o);
	o->algorithm = MV_FIT_SLSQP;
	o->xtol_rel = 1e-10;
	o->ftol_rel = 1e-14;
	o->maxeval = 200;
	mv_newton_defaults(&o->nw);
	/* to the solve's last digits, each factorization one Newton step: a
	 * warm start converges in a few */
	o->nw.tol = 1e-6;
	o->nw.polish = 1;
	o->nw.stall = 10;
	o->nw.krylov = 0;
}

/* Papillary roots are fixed vertices and edge_rows a count: neither
 * enters the link laws. */
static int
add_key(mv_fit_vary *v, const mv_params *p0, const char *key, mv_err *e)
{
	const mv_param *q = mv_params_find(p0, key);
	int i;

	if (!q)
		return mv_err_set(e, "--vary: unknown coefficient '%s'", key);
	if (!strncmp(key, "root", 4) && key[4] >= '0' && key[4] <= '9')
		return mv_err_set(e, "--vary: %s is a papillary root (a fixed vertex), not a link "
		                     "coefficient", key);
	if (!strcmp(key, "edge_rows"))
		return mv_err_set(e, "--vary: edge_rows is a count of rows, not a coefficient");
	for (i = 0; i < v->m; i++)
		if (!strcmp(v->key[i], key))
			return 0;
	if (v->m == MV_FIT_MAXVARY)
		return mv_err_set(e, "--vary: more than %d coefficients", MV_FIT_MAXVARY);
	snprintf(v->key[v->m], sizeof v->key[0], "%s", key);
	/* the parameter reader's range (0, 1e6]: closed below at 1e-3 of the
	 * start (no tension, no equilibrium at 0) */
	v->lo[v->m] = 1e-3 * q->v[0];
	v->hi[v->m] = 1e6;
	v->m++;
	return 0;
}

int
mv_fit_vary_parse(mv_fit_vary *v, const mv_params *p0, const char *list, mv_err *e)
{
	char buf[1024], *tok, *save;
	size_t r;

	if (snprintf(buf, sizeof buf, "%s", list) >= (int)sizeof buf)
		return mv_err_set(e, "--vary: list too long");
	for (tok = strtok_r(buf, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
		for (r = 0; r < sizeof regions / sizeof *regions; r++)
			if (!strcmp(tok, regions[r].name))
				break;
		if (r < sizeof regions / sizeof *regions) {
			if (mv_fit_vary_parse(v, p0, regions[r].keys, e))
				return 1;
		} else if (add_key(v, p0, tok, e))
			return 1;
	}
	return 0;
}

void
mv_fit_free(mv_fit *f)
{
	if (!f)
		return;
	mv_equil_free(f->q);
	mv_sparse_free(f->J);
	free(f->tmax0), free(f->ls0), free(f->et), free(f->el);
	free(f->tok), free(f->lok), free(f->tnew), free(f->lnew);
	free(f->x), free(f->xok), free(f->lam), free(f->g), free(f->w), free(f->c);
	free(f->T), free(f->L), free(f->dT), free(f->Y), free(f->wx);
	free(f->edge), free(f->edge_side), free(f->other), free(f->lreg), free(f->F);
	free(f);
}

int
mv_fit_size(const mv_fit *f)
{
	return f->m;
}

const char *
mv_fit_key(const mv_fit *f, int i)
{
	return f->key[i];
}

double
mv_fit_start(const mv_fit *f, int i)
{
	return f->p0[i];
}

/* Exponent of coefficient i in column col of every link: from meshes
 * rebuilt with it doubled and halved (a power law gives the same twice). */
static int
exponents(mv_fit *f, const mv_stream *s, const mv_params *p0, int i, mv_err *e)
{
	static const char *col[2] = {"tmax", "lscale"};
	mv_params p = *p0;
	mv_param *q = (mv_param *)mv_params_find(&p, f->key[i]);
	mv_stream *up = NULL, *down = NULL;
	const double *base[2] = {f->tmax0, f->ls0};
	double *ex[2] = {f->et + (size_t)i * f->nl, f->el + (size_t)i * f->nl}, a, b;
	long l;
	int k, rc = 1;

	q->v[0] = 2 * f->p0[i];
	if (mv_mesh_rebuild(s, f->N, &p, &up, e))
		goto done;
	q->v[0] = 0.5 * f->p0[i];
	if (mv_mesh_rebuild(s, f->N, &p, &down, e))
		goto done;
	for (k = 0; k < 2; k++) {
		const double *u = mv_table_num(mv_stream_table(up, "links"), col[k]);
		const double *d = mv_table_num(mv_stream_table(down, "links"), col[k]);
		for (l = 0; l < f->nl; l++) {
			a = log2(u[l] / base[k][l]), b = log2(base[k][l] / d[l]);
			if (!(fabs(a - b) <= 1e-9 * (1 + fabs(a)))) {
				mv_err_set(e, "%s does not enter link %ld's %s as a power (%g, %g)", f->key[i], l,
				           col[k], a, b);
				goto done;
			}
			ex[k][l] = fabs(a) < 1e-12 ? 0 : a;
		}
	}
	rc = 0;
done:
	mv_stream_free(up);
	mv_stream_free(down);
	return rc;
}

/* The stream must have the links of the mesh p0 makes (its positions
 * are the first guess, its own coefficients where they are an
 * equilibrium); the start's link coefficients are the rebuilt mesh's. */
static int
start_mesh(mv_fit *f, const mv_stream *s, const mv_params *p0, mv_stream **m, mv_err *e)
{
	if (mv_meta_long(s, "N", &f->N, e))
		return 1;
	if (mv_mesh_rebuild(s, f->N, p0, m, e))
		return mv_err_prefix(e, "rebuilding the mesh");
	if (!mv_mesh_same_links(s, *m))
		return mv_err_set(e, "the stream's vertices and links are not those of mv-mesh at N = "
		                     "%ld with the start coefficients", f->N);
	return 0;
}

static int
allocate(mv_fit *f, const mv_stream *s, const mv_stream *mesh, mv_err *e)
{
	const mv_table *t = mv_stream_table(s, "links"), *tm = mv_stream_table(mesh, "links");
	size_t n = (size_t)f->n, nl = (size_t)f->nl, m = (size_t)f->m;

	f->tmax0 = mv_alloc(nl, sizeof *f->tmax0), f->ls0 = mv_alloc(nl, sizeof *f->ls0);
	f->et = mv_alloc(nl * m, sizeof *f->et), f->el = mv_alloc(nl * m, sizeof *f->el);
	f->tok = mv_alloc(nl, sizeof *f->tok), f->lok = mv_alloc(nl, sizeof *f->lok);
	f->tnew = mv_alloc(nl, sizeof *f->tnew), f->lnew = mv_alloc(nl, sizeof *f->lnew);
	f->x = mv_alloc(n, sizeof *f->x), f->xok = mv_alloc(n, sizeof *f->xok);
	f->lam = mv_alloc(n, sizeof *f->lam), f->g = mv_alloc(n, sizeof *f->g);
	f->F = mv_alloc(n, sizeof *f->F);
	f->w = mv_alloc(nl, sizeof *f->w), f->c = mv_alloc(nl, sizeof *f->c);
	f->T = mv_alloc(nl, sizeof *f->T), f->L = mv_alloc(nl, sizeof *f->L);
	f->dT = mv_alloc(nl, sizeof *f->dT);
	if (!f->tmax0 || !f->ls0 || !f->et || !f->el || !f->x || !f->xok || !f->tok || !f->lok ||
	    !f->tnew || !f->lnew || !f->lam || !f->g ||
	    !f->F || !f->w || !f->c || !f->T || !f->L || !f->dT)
		return mv_err_set(e, "out of memory");
	if (!mv_table_num(t, "tmax") || !mv_table_num(t, "lscale"))
		return mv_err_set(e, "links: need columns tmax lscale (a decreasing law)");
	memcpy(f->tmax0, mv_table_num(tm, "tmax"), nl * sizeof *f->tmax0);
	memcpy(f->ls0, mv_table_num(tm, "lscale"), nl * sizeof *f->ls0);
	memcpy(f->tok, mv_table_num(t, "tmax"), nl * sizeof *f->tok);
	memcpy(f->lok, mv_table_num(t, "lscale"), nl * sizeof *f->lok);
	return 0;
}

static int
sizes_bounds(mv_fit *f, const mv_params *p0, const mv_fit_vary *v, mv_err *e)
{
	mv_equil_sizes z;
	int i;

	mv_equil_get_sizes(f->q, &z);
	f->n = z.unknowns, f->nl = z.links, f->nv = z.points + z.fixed;
	for (i = 0; i < f->m; i++) {
		snprintf(f->key[i], sizeof f->key[i], "%s", v->key[i]);
		f->p0[i] = mv_params_get(p0, v->key[i]);
		f->lo[i] = v->lo[i] / f->p0[i], f->hi[i] = v->hi[i] / f->p0[i];
		if (!(f->lo[i] <= 1 && 1 <= f->hi[i]))
			return mv_err_set(e, "%s: the bounds [%g, %g] exclude the start %g", f->key[i],
			                  v->lo[i], v->hi[i], f->p0[i]);
	}
	return 0;
}

static int
setup(mv_fit *f, const mv_stream *s, const mv_params *p0, const mv_fit_vary *v,
      const mv_fit_goals *g, mv_err *e)
{
	mv_stream *m = NULL;
	int i, rc;

	rc = start_mesh(f, s, p0, &m, e) || mv_equil_new(&f->q, s, e);
	rc = rc || sizes_bounds(f, p0, v, e) || allocate(f, s, m, e);
	mv_stream_free(m);
	if (rc)
		return 1;
	for (i = 0; i < f->m; i++)
		if (exponents(f, s, p0, i, e))
			return 1;
	mv_equil_fn(f->q, &f->fn);
	mv_equil_start(f->q, f->x);
	memcpy(f->xok, f->x, (size_t)f->n * sizeof *f->x);
	if (!(f->J = mv_sparse_new(f->n, MV_ORDER_AUTO, MV_STRAT_AUTO)))
		return mv_err_set(e, "out of memory");
	mv_sparse_set_factor(f->J, MV_FACTOR_LU);
	return mv_fit_goals_setup(f, s, g, e);
}

int
mv_fit_new(mv_fit **out, const mv_stream *s, const mv_params *p0, const mv_fit_vary *v,
           double p, const mv_fit_goals *g, const mv_fit_opts *o, mv_err *e)
{
	mv_fit *f;

	*out = NULL;
	if (v->m < 1)
		return mv_err_set(e, "no coefficient to vary (--vary)");
	if (!(f = mv_alloc(1, sizeof *f)))
		return mv_err_set(e, "out of memory");
	f->m = v->m, f->p = p, f->o = *o;
	if (setup(f, s, p0, v, g, e)) {
		mv_fit_free(f);
		return 1;
	}
	*out = f;
	return 0;
}

/* Link l's tmax and lscale at s (logs: log s_i). */
static void
law_at(const mv_fit *f, const double *logs, long l, double *tmax, double *ls)
{
	double at = 0, al = 0;
	int i;

	for (i = 0; i < f->m; i++) {
		at += f->et[(size_t)i * f->nl + l] * logs[i];
		al += f->el[(size_t)i * f->nl + l] * logs[i];
	}
	*tmax = f->tmax0[l] * exp(at);
	*ls = f->ls0[l] * exp(al);
}

static void
logs_of(const mv_fit *f, const double *s, double *logs)
{
	int i;

	for (i = 0; i < f->m; i++)
		logs[i] = log(s[i]);
}

/* The link laws at s into tnew, lnew. */
static void
wanted_laws(mv_fit *f, const double *s)
{
	double logs[MV_FIT_MAXVARY];
	long l;

	logs_of(f, s, logs);
	for (l = 0; l < f->nl; l++)
		law_at(f, logs, l, &f->tnew[l], &f->lnew[l]);
}

/* The laws a fraction t of the way from the last solution's to the
 * wanted ones (geometrically: both are positive scales). */
static void
set_laws_between(mv_fit *f, double t)
{
	long l;

	for (l = 0; l < f->nl; l++)
		mv_equil_set_law(f->q, l, t == 1 ? f->tnew[l] : f->tok[l] * pow(f->tnew[l] / f->tok[l], t),
		                 t == 1 ? f->lnew[l] : f->lok[l] * pow(f->lnew[l] / f->lok[l], t));
}

/* A warm solve (from an equilibrium of nearby laws) gets no continuation
 * in pressure: solve_path takes smaller steps in the laws instead. */
static int
newton(mv_fit *f, int warm, mv_newton_result *r, mv_err *e)
{
	mv_newton_opts o = f->o.nw;
	mv_sparse_stats st;
	int rc;

	if (warm)
		o.maxcont = -1, o.maxit = 20;
	rc = mv_newton_solve(&f->fn, f->x, f->p, &o, f->J, r, e);

	mv_sparse_get_stats(f->J, &st);
	f->r.factorizations = st.nnumeric;
	return rc;
}

/* The solve that failed from the last solution, in steps: the laws
 * walk there from the last solution's, halving a step that fails (an
 * unsolved start is first solved at its own laws).  0, or 1 with e. */
static int
solve_path(mv_fit *f, mv_newton_result *r, mv_err *e)
{
	double done = 0, step = 0.5, t;
	long l;
	int halvings = 0;

	memcpy(f->x, f->xok, (size_t)f->n * sizeof *f->x);
	if (!f->solved) {
		set_laws_between(f, 0);
		if (newton(f, 0, r, e))
			return 1;
		memcpy(f->xok, f->x, (size_t)f->n * sizeof *f->x);
		f->solved = 1;
	}
	while (done < 1) {
		t = fmin(1, done + step);
		set_laws_between(f, (t - done) / (1 - done));
		if (newton(f, 1, r, e)) {
			if (++halvings > MV_FIT_HALVINGS)
				return 1;
			memcpy(f->x, f->xok, (size_t)f->n * sizeof *f->x);
			step /= 2;
			continue;
		}
		done = t;
		memcpy(f->xok, f->x, (size_t)f->n * sizeof *f->x);
		for (l = 0; l < f->nl; l++)   /* the laws just solved are the new start */
			mv_equil_law_get(f->q, l, &f->tok[l], &f->lok[l]);
		step *= 2;
	}
	return 0;
}

/* x = xok + dX, J dX = -dF/ds (s - s_ok): the tangent predictor from the
 * last solution, one back-substitution with the factors there. */
static void
predict(mv_fit *f, const double *s)
{
	mv_err e;
	long l, k;
	int i;

	for (l = 0; l < f->nl; l++)
		for (i = 0, f->c[l] = 0; i < f->m; i++)
			f->c[l] += mv_fit_dtension(f, l, i, f->s_ok) * (s[i] - f->s_ok[i]);
	memset(f->F, 0, (size_t)f->n * sizeof *f->F);
	mv_equil_scatter(f->q, f->xok, f->c, f->F);
	for (k = 0; k < f->n; k++)
		f->F[k] = -f->F[k];
	if (mv_sparse_solve(f->J, f->F, f->lam, &e))
		return;   /* no predictor: Newton starts at xok */
	for (k = 0; k < f->n; k++)
		f->x[k] = f->xok[k] + f->lam[k];
}

/* The equilibrium at s: Newton from the predictor; in steps of the laws
 * from the last solution when that fails. */
static int
solve(mv_fit *f, const double *s, mv_err *e)
{
	mv_newton_result r;
	double t0 = mv_clock_now();
	int rc;

	wanted_laws(f, s);
	if (f->state_ok)
		predict(f, s);
	f->state_ok = 0;
	set_laws_between(f, 1);
	rc = newton(f, f->solved, &r, e);
	if (rc)
		rc = solve_path(f, &r, e);
	if (!rc) {
		memcpy(f->xok, f->x, (size_t)f->n * sizeof *f->x);
		memcpy(f->tok, f->tnew, (size_t)f->nl * sizeof *f->tok);
		memcpy(f->lok, f->lnew, (size_t)f->nl * sizeof *f->lok);
		f->solved = 1;
	}
	f->res = r.res, f->iterations = r.iterations;
	f->r.solves++;
	f->r.t_solve += mv_clock_now() - t0;
	if (!rc)
		return 0;
	memcpy(f->x, f->xok, (size_t)f->n * sizeof *f->x);   /* the next start */
	f->r.failed_solves++;
	mv_err_prefix(e, "the equilibrium solve");
	return 2;
}

double
mv_fit_dtension(const mv_fit *f, long l, int i, const double *s)
{
	size_t k = (size_t)i * f->nl + l;

	return (f->et[k] * f->T[l] - f->el[k] * f->L[l] * f->dT[l]) / s[i];
}

/* J assembled at the solution (no factorization: Newton's last factors
 * stay, refinement corrects for the one step between them). */
static int
assemble(mv_fit *f, mv_err *e)
{
	return f->fn.jacobian(f->fn.ctx, f->x, f->p, f->J, e) || mv_sparse_finish(f->J, e);
}

/* lam = J^-T dPhi/dX with the factors already made; grad -= sum_l
 * (lam . g_l) dT_l/ds. */
static int
adjoint(mv_fit *f, const double *s, double *grad, mv_err *e)
{
	double t0 = mv_clock_now();
	long l;
	int i;

	mv_sparse_stats a, b;

	mv_sparse_get_stats(f->J, &a);
	if (assemble(f, e) || mv_sparse_solve_transpose(f->J, f->g, f->lam, e))
		return mv_err_prefix(e, "the adjoint solve");
	mv_sparse_get_stats(f->J, &b);
	f->r.adjoint_solves++;
	f->r.adjoint_factorizations += b.nnumeric - a.nnumeric;
	mv_equil_gather(f->q, f->x, f->lam, f->w);
	for (i = 0; i < f->m; i++)
		for (l = 0; l < f->nl; l++)
			if (f->w[l] != 0)
				grad[i] -= f->w[l] * mv_fit_dtension(f, l, i, s);
	f->r.t_adjoint += mv_clock_now() - t0;
	return 0;
}

int
mv_fit_eval(mv_fit *f, const double *s, double *phi, double *grad, mv_err *e)
{
	double gx[MV_FIT_MAXVARY];
	long l;

	int rc = solve(f, s, e);

	if (rc)
		return rc;
	for (l = 0; l < f->nl; l++)
		mv_equil_link(f->q, f->x, l, &f->L[l], &f->T[l], &f->dT[l]);
	memcpy(f->s_ok, s, (size_t)f->m * sizeof *s);
	f->state_ok = 1;
	memset(gx, 0, sizeof gx);
	*phi = mv_fit_objective(f, s, gx);
	f->r.evals++;
	if (!grad)
		return 0;
	memcpy(grad, gx, (size_t)f->m * sizeof *grad);
	return adjoint(f, s, grad, e);
}

int
mv_fit_grad_fd(mv_fit *f, const double *s, double h, double *grad, mv_err *e)
{
	double sp[MV_FIT_MAXVARY], a, b;
	int i;

	memcpy(sp, s, (size_t)f->m * sizeof *s);
	for (i = 0; i < f->m; i++) {
		sp[i] = s[i] + h;
		if (mv_fit_eval(f, sp, &a, NULL, e))
			return 1;
		sp[i] = s[i] - h;
		if (mv_fit_eval(f, sp, &b, NULL, e))
			return 1;
		sp[i] = s[i];
		grad[i] = (a - b) / (2 * h);
	}
	return 0;
}

int
mv_fit_hessian(mv_fit *f, double *H, mv_err *e)
{
	double *S = mv_alloc((size_t)f->n * (size_t)f->m, sizeof *S);
	long l, k;
	int i, j;

	if (!S)
		return mv_err_set(e, "out of memory");
	if (assemble(f, e)) {
		free(S);
		return 1;
	}
	for (i = 0; i < f->m; i++) {
		double *Si = S + (size_t)i * f->n;
		for (l = 0; l < f->nl; l++)
			f->c[l] = -mv_fit_dtension(f, l, i, f->s_ok);
		memset(f->F, 0, (size_t)f->n * sizeof *f->F);
		mv_equil_scatter(f->q, f->x, f->c, f->F);
		if (mv_sparse_solve(f->J, f->F, Si, e)) {   /* J dX/ds_i = -dF/ds_i */
			free(S);
			return mv_err_prefix(e, "the sensitivity solve");
		}
	}
	for (i = 0; i < f->m; i++)
		for (j = 0; j < f->m; j++) {
			const double *Si = S + (size_t)i * f->n, *Sj = S + (size_t)j * f->n;
			double h = 0;
			for (k = 0; k < f->n; k++)
				h += f->wx[k / 3] * Si[k] * Sj[k];
			H[i * f->m + j] = h;
		}
	free(S);
	return 0;
}

int
mv_fit_store(const mv_fit *f, mv_stream *out, mv_params *p, mv_err *e)
{
	mv_table *t = mv_stream_table(out, "links");
	double *tmax = t ? mv_table_num(t, "tmax") : NULL, *ls = t ? mv_table_num(t, "lscale") : NULL;
	const double *s = f->s_ok;
	double logs[MV_FIT_MAXVARY];
	mv_param *q;
	long l;
	int i;

	if (!tmax || !ls || t->n != f->nl)
		return mv_err_set(e, "store: the stream does not match the fit");
	for (i = 0; i < f->m; i++) {
		q = (mv_param *)mv_params_find(p, f->key[i]);
		q->v[0] = f->p0[i] * s[i];
	}
	if (mv_equil_store(f->q, f->x, out, e))
		return 1;
	logs_of(f, s, logs);
	for (l = 0; l < f->nl; l++)
		law_at(f, logs, l, &tmax[l], &ls[l]);
	mv_meta_set_double(out, "pressure", f->p);
	mv_meta_set(out, "residual", "%.6e", f->res);
	mv_meta_set(out, "iterations", "%ld", f->iterations);
	return 0;
}

const mv_fit_result *
mv_fit_counts(const mv_fit *f)
{
	return &f->r;
}

/* One Jacobi rotation zeroing A[p][q] of the symmetric m x m A, V the
 * accumulated rotations. */
static void
jacobi_rotate(double *A, double *V, int m, int p, int q)
{
	double th = 0.5 * (A[q * m + q] - A[p * m + p]) / A[p * m + q];
	double t = (th >= 0 ? 1 : -1) / (fabs(th) + sqrt(th * th + 1)), c = 1 / sqrt(t * t + 1);
	double sn = t * c, a, b;
	int k;

	for (k = 0; k < m; k++) {   /* A = J^T A J, column then row */
		a = A[k * m + p], b = A[k * m + q];
		A[k * m + p] = c * a - sn * b, A[k * m + q] = sn * a + c * b;
	}
	for (k = 0; k < m; k++) {
		a = A[p * m + k], b = A[q * m + k];
		A[p * m + k] = c * a - sn * b, A[q * m + k] = sn * a + c * b;
	}
	for (k = 0; k < m; k++) {
		a = V[k * m + p], b = V[k * m + q];
		V[k * m + p] = c * a - sn * b, V[k * m + q] = sn * a + c * b;
	}
}

/* Cyclic Jacobi: the m x m symmetric problem is small (m <= 48). */
static void
symmetric_eigen(double *A, int m, double *val, double *V)
{
	double off;
	int sweep, p, q, i, j;

	for (i = 0; i < m * m; i++)
		V[i] = i % (m + 1) == 0;
	for (sweep = 0; sweep < 100; sweep++) {
		for (p = 0, off = 0; p < m; p++)
			for (q = p + 1; q < m; q++)
				off += A[p * m + q] * A[p * m + q];
		if (off == 0)
			break;
		for (p = 0; p < m; p++)
			for (q = p + 1; q < m; q++)
				if (A[p * m + q] != 0)
					jacobi_rotate(A, V, m, p, q);
	}
	for (i = 0; i < m; i++)
		val[i] = A[i * m + i];
	for (i = 0; i < m; i++)   /* ascending, vectors along */
		for (j = i + 1; j < m; j++)
			if (val[j] < val[i]) {
				double t = val[i];
				val[i] = val[j], val[j] = t;
				for (p = 0; p < m; p++)
					t = V[p * m + i], V[p * m + i] = V[p * m + j], V[p * m + j] = t;
			}
}

int
mv_fit_hessian_eigen(mv_fit *f, double *val, double *vec, mv_err *e)
{
	double H[MV_FIT_MAXVARY * MV_FIT_MAXVARY];

	if (mv_fit_hessian(f, H, e))
		return 1;
	symmetric_eigen(H, f->m, val, vec);
	return 0;
}
