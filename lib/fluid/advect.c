/* advect.c: upwind-biased advective-form convection on the MAC grid.
 * Second order overall (the velocity average is), third order in the
 * derivative, and dissipative enough to stay bounded at Re ~ 3000 on
 * coarse grids (the paper's run used upwind PPM in advective form).
 *
 * One vector loop over all directions for the rows of a band at a plane,
 * with the Laplacian of the same neighbours (the explicit viscous term)
 * in the same loop: the neighbours and the advecting velocities come from
 * the ring's padded planes (advect.h), so no point reads a neighbour
 * table or a parity and every offset is a constant of the loop; the
 * ghost columns between rows are computed too and not used. */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fluid/advect.h"
#include "fluid/advect_ring.h"
#include "fluid/grid.h"
#include "fluid/grid_rows.h"
#include "base/simd.h"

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

/* That average for direction d != c from its rows p, q, r, s, in the
 * order above. */
static inline __attribute__((always_inline)) double
avg4(int c, int d, const double *p, const double *q, const double *r, const double *s, int i)
{
	if (c == 0)
		return p[i] + p[i - 1] + r[i] + r[i - 1];
	if (d == 0)
		return p[i] + q[i] + p[i + 1] + q[i + 1];
	return p[i] + q[i] + r[i] + s[i];
}

/* The rows of u_d that avg4 reads for component c (the others NULL, so
 * no specialised loop loads them). */
typedef struct {
	const double *p, *q, *r, *s;
} avg_rows;

static inline __attribute__((always_inline)) avg_rows
avg_rows_of(const pass *ps, int c, int d, int dim)
{
	int on = d != c && d < dim;

	return (avg_rows){.p = on ? ps->P[d] : NULL,
	                  .q = on && c != 0 ? ps->Q[d] : NULL,
	                  .r = on && (c == 0 || d != 0) ? ps->R[d] : NULL,
	                  .s = on && c != 0 && d != 0 ? ps->S[d] : NULL};
}

/* The vector loop of points from .. to - 1 of one pass: e = scale
 * (u . grad) u_c + b L u_c, or with lap, e = the first and lap = the
 * second; c, dim and lap's presence are constants where it is called, so
 * it specialises. */
