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

/* The transform's shape for mv_fft_r2r and mv_fft_rc_*: the slowest
 * axis first; *off: the first unknown's offset. */
static void
shape(const mv_grid *g, const mv_stag *s, int forward, int *n, long *stride, int *kind, long *off)
{
	*off = 0;
	for (int a = 0; a < g->dim; a++) {
		int d = g->dim - 1 - a;
		n[a] = s->cnt[d];
		stride[a] = s->st[d];
		kind[a] = forward ? s->kf[d] : s->kb[d];
		*off += s->lo[d] * s->st[d];
	}
}

int
mv_stokes_transform(const mv_grid *g, const mv_stag *s, double *x, int forward, mv_err *e)
{
	int n[3], kind[3];
	long stride[3], off;

	shape(g, s, forward, n, stride, kind, &off);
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

/* x = x scale / (a - b lam) on the complex coefficients of the planes
 * k = k0 .. k1 - 1 of the slowest (periodic) axis: m points a plane, re
 * and im; 0 where that is 0. */
MV_SIMD_CLONES static void
scale_planes(const mv_grid *g, const mv_stag *s, double *c, double a, double b, long k0, long k1)
{
	const double *l0 = s->lam[0], *l1 = g->dim == 3 ? s->lam[1] : NULL, *lz = s->lam[g->dim - 1];
	double scale = 1 / s->norm;
	long nx = s->cnt[0], ny = g->dim == 3 ? s->cnt[1] : 1;

	for (long k = k0; k < k1; k++)
		for (long j = 0; j < ny; j++) {
			double lk = lz[k] + (l1 ? l1[j] : 0), *row = c + 2 * (k * ny + j) * nx;
#pragma omp simd
			for (long i = 0; i < 2 * nx; i++) {
				double den = a - b * (l0[i / 2] + lk);
				row[i] = den != 0 ? row[i] * scale / den : 0;
			}
		}
}

/* mv_stokes_solve where the slowest axis is periodic, in complex form
 * (mv_fft_rc_forward): the same diagonal, FFTW's faster r2c. */
static int
solve_complex(const mv_grid *g, const mv_stag *s, double *x, double a, double b, mv_err *e)
{
	int n[3], kind[3];
	long stride[3], off;
	double *c;

	shape(g, s, 1, n, stride, kind, &off);
	if (!(c = mv_fft_rc_forward(g->dim, n, stride, kind, x + off, e)))
		return 1;
#pragma omp parallel
	{
		long k0, k1;
		mv_thread_rows(n[0] / 2 + 1, &k0, &k1);
		scale_planes(g, s, c, a, b, k0, k1);
	}
	shape(g, s, 0, n, stride, kind, &off);
	return mv_fft_rc_backward(g->dim, n, stride, kind, x + off, e);
}

int
mv_stokes_solve(const mv_grid *g, const mv_stag *s, double *x, double a, double b, mv_err *e)
{
	if (g->dim >= 2 && s->kf[g->dim - 1] == MV_FFT_R2HC)
		return solve_complex(g, s, x, a, b, e);
	if (mv_stokes_transform(g, s, x, 1, e))
		return 1;
	MV_GRID_FOR_ROWS (s, j, k)
		scale_row(g, s, x, a, b, j, k);
	return mv_stokes_transform(g, s, x, 0, e);
}
