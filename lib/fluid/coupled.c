/* coupled.c: PCG on the pressure Schur complement (coupled.h). */
#include <math.h>
#include <string.h>

#include "fluid/coupled.h"
#include "base/err.h"
#include "fluid/fluid.h"
#include "fluid/grid.h"
#include "fluid/stokes.h"

static double
dot(const mv_stag *s, const double *a, const double *b)
{
	double sum = 0;
	long q;

#pragma omp parallel for schedule(static) reduction(+ : sum)
	for (q = 0; q < s->size; q++)
		sum += a[q] * b[q];
	return sum;
}

static double
absmax(const mv_stag *s, const double *a)
{
	double m = 0;
	long q;

#pragma omp parallel for schedule(static) reduction(max : m)
	for (q = 0; q < s->size; q++)
		m = fmax(m, fabs(a[q]));
	return m;
}

/* y = a x + b y over the pressure cells. */
static void
axpby(const mv_stag *s, double a, const double *x, double b, double *y)
{
	long q;

#pragma omp parallel for schedule(static)
	for (q = 0; q < s->size; q++)
		y[q] = a * x[q] + b * y[q];
}

/* z = M^-1 r = -(rho/dt) L_p^-1 r + (mu/2) r. */
static int
precondition(mv_fluid *fl, const double *r, double *z, mv_err *e)
{
	const mv_stag *ps = &fl->g.p;

	memcpy(z, r, (size_t)ps->size * sizeof *z);
	if (mv_stokes_solve(&fl->g, ps, z, 0, -1, e))
		return 1;
	axpby(ps, 0.5 * fl->mu, r, -fl->rho / fl->dt, z);
	return 0;
}

/* td = T d = -D A^-1 G d; aw[c] = A^-1 G_c d. */
static int
apply_t(mv_fluid *fl, const double *d, double *const *aw, double *td, mv_err *e)
{
	const mv_grid *g = &fl->g;
	int c;

	for (c = 0; c < g->dim; c++) {
		memset(aw[c], 0, (size_t)g->u[c].size * sizeof *aw[c]);
		mv_grid_grad_add(g, c, d, 1, aw[c]);
		if (mv_stokes_solve(g, &g->u[c], aw[c], fl->rho / fl->dt, 0.5 * fl->mu, e))
			return 1;
	}
	mv_grid_div(g, aw, td);
	axpby(&g->p, 0, td, -1, td);
	return 0;
}

int
mv_coupled_solve(mv_fluid *fl, mv_err *e)
{
	const mv_grid *g = &fl->g;
	const mv_stag *ps = &g->p;
	double *x = fl->phi, *r = fl->div, *z = fl->cgp[0], *d = fl->cgp[1], *td = fl->cgp[2];
	double *aw[3] = {fl->cgu[0], fl->cgu[1], fl->cgu[2]}, *acc[3] = {fl->cgu[3], fl->cgu[4], fl->cgu[5]};
	double rz, tol = 0, res = 0;
	int c, it;

	for (c = 0; c < g->dim; c++) {
		tol += absmax(&g->u[c], fl->w[c]) / g->h[c];
		memset(acc[c], 0, (size_t)g->u[c].size * sizeof *acc[c]);
	}
	tol *= 1e-12;
	memset(x, 0, (size_t)ps->size * sizeof *x);
	mv_grid_div(g, fl->w, r);
	axpby(ps, 0, r, -1, r);   /* r = b = -D u* */
	if (precondition(fl, r, z, e))
		return 1;
	memcpy(d, z, (size_t)ps->size * sizeof *d);
	rz = dot(ps, r, z);
	for (it = 1; it <= MV_COUPLED_MAXIT && (res = absmax(ps, r)) > tol; it++) {
		double alpha, rz_new;
		if (apply_t(fl, d, aw, td, e))
			return 1;
		alpha = rz / dot(ps, d, td);
		axpby(ps, alpha, d, 1, x);
		axpby(ps, -alpha, td, 1, r);
		for (c = 0; c < g->dim; c++) {
			const mv_stag *s = &g->u[c];
			double *a = acc[c], *w = aw[c];
			long q;
#pragma omp parallel for schedule(static)
			for (q = 0; q < s->size; q++)
				a[q] += alpha * w[q];
		}
		if (precondition(fl, r, z, e))
			return 1;
		rz_new = dot(ps, r, z);
		axpby(ps, 1, z, rz_new / rz, d);
		rz = rz_new;
	}
	fl->cg_iters = it - 1;
	res = absmax(ps, r);
	if (res > tol)
		return mv_err_set(e, "coupled Stokes CG: no convergence in %d iterations, max |div u| %.3g > %.3g",
		                  MV_COUPLED_MAXIT, res, tol);
	for (c = 0; c < g->dim; c++) {
		const mv_stag *s = &g->u[c];
		double *w = fl->w[c], *a = acc[c];
		long q;
#pragma omp parallel for schedule(static)
		for (q = 0; q < s->size; q++)
			w[q] -= a[q];
	}
	axpby(ps, 1, x, 1, fl->p);
	return 0;
}
