/* uv.c: interpolation of leaflet positions between meshes (uv.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "design/mesh.h"
#include "design/ring.h"
#include "stream/stream.h"
#include "design/uv.h"

long *
mv_uv_grid(const mv_layout *L, const double *j, const double *k, long nv)
{
	long n = L->N * L->kR, *g = mv_alloc((size_t)n, sizeof *g), i;

	if (!g)
		return NULL;
	for (i = 0; i < n; i++)
		g[i] = -1;
	for (i = 0; i < nv; i++)
		if (j[i] >= 1 && j[i] <= L->N && k[i] >= 1 && k[i] <= L->kR)
			g[((long)k[i] - 1) * L->N + (long)j[i] - 1] = i;
	return g;
}

typedef struct {
	mv_layout L;
	mv_ring_opts ring;
	const double *x, *y, *z, *j, *k;
	long nv, *grid;
} mesh;

static int
open_mesh(mesh *m, const mv_stream *s, mv_err *e)
{
	const mv_table *v = mv_stream_table(s, "vertices");
	long N;

	memset(m, 0, sizeof *m);
	mv_ring_defaults(&m->ring);
	if (!v || mv_meta_long(s, "N", &N, e) ||
	    mv_meta_double(s, "anterior_angle", &m->ring.anterior, e))
		return v ? 1 : mv_err_set(e, "no vertices section");
	m->x = mv_table_num(v, "x"), m->y = mv_table_num(v, "y"), m->z = mv_table_num(v, "z");
	m->j = mv_table_num(v, "j"), m->k = mv_table_num(v, "k");
	if (!m->j || !m->k || N < 4 || N % 2)
		return mv_err_set(e, "vertices: need mesh columns j and k and an even N");
	m->ring.N = N;
	m->nv = v->n;
	if (mv_layout_of(&m->L, s, N, e))
		return 1;
	if (!(m->grid = mv_uv_grid(&m->L, m->j, m->k, m->nv)))
		return mv_err_set(e, "out of memory");
	return 0;
}

/* Source column c (1-based) below which theta falls, and the weight of the
 * next column (cyclic: theta_1 + 2 pi follows theta_N). */
static long
bracket(const mesh *m, double theta, double *w)
{
	long lo = 1, hi = m->L.N, mid, N = m->L.N;
	double t0 = mv_ring_theta(&m->ring, 0), t1, t2;

	while (theta < t0)
		theta += 2 * M_PI;
	while (theta >= t0 + 2 * M_PI)
		theta -= 2 * M_PI;
	while (lo < hi) {   /* largest c with theta_c <= theta */
		mid = (lo + hi + 1) / 2;
		if (mv_ring_theta(&m->ring, mid - 1) <= theta)
			lo = mid;
		else
			hi = mid - 1;
	}
	t1 = mv_ring_theta(&m->ring, lo - 1);
	t2 = lo == N ? t0 + 2 * M_PI : mv_ring_theta(&m->ring, lo);
	*w = (theta - t1) / (t2 - t1);
	return lo;
}

/* Position of column c of m at distance d below the ring, into P; 0 when
 * not available (strict and a point is missing).  Not strict, below the
 * column's lowest row the last two rows are extrapolated linearly (so
 * that extrapolated points keep their spacing). */
static int
column_at(const mesh *m, long c, double d, int strict, double P[3])
{
	double kr = (double)m->L.kR - d * (double)m->L.N, f;
	long k0 = (long)floor(kr), kmin = mv_layout_kmin(&m->L, c), v0, v1;

	f = kr - (double)k0;
	if (k0 > m->L.kR || (k0 == m->L.kR && f > 0))
		return 0;
	if (k0 < kmin) {
		if (strict || kmin >= m->L.kR)
			return 0;
		k0 = kmin;
		f = kr - (double)kmin;
	}
	if (k0 == m->L.kR)
		f = 0;
	v0 = m->grid[(k0 - 1) * m->L.N + c - 1];
	v1 = f != 0 ? m->grid[k0 * m->L.N + c - 1] : v0;
	if (v0 < 0 || v1 < 0)
		return 0;
	P[0] = (1 - f) * m->x[v0] + f * m->x[v1];
	P[1] = (1 - f) * m->y[v0] + f * m->y[v1];
	P[2] = (1 - f) * m->z[v0] + f * m->z[v1];
	return 1;
}

int
mv_uv_interp(const mv_stream *src, const mv_stream *dst, int strict, double *X, char *ok,
             mv_err *e)
{
	mesh s, d;
	double w, dist, P[3], Q[3];
	long i, c;
	int rc = 1;

	memset(&d, 0, sizeof d);
	if (open_mesh(&s, src, e) || open_mesh(&d, dst, e))
		goto done;
	for (i = 0; i < d.nv; i++) {
		ok[i] = 0;
		if (d.j[i] < 1 || d.k[i] < 1)
			continue;
		dist = ((double)d.L.kR - d.k[i]) / (double)d.L.N;
		c = bracket(&s, mv_ring_theta(&d.ring, (long)d.j[i] - 1), &w);
		/* a column of weight 0 is not needed (an exact match in theta) */
		if ((w < 1 && !column_at(&s, c, dist, strict, P)) ||
		    (w > 0 && !column_at(&s, c == s.L.N ? 1 : c + 1, dist, strict, Q)))
			continue;
		if (w == 0)
			memcpy(Q, P, sizeof Q);
		if (w == 1)
			memcpy(P, Q, sizeof P);
		X[3 * i] = (1 - w) * P[0] + w * Q[0];
		X[3 * i + 1] = (1 - w) * P[1] + w * Q[1];
		X[3 * i + 2] = (1 - w) * P[2] + w * Q[2];
		ok[i] = 1;
	}
	rc = 0;
done:
	free(s.grid);
	free(d.grid);
	return rc;
}

