/* fluid.c: the Navier-Stokes step of fluid.h, its diagnostics and guard. */
#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <string.h>

#include "fluid/coupled.h"
#include "base/err.h"
#include "fluid/fluid.h"
#include "fluid/grid.h"
#include "fluid/grid_rows.h"
#include "fluid/predict.h"
#include "base/simd.h"
#include "fluid/stokes.h"

static const char axis_name[] = "xyz";

int
mv_fluid_init(mv_fluid *fl, const mv_fluid_opts *o, mv_err *e)
{
	double hmin = INFINITY;
	int c, d;

	*fl = (mv_fluid){0};
	if (!(o->rho > 0) || !(o->mu >= 0) || !(o->dt > 0) || !isfinite(o->rho + o->mu + o->dt))
		return mv_err_set(e, "fluid: need rho > 0, mu >= 0, dt > 0 (got %g, %g, %g)", o->rho,
		                  o->mu, o->dt);
	if (mv_grid_init(&fl->g, o->dim, o->n, o->h, o->lo, o->bc, e))
		return 1;
	fl->rho = o->rho, fl->mu = o->mu, fl->dt = o->dt, fl->convect = o->convect;
	for (d = 0; d < o->dim; d++)
		hmin = fmin(hmin, o->h[d]);
	fl->visc_number = o->mu * o->dt / (o->rho * hmin * hmin);
	fl->visc = o->visc;
	if (fl->visc == MV_VISC_AUTO)
		fl->visc = fl->visc_number <= o->explicit_limit ? MV_VISC_EXPLICIT : MV_VISC_IMPLICIT;
	for (c = 0; c < fl->g.dim; c++) {
		const mv_stag *s = &fl->g.u[c];
		if (!(fl->u[c] = mv_grid_alloc(s)) || !(fl->f[c] = mv_grid_alloc(s)) ||
		    !(fl->eold[c] = mv_grid_alloc(s)) || !(fl->w[c] = mv_grid_alloc(s)))
			return mv_err_set(e, "fluid: out of memory");
	}
	if (!(fl->p = mv_grid_alloc(&fl->g.p)) || !(fl->div = mv_grid_alloc(&fl->g.p)) ||
	    !(fl->phi = mv_grid_alloc(&fl->g.p)))
		return mv_err_set(e, "fluid: out of memory");
	for (d = 0; d < o->dim; d++)
		fl->exact |= o->exact && o->bc[d] != MV_BC_PERIODIC && fl->visc == MV_VISC_IMPLICIT;
	for (c = 0; c < 6 && fl->exact; c++)
		if ((c < 3 && !(fl->cgp[c] = mv_grid_alloc(&fl->g.p))) ||
		    (c % 3 < fl->g.dim && !(fl->cgu[c] = mv_grid_alloc(&fl->g.u[c % 3]))))
			return mv_err_set(e, "fluid: out of memory");
	return 0;
}

void
mv_fluid_free(mv_fluid *fl)
{
	int c;

	for (c = 0; c < 3; c++) {
		mv_grid_dealloc(fl->u[c]);
		mv_grid_dealloc(fl->f[c]);
		mv_grid_dealloc(fl->eold[c]);
		mv_grid_dealloc(fl->w[c]);
	}
	for (c = 0; c < 6; c++) {
		if (c < 3)
			mv_grid_dealloc(fl->cgp[c]);
		mv_grid_dealloc(fl->cgu[c]);
	}
	mv_grid_dealloc(fl->p);
	mv_grid_dealloc(fl->div);
	mv_grid_dealloc(fl->phi);
	mv_fluid_predict_free(fl);
	mv_grid_free(&fl->g);
	*fl = (mv_fluid){0};
}

double
mv_fluid_time(const mv_fluid *fl)
{
	return fl->t_base + (double)(fl->step - fl->step_base) * fl->dt;
}

/* D u* on the cell rows [r0, r1) into phi (the pressure solve's input)
 * and, where mu2 != 0 (the rotational term), div. */
