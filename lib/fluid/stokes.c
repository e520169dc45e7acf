/* stokes.c: Helmholtz and Poisson solves by separable r2r transforms.
 *
 * With T the product of the per-axis transforms of s, T L T^-1 is
 * diagonal with entries sum_d lam_d[k_d]; so y = T^-1 diag(1 / (a - b
 * sum lam)) T x, T^-1 being the backward kinds divided by s->norm. */
#include "base/err.h"
#include "base/fft.h"
#include "fluid/grid.h"
#include "fluid/grid_rows.h"
#include "base/simd.h"
#include "fluid/stokes.h"

int
mv_stokes_transform(const mv_grid *g, const mv_stag *s, double *x, int forward, mv_err *e)
{
	int n[3], kind[3], a;
	long stride[3], off = 0;

	for (a = 0; a < g->dim; a++) {
		int d = g->dim - 1 - a;   /* slowest axis first */
		n[a] = s->cnt[d];
		stride[a] = s->st[d];
		kind[a] = forward ? s->kf[d] : s->kb[d];
		off += s->lo[d] * s->st[d];
	}
	return mv_fft_r2r(g->dim, n, stride, kind, x + off, e);
}

/* x = x scale / (a - b lam) on one row (j, k) of s, 0 where that is 0. */
MV_SIMD_CLONES static void
scale_row(const mv_grid *g, const mv_stag *s, double *x, double a, double b, int j, int k)
{
	const double *l0 = s->lam[0];
	double scale = 1 / s->norm, l1 = s->lam[1][j - s->lo[1]];
	double l2 = g->dim == 3 ? s->lam[2][k - s->lo[2]] : 0;
	double *xr = x + j * s->st[1] + k * s->st[2] + s->lo[0];

#pragma omp simd
	for (int i = 0; i < s->cnt[0]; i++) {
		double den = a - b * (l0[i] + l1 + l2);
		xr[i] = den != 0 ? xr[i] * scale / den : 0;
	}
}

int
mv_stokes_solve(const mv_grid *g, const mv_stag *s, double *x, double a, double b, mv_err *e)
{
	if (mv_stokes_transform(g, s, x, 1, e))
		return 1;
	MV_GRID_FOR_ROWS (s, j, k)
		scale_row(g, s, x, a, b, j, k);
	return mv_stokes_transform(g, s, x, 0, e);
}
