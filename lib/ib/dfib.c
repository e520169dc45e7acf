/* dfib.c: the divergence-free interpolation and spreading of dfib.h.
 *
 * On a doubly periodic 2D grid every staggering stores n_x x n_y points,
 * x fastest, with the same periodic transform and eigenvalues, so node
 * fields live in arrays of the cell-centre layout and (-L)^-1 is the
 * project's fast Poisson solve on it (stokes.h; its zero mode set to 0).
 * Face (i, j) of u sits at (i, j + 1/2) h, of v at (i + 1/2, j) h, node
 * (i, j) at (i, j) h: C u at node (i, j) = (v[i, j] - v[i-1, j]) / h_x -
 * (u[i, j] - u[i, j-1]) / h_y, and R psi = ((psi[i, j+1] - psi[i, j]) / h_y,
 * -(psi[i+1, j] - psi[i, j]) / h_x) at faces (i, j). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ib/dfib.h"
#include "base/err.h"
#include "fluid/grid.h"
#include "ib/kernel.h"
#include "fluid/stokes.h"

#define MAXW MV_KERNEL_MAXW

int
mv_dfib_init(mv_dfib *df, const mv_grid *g, int kind, mv_err *e)
{
	int d;

	*df = (mv_dfib){.g = g, .kind = kind};
	if (kind < 0 || kind >= MV_NKERNELS)
		return mv_err_set(e, "interpolation divfree: unknown kernel %d", kind);
	if (g->dim != 2)
		return mv_err_set(e, "interpolation divfree: 2D only (the grid is %dD)", g->dim);
	df->sup = mv_kernel_support(kind);
	for (d = 0; d < 2; d++) {
		if (g->bc[d] != MV_BC_PERIODIC)
			return mv_err_set(e, "interpolation divfree: needs both axes periodic (axis %c has "
			                  "walls)", "xy"[d]);
		if (g->n[d] < df->sup)
			return mv_err_set(e, "interpolation divfree: %d cells along %c, the %s kernel "
			                  "needs %d", g->n[d], "xy"[d], mv_kernel_name(kind), df->sup);
	}
	df->psi = mv_grid_alloc(&g->p), df->work = mv_grid_alloc(&g->p);
	if (!df->psi || !df->work)
		return mv_err_set(e, "interpolation divfree: out of memory");
	return 0;
}

void
mv_dfib_free(mv_dfib *df)
{
	free(df->first), free(df->w), free(df->dw);
	mv_grid_dealloc(df->psi), mv_grid_dealloc(df->work);
	*df = (mv_dfib){0};
}

static int
reserve(mv_dfib *df, long np, mv_err *e)
{
	void *a, *b, *c;
	size_t slots = 2 * (size_t)np + 1;

	if (np <= df->cap)
		return 0;
	a = realloc(df->first, slots * sizeof *df->first);
	if (a)
		df->first = a;
	b = realloc(df->w, slots * MAXW * sizeof *df->w);
	if (b)
		df->w = b;
	c = realloc(df->dw, slots * MAXW * sizeof *df->dw);
	if (c)
		df->dw = c;
	if (!a || !b || !c)
		return mv_err_set(e, "interpolation divfree: out of memory for %ld points", np);
	df->cap = np;
	return 0;
}

int
mv_dfib_prepare(mv_dfib *df, long np, const double *X, mv_err *e)
{
	const mv_grid *g = df->g;
	long p;
	int d;

	if (reserve(df, np, e))
		return 1;
	df->np = np;
	for (p = 0; p < np; p++)
		for (d = 0; d < 2; d++) {
			double v = X[3 * p + d], s;
			long at = 2 * p + d, first;
			if (!isfinite(v))
				return mv_err_set(e, "point %ld: coordinate %c is not finite", p, "xy"[d]);
			s = (mv_grid_wrap(g, d, v) - g->lo[d]) / g->h[d];
			mv_kernel_dweights(df->kind, s, &first, df->w + at * MAXW, df->dw + at * MAXW);
			df->first[at] = (int)((first % g->n[d] + g->n[d]) % g->n[d]);
		}
	return 0;
}

/* Index of the node first + a along an axis of n nodes (first < n, a < n). */
static inline int
node(int first, int a, int n)
{
	return first + a < n ? first + a : first + a - n;
}

void
mv_dfib_vorticity(const mv_grid *g, double *const *u, double *omega)
{
	int nx = g->n[0], ny = g->n[1];
	double hx = g->h[0], hy = g->h[1];

#pragma omp parallel for schedule(static)
	for (int j = 0; j < ny; j++) {
		const double *u0 = u[0] + (long)j * nx, *u0s = u[0] + (long)(j ? j - 1 : ny - 1) * nx;
		const double *v = u[1] + (long)j * nx;
		for (int i = 0; i < nx; i++)
			omega[(long)j * nx + i] = (v[i] - v[i ? i - 1 : nx - 1]) / hx - (u0[i] - u0s[i]) / hy;
	}
}

