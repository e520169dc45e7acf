/* grid.c: MAC grid layout, boundary parities, stencils (D, G, L).
 *
 * L u = sum_d (u[i-1] - 2u[i] + u[i+1]) / h_d^2 with ghosts from the parity
 * tables; D u = sum_c (u_c[i+1] - u_c[i]) / h_c at cells; G_c p =
 * (p[i] - p[i-1]) / h_c at c-faces, so D G = L_p (the Neumann or periodic
 * pressure Laplacian) exactly. */
#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "base/fft.h"
#include "fluid/grid.h"
#include "fluid/grid_rows.h"
#include "base/simd.h"

#define NB(s, d, o, i) ((s)->nb[d][((o) + 2) * (s)->m[d] + (i)])
#define SG(s, d, o, i) ((s)->sg[d][((o) + 2) * (s)->m[d] + (i)])

/* One rule for ghosts and wall reflections, used three ways: this file
 * tabulates it two deep for the stencils (nb, sg, and the x ghosts
 * gx_at, gx_sg), the advection ring copies its ghosts from those tables
 * (mv_grid_ghost), and interact.c tabulates it as deep as a kernel
 * reaches, there with the wall faces themselves weighted 0. */
void
mv_grid_mirror(int bc, int face, int n, double par, int t, int *to, double *sign)
{
	*to = t;
	*sign = 1;
	if (bc == MV_BC_PERIODIC) {
		*to = (t % n + n) % n;
	} else if (face && (t < 0 || t > n)) {
		*to = t < 0 ? -t : 2 * n - t;
		*sign = -1;
	} else if (!face && (t < 0 || t >= n)) {
		*to = t < 0 ? -1 - t : 2 * n - 1 - t;
		*sign = par;
	}
}

static void
axis_kinds(mv_stag *s, int d, int wall, int face, double par, int n, double h)
{
	int k, shift = 0;

	if (!wall) {
		s->kf[d] = MV_FFT_R2HC, s->kb[d] = MV_FFT_HC2R;
	} else if (face) {
		s->kf[d] = s->kb[d] = MV_FFT_DST1, shift = 1;
	} else if (par < 0) {
		s->kf[d] = MV_FFT_DST2, s->kb[d] = MV_FFT_DST3, shift = 1;
	} else {
		s->kf[d] = MV_FFT_DCT2, s->kb[d] = MV_FFT_DCT3;
	}
	for (k = 0; k < s->cnt[d]; k++) {
		double a = wall ? M_PI * (k + shift) / (2.0 * n) : M_PI * k / n, sn = sin(a);
		s->lam[d][k] = -4.0 / (h * h) * sn * sn;
	}
	s->norm *= mv_fft_logical(s->kf[d], s->cnt[d]);
}

/* Whether neighbour o along d of stored index i is the plain stride. */
static int
plain_at(const mv_stag *s, int d, int o, int i)
{
	return NB(s, d, o, i) == o * s->st[d] && SG(s, d, o, i) == 1;
}

/* s->px and s->flat from the tables (offsets already in doubles). */
static void
plain_ranges(mv_stag *s)
{
	int olo, ohi, o, i, d;

	for (olo = -2; olo <= 2; olo++)
		for (ohi = olo; ohi <= 2; ohi++) {
			int *r = s->px[olo + 2][ohi + 2];
			r[0] = 0, r[1] = s->m[0];
			for (o = olo; o <= ohi; o++) {
				int a, b;
				for (a = 0; a < s->m[0] && !plain_at(s, 0, o, a); a++)
					;
				for (b = a; b < s->m[0] && plain_at(s, 0, o, b); b++)
					;
				r[0] = a > r[0] ? a : r[0], r[1] = b < r[1] ? b : r[1];
			}
			r[1] = r[1] < r[0] ? r[0] : r[1];
		}
	for (d = 0; d < 3; d++)
		for (i = 0; i < s->m[d]; i++)
			for (s->flat[d][i] = 1, o = -2; o <= 2; o++)
				s->flat[d][i] &= plain_at(s, d, o, i);
	for (o = 0; o < 4; o++) {   /* ghosts -2, -1 of point 0; m, m + 1 of point m - 1 */
		int at = o < 2 ? 0 : s->m[0] - 1, off = o < 2 ? o - 2 : o - 1;
		s->gx_at[o] = at + (int)NB(s, 0, off, at);
		s->gx_sg[o] = SG(s, 0, off, at);
	}
}

