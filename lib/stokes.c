/* stokes.c: Helmholtz and Poisson solves by separable r2r transforms.
 *
 * With T the product of the per-axis transforms of s, T L T^-1 is
 * diagonal with entries sum_d lam_d[k_d]; so y = T^-1 diag(1 / (a - b
 * sum lam)) T x, T^-1 being the backward kinds divided by s->norm. */
#include "mv.h"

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

int
mv_stokes_solve(const mv_grid *g, const mv_stag *s, double *x, double a, double b, mv_err *e)
{
	double scale = 1 / s->norm;
	int three = g->dim == 3;

	if (mv_stokes_transform(g, s, x, 1, e))
		return 1;
	MV_GRID_FOR (s, q, i, j, k) {
		double lam = s->lam[0][i - s->lo[0]] + s->lam[1][j - s->lo[1]] + (three ? s->lam[2][k - s->lo[2]] : 0);
		double den = a - b * lam;
		x[q] = den != 0 ? x[q] * scale / den : 0;
	}
	return mv_stokes_transform(g, s, x, 0, e);
}
