/* interact.c: spreading and interpolation of interact.h.  The weight of
 * grid node (i, j, k) of component c for point p is w_0(i) w_1(j) w_2(k)
 * / (h_0 h_1 h_2), w_d = phi(X_d/h_d - node_d) times the image sign, from
 * the face set along d when d = c, else the centre set; map[c][d] turns a
 * node index (possibly off the grid) into a stored offset, so the loops
 * never branch on the boundary.  Where a point's support is plain (no
 * wrap, no image) on every axis, its nodes are a box of consecutive
 * offsets and the loops run on strides instead (the same sums in the same
 * order: the same bits). */
#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "fluid/grid.h"
#include "ib/interact.h"
#include "ib/kernel.h"
#include "base/simd.h"

#define PAD MV_INTERACT_PAD
#define MAXW MV_KERNEL_MAXW
/* the point loops inline their kernels, so the AVX2 clones vectorize them */
#define POINT_FN static inline __attribute__((always_inline))

/* Four lanes (GCC and clang vector extension): two SSE2 operations, one
 * AVX2; each lane rounds as the scalar operation would. */
typedef double v4 __attribute__((vector_size(32)));
#define LOAD4(v, p) memcpy(&(v), (p), sizeof(v))   /* unaligned; a function would pass v4 by value */

/* Stored index and sign of node i of an axis of n cells: the grid's rule
 * (mv_grid_mirror), except that the wall faces themselves get sign 0
 * (no unknown there: a force spread onto one is dropped, and u is 0 on
 * it).  A table of its own because a kernel reaches deeper than the
 * grid's two-deep stencil tables. */
static void
node_map(int bc, int face, int n, int i, int *to, double *sign)
{
	mv_grid_mirror(bc, face, n, bc == MV_BC_FREESLIP ? 1 : -1, i, to, sign);
	if (face && bc != MV_BC_PERIODIC && (i == 0 || i == n))
		*sign = 0;
}

static int
table_len(const mv_interact *it, int d)
{
	return (d < it->g->dim ? it->g->n[d] : 1) + 2 * PAD + 1;
}

/* to, sgn and plain of axis d, set f (1: faces along d). */
static int
set_tables(mv_interact *it, int d, int f, mv_err *e)
{
	const mv_grid *g = it->g;
	int len = table_len(it, d), i, j, m = d < g->dim ? (f ? g->u[d].m[d] : g->p.m[d]) : 1;

	it->to[d][f] = mv_alloc((size_t)len, sizeof(int));
	it->sgn[d][f] = mv_alloc((size_t)len, sizeof(double));
	it->plain[d][f] = mv_alloc((size_t)len, 1);
	if (!it->to[d][f] || !it->sgn[d][f] || !it->plain[d][f])
		return mv_err_set(e, "interact: out of memory");
	for (i = 0; i < len; i++) {
		int to = 0;
		double sign = 1;
		if (d < g->dim) {
			node_map(g->bc[d], f, g->n[d], i - PAD, &to, &sign);
			if (to < 0 || to >= m)   /* beyond one reflection: never used */
				to = 0, sign = 0;
		}
		it->to[d][f][i] = to, it->sgn[d][f][i] = sign;
	}
	for (i = 0; i < len; i++) {
		int ok = i + it->sup[d] <= len;
		for (j = 0; ok && j < it->sup[d]; j++)
			ok = it->to[d][f][i + j] == it->to[d][f][i] + j && it->sgn[d][f][i + j] == 1;
		it->plain[d][f][i] = (unsigned char)ok;
	}
	return 0;
}

static int
map_table(mv_interact *it, int c, int d, mv_err *e)
{
	const mv_stag *s = &it->g->u[c];
	const int *to = it->to[d][d == c];
	int len = table_len(it, d), i;

	if (!(it->map[c][d] = mv_alloc((size_t)len, sizeof(int))))
		return mv_err_set(e, "interact: out of memory");
	for (i = 0; i < len; i++)
		it->map[c][d][i] = d < it->g->dim ? (int)(to[i] * s->st[d]) : 0;
	return 0;
}

