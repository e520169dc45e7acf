/* flows.c: Taylor-Green and shear-layer fields sampled on the MAC grid. */
#include <math.h>

#include "fluid/flows.h"
#include "fluid/grid.h"

/* Calls fn(x, comp) for every stored point of every component; stores. */
typedef double field_fn(const double *x, int c, const double *par);

static void
sample(const mv_grid *g, field_fn *fn, const double *par, double *const *out)
{
	int c;

	for (c = 0; c < g->dim; c++) {
		const mv_stag *s = &g->u[c];
		long q;
#pragma omp parallel for schedule(static)
		for (q = 0; q < s->size; q++) {
			int ijk[3] = {(int)(q % s->m[0]), (int)(q / s->st[1] % s->m[1]), (int)(q / s->st[2])}, d;
			double x[3] = {0, 0, 0};
			for (d = 0; d < g->dim; d++)
				x[d] = mv_grid_coord(g, s, d, ijk[d]);
			out[c][q] = fn(x, c, par);
		}
	}
}

/* par: a, b, U, k, decay */
static double
tg(const double *x, int c, const double *par)
{
	int a = (int)par[0], b = (int)par[1];
	double U = par[2] * par[4], k = par[3];

	if (c == a)
		return -U * cos(k * x[a]) * sin(k * x[b]);
	if (c == b)
		return U * sin(k * x[a]) * cos(k * x[b]);
	return 0;
}

void
mv_flow_taylor_green(const mv_grid *g, int a, int b, double U, double k, double nu, double t,
                     double *const *out)
{
	double par[5] = {a, b, U, k, exp(-2 * nu * k * k * t)};

	sample(g, tg, par, out);
}

double
mv_flow_taylor_green_error(const mv_grid *g, int a, int b, double U, double k, double nu, double t,
                           double *const *u)
{
	double par[5] = {a, b, U, k, exp(-2 * nu * k * k * t)}, worst = 0;
	int c;

	for (c = 0; c < g->dim; c++) {
		const mv_stag *s = &g->u[c];
		long q;
#pragma omp parallel for schedule(static) reduction(max : worst)
		for (q = 0; q < s->size; q++) {
			int ijk[3] = {(int)(q % s->m[0]), (int)(q / s->st[1] % s->m[1]), (int)(q / s->st[2])}, d;
			double x[3] = {0, 0, 0};
			for (d = 0; d < g->dim; d++)
				x[d] = mv_grid_coord(g, s, d, ijk[d]);
			worst = fmax(worst, fabs(u[c][q] - tg(x, c, par)));
		}
	}
	return worst;
}

/* par: a, b, U, delta, eps, L, lo_a, lo_b */
static double
shear(const double *x, int c, const double *par)
{
	int a = (int)par[0], b = (int)par[1];
	double U = par[2], L = par[5], xa = x[a] - par[6], yb = x[b] - par[7];

	if (c == a)
		return U * (yb <= L / 2 ? tanh((yb - L / 4) / par[3]) : tanh((3 * L / 4 - yb) / par[3]));
	if (c == b)
		return par[4] * U * sin(2 * M_PI * xa / L);
	return 0;
}

void
mv_flow_shear_layer(const mv_grid *g, int a, int b, double U, double delta, double eps,
                    double *const *out)
{
	double par[8] = {a, b, U, delta, eps, g->n[a] * g->h[a], g->lo[a], g->lo[b]};

	sample(g, shear, par, out);
}
