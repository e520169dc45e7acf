/* grid.c: MAC grid layout, boundary parities, stencils (D, G, L).
 *
 * L u = sum_d (u[i-1] - 2u[i] + u[i+1]) / h_d^2 with ghosts from the parity
 * tables; D u = sum_c (u_c[i+1] - u_c[i]) / h_c at cells; G_c p =
 * (p[i] - p[i-1]) / h_c at c-faces, so D G = L_p (the Neumann or periodic
 * pressure Laplacian) exactly. */
#include <math.h>
#include <stdlib.h>

#include "mv.h"

#define NB(s, d, o, i) ((s)->nb[d][((o) + 2) * (s)->m[d] + (i)])
#define SG(s, d, o, i) ((s)->sg[d][((o) + 2) * (s)->m[d] + (i)])

/* The stored index and parity of neighbour t = i + o along a boundary. */
static void
mirror(int wall, int face, int n, double par, int t, int *to, double *sign)
{
	*to = t;
	*sign = 1;
	if (!wall) {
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

/* s->px: per x offset o the first run of stored i where neighbour o is
 * the plain stride with parity +1. */
static void
plain_ranges(mv_stag *s)
{
	int o, i;

	for (o = -2; o <= 2; o++) {
		for (i = 0; i < s->m[0] && !(NB(s, 0, o, i) == o && SG(s, 0, o, i) == 1); i++)
			;
		s->px[o + 2][0] = i;
		for (; i < s->m[0] && NB(s, 0, o, i) == o && SG(s, 0, o, i) == 1; i++)
			;
		s->px[o + 2][1] = i;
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
		if (!s->nb[d] || !s->sg[d] || !s->lam[d])
			return mv_err_set(e, "grid: out of memory");
		if (d < g->dim)
			axis_kinds(s, d, wall, isface, isface ? -1 : par, n, g->h[d]);
		for (o = -2; o <= 2; o++)
			for (i = 0; i < s->m[d]; i++) {
				int to = i;
				double sign = 1;
				if (d < g->dim)
					mirror(wall, isface, n, par, i + o, &to, &sign);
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
		}
	}
	*g = (mv_grid){0};
}

double *
mv_grid_alloc(const mv_stag *s)
{
	return mv_fft_alloc(s->size);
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

/* Neighbours -1 and +1 along one axis at one point: offsets, parities. */
typedef struct {
	long o[2];
	double sg[2];
} pair;

static const pair plain1 = {{-1, 1}, {1, 1}};

static inline void
pair_at(const mv_stag *s, int d, int i, pair *p)
{
	p->o[0] = NB(s, d, -1, i), p->o[1] = NB(s, d, 1, i);
	p->sg[0] = SG(s, d, -1, i), p->sg[1] = SG(s, d, 1, i);
}

/* Second difference at stored index q with the neighbours p. */
static inline double
d2(const double *u, long q, const pair *p)
{
	return p->sg[0] * u[q + p->o[0]] - 2 * u[q] + p->sg[1] * u[q + p->o[1]];
}

void
mv_grid_plain_x(const mv_stag *s, int olo, int ohi, int *i0, int *i1)
{
	int o;

	*i0 = s->lo[0], *i1 = s->lo[0] + s->cnt[0];
	for (o = olo; o <= ohi; o++) {
		*i0 = s->px[o + 2][0] > *i0 ? s->px[o + 2][0] : *i0;
		*i1 = s->px[o + 2][1] < *i1 ? s->px[o + 2][1] : *i1;
	}
	if (*i1 < *i0)
		*i1 = *i0;
}

/* b L u at q, x neighbours x (the y, z ones are row constants). */
static inline double
lap_at(const double *u, long q, const pair *x, const pair *y, const pair *z, const double *ih2,
       int three)
{
	double v = ih2[0] * d2(u, q, x) + ih2[1] * d2(u, q, y);

	return three ? v + ih2[2] * d2(u, q, z) : v;
}

/* The plain x range of one row; the constant flags select the loop so
 * each one vectorises. */
static inline void
lap_loop(const double *ur, double *orow, int i0, int i1, const pair *y, const pair *z,
         const double *ih2, double a, int three, int axpy)
{
#pragma omp simd
	for (int t = i0; t < i1; t++) {
		double w = lap_at(ur, t, &plain1, y, z, ih2, three);
		orow[t] = axpy ? a * orow[t] + w : w;
	}
}

/* out = a out + b L u on one row; a = 0 overwrites. */
MV_SIMD_CLONES void
mv_grid_lap_row(const mv_grid *g, const mv_stag *s, const double *u, int j, int k, double a,
                double b, double *out)
{
	double ih2[3];
	long base = j * s->st[1] + k * s->st[2];
	int d, i, i0, i1, three = g->dim == 3, end = s->lo[0] + s->cnt[0];
	pair x, y, z = plain1;

	for (d = 0; d < 3; d++)
		ih2[d] = d < g->dim ? b / (g->h[d] * g->h[d]) : 0;
	pair_at(s, 1, j, &y);
	if (three)
		pair_at(s, 2, k, &z);
	mv_grid_plain_x(s, -1, 1, &i0, &i1);
	if (three && a != 0)
		lap_loop(u + base, out + base, i0, i1, &y, &z, ih2, a, 1, 1);
	else if (three)
		lap_loop(u + base, out + base, i0, i1, &y, &z, ih2, a, 1, 0);
	else if (a != 0)
		lap_loop(u + base, out + base, i0, i1, &y, &z, ih2, a, 0, 1);
	else
		lap_loop(u + base, out + base, i0, i1, &y, &z, ih2, a, 0, 0);
	MV_GRID_FOR_OUTSIDE (i, s->lo[0], end, i0, i1) {
		double v;
		pair_at(s, 0, i, &x);
		v = lap_at(u, base + i, &x, &y, &z, ih2, three);
		out[base + i] = a != 0 ? a * out[base + i] + v : v;
	}
}

void
mv_grid_lap_axpy(const mv_grid *g, const mv_stag *s, const double *u, double a, double b,
                 double *out)
{
	MV_GRID_FOR_ROWS (s, j, k)
		mv_grid_lap_row(g, s, u, j, k, a, b, out);
}

void
mv_grid_lap(const mv_grid *g, const mv_stag *s, const double *u, double *out)
{
	mv_grid_lap_axpy(g, s, u, 0, 1, out);
}

/* D u on one row of cells (j, k): the x term reads u_0's x table only near
 * the ends; the y, z offsets are row constants. */
MV_SIMD_CLONES void
mv_grid_div_row(const mv_grid *g, double *const *u, int j, int k, double *div)
{
	const mv_stag *p = &g->p, *s0 = &g->u[0];
	const double *uc[3] = {NULL, NULL, NULL};
	long off[3] = {1, 0, 0};
	int c, i, i0, i1, n = p->cnt[0], ijk[3] = {0, j, k};
	double *dr = div + j * p->st[1] + k * p->st[2];

	for (c = 0; c < g->dim; c++) {
		const mv_stag *s = &g->u[c];
		uc[c] = u[c] + j * s->st[1] + k * s->st[2];
		if (c)
			off[c] = NB(s, c, 1, ijk[c]);
	}
	mv_grid_plain_x(s0, 1, 1, &i0, &i1);
	i0 = i0 < 0 ? 0 : i0, i1 = i1 > n ? n : i1;
	if (g->dim == 3) {
		const double *a = uc[0], *b = uc[1], *cz = uc[2];
		double hx = g->h[0], hy = g->h[1], hz = g->h[2];
		long oy = off[1], oz = off[2];
#pragma omp simd
		for (int t = i0; t < i1; t++)
			dr[t] = (a[t + 1] - a[t]) / hx + (b[t + oy] - b[t]) / hy + (cz[t + oz] - cz[t]) / hz;
	} else {
		const double *a = uc[0], *b = uc[1];
		double hx = g->h[0], hy = g->h[1];
		long oy = off[1];
#pragma omp simd
		for (int t = i0; t < i1; t++)
			dr[t] = (a[t + 1] - a[t]) / hx + (b[t + oy] - b[t]) / hy;
	}
	MV_GRID_FOR_OUTSIDE (i, 0, n, i0, i1) {
		double v = 0;
		off[0] = NB(s0, 0, 1, i);
		for (c = 0; c < g->dim; c++)
			v += (uc[c][i + off[c]] - uc[c][i]) / g->h[c];
		dr[i] = v;
	}
}

void
mv_grid_div(const mv_grid *g, double *const *u, double *div)
{
	MV_GRID_FOR_ROWS (&g->p, j, k)
		mv_grid_div_row(g, u, j, k, div);
}

/* out_c += scale G_c p on one row (j, k) of the c-faces. */
MV_SIMD_CLONES void
mv_grid_grad_add_row(const mv_grid *g, int c, const double *p, double scale, int j, int k,
                     double *out)
{
	const mv_stag *s = &g->u[c], *ps = &g->p;
	const double *pr = p + j * ps->st[1] + k * ps->st[2];
	double f = scale / g->h[c], *orow = out + j * s->st[1] + k * s->st[2];
	long o = c ? NB(ps, c, -1, c == 1 ? j : k) : -1;
	int i, i0 = s->lo[0], i1 = s->lo[0] + s->cnt[0], end = i1;

	if (c == 0) {
		int a, b;
		mv_grid_plain_x(ps, -1, -1, &a, &b);
		i0 = a > i0 ? a : i0, i1 = b < i1 ? b : i1;
		i1 = i1 < i0 ? i0 : i1;
	}
#pragma omp simd
	for (int t = i0; t < i1; t++)
		orow[t] += f * (pr[t] - pr[t + o]);
	MV_GRID_FOR_OUTSIDE (i, s->lo[0], end, i0, i1)
		orow[i] += f * (pr[i] - pr[i + (c ? o : NB(ps, 0, -1, i))]);
}

void
mv_grid_grad_add(const mv_grid *g, int c, const double *p, double scale, double *out)
{
	MV_GRID_FOR_ROWS (&g->u[c], j, k)
		mv_grid_grad_add_row(g, c, p, scale, j, k, out);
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