int
mv_interact_init(mv_interact *it, const mv_grid *g, int kind, mv_err *e)
{
	int c, d, f;

	*it = (mv_interact){.g = g, .kind = kind};
	if (kind < 0 || kind >= MV_NKERNELS)
		return mv_err_set(e, "interact: unknown kernel %d", kind);
	for (d = 0; d < 3; d++) {
		it->sup[d] = d < g->dim ? mv_kernel_support(kind) : 1;
		if (d < g->dim && g->n[d] < it->sup[d])
			return mv_err_set(e, "interact: %d cells along axis %d, the %s kernel needs %d",
			                  g->n[d], d, mv_kernel_name(kind), it->sup[d]);
	}
	it->box5 = it->sup[0] == 5 && it->sup[1] == 5 && it->sup[2] == 5;
	for (d = 0; d < 3; d++)
		for (f = 0; f < 2; f++)
			if (set_tables(it, d, f, e))
				return 1;
	for (c = 0; c < g->dim; c++)
		for (d = 0; d < 3; d++)
			if (map_table(it, c, d, e))
				return 1;
	if (!(it->rowslot = mv_alloc((size_t)g->n[1] * (g->dim == 3 ? g->n[2] : 1) + 1, sizeof *it->rowslot)))
		return mv_err_set(e, "interact: out of memory");
	return 0;
}

void
mv_interact_free(mv_interact *it)
{
	int c, d;

	for (d = 0; d < 3; d++) {
		for (c = 0; c < 3; c++)
			free(it->map[c][d]);
		for (c = 0; c < 2; c++)
			free(it->to[d][c]), free(it->sgn[d][c]), free(it->plain[d][c]);
	}
	free(it->first), free(it->w), free(it->base), free(it->order), free(it->rowslot), free(it->x), free(it->cell);
	free(it->count);
	*it = (mv_interact){0};
}

/* mv_grow of *p to n elements of size sz, storing the result; 0 when out
 * of memory (*p kept, for mv_interact_free). */
static int
grow(void *p, size_t n, size_t sz)
{
	void *q = mv_grow(*(void **)p, n, sz);

	if (q)
		*(void **)p = q;
	return q != NULL;
}

static int
reserve(mv_interact *it, long np, mv_err *e)
{
	size_t n = (size_t)np + 1;
	int ok = 1;

	if (np <= it->cap)
		return 0;
	ok &= grow(&it->first, n * 6, sizeof *it->first);
	ok &= grow(&it->w, n * 6 * MAXW, sizeof *it->w);
	ok &= grow(&it->base, n * 3, sizeof *it->base);
	ok &= grow(&it->order, n, sizeof *it->order);
	ok &= grow(&it->x, n * 3, sizeof *it->x);
	ok &= grow(&it->cell, n, sizeof *it->cell);
	if (!ok)
		return mv_err_set(e, "interact: out of memory for %ld points", np);
	it->cap = np;
	return 0;
}

/* Position of point p along axis d, wrapped into a periodic box; 1 when
 * it is not finite or outside a wall (or nearer than the margin), with e
 * (may be NULL) saying so. */