static inline __attribute__((always_inline)) void
pass_loop(const pass *ps, double *e, double *lap, int c, int dim, int from, int to)
{
	avg_rows a0 = avg_rows_of(ps, c, 0, dim), a1 = avg_rows_of(ps, c, 1, dim);
	avg_rows a2 = avg_rows_of(ps, c, 2, dim);
	const double *x = ps->n.x, *y0 = ps->n.y[0], *y1 = ps->n.y[1], *y3 = ps->n.y[3];
	const double *y4 = ps->n.y[4], *z0 = ps->n.z[0], *z1 = ps->n.z[1], *z3 = ps->n.z[3];
	const double *z4 = ps->n.z[4];
	double ih0 = ps->ih[0], ih1 = ps->ih[1], ih2 = ps->ih[2];
	double hx = ps->ih2[0], hy = ps->ih2[1], hz = ps->ih2[2];

#pragma omp simd
	for (int i = from; i < to; i++) {
		double u0 = x[i], u2 = 2 * u0, u6 = 6 * u0, sx, sy, sz = 0, v, l;
		/* the own velocity as 4 u: the same 1/4 as the averages */
		v = upwind(x[i - 2], x[i - 1], u6, x[i + 1], x[i + 2], c == 0 ? 4 * u0 : avg4(c, 0, a0.p, a0.q, a0.r, a0.s, i), ih0, &sx);
		v += upwind(y0[i], y1[i], u6, y3[i], y4[i], c == 1 ? 4 * u0 : avg4(c, 1, a1.p, a1.q, a1.r, a1.s, i), ih1, &sy);
		if (dim == 3)
			v += upwind(z0[i], z1[i], u6, z3[i], z4[i], c == 2 ? 4 * u0 : avg4(c, 2, a2.p, a2.q, a2.r, a2.s, i), ih2, &sz);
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

/* The pass in vector loops with no scalar tail (mv_row_spans). */
static inline __attribute__((always_inline)) void
pass_spans(const pass *ps, double *e, double *lap, int c, int dim)
{
	int from[2], to[2], n = mv_row_spans(ps->len, from, to);

	for (int s = 0; s < n; s++)
		pass_loop(ps, e, lap, c, dim, from[s], to[s]);
}

/* pass_spans with c, dim and whether lap is given made constants: one
 * specialised loop per case. */
static inline __attribute__((always_inline)) void
pass_cases(const pass *ps, double *e, double *lap, int c, int dim)
{
	if (dim == 2 && c == 0)
		pass_spans(ps, e, lap, 0, 2);
	else if (dim == 2)
		pass_spans(ps, e, lap, 1, 2);
	else if (c == 0)
		pass_spans(ps, e, lap, 0, 3);
	else if (c == 1)
		pass_spans(ps, e, lap, 1, 3);
	else
		pass_spans(ps, e, lap, 2, 3);
}

MV_SIMD_CLONES static void
pass_run(const pass *ps, double *e, double *lap, int c, int dim)
{
	if (lap)
		pass_cases(ps, e, lap, c, dim);
	else
		pass_cases(ps, e, NULL, c, dim);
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

int
mv_advect_ring_stride(const mv_grid *g)
{
	int c, m = 0;

	for (c = 0; c < g->dim; c++)
		m = g->u[c].m[0] > m ? g->u[c].m[0] : m;
	return m + 4;
}

long
mv_advect_ring_doubles(const mv_grid *g, int band)
{
	return (long)g->dim * (g->dim == 3 ? 5 : 1) * (band + 4) * mv_advect_ring_stride(g);
}

void
mv_advect_ring_init(mv_advect_ring *ring, const mv_grid *g, int band, double *mem)
{
	int c, o;

	*ring = (mv_advect_ring){.stride = mv_advect_ring_stride(g), .planes = g->dim == 3 ? 5 : 1, .j0 = -1};
	for (c = 0; c < g->dim; c++)
		for (o = 0; o < ring->planes; o++) {
			ring->slot[c][o] = mem + (long)(c * ring->planes + o) * (band + 4) * ring->stride;
			ring->at[c][o] = INT_MIN;
		}
}

/* Which slot holds plane kk (planes k - 2 .. k + 2 take the five in turn). */
static int
ring_slot(const mv_advect_ring *ring, int kk)
{
	return ((kk % ring->planes) + ring->planes) % ring->planes;
}

/* The slot of plane kk of component c (as loaded). */
static double *
ring_plane(const mv_advect_ring *ring, int c, int kk)
{
	return ring->slot[c][ring_slot(ring, kk)];
}

/* dst[t + 2] = sg u(t) for t = -2 .. m + 1 of the x row src of s: the
 * stored points, then the four x ghosts of the tables (sg = +-1, so the
 * products are exact and the order of the factors does not matter). */
static inline void
ring_row(const mv_stag *s, const double *src, double sg, double *dst)
{
	int m = s->m[0], t;

	if (sg == 1)
		memcpy(dst + 2, src, (size_t)m * sizeof *dst);
	else
		for (t = 0; t < m; t++)
			dst[t + 2] = sg * src[t];
	dst[0] = sg * s->gx_sg[0] * src[s->gx_at[0]];   /* ghosts -2, -1, m, m + 1 */
	dst[1] = sg * s->gx_sg[1] * src[s->gx_at[1]];
	dst[m + 2] = sg * s->gx_sg[2] * src[s->gx_at[2]];
	dst[m + 3] = sg * s->gx_sg[3] * src[s->gx_at[3]];
}

/* Copies plane kk of u_c's rows j0 - 2 .. j1 + 1 into its slot: stored
 * rows and planes as they are, beyond them the ghosts the tables give,
 * with their parities. */
static void
ring_fill(mv_advect_ring *ring, const mv_grid *g, const double *uc, int c, int kk)
{
	const mv_stag *s = &g->u[c];
	double *dst = ring_plane(ring, c, kk), sz = 1;
	int pz = 0, r, rows = ring->j1 - ring->j0 + 4;

	if (g->dim == 3)
		mv_grid_ghost(s, 2, kk, &pz, &sz);
	for (r = 0; r < rows; r++, dst += ring->stride) {
		int py = ring->j0 - 2 + r;
		double sy = 1;
		if (py < 0 || py >= s->m[1])
			mv_grid_ghost(s, 1, py, &py, &sy);
		ring_row(s, uc + py * s->st[1] + pz * s->st[2], sy * sz, dst);
	}
}

void
mv_advect_ring_load(mv_advect_ring *ring, const mv_grid *g, double *const *u, int j0, int j1, int k)
{
	int c, o, lo = ring->planes == 5 ? -2 : 0, hi = -lo;

	if (j0 != ring->j0 || j1 != ring->j1) {
		ring->j0 = j0, ring->j1 = j1;
		for (c = 0; c < g->dim; c++)
			for (o = 0; o < ring->planes; o++)
				ring->at[c][o] = INT_MIN;
	}
	for (c = 0; c < g->dim; c++)
		for (o = lo; o <= hi; o++) {
			int kk = k + o, *at = &ring->at[c][ring_slot(ring, kk)];
			if (*at != kk) {
				ring_fill(ring, g, u[c], c, kk);
				*at = kk;
			}
		}
}

void
mv_advect_band(const mv_grid *g, const mv_advect_ring *ring, const mv_advect_coef *co, int c,
               int k, int ja, int jb, double *e, double *lap)
{
	const mv_stag *s = &g->u[c];
	long S = ring->stride, first = (ja - ring->j0 + 2) * S + 2 + s->lo[0];
	const double *own = ring_plane(ring, c, k) + first;
	int d, o;
	pass ps;

	for (d = 0; d < 3; d++)
		ps.ih[d] = co->ih[d], ps.ih2[d] = co->ih2[d];
	ps.len = (int)((jb - ja - 1) * S + s->cnt[0]);
	ps.n.x = own;
	for (o = 0; o < 5; o++) {   /* z stays the row in 2D */
		ps.n.y[o] = own + (o - 2) * S;
		ps.n.z[o] = g->dim == 3 ? ring_plane(ring, c, k + o - 2) + first : own;
	}
	for (d = 0; d < g->dim; d++) {   /* the rows of the averages of u_d (pass's comment) */
		const double *P = ring_plane(ring, d, k) + first;
		const double *Pc = c == 1 ? P - S : c == 2 ? ring_plane(ring, d, k - 1) + first : P;
		long dy = d == 1 ? S : 0;   /* +1 along d = 1 within the plane; d = 2: the next plane */
		if (d == c)
			continue;
		ps.P[d] = P, ps.Q[d] = Pc;
		ps.R[d] = d == 2 ? ring_plane(ring, d, k + 1) + first : P + dy;
		ps.S[d] = d == 2 ? ring_plane(ring, d, k + 1) + first - S : Pc + dy;
	}
	pass_run(&ps, e, lap, c, g->dim);
}

int
mv_advect(const mv_grid *g, double *const *u, double scale, double *const *out)
{
	const mv_stag *ps = &g->p;
	int ny = ps->cnt[1], nz = ps->cnt[2], k, c;
	long S = mv_advect_ring_stride(g);
	double *mem = malloc(((size_t)mv_advect_ring_doubles(g, ny) + (size_t)ny * S) * sizeof *mem), *e;
	mv_advect_ring ring;
	mv_advect_coef co;

	if (!mem)
		return 1;
	e = mem + mv_advect_ring_doubles(g, ny);
	mv_advect_coef_init(g, scale, 0, &co);
	mv_advect_ring_init(&ring, g, ny, mem);
	for (k = 0; k < nz; k++) {
		mv_advect_ring_load(&ring, g, u, 0, ny, k);
		for (c = 0; c < g->dim; c++) {
			const mv_stag *s = &g->u[c];
			mv_advect_band(g, &ring, &co, c, k, 0, ny, e, NULL);
			for (int j = s->lo[1]; j < s->lo[1] + s->cnt[1]; j++)
				if (k >= s->lo[2] && k < s->lo[2] + s->cnt[2])
					memcpy(out[c] + j * s->st[1] + k * s->st[2] + s->lo[0], e + j * S,
					       (size_t)s->cnt[0] * sizeof *e);
		}
	}
	free(mem);
	return 0;
}
