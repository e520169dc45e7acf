/* interact.c: spreading and interpolation of interact.h.  The weight of
 * grid node (i, j, k) of component c for point p is
 * w_0(i) w_1(j) w_2(k), w_d = phi(X_d/h_d - node_d)/h_d times the image
 * sign; map[c][d] turns a node index (possibly off the grid) into a stored
 * offset, so the loops never branch on the boundary. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"

#define PAD MV_INTERACT_PAD
#define MAXW MV_KERNEL_MAXW

/* Stored index and sign of node i of an axis of n cells. */
static void
node_map(int bc, int face, int n, int i, int *to, double *sign)
{
	double par = bc == MV_BC_FREESLIP && !face ? 1 : -1;

	*to = i, *sign = 1;
	if (bc == MV_BC_PERIODIC) {
		*to = (i % n + n) % n;
	} else if (face) {
		if (i <= 0 || i >= n)
			*sign = i == 0 || i == n ? 0 : -1;
		*to = i < 0 ? -i : i > n ? 2 * n - i : i;
	} else if (i < 0 || i >= n) {
		*to = i < 0 ? -1 - i : 2 * n - 1 - i;
		*sign = par;
	}
}

static int
axis_tables(mv_interact *it, int c, int d, mv_err *e)
{
	const mv_grid *g = it->g;
	const mv_stag *s = &g->u[c];
	int len = (d < g->dim ? g->n[d] : 1) + 2 * PAD + 1, i, to;
	double sign;

	it->map[c][d] = malloc((size_t)len * sizeof(int));
	it->sgn[c][d] = malloc((size_t)len * sizeof(double));
	if (!it->map[c][d] || !it->sgn[c][d])
		return mv_err_set(e, "interact: out of memory");
	for (i = 0; i < len; i++) {
		to = 0, sign = 1;
		if (d < g->dim) {
			node_map(g->bc[d], d == c, g->n[d], i - PAD, &to, &sign);
			if (to < 0 || to >= s->m[d])   /* beyond one reflection: never used */
				to = 0, sign = 0;
		}
		it->map[c][d][i] = (int)(to * s->st[d]);
		it->sgn[c][d][i] = sign;
	}
	return 0;
}

int
mv_interact_init(mv_interact *it, const mv_grid *g, int kind, mv_err *e)
{
	int c, d;

	*it = (mv_interact){.g = g, .kind = kind, .sorted = 1};
	if (kind < 0 || kind >= MV_NKERNELS)
		return mv_err_set(e, "interact: unknown kernel %d", kind);
	for (d = 0; d < 3; d++) {
		it->sup[d] = d < g->dim ? mv_kernel_support(kind) : 1;
		if (d < g->dim && g->n[d] < it->sup[d])
			return mv_err_set(e, "interact: %d cells along axis %d, the %s kernel needs %d",
			                  g->n[d], d, mv_kernel_name(kind), it->sup[d]);
	}
	for (c = 0; c < g->dim; c++)
		for (d = 0; d < 3; d++)
			if (axis_tables(it, c, d, e))
				return 1;
	return 0;
}

void
mv_interact_free(mv_interact *it)
{
	int c, d;

	for (c = 0; c < 3; c++)
		for (d = 0; d < 3; d++) {
			free(it->map[c][d]);
			free(it->sgn[c][d]);
		}
	free(it->first);
	free(it->w);
	free(it->order);
	free(it->slab);
	*it = (mv_interact){0};
}

static int
reserve(mv_interact *it, long np, mv_err *e)
{
	int dim = it->g->dim, ns = it->g->n[dim - 1] / 8 + 1;
	void *a, *b, *c, *d;

	if (np <= it->cap)
		return 0;
	a = realloc(it->first, (size_t)np * dim * 3 * sizeof *it->first);
	if (a)
		it->first = a;
	b = realloc(it->w, (size_t)np * dim * 3 * MAXW * sizeof *it->w);
	if (b)
		it->w = b;
	c = realloc(it->order, (size_t)np * sizeof *it->order);
	if (c)
		it->order = c;
	d = realloc(it->slab, (size_t)(ns + 1) * sizeof *it->slab);
	if (d)
		it->slab = d;
	if (!a || !b || !c || !d)
		return mv_err_set(e, "interact: out of memory for %ld points", np);
	it->cap = np;
	return 0;
}

