/* advect.c: upwind-biased advective-form convection on the MAC grid.
 * Second order overall (the velocity average is), third order in the
 * derivative, and dissipative enough to stay bounded at Re ~ 3000 on
 * coarse grids (the paper's run used upwind PPM in advective form).
 *
 * Per pass of a row one vector loop over all directions, with the Laplacian of the
 * same neighbours (the explicit viscous term) in the same loop: the
 * neighbours come from mv_grid_nbhd and the advecting velocities from
 * padded copies only where an x offset wraps, so no point reads a
 * neighbour table or a parity and every offset is a row constant. */
#include <math.h>

#include "mv.h"

/* The upwind-biased a d u / d x_d at one point from the five values
 * along d, as ih (s cen + |s| dis) for the advecting velocity a = s / 4
 * with ih = scale / 48h (the 1/4 is exact, so it joins ih); u6 = 6 u
 * (shared by the directions) and *s1 = u[-1] + u[+1] (for the Laplacian). */
static inline double
upwind(double um2, double um1, double u6, double up1, double up2, double s, double ih, double *s1)
{
	double cen = (um2 - up2) + 8 * (up1 - um1), dis = (up2 + um2) - 4 * (up1 + um1) + u6;

	*s1 = up1 + um1;
	return ih * (s * cen + fabs(s) * dis);
}

/* One pass over x indices t0 .. t0 + len - 1 of a row of component c,
 * everything indexed by i = t - t0: n the neighbourhood of u_c; the
 * advecting velocity of direction d != c the average of four u_d values,
 * P[d][i] + P[d][i - 1] + R[d][i] + R[d][i - 1] for c = 0 (x - 1 is an
 * offset of the row), P[d][i] + Q[d][i] + P[d][i + 1] + Q[d][i + 1] for
 * d = 0, else P + Q + R + S (rows at y, z offsets), in that order. */
typedef struct {
	mv_nbhd n;
	const double *P[3], *Q[3], *R[3], *S[3];
	double ih[3], ih2[3];   /* mv_advect_coef's */
	int len;
} pass;

#define SUM4(d)                                                             \
	(c == 0    ? P##d[i] + P##d[i - 1] + R##d[i] + R##d[i - 1]                 \
	 : d == 0 ? P##d[i] + Q##d[i] + P##d[i + 1] + Q##d[i + 1]                  \
	          : P##d[i] + Q##d[i] + R##d[i] + S##d[i])

/* The vector loop of points from .. to - 1 of one pass: e = scale
 * (u . grad) u_c + b L u_c, or with lap, e = the first and lap = the
 * second; c, dim and lap's presence are constants where it is called, so
 * it specialises. */
static inline __attribute__((always_inline)) void
pass_loop(const pass *ps, double *e, double *lap, int c, int dim, int from, int to)
{
	/* only the ones the formula of (c, d) reads are set */
#define USED(d, q) ((d) != c && (d) < dim && ((q) == 'P' || ((q) == 'Q' && c != 0) ||  \
	                ((q) == 'R' && (c == 0 || (d) != 0)) || ((q) == 'S' && c != 0 && (d) != 0)))
#define VEL(q, d) (USED(d, #q[0]) ? ps->q[d] : NULL)
	const double *P0 = VEL(P, 0), *Q0 = VEL(Q, 0), *R0 = VEL(R, 0), *S0 = VEL(S, 0);
	const double *P1 = VEL(P, 1), *Q1 = VEL(Q, 1), *R1 = VEL(R, 1), *S1 = VEL(S, 1);
	const double *P2 = VEL(P, 2), *Q2 = VEL(Q, 2), *R2 = VEL(R, 2), *S2 = VEL(S, 2);
#undef VEL
#undef USED
	const double *x = ps->n.x, *y0 = ps->n.y[0], *y1 = ps->n.y[1], *y3 = ps->n.y[3];
	const double *y4 = ps->n.y[4], *z0 = ps->n.z[0], *z1 = ps->n.z[1], *z3 = ps->n.z[3];
	const double *z4 = ps->n.z[4];
	double ih0 = ps->ih[0], ih1 = ps->ih[1], ih2 = ps->ih[2];
	double hx = ps->ih2[0], hy = ps->ih2[1], hz = ps->ih2[2];

#pragma omp simd
	for (int i = from; i < to; i++) {
		double u0 = x[i], u2 = 2 * u0, u6 = 6 * u0, sx, sy, sz = 0, v, l;
		/* the own velocity as 4 u: the same 1/4 as the averages */
		v = upwind(x[i - 2], x[i - 1], u6, x[i + 1], x[i + 2], c == 0 ? 4 * u0 : SUM4(0), ih0, &sx);
		v += upwind(y0[i], y1[i], u6, y3[i], y4[i], c == 1 ? 4 * u0 : SUM4(1), ih1, &sy);
		if (dim == 3)
			v += upwind(z0[i], z1[i], u6, z3[i], z4[i], c == 2 ? 4 * u0 : SUM4(2), ih2, &sz);
		l = hx * (sx - u2) + hy * (sy - u2);
		if (dim == 3)
			l += hz * (sz - u2);
		if (lap)
			lap[i] = l;
		else
			v += l;
		e[i] = v;
	}
}