/* Staggering on axis face (-1: cells, pressure).  Ghost parity across a
 * wall: odd for the normal component, odd for tangential velocity at a
 * no-slip wall, even at a free-slip wall and for pressure (Neumann). */
static int
stag_init(mv_stag *s, const mv_grid *g, int face, mv_err *e)
{
	int d, o, i;

	s->face = face;
	s->norm = 1;
	for (d = 0; d < 3; d++) {
		int wall = d < g->dim && g->bc[d] != MV_BC_PERIODIC, isface = d == face;
		int n = d < g->dim ? g->n[d] : 1;
		double par = face >= 0 && g->bc[d] == MV_BC_NOSLIP ? -1 : 1;

		s->m[d] = n + (wall && isface);
		s->lo[d] = wall && isface;
		s->cnt[d] = n - (wall && isface);
		s->nb[d] = malloc(5 * (size_t)s->m[d] * sizeof *s->nb[d]);
		s->sg[d] = malloc(5 * (size_t)s->m[d] * sizeof *s->sg[d]);
		s->lam[d] = calloc((size_t)s->cnt[d], sizeof *s->lam[d]);
		s->flat[d] = malloc((size_t)s->m[d]);
		if (!s->nb[d] || !s->sg[d] || !s->lam[d] || !s->flat[d])
			return mv_err_set(e, "grid: out of memory");
		if (d < g->dim)
			axis_kinds(s, d, wall, isface, isface ? -1 : par, n, g->h[d]);
		for (o = -2; o <= 2; o++)
			for (i = 0; i < s->m[d]; i++) {
				int to = i;
				double sign = 1;
				if (d < g->dim)
					mv_grid_mirror(g->bc[d], isface, n, par, i + o, &to, &sign);
				s->nb[d][(o + 2) * s->m[d] + i] = (long)(to - i);
				s->sg[d][(o + 2) * s->m[d] + i] = sign;
			}
	}
	s->st[0] = 1, s->st[1] = s->m[0], s->st[2] = (long)s->m[0] * s->m[1];
	for (d = 0; d < 3; d++)
		for (i = 0; i < 5 * s->m[d]; i++)
			s->nb[d][i] *= s->st[d];
	s->size = s->st[2] * s->m[2];
	plain_ranges(s);
	return 0;
}

int
mv_grid_init(mv_grid *g, int dim, const int *n, const double *h, const double *lo, const int *bc,
             mv_err *e)
{
	int d;

	*g = (mv_grid){.dim = dim};
	if (dim != 2 && dim != 3)
		return mv_err_set(e, "grid: dimension %d, expected 2 or 3", dim);
	for (d = 0; d < dim; d++) {
		if (n[d] < 4 || !(h[d] > 0) || !isfinite(h[d]) || !isfinite(lo[d]))
			return mv_err_set(e, "grid: axis %d: need n >= 4 cells and h > 0, got n = %d, h = %g",
			                  d, n[d], h[d]);
		if (bc[d] < MV_BC_PERIODIC || bc[d] > MV_BC_FREESLIP)
			return mv_err_set(e, "grid: axis %d: unknown boundary %d", d, bc[d]);
		g->n[d] = n[d], g->h[d] = h[d], g->lo[d] = lo[d], g->bc[d] = bc[d];
	}
	for (; d < 3; d++)
		g->n[d] = 1, g->h[d] = 1;
	for (d = 0; d < dim; d++)
		if (stag_init(&g->u[d], g, d, e))
			return 1;
	return stag_init(&g->p, g, -1, e);
}

void
mv_grid_free(mv_grid *g)
{
	int c, d;

	for (c = 0; c < 4; c++) {
		mv_stag *s = c < 3 ? &g->u[c] : &g->p;
		for (d = 0; d < 3; d++) {
			free(s->nb[d]);
			free(s->sg[d]);
			free(s->lam[d]);
			free(s->flat[d]);
		}
	}
	*g = (mv_grid){0};
}