/* Position of point p along axis d, wrapped into a periodic box; 1 when
 * it is not finite or outside a wall (or nearer than the margin). */
static int
coordinate(const mv_interact *it, const double *X, long p, int d, double *x, mv_err *e)
{
	const mv_grid *g = it->g;
	double lo = g->lo[d], L = g->n[d] * g->h[d], v = X[3 * p + d];

	if (!isfinite(v))
		return mv_err_set(e, "point %ld: coordinate %c is not finite", p, "xyz"[d]);
	if (g->bc[d] == MV_BC_PERIODIC) {
		*x = mv_grid_wrap(g, d, v);
		return 0;
	}
	if (v < lo + it->margin || v > lo + L - it->margin)
		return mv_err_set(e, "point %ld at (%.6g, %.6g, %.6g) %s the walls at %c = %g and %g (margin %g cm)",
		                  p, X[3 * p], X[3 * p + 1], X[3 * p + 2],
		                  v < lo || v > lo + L ? "is outside" : "is too near", "xyz"[d], lo, lo + L,
		                  it->margin);
	*x = v;
	return 0;
}

/* Weights of slot p (a point), all components, from its wrapped
 * position x. */
static void
point_weights(mv_interact *it, long p, const double *x)
{
	const mv_grid *g = it->g;
	int c, d, j;

	for (c = 0; c < g->dim; c++)
		for (d = 0; d < 3; d++) {
			long at = ((long)p * g->dim + c) * 3 + d, first = 0;
			double *w = it->w + at * MAXW;
			if (d < g->dim) {
				double s = (x[d] - g->lo[d]) / g->h[d] - (d == c ? 0 : 0.5);
				mv_kernel_weights(it->kind, s, &first, w);
				for (j = 0; j < it->sup[d]; j++)
					w[j] *= it->sgn[c][d][first + j + PAD] / g->h[d];
			} else {
				w[0] = 1;
			}
			it->first[at] = (int)first + PAD;
		}
}

/* Counting sort of the points by their grid row (the cell indices of
 * every axis but x, the last slowest; input order when it->sorted is 0),
 * and the slab ranges of that order along the last axis. */
static int
bin(mv_interact *it, const long *cell, mv_err *e)
{
	const mv_grid *g = it->g;
	int n = g->n[g->dim - 1], ns = n / 8;
	long p, b, per = g->dim == 3 ? g->n[1] : 1, nk = n * per;
	long *count = calloc((size_t)nk + 1, sizeof *count);

	if (!count)
		return mv_err_set(e, "interact: out of memory");
	if (ns % 2 && g->bc[g->dim - 1] == MV_BC_PERIODIC)
		ns--;   /* even count: the slabs on both sides of the seam differ in parity */
	if (ns < 2 || !it->sorted)
		ns = 1;
	it->nslab = ns;
	for (p = 0; p < it->np; p++)
		count[it->sorted ? cell[p] + 1 : 1]++;
	for (b = 0; b < nk; b++)
		count[b + 1] += count[b];
	for (b = 0; b <= ns; b++)   /* slab b starts at last-axis cell b n / ns */
		it->slab[b] = count[b * n / ns * per];
	for (p = 0; p < it->np; p++)
		it->order[count[it->sorted ? cell[p] : 0]++] = p;
	free(count);
	return 0;
}