static void
divergence_rows(mv_fluid *fl, long r0, long r1, double mu2)
{
	long n = fl->g.p.cnt[0];

	mv_grid_div_rows(&fl->g, fl->w, r0, r1, fl->phi);
	if (mu2 != 0)
		for (long q = r0 * n; q < r1 * n; q++)
			fl->div[q] = fl->phi[q];
}

/* After the pressure solve, one sweep over the cell rows, a plane of
 * them at a time (whose rows of phi the components share while in
 * cache): w = u* - (dt/rho) G phi in place on the face rows of each
 * component (every unknown face row is a cell row; in place, no line of a
 * separate u is fetched only to be overwritten), and p += phi - mu2 D u*
 * on the cell rows (one run of cells: p stores the cells only). */
MV_SIMD_CLONES static void
correct(mv_fluid *fl, double mu2)
{
	const mv_grid *g = &fl->g;
	const mv_stag *ps = &g->p;
	const double *phi = fl->phi, *div = fl->div;
	double *p = fl->p, sc = -fl->dt / fl->rho;
	long rows = mv_grid_rows(ps), n = ps->cnt[0], ny = ps->cnt[1];

#pragma omp parallel
	{
		long r0, r1;
		mv_thread_rows(rows, &r0, &r1);
		for (long ra = r0; ra < r1; ra += ny) {
			long rb = ra + ny < r1 ? ra + ny : r1;
			for (int c = 0; c < g->dim; c++)
				mv_grid_grad_add_rows(g, c, phi, sc, ra, rb, fl->w[c]);
			if (mu2 != 0) {
#pragma omp simd
				for (long q = ra * n; q < rb * n; q++)
					p[q] += phi[q] - mu2 * div[q];
			} else {
#pragma omp simd
				for (long q = ra * n; q < rb * n; q++)
					p[q] += phi[q];
			}
		}
	}
}

/* u = u* - (dt/rho) G phi with L_p phi = (rho/dt) D u*; p updated.
 * have_div: the predictor has put D u* in phi already. */
static int
project(mv_fluid *fl, int have_div, mv_err *e)
{
	const mv_grid *g = &fl->g;
	const mv_stag *ps = &g->p;
	double mu2 = fl->visc == MV_VISC_IMPLICIT ? 0.5 * fl->mu : 0;

	if (!have_div)
#pragma omp parallel
	{
		long r0, r1;
		mv_thread_rows(mv_grid_rows(ps), &r0, &r1);
		divergence_rows(fl, r0, r1, mu2);
	}
	if (mv_stokes_solve(g, ps, fl->phi, 0, -fl->dt / fl->rho, e))
		return 1;
	correct(fl, mu2);
	return 0;
}

int
mv_fluid_step(mv_fluid *fl, mv_err *e)
{
	return mv_fluid_step_with(fl, mv_fluid_predict, e);
}

int
mv_fluid_step_with(mv_fluid *fl, int (*predict)(mv_fluid *, int, mv_err *), mv_err *e)
{
	const mv_grid *g = &fl->g;
	int c, any_explicit = fl->convect || fl->visc == MV_VISC_EXPLICIT;
	int fuse_div = fl->visc == MV_VISC_EXPLICIT && !fl->exact;

	if (predict(fl, fuse_div, e))
		return mv_err_prefix(e, "step %ld", fl->step + 1);
	for (c = 0; c < g->dim; c++) {
		if (fl->visc == MV_VISC_IMPLICIT &&
		    mv_stokes_solve(g, &g->u[c], fl->w[c], fl->rho / fl->dt, 0.5 * fl->mu, e))
			return mv_err_prefix(e, "step %ld: velocity %c solve", fl->step + 1, axis_name[c]);
	}
	if (fl->exact ? mv_coupled_solve(fl, e) : project(fl, fuse_div, e))
		return mv_err_prefix(e, "step %ld: pressure solve", fl->step + 1);
	for (c = 0; c < g->dim; c++) {   /* u^{n+1} is in w (0 off the unknowns, as u) */
		double *t = fl->u[c];
		fl->u[c] = fl->w[c], fl->w[c] = t;
	}
	fl->have_old = any_explicit;
	fl->step++;
	return 0;
}