static int
is_free(const mv_col *reg, long i)
{
	const char *r = mv_col_str(reg, i);

	return strcmp(r, MV_REGION_RING) && strcmp(r, MV_REGION_PAPILLARY);
}

/* Vertex of (tree t, node i) in a stream's chordae, per tree a table of
 * node -> vertex over nodes 0..2N. */
static long *
tree_table(const mv_table *v, long N)
{
	const double *tr = mv_table_num(v, "tree"), *nd = mv_table_num(v, "node");
	long *tab = mv_alloc((size_t)(MV_NTREES * 2 * N), sizeof *tab), i;

	if (!tab || !tr || !nd) {
		free(tab);
		return NULL;
	}
	for (i = 0; i < MV_NTREES * 2 * N; i++)
		tab[i] = -1;
	for (i = 0; i < v->n; i++)
		if (tr[i] >= 1 && tr[i] <= MV_NTREES && nd[i] >= 0 && nd[i] < 2 * N)
			tab[((long)tr[i] - 1) * 2 * N + (long)nd[i]] = i;
	return tab;
}

/* Leaflet vertex of the leftmost (right = 0) or rightmost descendant
 * leaf of heap node i in tree t. */
static long
leaf_vertex(const mesh *m, const mv_tree_info *t, long i, int right)
{
	long slot = i, j;

	while (slot < t->leaves)
		slot = 2 * slot + right;
	j = t->first + slot - t->leaves;
	return m->grid[(mv_layout_katt(&m->L, j) - 1) * m->L.N + j - 1];
}

static int
guess_trees(const mesh *s, const mv_table *sv, const mesh *d, mv_table *dv, mv_err *e)
{
	long *st = tree_table(sv, s->L.N), *dt = tree_table(dv, d->L.N), i, a, b, par, vl, vr;
	double *x = mv_table_num(dv, "x"), *y = mv_table_num(dv, "y"), *z = mv_table_num(dv, "z");
	mv_tree_info tr[MV_NTREES];
	int t, rc = 0;

	if (!st || !dt) {
		free(st), free(dt);
		return mv_err_set(e, "vertices: need columns tree and node");
	}
	mv_mesh_trees(d->L.N, tr);
	for (t = 0; t < MV_NTREES && !rc; t++)
		for (i = 1; i < tr[t].leaves && !rc; i++) {   /* parents before children */
			b = dt[t * 2 * d->L.N + i];
			a = i < 2 * s->L.N ? st[t * 2 * s->L.N + i] : -1;
			par = dt[t * 2 * d->L.N + i / 2];
			vl = leaf_vertex(d, &tr[t], i, 0), vr = leaf_vertex(d, &tr[t], i, 1);
			if (b < 0 || par < 0 || vl < 0 || vr < 0) {
				rc = mv_err_set(e, "tree %d: node %ld or its parent or leaves missing", t + 1, i);
			} else if (a >= 0) {
				x[b] = s->x[a], y[b] = s->y[a], z[b] = s->z[a];
			} else {
				x[b] = 0.5 * x[par] + 0.25 * (x[vl] + x[vr]);
				y[b] = 0.5 * y[par] + 0.25 * (y[vl] + y[vr]);
				z[b] = 0.5 * z[par] + 0.25 * (z[vl] + z[vr]);
			}
		}
	free(st);
	free(dt);
	return rc;
}

int
mv_uv_guess(const mv_stream *src, mv_stream *dst, mv_err *e)
{
	mv_table *dv = mv_stream_table(dst, "vertices");
	const mv_table *sv = mv_stream_table(src, "vertices");
	const mv_col *reg = dv ? mv_table_word(dv, "region") : NULL;
	double *X = NULL, *x, *y, *z;
	char *ok = NULL;
	mesh s, d;
	long i;
	int rc = 1;

	memset(&s, 0, sizeof s), memset(&d, 0, sizeof d);
	if (!dv || !sv || !reg)
		return mv_err_set(e, "guess: both streams need vertices with a region");
	if (!(X = mv_alloc(3 * (size_t)dv->n, sizeof *X)) || !(ok = mv_alloc((size_t)dv->n, 1))) {
		mv_err_set(e, "out of memory");
		goto done;
	}
	if (mv_uv_interp(src, dst, 0, X, ok, e))
		goto done;
	x = mv_table_num(dv, "x"), y = mv_table_num(dv, "y"), z = mv_table_num(dv, "z");
	for (i = 0; i < dv->n; i++)
		if (ok[i] && is_free(reg, i))
			x[i] = X[3 * i], y[i] = X[3 * i + 1], z[i] = X[3 * i + 2];
	rc = open_mesh(&s, src, e) || open_mesh(&d, dst, e) || guess_trees(&s, sv, &d, dv, e);
done:
	free(X);
	free(ok);
	free(s.grid);
	free(d.grid);
	return rc;
}