double *
mv_grid_alloc(const mv_stag *s)
{
	return mv_fft_alloc(s->size);
}

void
mv_grid_dealloc(double *a)
{
	mv_fft_free(a);
}

double
mv_grid_coord(const mv_grid *g, const mv_stag *s, int d, int i)
{
	return g->lo[d] + (i + (d == s->face ? 0.0 : 0.5)) * g->h[d];
}

double
mv_grid_wrap(const mv_grid *g, int d, double v)
{
	double lo = g->lo[d], L = g->n[d] * g->h[d];

	v -= L * floor((v - lo) / L);
	return v < lo + L ? v : lo;   /* v just below lo can round up to lo + L */
}

long
mv_grid_rows(const mv_stag *s)
{
	return (long)s->cnt[1] * s->cnt[2];
}

long
mv_grid_row(const mv_stag *s, long r, int *j, int *k)
{
	*j = s->lo[1] + (int)(r % s->cnt[1]);
	*k = s->lo[2] + (int)(r / s->cnt[1]);
	return *j * s->st[1] + *k * s->st[2];
}

void
mv_grid_ghost(const mv_stag *s, int d, int t, int *to, double *sign)
{
	int at = t < 0 ? 0 : s->m[d] - 1;

	if (t >= 0 && t < s->m[d]) {
		*to = t, *sign = 1;
		return;
	}
	*to = at + (int)(NB(s, d, t - at, at) / s->st[d]);
	*sign = SG(s, d, t - at, at);
}

/* buf[t - t0 + 2] = the row at x index t for t0 - 2 <= t < t0 + len + 2:
 * stored points as they are, beyond them the ghosts the x tables give. */
void
mv_grid_pad_row(const mv_stag *s, const double *row, int t0, int len, double *buf)
{
	int m = s->m[0], lo = t0 - 2, hi = t0 + len + 2, a = lo < 0 ? 0 : lo, b = hi > m ? m : hi, t;

	memcpy(buf + (a - lo), row + a, (size_t)(b - a) * sizeof *buf);
	for (t = lo; t < a; t++)   /* x ghosts -2, -1 */
		buf[t - lo] = s->gx_sg[t + 2] * row[s->gx_at[t + 2]];
	for (t = b; t < hi; t++)   /* x ghosts m, m + 1 */
		buf[t - lo] = s->gx_sg[t - m + 2] * row[s->gx_at[t - m + 2]];
}

/* Neighbour o along axis d (1 or 2) of row r (at its point t0) at index
 * idx: the neighbouring row itself, or its mirror image in buf. */
static const double *
axis_row(const mv_stag *s, const double *r, int d, int idx, int o, int len, double *buf)
{
	long off = NB(s, d, o, idx);
	double sg = SG(s, d, o, idx);
	int i;

	if (sg == 1)
		return r + off;
	for (i = 0; i < len; i++)
		buf[i] = sg * r[off + i];
	return buf;
}

/* The y, z rows of n from the tables, for a row near a wall or a
 * periodic seam; r: the row at t0, buf: for mirror images. */
void
mv_grid_nbhd_walls(const mv_grid *g, const mv_stag *s, const double *r, int j, int k, int len,
                   int deep, double (*buf)[MV_ROW_PAD], mv_nbhd *n)
{
	int o, nb = 0;

	for (o = 0; o < 5; o++)   /* beyond deep (unread) and z in 2D: the row */
		n->y[o] = n->z[o] = r;
	for (o = -deep; o <= deep; o++) {
		if (o == 0)
			continue;
		n->y[o + 2] = axis_row(s, r, 1, j, o, len, buf[nb]);
		nb += n->y[o + 2] == buf[nb];
		if (g->dim == 3) {
			n->z[o + 2] = axis_row(s, r, 2, k, o, len, buf[nb]);
			nb += n->z[o + 2] == buf[nb];
		}
	}
}

/* out = a out + L u on one pass (ih2 holds b / h^2); the constant flags
 * select the loop so each one vectorises. */