void
mv_fluid_clear_force(mv_fluid *fl)
{
#pragma omp parallel   /* the threads share the stores: one alone does not fill the bandwidth */
	for (int c = 0; c < fl->g.dim; c++) {
		long q0, q1;
		mv_thread_rows(fl->g.u[c].size, &q0, &q1);
		memset(fl->f[c] + q0, 0, (size_t)(q1 - q0) * sizeof *fl->f[c]);
	}
}

/* Sum of squares (NaN propagates) and max |v| (NaN ignored, as fmax
 * does) over the stored points of the thread's share [q0, q1): a vector
 * loop (the guard runs it every step), so the compare, not fmax. */
MV_SIMD_CLONES static void
norms_range(const double *v, long q0, long q1, double *sumsq, double *amax)
{
	double ss = 0, am = 0;

#ifndef __clang__   /* clang cannot vectorize the select and says so (-Wpass-failed) */
#pragma omp simd reduction(+ : ss) reduction(max : am)
#endif
	for (long q = q0; q < q1; q++) {
		double a = fabs(v[q]);
		ss += v[q] * v[q];
		am = a > am ? a : am;
	}
	*sumsq = ss, *amax = am;
}

/* Sum of squares (NaN propagates) and max |v| over the stored points. */
static void
norms(const mv_stag *s, const double *v, double *sumsq, double *amax)
{
	double ss = 0, am = 0;

#pragma omp parallel reduction(+ : ss) reduction(max : am)
	{
		long q0, q1;
		double t_ss, t_am;
		mv_thread_rows(s->size, &q0, &q1);
		norms_range(v, q0, q1, &t_ss, &t_am);
		ss += t_ss, am = fmax(am, t_am);
	}
	*sumsq = ss, *amax = am;
}

/* Tangential velocity the correction -(dt/rho) G_c phi leaves on the
 * walls normal to axis d, extrapolated linearly from the first two
 * layers of c-faces. */
static double
wall_slip(const mv_fluid *fl, int c, int d)
{
	const mv_grid *g = &fl->g;
	const mv_stag *s = &g->u[c], *ps = &g->p;
	double worst = 0, f = fl->dt / (fl->rho * g->h[c]);
	long r, rows = mv_grid_rows(s);

	for (r = 0; r < rows; r++) {
		int i, ijk[3], side;
		mv_grid_row(s, r, &ijk[1], &ijk[2]);   /* the row's j, k; its base index is not needed */
		for (i = s->lo[0]; i < s->lo[0] + s->cnt[0]; i++) {
			ijk[0] = i;
			for (side = 0; side < 2; side++) {
				int at = side ? g->n[d] - 1 : 0, in = side ? g->n[d] - 2 : 1, layer;
				double gr[2];
				if (ijk[d] != at)
					continue;
				for (layer = 0; layer < 2; layer++) {
					int idx[3] = {ijk[0], ijk[1], ijk[2]};
					long pq;
					idx[d] = layer ? in : at;
					pq = idx[0] + idx[1] * ps->st[1] + idx[2] * ps->st[2];
					gr[layer] = fl->phi[pq] - fl->phi[pq + ps->nb[c][1 * ps->m[c] + idx[c]]];
				}
				worst = fmax(worst, f * fabs(1.5 * gr[0] - 0.5 * gr[1]));
			}
		}
	}
	return worst;
}

void
mv_fluid_diag_get(mv_fluid *fl, mv_fluid_diag *d)
{
	const mv_grid *g = &fl->g;
	double vol = 1, ss, am, dummy;
	int c, a;

	*d = (mv_fluid_diag){.t = mv_fluid_time(fl)};
	for (a = 0; a < g->dim; a++)
		vol *= g->h[a];
	for (c = 0; c < g->dim; c++) {
		norms(&g->u[c], fl->u[c], &ss, &am);
		d->ke += 0.5 * fl->rho * vol * ss;
		d->umax = fmax(d->umax, am);
		d->cfl += fl->dt * am / g->h[c];
		for (a = 0; a < g->dim && fl->visc == MV_VISC_IMPLICIT && !fl->exact; a++)
			if (a != c && g->bc[a] != MV_BC_PERIODIC)
				d->slip = fmax(d->slip, wall_slip(fl, c, a));
	}
	mv_grid_div(g, fl->u, fl->div);
	norms(&g->p, fl->div, &dummy, &d->divmax);
}

