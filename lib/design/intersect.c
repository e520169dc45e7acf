/* intersect.c: triangle-triangle intersection between the two leaflets.
 * Two triangles that are not coplanar meet exactly when an edge of one
 * crosses the other (the segment they share ends on such edges), so the
 * test is six segment-triangle tests (Moller-Trumbore, closed bounds). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "design/intersect.h"
#include "stream/stream.h"

static void
sub(double *r, const double *a, const double *b)
{
	r[0] = a[0] - b[0], r[1] = a[1] - b[1], r[2] = a[2] - b[2];
}

static void
cross(double *r, const double *a, const double *b)
{
	r[0] = a[1] * b[2] - a[2] * b[1];
	r[1] = a[2] * b[0] - a[0] * b[2];
	r[2] = a[0] * b[1] - a[1] * b[0];
}

static double
dot(const double *a, const double *b)
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Does segment a-b cross triangle t?  Solves a + s (b - a) = t0 + u e1 +
 * v e2 with s, u, v, 1 - u - v in [0, 1]. */
static int
segment_hits(const double *a, const double *b, const double *t[3])
{
	double d[3], e1[3], e2[3], p[3], q[3], w[3], det, u, v, s;

	sub(d, b, a);
	sub(e1, t[1], t[0]);
	sub(e2, t[2], t[0]);
	cross(p, d, e2);
	det = dot(e1, p);
	if (fabs(det) <= 1e-14 * sqrt(dot(d, d) * dot(e1, e1) * dot(e2, e2)))
		return 0;   /* parallel to the plane */
	sub(w, a, t[0]);
	u = dot(w, p) / det;
	if (u < 0 || u > 1)
		return 0;
	cross(q, w, e1);
	v = dot(d, q) / det;
	if (v < 0 || u + v > 1)
		return 0;
	s = dot(e2, q) / det;
	return s >= 0 && s <= 1;
}

int
mv_intersect_triangles(const double *p[3], const double *q[3])
{
	int i;

	for (i = 0; i < 3; i++)
		if (segment_hits(p[i], p[(i + 1) % 3], q) || segment_hits(q[i], q[(i + 1) % 3], p))
			return 1;
	return 0;
}

/* ---- the leaflet triangles --------------------------------------------- */

typedef struct {
	long n, cap;
	long (*v)[3];     /* vertex indices */
} tris;

static int
tris_add(tris *t, long a, long b, long c)
{
	if (t->n == t->cap) {
		long cap = t->cap ? 2 * t->cap : 256;
		long (*p)[3] = mv_grow(t->v, (size_t)cap, sizeof *p);
		if (!p)
			return 1;
		t->v = p, t->cap = cap;
	}
	t->v[t->n][0] = a, t->v[t->n][1] = b, t->v[t->n][2] = c;
	t->n++;
	return 0;
}

enum { SIDE_NONE, SIDE_ANT, SIDE_POST };

/* Leaflet of a quad from its corner regions (ring corners are neutral). */
static int
quad_side(const mv_col *region, const long c[4])
{
	int side = SIDE_NONE, i;

	for (i = 0; i < 4; i++) {
		const char *r = mv_col_str(region, c[i]);
		int s = !strcmp(r, MV_REGION_ANTERIOR)    ? SIDE_ANT
		        : !strcmp(r, MV_REGION_POSTERIOR) ? SIDE_POST
		                                          : -1;
		if (!strcmp(r, MV_REGION_RING))
			continue;
		if (s < 0 || (side != SIDE_NONE && s != side))
			return SIDE_NONE;
		side = s;
	}
	return side;
}

/* grid[(k)(J+1) + j] = vertex at (j, k), -1 if none. */
static long *
index_grid(const mv_table *v, long *J, long *K, mv_err *e)
{
	const double *j = mv_table_num(v, "j"), *k = mv_table_num(v, "k"), *layer = mv_table_num(v, "layer");
	long i, *g;

	*J = *K = 0;
	for (i = 0; i < v->n; i++)
		if (!layer || layer[i] == 0) {
			*J = (long)j[i] > *J ? (long)j[i] : *J;
			*K = (long)k[i] > *K ? (long)k[i] : *K;
		}
	/* the reader bounds j, k by the vertex count; a grid far larger than
	 * the mesh is still no mesh-built one, and not worth gigabytes */
	if ((double)(*J + 1) * (double)(*K + 2) > 64.0 * (double)v->n + 4096) {
		mv_err_set(e, "vertices: j up to %ld and k up to %ld for %ld vertices: not a mesh grid",
		           *J, *K, v->n);
		return NULL;
	}
	if (!(g = mv_alloc((size_t)(*J + 1) * (size_t)(*K + 2), sizeof *g))) {
		mv_err_set(e, "out of memory");
		return NULL;
	}
	for (i = 0; i < (*J + 1) * (*K + 2); i++)
		g[i] = -1;
	for (i = 0; i < v->n; i++)
		if ((!layer || layer[i] == 0) && j[i] >= 1 && k[i] >= 1)
			g[(long)k[i] * (*J + 1) + (long)j[i]] = i;
	return g;
}