int
mv_interact_prepare(mv_interact *it, long np, const double *X, mv_err *e)
{
	const mv_grid *g = it->g;
	int last = g->dim - 1, bad = 0;
	long p, i, *cell;
	double *x;

	if (reserve(it, np, e))
		return 1;
	cell = malloc(((size_t)np + 1) * sizeof *cell);
	x = malloc((3 * (size_t)np + 1) * sizeof *x);
	if (!cell || !x) {
		free(cell), free(x);
		return mv_err_set(e, "interact: out of memory");
	}
	it->np = np;
	for (p = 0; p < np && !bad; p++) {
		int d;
		x[3 * p + 2] = 0;
		for (d = 0; d < g->dim && !bad; d++)
			bad = coordinate(it, X, p, d, &x[3 * p + d], e);
		if (bad)
			break;
		cell[p] = 0;
		for (d = last; d >= 1; d--) {   /* the row key, last axis slowest */
			long c = (long)floor((x[3 * p + d] - g->lo[d]) / g->h[d]);
			cell[p] = cell[p] * g->n[d] + (c < 0 ? 0 : c >= g->n[d] ? g->n[d] - 1 : c);
		}
	}
	if (!bad)
		bad = bin(it, cell, e);
	/* weights in slot order, so the loops read them sequentially */
	for (i = 0; i < np && !bad; i++)
		point_weights(it, i, x + 3 * it->order[i]);
	free(cell), free(x);
	return bad;
}

/* f_c += F w over the support of slot p, component c. */
static inline void
spread_point(const mv_interact *it, long p, int c, double F, double *f)
{
	long at = ((long)p * it->g->dim + c) * 3;
	const int *fi = it->first + at, *m0 = it->map[c][0] + fi[0], *m1 = it->map[c][1] + fi[1],
	          *m2 = it->map[c][2] + fi[2];
	const double *w = it->w + at * MAXW;
	int a, b, k;

	for (k = 0; k < it->sup[2]; k++)
		for (b = 0; b < it->sup[1]; b++) {
			double wk = F * w[2 * MAXW + k] * w[MAXW + b];
			double *row = f + m2[k] + m1[b];
			for (a = 0; a < it->sup[0]; a++)
				row[m0[a]] += wk * w[a];
		}
}

static void
spread_range(const mv_interact *it, long from, long to, const double *F, double *const *f)
{
	long i;
	int c;

	for (i = from; i < to; i++) {
		long p = it->order[i];
		for (c = 0; c < it->g->dim; c++)
			if (F[3 * p + c] != 0)
				spread_point(it, i, c, F[3 * p + c], f[c]);
	}
}

void
mv_interact_spread(const mv_interact *it, const double *F, double *const *f)
{
	int colour, b;

	if (it->nslab < 2) {
		spread_range(it, 0, it->np, F, f);
		return;
	}
	for (colour = 0; colour < 2; colour++) {
#pragma omp parallel for schedule(dynamic, 1)
		for (b = colour; b < it->nslab; b += 2)
			spread_range(it, it->slab[b], it->slab[b + 1], F, f);
	}
}

void
mv_interact_spread_serial(const mv_interact *it, const double *F, double *const *f)
{
	spread_range(it, 0, it->np, F, f);
}

void
mv_interact_interp(const mv_interact *it, double *const *u, double *U)
{
	const mv_grid *g = it->g;
	double vol = 1;
	long p;
	int d;

	for (d = 0; d < g->dim; d++)
		vol *= g->h[d];
#pragma omp parallel for schedule(static)
	for (p = 0; p < it->np; p++) {
		long pt = it->order[p];
		int c, a, b, k;
		for (c = 0; c < g->dim; c++) {
			long at = ((long)p * g->dim + c) * 3;
			const int *fi = it->first + at, *m0 = it->map[c][0] + fi[0],
			          *m1 = it->map[c][1] + fi[1], *m2 = it->map[c][2] + fi[2];
			const double *w = it->w + at * MAXW, *uc = u[c];
			double sum = 0;
			for (k = 0; k < it->sup[2]; k++)
				for (b = 0; b < it->sup[1]; b++) {
					const double *row = uc + m2[k] + m1[b];
					double part = 0;
					for (a = 0; a < it->sup[0]; a++)
						part += w[a] * row[m0[a]];
					sum += w[2 * MAXW + k] * w[MAXW + b] * part;
				}
			U[3 * pt + c] = sum * vol;
		}
	}
}