double
mv_fluid_flux(const mv_fluid *fl, int c, int i)
{
	const mv_grid *g = &fl->g;
	const mv_stag *s = &g->u[c];
	double sum = 0, area = 1;
	long q;
	int a;

	for (a = 0; a < g->dim; a++)
		if (a != c)
			area *= g->h[a];
	for (q = 0; q < s->size; q++) {
		int idx = (int)(q / s->st[c] % s->m[c]);
		if (idx == i)
			sum += fl->u[c][q];
	}
	return sum * area;
}

/* The straightener on component c: only the planes normal to axis within
 * h of at carry it (two or three of them), so only those are visited.
 * L > 0: the axis is periodic with that length. */
static void
straighten(mv_fluid *fl, int c, int axis, double at, double eta, double ref, double L)
{
	const mv_grid *g = &fl->g;
	const mv_stag *s = &g->u[c];
	double h = g->h[axis], *u = fl->u[c], *f = fl->f[c];
	int b = (axis + 1) % 3, e = (axis + 2) % 3, a;

	for (a = s->lo[axis]; a < s->lo[axis] + s->cnt[axis]; a++) {
		double d = mv_grid_coord(g, s, axis, a) - at, w;
		if (L > 0)
			d -= L * floor(d / L + 0.5);
		if (!(fabs(d) < h))
			continue;
		w = eta * 0.5 * (1 + cos(M_PI * d / h));
		for (int ie = s->lo[e]; ie < s->lo[e] + s->cnt[e]; ie++)
			for (int ib = s->lo[b]; ib < s->lo[b] + s->cnt[b]; ib++) {
				long q = a * s->st[axis] + ib * s->st[b] + ie * s->st[e];
				f[q] -= w * (u[q] - ref);
			}
	}
}

void
mv_fluid_straightener(mv_fluid *fl, int axis, double at, double eta, double wbar)
{
	const mv_grid *g = &fl->g;
	const mv_stag *sa = &g->u[axis];
	double h = g->h[axis], L = g->n[axis] * h;
	long q;
	int c, periodic = g->bc[axis] == MV_BC_PERIODIC;

	if (isnan(wbar)) {
		wbar = 0;
		for (q = 0; q < sa->size; q++)
			wbar += fl->u[axis][q];
		wbar /= sa->size;
	}
	fl->f_used = 1;
	for (c = 0; c < g->dim; c++)
		straighten(fl, c, axis, at, eta, c == axis ? wbar : 0, periodic ? L : 0);
}

int
mv_fluid_guard(const mv_fluid *fl, double cfl_max, mv_err *e)
{
	const mv_grid *g = &fl->g;
	double cfl = 0, ss, am[3];
	int c, fast, at[3];

	for (c = 0; c < g->dim; c++) {
		norms(&g->u[c], fl->u[c], &ss, &am[c]);
		if (!isfinite(ss)) {
			mv_grid_absmax(&g->u[c], fl->u[c], at);
			return mv_err_set(e, "step %ld, t = %.9g s: velocity %c is not finite at face (%d, %d, %d)",
			                  fl->step, mv_fluid_time(fl), axis_name[c], at[0], at[1], at[2]);
		}
		cfl += fl->dt * am[c] / g->h[c];
	}
	if (cfl <= cfl_max)
		return 0;
	for (c = 1, fast = 0; c < g->dim; c++)
		if (am[c] / g->h[c] > am[fast] / g->h[fast])
			fast = c;
	mv_grid_absmax(&g->u[fast], fl->u[fast], at);
	return mv_err_set(e, "step %ld, t = %.9g s: CFL %.3g > limit %g (|%c velocity| %.4g cm/s at face (%d, %d, %d))",
	                  fl->step, mv_fluid_time(fl), cfl, cfl_max, axis_name[fast], am[fast], at[0], at[1], at[2]);
}