static int
leaflet_triangles(const mv_table *v, tris *ant, tris *post, mv_err *e)
{
	const mv_col *region = mv_table_word(v, "region");
	long J, K, j, k, *g;
	int rc = 0;

	if (!region || !mv_table_num(v, "j") || !mv_table_num(v, "k"))
		return mv_err_set(e, "vertices: expected columns region, j and k (an mv-mesh stream)");
	if (!(g = index_grid(v, &J, &K, e)))
		return 1;
	for (k = 1; k < K && !rc; k++)
		for (j = 1; j < J && !rc; j++) {
			long c[4] = {g[k * (J + 1) + j], g[k * (J + 1) + j + 1], g[(k + 1) * (J + 1) + j + 1],
			             g[(k + 1) * (J + 1) + j]};
			int side;
			tris *t;
			if (c[0] < 0 || c[1] < 0 || c[2] < 0 || c[3] < 0)
				continue;
			if ((side = quad_side(region, c)) == SIDE_NONE)
				continue;
			t = side == SIDE_ANT ? ant : post;
			rc = tris_add(t, c[0], c[1], c[2]) || tris_add(t, c[0], c[2], c[3]);
		}
	free(g);
	return rc ? mv_err_set(e, "out of memory") : 0;
}

/* ---- buckets ------------------------------------------------------------ */

typedef struct {
	double lo[3], h;
	long n[3];
	long *start, *item;   /* CSR: triangles of cell c are item[start[c] .. start[c+1]) */
} buckets;

static void
tri_box(const double *X, const long t[3], double lo[3], double hi[3])
{
	int a, i;

	for (a = 0; a < 3; a++) {
		lo[a] = DBL_MAX, hi[a] = -DBL_MAX;
		for (i = 0; i < 3; i++) {
			lo[a] = fmin(lo[a], X[3 * t[i] + a]);
			hi[a] = fmax(hi[a], X[3 * t[i] + a]);
		}
	}
}

static void
cell_range(const buckets *b, const double lo[3], const double hi[3], long c0[3], long c1[3])
{
	int a;

	for (a = 0; a < 3; a++) {
		c0[a] = (long)floor((lo[a] - b->lo[a]) / b->h);
		c1[a] = (long)floor((hi[a] - b->lo[a]) / b->h);
		c0[a] = c0[a] < 0 ? 0 : c0[a] >= b->n[a] ? b->n[a] - 1 : c0[a];
		c1[a] = c1[a] < 0 ? 0 : c1[a] >= b->n[a] ? b->n[a] - 1 : c1[a];
	}
}

/* Loops `cell` over the cells from c0 to c1 (inclusive, x fastest). */
#define FOR_CELLS(b, c0, c1, cell)                                              \
	for (long i2_ = c0[2]; i2_ <= c1[2]; i2_++)                                  \
		for (long i1_ = c0[1]; i1_ <= c1[1]; i1_++)                              \
			for (long i0_ = c0[0], cell = 0; i0_ <= c1[0] &&                     \
			     ((cell = (i2_ * (b)->n[1] + i1_) * (b)->n[0] + i0_), 1); i0_++)