static inline __attribute__((always_inline)) void
lap_loop(const mv_nbhd *n, double *out, int len, const double *ih2, double a, int three, int axpy)
{
	const double *x = n->x, *ym = n->y[1], *yp = n->y[3], *zm = n->z[1], *zp = n->z[3];
	double hx = ih2[0], hy = ih2[1], hz = ih2[2];

#pragma omp simd
	for (int i = 0; i < len; i++) {
		double v = hx * mv_grid_d2(x[i - 1], x[i], x[i + 1]) + hy * mv_grid_d2(ym[i], x[i], yp[i]);
		if (three)
			v += hz * mv_grid_d2(zm[i], x[i], zp[i]);
		out[i] = axpy ? a * out[i] + v : v;
	}
}

MV_SIMD_CLONES void
mv_grid_lap_pass(const mv_grid *g, const mv_stag *s, const double *u, int j, int k, int t0,
                 int len, double a, double b, double *out)
{
	double ih2[3], buf[MV_NBHD_BUFS][MV_ROW_PAD];
	mv_nbhd n;
	int d;

	for (d = 0; d < 3; d++)
		ih2[d] = d < g->dim ? b / (g->h[d] * g->h[d]) : 0;
	mv_grid_nbhd(g, s, u, j, k, t0, len, 1, buf, &n);
	if (g->dim == 3 && a != 0)
		lap_loop(&n, out, len, ih2, a, 1, 1);
	else if (g->dim == 3)
		lap_loop(&n, out, len, ih2, a, 1, 0);
	else if (a != 0)
		lap_loop(&n, out, len, ih2, a, 0, 1);
	else
		lap_loop(&n, out, len, ih2, a, 0, 0);
}

/* out = a out + b L u on one row; a = 0 overwrites. */
static void
lap_row(const mv_grid *g, const mv_stag *s, const double *u, int j, int k, double a, double b,
        double *out)
{
	double *orow = out + j * s->st[1] + k * s->st[2];
	int t0, end = s->lo[0] + s->cnt[0];

	for (t0 = s->lo[0]; t0 < end; t0 += MV_ROW_CHUNK)
		mv_grid_lap_pass(g, s, u, j, k, t0, end - t0 < MV_ROW_CHUNK ? end - t0 : MV_ROW_CHUNK, a,
		                 b, orow + t0);
}

void
mv_grid_lap_axpy(const mv_grid *g, const mv_stag *s, const double *u, double a, double b,
                 double *out)
{
	MV_GRID_FOR_ROWS (s, j, k)
		lap_row(g, s, u, j, k, a, b, out);
}

void
mv_grid_lap(const mv_grid *g, const mv_stag *s, const double *u, double *out)
{
	mv_grid_lap_axpy(g, s, u, 0, 1, out);
}

/* (ihx, ihy, ihz: 1 / h: three vector divisions a cell cost more than the
 * rest of the loop) */
static inline __attribute__((always_inline)) void
div_loop(double *dt, const double *a, const double *b, const double *cz, long oy, long oz,
         double ihx, double ihy, double ihz, int three, int from, int to)
{
#pragma omp simd
	for (int i = from; i < to; i++) {
		double v = (a[i + 1] - a[i]) * ihx + (b[i + oy] - b[i]) * ihy;
		dt[i] = three ? v + (cz[i + oz] - cz[i]) * ihz : v;
	}
}

/* D u on the cell rows [r0, r1), row by row: u_0 at x + 1 from a padded
 * copy where that wraps, the y, z offsets row constants. */