/* The pass in vector loops with no scalar tail (MV_ROW_SPANS). */
static inline __attribute__((always_inline)) void
pass_spans(const pass *ps, double *e, double *lap, int c, int dim)
{
#define PASS_SPAN(from, to) pass_loop(ps, e, lap, c, dim, from, to)
	MV_ROW_SPANS(ps->len, PASS_SPAN);
#undef PASS_SPAN
}

#define PASS_RUN(lap)                                  \
	do {                                               \
		if (dim == 2 && c == 0)                        \
			pass_spans(ps, e, lap, 0, 2);               \
		else if (dim == 2)                             \
			pass_spans(ps, e, lap, 1, 2);               \
		else if (c == 0)                               \
			pass_spans(ps, e, lap, 0, 3);               \
		else if (c == 1)                               \
			pass_spans(ps, e, lap, 1, 3);               \
		else                                           \
			pass_spans(ps, e, lap, 2, 3);               \
	} while (0)

MV_SIMD_CLONES static void
pass_run(const pass *ps, double *e, double *lap, int c, int dim)
{
	if (lap)
		PASS_RUN(lap);
	else
		PASS_RUN((double *)NULL);
}

/* The advecting velocities of direction d != c at the points of the pass
 * (ijk: the row's indices), from buf[0] and buf[1] where copies are due. */
static void
velocity_rows(const mv_grid *g, double *const *u, int c, int d, const int *ijk, int t0,
              double (*buf)[MV_ROW_PAD], pass *ps)
{
	const mv_stag *sd = &g->u[d];
	const double *ad = u[d] + ijk[1] * sd->st[1] + ijk[2] * sd->st[2];
	long o1 = c ? sd->nb[c][1 * sd->m[c] + ijk[c]] : 0;   /* -1 along c */
	long o2 = d ? sd->nb[d][3 * sd->m[d] + ijk[d]] : 0;   /* +1 along d */

	if (c == 0) {   /* ad[t] + ad[t - 1] + ad[t + o2] + ad[t - 1 + o2] */
		ps->P[d] = mv_grid_row_x(sd, ad, t0, ps->len, -1, 0, buf[0]);
		ps->R[d] = mv_grid_row_x(sd, ad + o2, t0, ps->len, -1, 0, buf[1]);
	} else if (d == 0) {   /* ad[t] + ad[t + o1] + ad[t + 1] + ad[t + o1 + 1] */
		ps->P[d] = mv_grid_row_x(sd, ad, t0, ps->len, 0, 1, buf[0]);
		ps->Q[d] = mv_grid_row_x(sd, ad + o1, t0, ps->len, 0, 1, buf[1]);
	} else {   /* offsets along y, z only: the rows themselves */
		ps->P[d] = ad + t0, ps->Q[d] = ad + o1 + t0;
		ps->R[d] = ad + o2 + t0, ps->S[d] = ad + o1 + o2 + t0;
	}
}

void
mv_advect_coef_init(const mv_grid *g, double scale, double b, mv_advect_coef *co)
{
	int d;

	for (d = 0; d < 3; d++) {   /* h = 1 on an unused axis */
		co->ih[d] = scale / (48 * g->h[d]);
		co->ih2[d] = b / (g->h[d] * g->h[d]);
	}
}

void
mv_advect_pass(const mv_grid *g, double *const *u, const mv_advect_coef *co, int c, int j, int k,
               int t0, int len, double *e, double *lap)
{
	const mv_stag *s = &g->u[c];
	double nbuf[MV_NBHD_BUFS][MV_ROW_PAD], vbuf[4][MV_ROW_PAD];
	int d, nb = 0, ijk[3] = {0, j, k};
	pass ps;

	for (d = 0; d < 3; d++)
		ps.ih[d] = co->ih[d], ps.ih2[d] = co->ih2[d];
	ps.len = len;
	mv_grid_nbhd(g, s, u[c], j, k, t0, len, 2, nbuf, &ps.n);
	for (d = 0; d < g->dim; d++)
		if (d != c) {
			velocity_rows(g, u, c, d, ijk, t0, vbuf + nb, &ps);
			nb += 2;
		}
	pass_run(&ps, e, lap, c, g->dim);
}

void
mv_advect(const mv_grid *g, double *const *u, double scale, double *const *out)
{
	mv_advect_coef co;
	int c;

	mv_advect_coef_init(g, scale, 0, &co);
	for (c = 0; c < g->dim; c++) {
		const mv_stag *s = &g->u[c];
		int end = s->lo[0] + s->cnt[0];
		MV_GRID_FOR_ROWS (s, j, k)
			for (int t0 = s->lo[0]; t0 < end; t0 += MV_ROW_CHUNK)
				mv_advect_pass(g, u, &co, c, j, k, t0, end - t0 < MV_ROW_CHUNK ? end - t0 : MV_ROW_CHUNK,
				               out[c] + j * s->st[1] + k * s->st[2] + t0, NULL);
	}
}