static int
buckets_build(buckets *b, const double *X, const tris *t)
{
	double lo[3], hi[3], glo[3] = {DBL_MAX, DBL_MAX, DBL_MAX}, ghi[3] = {-DBL_MAX, -DBL_MAX, -DBL_MAX}, ext = 0;
	long r, c0[3], c1[3], ncell;
	int a;

	for (r = 0; r < t->n; r++) {
		tri_box(X, t->v[r], lo, hi);
		for (a = 0; a < 3; a++) {
			glo[a] = fmin(glo[a], lo[a]), ghi[a] = fmax(ghi[a], hi[a]);
			ext += hi[a] - lo[a];
		}
	}
	b->h = t->n ? fmax(ext / (double)t->n, 1e-12) : 1;
	for (a = 0; a < 3; a++) {
		b->lo[a] = t->n ? glo[a] : 0;
		b->n[a] = t->n ? (long)((ghi[a] - glo[a]) / b->h) + 1 : 1;
		b->n[a] = b->n[a] > 200 ? 200 : b->n[a];
	}
	b->h = fmax(b->h, fmax((ghi[0] - glo[0]) / 200, fmax((ghi[1] - glo[1]) / 200, (ghi[2] - glo[2]) / 200)));
	ncell = b->n[0] * b->n[1] * b->n[2];
	if (!(b->start = mv_alloc((size_t)ncell + 2, sizeof *b->start)))
		return 1;
	for (r = 0; r < t->n; r++) {   /* count, then fill: CSR */
		tri_box(X, t->v[r], lo, hi);
		cell_range(b, lo, hi, c0, c1);
		FOR_CELLS(b, c0, c1, cell) b->start[cell + 2]++;
	}
	for (r = 2; r <= ncell + 1; r++)
		b->start[r] += b->start[r - 1];
	if (!(b->item = mv_alloc((size_t)b->start[ncell + 1], sizeof *b->item)))
		return 1;
	for (r = 0; r < t->n; r++) {
		tri_box(X, t->v[r], lo, hi);
		cell_range(b, lo, hi, c0, c1);
		FOR_CELLS(b, c0, c1, cell) b->item[b->start[cell + 1]++] = r;
	}
	return 0;
}

static void
record(mv_intersect *r, const double *X, const long *ta, const long *tp)
{
	int a;

	if (r->pairs++)
		return;
	r->first[0] = ta[0], r->first[1] = tp[0];
	for (a = 0; a < 3; a++)
		r->where[a] = (X[3 * ta[0] + a] + X[3 * ta[1] + a] + X[3 * ta[2] + a]) / 3;
}

/* Tests every anterior triangle against the posterior ones near it. */
static int
count_pairs(const double *X, const tris *ant, const tris *post, mv_intersect *res)
{
	buckets b;
	long *seen, r, c0[3], c1[3];
	double lo[3], hi[3];
	int rc = 1;

	memset(&b, 0, sizeof b);
	if (!(seen = mv_alloc((size_t)post->n, sizeof *seen)) || buckets_build(&b, X, post))
		goto out;
	for (r = 0; r < post->n; r++)
		seen[r] = -1;
	for (r = 0; r < ant->n; r++) {
		const double *p[3] = {X + 3 * ant->v[r][0], X + 3 * ant->v[r][1], X + 3 * ant->v[r][2]};
		tri_box(X, ant->v[r], lo, hi);
		cell_range(&b, lo, hi, c0, c1);
		FOR_CELLS(&b, c0, c1, cell) {
			long m;
			for (m = b.start[cell]; m < b.start[cell + 1]; m++) {
				long q = b.item[m];
				const double *qq[3] = {X + 3 * post->v[q][0], X + 3 * post->v[q][1], X + 3 * post->v[q][2]};
				if (seen[q] == r)
					continue;
				seen[q] = r;
				if (mv_intersect_triangles(p, qq))
					record(res, X, ant->v[r], post->v[q]);
			}
		}
	}
	rc = 0;
out:
	free(seen), free(b.start), free(b.item);
	return rc;
}

int
mv_intersect_leaflets(const mv_stream *s, mv_intersect *res, mv_err *e)
{
	const mv_table *v = mv_stream_table(s, "vertices");
	tris ant = {0, 0, NULL}, post = {0, 0, NULL};
	const double *x, *y, *z;
	double *X;
	long i;
	int rc;

	memset(res, 0, sizeof *res);
	if (!v)
		return mv_err_set(e, "no vertices section");
	x = mv_table_num(v, "x"), y = mv_table_num(v, "y"), z = mv_table_num(v, "z");
	if (!(X = mv_alloc(3 * (size_t)v->n, sizeof *X)))
		return mv_err_set(e, "out of memory");
	for (i = 0; i < v->n; i++)
		X[3 * i] = x[i], X[3 * i + 1] = y[i], X[3 * i + 2] = z[i];
	rc = leaflet_triangles(v, &ant, &post, e);
	if (!rc && count_pairs(X, &ant, &post, res))
		rc = mv_err_set(e, "out of memory");
	res->tri_ant = ant.n, res->tri_post = post.n;
	free(X), free(ant.v), free(post.v);
	return rc;
}