MV_SIMD_CLONES void
mv_grid_div_rows(const mv_grid *g, double *const *u, long r0, long r1, double *div)
{
	const mv_stag *p = &g->p;
	int t0, n = p->cnt[0], ny = p->cnt[1], j = (int)(r0 % ny), k = (int)(r0 / ny);
	double buf[MV_ROW_PAD], ihx = 1 / g->h[0], ihy = 1 / g->h[1], ihz = 1 / g->h[2];

	for (long r = r0; r < r1; r++, j = j + 1 < ny ? j + 1 : (k++, 0)) {
		const double *uc[3] = {NULL, NULL, NULL};
		long off[3] = {1, 0, 0};
		int c, ijk[3] = {0, j, k};
		double *dr = div + r * n;   /* the cells are stored row after row */
		for (c = 0; c < g->dim; c++) {
			const mv_stag *s = &g->u[c];
			uc[c] = u[c] + j * s->st[1] + k * s->st[2];
			if (c)
				off[c] = NB(s, c, 1, ijk[c]);
		}
		for (t0 = 0; t0 < n; t0 += MV_ROW_CHUNK) {
			int len = n - t0 < MV_ROW_CHUNK ? n - t0 : MV_ROW_CHUNK;
			const double *a = mv_grid_row_x(&g->u[0], uc[0], t0, len, 0, 1, buf);
			const double *b = uc[1] + t0, *cz = g->dim == 3 ? uc[2] + t0 : NULL;
			double *dt = dr + t0;
			long oy = off[1], oz = off[2];
			int from[2], to[2], spans = mv_row_spans(len, from, to);
			for (int sp = 0; sp < spans; sp++)
				if (g->dim == 3)
					div_loop(dt, a, b, cz, oy, oz, ihx, ihy, ihz, 1, from[sp], to[sp]);
				else
					div_loop(dt, a, b, cz, oy, oz, ihx, ihy, ihz, 0, from[sp], to[sp]);
		}
	}
}

void
mv_grid_div(const mv_grid *g, double *const *u, double *div)
{
	long rows = mv_grid_rows(&g->p);

#pragma omp parallel
	{
		long r0, r1;
		mv_thread_rows(rows, &r0, &r1);
		mv_grid_div_rows(g, u, r0, r1, div);
	}
}

/* out += f (hi - lo) on points 0 .. len - 1. */
static inline __attribute__((always_inline)) void
grad_loop(double *out, const double *hi, const double *lo, double f, int len)
{
#pragma omp simd
	for (int i = 0; i < len; i++)
		out[i] = out[i] + f * (hi[i] - lo[i]);
}

MV_SIMD_CLONES void
mv_grid_grad_add_rows(const mv_grid *g, int c, const double *p, double scale, long r0, long r1,
                      double *out)
{
	const mv_stag *s = &g->u[c];
	double f = scale / g->h[c], buf[MV_ROW_PAD];
	int t0, end = s->lo[0] + s->cnt[0], ny = g->p.cnt[1];
	int j = (int)(r0 % ny), k = (int)(r0 / ny), jhi = s->lo[1] + s->cnt[1];
	int khi = s->lo[2] + s->cnt[2];

	for (long r = r0; r < r1; r++, j = j + 1 < ny ? j + 1 : (k++, 0)) {
		long base = j * s->st[1] + k * s->st[2];
		if (j < s->lo[1] || j >= jhi || k < s->lo[2] || k >= khi)
			continue;
		for (t0 = s->lo[0]; t0 < end; t0 += MV_ROW_CHUNK) {
			int len = end - t0 < MV_ROW_CHUNK ? end - t0 : MV_ROW_CHUNK;
			const double *hi, *lo;
			mv_grid_grad_rows(g, c, p, j, k, t0, len, buf, &hi, &lo);
			grad_loop(out + base + t0, hi, lo, f, len);
		}
	}
}

void
mv_grid_grad_add(const mv_grid *g, int c, const double *p, double scale, double *out)
{
	long rows = mv_grid_rows(&g->p);

#pragma omp parallel
	{
		long r0, r1;
		mv_thread_rows(rows, &r0, &r1);
		mv_grid_grad_add_rows(g, c, p, scale, r0, r1, out);
	}
}

double
mv_grid_absmax(const mv_stag *s, const double *v, int *where)
{
	double best = 0;
	long q, at = 0;

	for (q = 0; q < s->size; q++)
		if (!(fabs(v[q]) <= best)) {   /* NaN wins, so it is located */
			best = fabs(v[q]);
			at = q;
			if (isnan(best))
				break;
		}
	if (where) {
		where[0] = (int)(at % s->m[0]);
		where[1] = (int)(at / s->m[0] % s->m[1]);
		where[2] = (int)(at / s->st[2]);
	}
	return best;
}