void
mv_dfib_curl_add(const mv_grid *g, const double *psi, double *const *u)
{
	int nx = g->n[0], ny = g->n[1];
	double hx = g->h[0], hy = g->h[1];

#pragma omp parallel for schedule(static)
	for (int j = 0; j < ny; j++) {
		const double *row = psi + (long)j * nx, *up = psi + (long)(j + 1 < ny ? j + 1 : 0) * nx;
		double *u0 = u[0] + (long)j * nx, *v = u[1] + (long)j * nx;
		for (int i = 0; i < nx; i++) {
			u0[i] += (up[i] - row[i]) / hy;
			v[i] -= (row[i + 1 < nx ? i + 1 : 0] - row[i]) / hx;
		}
	}
}

int
mv_dfib_potential(mv_dfib *df, double *const *u, mv_err *e)
{
	const mv_grid *g = df->g;
	long q, size = (long)g->n[0] * g->n[1];

	for (int c = 0; c < 2; c++) {
		double sum = 0;
		for (q = 0; q < size; q++)
			sum += u[c][q];
		df->mean[c] = sum / (double)size;
	}
	mv_dfib_vorticity(g, u, df->psi);
	return mv_stokes_solve(g, &g->p, df->psi, 0, 1, e) ? mv_err_prefix(e, "interpolation divfree") : 0;
}

void
mv_dfib_interp(const mv_dfib *df, double *U)
{
	const mv_grid *g = df->g;
	const double *psi = df->psi;
	int nx = g->n[0], ny = g->n[1], sup = df->sup;
	double hx = g->h[0], hy = g->h[1], m0 = df->mean[0], m1 = df->mean[1];

#pragma omp parallel for schedule(static)
	for (long p = 0; p < df->np; p++) {
		const double *wx = df->w + 2 * p * MAXW, *wy = wx + MAXW;
		const double *dwx = df->dw + 2 * p * MAXW, *dwy = dwx + MAXW;
		int fx = df->first[2 * p], fy = df->first[2 * p + 1];
		double psi_x = 0, psi_y = 0;   /* d Psi / d s_x, d Psi / d s_y */
		for (int b = 0; b < sup; b++) {
			const double *row = psi + (long)node(fy, b, ny) * nx;
			double part = 0, dpart = 0;
			for (int a = 0; a < sup; a++) {
				double v = row[node(fx, a, nx)];
				part += wx[a] * v, dpart += dwx[a] * v;
			}
			psi_y += dwy[b] * part, psi_x += wy[b] * dpart;
		}
		U[3 * p] = m0 + psi_y / hy;
		U[3 * p + 1] = m1 - psi_x / hx;
	}
}

int
mv_dfib_spread(mv_dfib *df, const double *F, double *const *f, mv_err *e)
{
	const mv_grid *g = df->g;
	double *q = df->work, hx = g->h[0], hy = g->h[1], cell = hx * hy, total[2] = {0, 0};
	int nx = g->n[0], ny = g->n[1], sup = df->sup;
	long size = (long)nx * ny, p, i;

	memset(q, 0, (size_t)size * sizeof *q);
	/* serial: a fixed sum order, the same result on any thread count */
	for (p = 0; p < df->np; p++) {
		const double *wx = df->w + 2 * p * MAXW, *wy = wx + MAXW;
		const double *dwx = df->dw + 2 * p * MAXW, *dwy = dwx + MAXW;
		int fx = df->first[2 * p], fy = df->first[2 * p + 1];
		double Fx = F[3 * p] / (hy * cell), Fy = F[3 * p + 1] / (hx * cell);
		total[0] += F[3 * p], total[1] += F[3 * p + 1];
		for (int b = 0; b < sup; b++) {
			double *row = q + (long)node(fy, b, ny) * nx;
			for (int a = 0; a < sup; a++)
				row[node(fx, a, nx)] += Fx * wx[a] * dwy[b] - Fy * dwx[a] * wy[b];
		}
	}
	if (mv_stokes_solve(g, &g->p, q, 0, 1, e))
		return mv_err_prefix(e, "interpolation divfree");
	mv_dfib_curl_add(g, q, f);
	for (int c = 0; c < 2; c++)
		for (i = 0; i < size; i++)
			f[c][i] += total[c] / (cell * (double)size);
	return 0;
}