POINT_FN int
coordinate(const mv_interact *it, const double *X, long p, int d, double *x, mv_err *e)
{
	const mv_grid *g = it->g;
	double lo = g->lo[d], L = g->n[d] * g->h[d], v = X[3 * p + d];

	if (!isfinite(v))
		return mv_err_set(e, "point %ld: coordinate %c is not finite", p, "xyz"[d]);
	if (g->bc[d] == MV_BC_PERIODIC) {   /* inside: what mv_grid_wrap gives, without its floor */
		*x = v >= lo && v < lo + L ? v : mv_grid_wrap(g, d, v);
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

/* Wrapped position and row key (the cell indices of every axis but x,
 * the last slowest) of point p; 1 (e set) when it is not allowed. */
POINT_FN int
locate(mv_interact *it, const double *X, long p, mv_err *e)
{
	const mv_grid *g = it->g;
	double *x = it->x + 3 * p;
	long key = 0;
	int d;

	x[2] = 0;
	for (d = 0; d < g->dim; d++)
		if (coordinate(it, X, p, d, &x[d], e))
			return 1;
	for (d = g->dim - 1; d >= 1; d--) {
		long c = (long)floor((x[d] - g->lo[d]) / g->h[d]);
		key = key * g->n[d] + (c < 0 ? 0 : c >= g->n[d] ? g->n[d] - 1 : c);
	}
	it->cell[p] = key;
	return 0;
}

/* Counting sort of the points by row key and the slot ranges of the
 * rows, in parallel: thread t counts and then places the points of its
 * share of them after those of the threads before it, so the order is
 * the serial sort's (by key, then by point). */
static int
bin(mv_interact *it, mv_err *e)
{
	const mv_grid *g = it->g;
	int n = g->n[g->dim - 1], T = omp_get_max_threads();
	long per = g->dim == 3 ? g->n[1] : 1, nk = n * per;

	if (T > it->ncount && !grow(&it->count, (size_t)T * (size_t)(nk + 1), sizeof *it->count))
		return mv_err_set(e, "interact: out of memory");
	it->ncount = T > it->ncount ? T : it->ncount;
#pragma omp parallel num_threads(T)
	{
		int t = omp_get_thread_num(), nt = omp_get_num_threads();
		long p0 = it->np * t / nt, p1 = it->np * (t + 1) / nt, *cnt = it->count + t * (nk + 1);
		memset(cnt, 0, (size_t)(nk + 1) * sizeof *cnt);
		for (long p = p0; p < p1; p++)
			cnt[it->cell[p]]++;
#pragma omp barrier
#pragma omp single
		{   /* cnt[b] of thread t becomes its first slot in row b */
			long at = 0;
			for (long b = 0; b < nk; b++) {
				it->rowslot[b] = at;
				for (int u = 0; u < nt; u++) {
					long *c = it->count + u * (nk + 1) + b, k = *c;
					*c = at, at += k;
				}
			}
			it->rowslot[nk] = at;
		}
		for (long p = p0; p < p1; p++)
			it->order[cnt[it->cell[p]]++] = p;
	}
	return 0;
}

/* Is the fast IB_5 box path the one for this grid? */
static inline int
box5(const mv_interact *it)
{
	return it->box5;
}

/* Both weight sets of every axis of slot i, from its wrapped position x
 * (image signs folded in where the support is not plain), and base
 * (which the IB_5 3D loops do without). */
POINT_FN void
slot_weights(mv_interact *it, long i, const double *x)
{
	const mv_grid *g = it->g;
	int c, d, f, j;

	for (d = 0; d < 3; d++) {
		double s = d < g->dim ? (x[d] - g->lo[d]) / g->h[d] : 0;
		for (f = 0; f < 2; f++) {
			long at = (i * 3 + d) * 2 + f, first = 0;
			double *w = it->w + at * MAXW;
			if (d < g->dim) {
				if (it->kind == MV_KERNEL_IB5)
					mv_kernel_ib5(s - (f ? 0 : 0.5), &first, w);
				else
					mv_kernel_weights(it->kind, s - (f ? 0 : 0.5), &first, w);
				first += PAD;
				if (!it->plain[d][f][first])
					for (j = 0; j < it->sup[d]; j++)
						w[j] *= it->sgn[d][f][first + j];
			} else {
				w[0] = 1, first = PAD;
			}
			it->first[at] = (int)first;
		}
	}
	for (c = 0; c < 3 && !box5(it); c++) {
		long b = 0;
		for (d = 0; d < 3 && c < g->dim && b >= 0; d++) {
			int fi = it->first[(i * 3 + d) * 2 + (d == c)];
			b = it->plain[d][d == c][fi] ? b + it->map[c][d][fi] : -1;
		}
		it->base[i * 3 + c] = b;
	}
}

/* locate for points from .. to - 1 (no message): 1 if one is bad. */
MV_SIMD_CLONES static int
locate_range(mv_interact *it, const double *X, long from, long to)
{
	int bad = 0;

	for (long p = from; p < to; p++)
		bad |= locate(it, X, p, NULL);
	return bad;
}

/* slot_weights for slots from .. to - 1 (the AVX2 clone rounds with
 * roundsd, not a call to floor). */
/* How many slots ahead the point loops fetch a point's own data (its
 * position, force or velocity, stored in point order: a gather the
 * long loop bodies would otherwise wait on). */
enum { AHEAD = 8 };

MV_SIMD_CLONES static void
weights_range(mv_interact *it, long from, long to)
{
	for (long i = from; i < to; i++) {
		if (i + AHEAD < to)
			__builtin_prefetch(it->x + 3 * it->order[i + AHEAD]);
		slot_weights(it, i, it->x + 3 * it->order[i]);
	}
}

int
mv_interact_prepare(mv_interact *it, long np, const double *X, mv_err *e)
{
	int bad = 0;

	if (reserve(it, np, e))
		return 1;
	it->np = np;
#pragma omp parallel reduction(| : bad)
	{
		int t = omp_get_thread_num(), T = omp_get_num_threads();
		bad |= locate_range(it, X, np * t / T, np * (t + 1) / T);
	}
	if (bad) {   /* the first bad point, named */
		for (long p = 0; p < np; p++)
			if (locate(it, X, p, e))
				return 1;
	}
	if (bin(it, e))
		return 1;
	/* weights in slot order, so the loops read them sequentially */
#pragma omp parallel
	{
		int t = omp_get_thread_num(), T = omp_get_num_threads();
		weights_range(it, np * t / T, np * (t + 1) / T);
	}
	return 0;
}

/* The nodes of slot i, component c: weights, offset tables and strides
 * per axis; base >= 0 (the first node's offset) when the support is plain. */
typedef struct {
	const double *w[3];
	const int *m[3], *to;   /* to: stored index along y */
	long base, st[3];
	int xplain;             /* the x nodes are consecutive, sign 1 */
} nodes;

POINT_FN void
slot_nodes(const mv_interact *it, long i, int c, nodes *nd)
{
	const int *fi = it->first + i * 6;
	const double *w = it->w + i * 6 * MAXW;
	const long *st = it->g->u[c].st;
	for (int d = 0; d < 3; d++) {
		int f = d == c;
		nd->w[d] = w + (2 * d + f) * MAXW;
		nd->m[d] = it->map[c][d] + fi[2 * d + f];
	}
	nd->to = it->to[1][c == 1] + fi[2 + (c == 1)];
	nd->xplain = it->plain[0][c == 0][fi[c == 0]];
	nd->base = box5(it) ? -1 : it->base[i * 3 + c];
	nd->st[0] = 1, nd->st[1] = st[1], nd->st[2] = it->g->dim == 3 ? st[2] : 0;
}

/* sum_kba w2[k] w1[b] w0[a] u[base + a + b s1 + k s2]: the rows' products
 * summed per x offset first (one independent sum per lane). */
static inline double
gather_box(const double *u, const nodes *nd, int n0, int n1, int n2)
{
	double acc[MAXW] = {0}, sum = 0;
	int a, b, k;

	for (k = 0; k < n2; k++)
		for (b = 0; b < n1; b++) {
			const double *row = u + nd->base + k * nd->st[2] + b * nd->st[1];
			double wkb = nd->w[2][k] * nd->w[1][b];
			for (a = 0; a < n0; a++)
				acc[a] += wkb * row[a];
		}
	for (a = 0; a < n0; a++)
		sum += nd->w[0][a] * acc[a];
	return sum;
}

/* The same sum through the offset tables (wraps and images). */
static double
gather_mapped(const double *u, const nodes *nd, const int *sup)
{
	double acc[MAXW] = {0}, sum = 0;
	int a, b, k;

	for (k = 0; k < sup[2]; k++)
		for (b = 0; b < sup[1]; b++) {
			const double *row = u + nd->m[2][k] + nd->m[1][b];
			double wkb = nd->w[2][k] * nd->w[1][b];
			for (a = 0; a < sup[0]; a++)
				acc[a] += wkb * row[nd->m[0][a]];
		}
	for (a = 0; a < sup[0]; a++)
		sum += nd->w[0][a] * acc[a];
	return sum;
}

/* gather_mapped for IB_5 in 3D, its x loop written out (one lane each):
 * the same sums in the same order. */
static inline double
gather5(const double *u, const nodes *nd)
{
	const int *m0 = nd->m[0], *m1 = nd->m[1], *m2 = nd->m[2];
	const double *w0 = nd->w[0], *w1 = nd->w[1], *w2 = nd->w[2];
	int o0 = m0[0], o1 = m0[1], o2 = m0[2], o3 = m0[3], o4 = m0[4];
	double a0 = 0, a1 = 0, a2 = 0, a3 = 0, a4 = 0;

	for (int k = 0; k < 5; k++)
		for (int b = 0; b < 5; b++) {
			const double *r = u + m2[k] + m1[b];
			double wkb = w2[k] * w1[b];
			a0 += wkb * r[o0], a1 += wkb * r[o1], a2 += wkb * r[o2], a3 += wkb * r[o3], a4 += wkb * r[o4];
		}
	return w0[0] * a0 + w0[1] * a1 + w0[2] * a2 + w0[3] * a3 + w0[4] * a4;
}

/* gather5 where the x nodes are consecutive (the usual case): r[0..3]
 * one vector loop (AVX2 where the clone runs), r[4] alone; the same
 * sums, so the same bits. */
static inline double
gather5x(const double *u, const nodes *nd)
{
	const int *m1 = nd->m[1], *m2 = nd->m[2];
	const double *w0 = nd->w[0], *w1 = nd->w[1], *w2 = nd->w[2];
	v4 acc = {0, 0, 0, 0};
	double a4 = 0;

	u += nd->m[0][0];
	for (int k = 0; k < 5; k++)
#pragma GCC unroll 5   /* w1 and m1 stay in registers */
		for (int b = 0; b < 5; b++) {
			const double *r = u + m2[k] + m1[b];
			double wkb = w2[k] * w1[b];
			v4 row;
			LOAD4(row, r);
			acc += wkb * row;
			a4 += wkb * r[4];
		}
	return w0[0] * acc[0] + w0[1] * acc[1] + w0[2] * acc[2] + w0[3] * acc[3] + w0[4] * a4;
}

POINT_FN double
interp_slot(const mv_interact *it, long i, int c, const double *u)
{
	nodes nd;

	slot_nodes(it, i, c, &nd);
	if (box5(it))
		return nd.xplain ? gather5x(u, &nd) : gather5(u, &nd);
	if (nd.base < 0)
		return gather_mapped(u, &nd, it->sup);
	return gather_box(u, &nd, it->sup[0], it->sup[1], it->sup[2]);
}

MV_SIMD_CLONES static void
interp_range(const mv_interact *it, long from, long to, double *const *u, double *U)
{
	for (long i = from; i < to; i++) {
		long p = it->order[i];
		if (i + AHEAD < to)
			__builtin_prefetch(U + 3 * it->order[i + AHEAD], 1);
		for (int c = 0; c < it->g->dim; c++)
			U[3 * p + c] = interp_slot(it, i, c, u[c]);
	}
}

void
mv_interact_interp(const mv_interact *it, double *const *u, double *U)
{
#pragma omp parallel
	{
		int t = omp_get_thread_num(), T = omp_get_num_threads();
		interp_range(it, it->np * t / T, it->np * (t + 1) / T, u, U);
	}
}

/* f[node] += F w over the nodes of nd whose stored y index lies in
 * [lo, hi) (own: that test per y node). */
static inline void
scatter_box(double *f, const nodes *nd, double F, const unsigned char *own, int n0, int n1, int n2)
{
	int a, b, k;

	for (k = 0; k < n2; k++)
		for (b = 0; b < n1; b++) {
			double *row = f + nd->base + k * nd->st[2] + b * nd->st[1];
			double wkb = F * nd->w[2][k] * nd->w[1][b];
			if (!own[b])
				continue;
			for (a = 0; a < n0; a++)
				row[a] += wkb * nd->w[0][a];
		}
}

static void
scatter_mapped(double *f, const nodes *nd, double F, const unsigned char *own, const int *sup)
{
	int a, b, k;

	for (k = 0; k < sup[2]; k++)
		for (b = 0; b < sup[1]; b++) {
			double *row = f + nd->m[2][k] + nd->m[1][b];
			double wkb = F * nd->w[2][k] * nd->w[1][b];
			if (!own[b])
				continue;
			for (a = 0; a < sup[0]; a++)
				row[nd->m[0][a]] += wkb * nd->w[0][a];
		}
}

/* scatter_mapped for IB_5 in 3D on the y planes b with own[b]. */
static inline void
scatter5(double *f, const nodes *nd, double F, const unsigned char *own)
{
	const int *m0 = nd->m[0], *m1 = nd->m[1], *m2 = nd->m[2];
	const double *w0 = nd->w[0], *w1 = nd->w[1], *w2 = nd->w[2];
	int o0 = m0[0], o1 = m0[1], o2 = m0[2], o3 = m0[3], o4 = m0[4];

	for (int k = 0; k < 5; k++)
		for (int b = 0; b < 5; b++) {
			double *r = f + m2[k] + m1[b], wkb = F * w2[k] * w1[b];
			if (!own[b])
				continue;
			r[o0] += wkb * w0[0], r[o1] += wkb * w0[1], r[o2] += wkb * w0[2];
			r[o3] += wkb * w0[3], r[o4] += wkb * w0[4];
		}
}

/* scatter5 where the x nodes are consecutive: r[0..3] one vector loop. */
static inline void
scatter5x(double *f, const nodes *nd, double F, const unsigned char *own)
{
	const int *m1 = nd->m[1], *m2 = nd->m[2];
	const double *w0 = nd->w[0], *w1 = nd->w[1], *w2 = nd->w[2];
	v4 w4;

	LOAD4(w4, w0);

	f += nd->m[0][0];
	for (int k = 0; k < 5; k++) {
#pragma GCC unroll 5
		for (int b = 0; b < 5; b++) {
			double *r = f + m2[k] + m1[b], wkb = F * w2[k] * w1[b];
			v4 sum;
			if (!own[b])
				continue;
			LOAD4(sum, r);
			sum += wkb * w4;
			memcpy(r, &sum, sizeof sum);
			r[4] += wkb * w0[4];
		}
	}
}

/* Slot i's part of f_c += S F_c on the y planes [lo, hi). */
POINT_FN void
spread_slot(const mv_interact *it, long i, int c, double F, double *f, int lo, int hi)
{
	unsigned char own[MAXW];
	int j, any = 0;
	nodes nd;

	slot_nodes(it, i, c, &nd);
	for (j = 0; j < it->sup[1]; j++)
		any |= (own[j] = nd.to[j] >= lo && nd.to[j] < hi);
	if (!any)
		return;
	if (box5(it) && nd.xplain)
		scatter5x(f, &nd, F, own);
	else if (box5(it))
		scatter5(f, &nd, F, own);
	else if (nd.base < 0)
		scatter_mapped(f, &nd, F, own, it->sup);
	else
		scatter_box(f, &nd, F, own, it->sup[0], it->sup[1], it->sup[2]);
}

static double
inv_volume(const mv_grid *g)
{
	double vol = 1;

	for (int d = 0; d < g->dim; d++)
		vol *= g->h[d];
	return 1 / vol;
}

MV_SIMD_CLONES static void
spread_range(const mv_interact *it, long from, long to, const double *F, double *const *f, int lo,
             int hi)
{
	double iv = inv_volume(it->g);
	long i;
	int c;

	for (i = from; i < to; i++) {
		long p = it->order[i];
		if (i + AHEAD < to)
			__builtin_prefetch(F + 3 * it->order[i + AHEAD]);
		for (c = 0; c < it->g->dim; c++)
			if (F[3 * p + c] != 0)
				spread_slot(it, i, c, F[3 * p + c] * iv, f[c], lo, hi);
	}
}

/* Does a point in y cell y touch a y plane in [lo, hi)?  Its nodes lie
 * within R cells of it, R = sup/2 + 1. */
static int
row_touches(const mv_interact *it, int y, int lo, int hi)
{
	int R = it->sup[1] / 2 + 1, j, f;

	for (f = 0; f < 2; f++)
		for (j = y - R; j <= y + R; j++) {
			int to = it->to[1][f][j + PAD];
			if (to >= lo && to < hi)
				return 1;
		}
	return 0;
}

/* Points in y cell y (all z cells). */
static double
y_count(const mv_interact *it, int y)
{
	int ny = it->g->n[1], nz = it->g->dim == 3 ? it->g->n[2] : 1;
	long sum = 0;

	for (int z = 0; z < nz; z++)
		sum += it->rowslot[(long)z * ny + y + 1] - it->rowslot[(long)z * ny + y];
	return (double)sum;
}

/* The y planes [*lo, *hi) of thread t of T: about equal shares of the
 * points' nodes (cell counts smeared over the support). */
static void
thread_planes(const mv_interact *it, int t, int T, int *lo, int *hi)
{
	int n = it->g->n[1], y, j, R = it->sup[1] / 2;
	double total = 0, cum = 0, part[2] = {(double)t / T, (double)(t + 1) / T};

	for (y = 0; y < n; y++)
		total += y_count(it, y);
	*lo = t == 0 ? 0 : n, *hi = t == T - 1 ? n + 1 : n;   /* n: a face plane of a wall */
	for (y = 0; y < n; y++) {
		double wy = 0;
		for (j = y - R; j <= y + R; j++)
			if (j >= 0 && j < n)
				wy += y_count(it, j) / (2 * R + 1);
		if (t > 0 && *lo == n && cum + wy / 2 >= part[0] * total)
			*lo = y;
		if (t < T - 1 && *hi == n && cum + wy / 2 >= part[1] * total)
			*hi = y;
		cum += wy;
	}
	if (*hi < *lo)
		*hi = *lo;
}

/* In parallel: thread t owns the y planes [lo, hi) (the points sit in
 * sheets across z in the chamber: y splits them evenly) and takes the
 * rows whose points can reach them, in row order (each node's terms in
 * slot order). */
void
mv_interact_spread(const mv_interact *it, const double *F, double *const *f)
{
	int ny = it->g->n[1], nz = it->g->dim == 3 ? it->g->n[2] : 1;

	if (omp_get_max_threads() < 2) {
		mv_interact_spread_serial(it, F, f);
		return;
	}
#pragma omp parallel
	{
		int lo, hi;
		thread_planes(it, omp_get_thread_num(), omp_get_num_threads(), &lo, &hi);
		for (int z = 0; z < nz && lo < hi; z++)
			for (int y = 0; y < ny; y++) {
				long r = (long)z * ny + y;
				if (it->rowslot[r + 1] > it->rowslot[r] && row_touches(it, y, lo, hi))
					spread_range(it, it->rowslot[r], it->rowslot[r + 1], F, f, lo, hi);
			}
	}
}

void
mv_interact_spread_serial(const mv_interact *it, const double *F, double *const *f)
{
	spread_range(it, 0, it->np, F, f, 0, it->g->n[1] + 1);
}
