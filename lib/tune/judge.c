/* judge.c: the numbers a tuner judges a design by (judge.h). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "stream/force.h"
#include "stream/stream.h"
#include "design/params.h"
#include "design/mesh.h"
#include "design/ring.h"
#include "stream/info.h"
#include "design/intersect.h"
#include "tune/judge.h"

typedef struct {
	const double *x, *y, *z, *j, *k;
	const mv_col *reg;
	long n, N;
	int ant, post, ring, pap;   /* region codes, -1 when absent */
} verts;

static int
verts_get(const mv_stream *s, verts *v, mv_err *e)
{
	const mv_table *t = mv_stream_table(s, "vertices");

	if (!t)
		return mv_err_set(e, "no vertices section");
	v->x = mv_table_num(t, "x");
	v->y = mv_table_num(t, "y");
	v->z = mv_table_num(t, "z");
	v->j = mv_table_num(t, "j");
	v->k = mv_table_num(t, "k");
	v->reg = mv_table_word(t, "region");
	v->n = t->n;
	if (!v->x || !v->y || !v->z || !v->j || !v->k || !v->reg)
		return mv_err_set(e, "vertices: expected columns x y z region j k");
	if (mv_meta_long(s, "N", &v->N, e))
		return 1;
	v->ant = mv_col_find(v->reg, MV_REGION_ANTERIOR);
	v->post = mv_col_find(v->reg, MV_REGION_POSTERIOR);
	v->ring = mv_col_find(v->reg, MV_REGION_RING);
	v->pap = mv_col_find(v->reg, MV_REGION_PAPILLARY);
	return 0;
}

static double
dist(const verts *v, long a, long b)
{
	double dx = v->x[a] - v->x[b], dy = v->y[a] - v->y[b], dz = v->z[a] - v->z[b];

	return sqrt(dx * dx + dy * dy + dz * dz);
}

/* Distance from vertex a to the nearest vertex of region code other. */
static double
nearest(const verts *v, long a, int other)
{
	double best = INFINITY;
	long i;

	for (i = 0; i < v->n; i++)
		if (v->reg->code[i] == other)
			best = fmin(best, dist(v, a, i));
	return best;
}

/* The free edge of leaflet `side` (0 anterior, 1 posterior) against the
 * other leaflet. */
static void
free_edge(const verts *v, const mv_layout *L, int side, mv_judge *jd)
{
	int self = side ? v->post : v->ant, other = side ? v->ant : v->post;
	long i;

	jd->edge[side] = jd->touching[side] = 0;
	jd->gap[side] = 0;
	for (i = 0; i < v->n; i++) {
		double d;
		if (v->reg->code[i] != self || (long)v->k[i] != mv_layout_kmin(L, (long)v->j[i]))
			continue;
		d = nearest(v, i, other);
		jd->edge[side]++;
		jd->touching[side] += d <= jd->touch;
		jd->gap[side] = fmax(jd->gap[side], d);
	}
}

/* Ring points in j order; perimeter, area, extents. */
static int
ring_shape(const verts *v, mv_judge *jd, mv_err *e)
{
	double *rx = mv_alloc((size_t)v->N, sizeof *rx), *ry = mv_alloc((size_t)v->N, sizeof *ry);
	double lo[2] = {DBL_MAX, DBL_MAX}, hi[2] = {-DBL_MAX, -DBL_MAX};
	long i, m = 0;

	if (!rx || !ry) {
		free(rx);
		free(ry);
		return mv_err_set(e, "out of memory");
	}
	for (i = 0; i < v->n; i++) {
		long j = (long)v->j[i] - 1;
		if (v->reg->code[i] != v->ring || j < 0 || j >= v->N)
			continue;
		rx[j] = v->x[i];
		ry[j] = v->y[i];
		lo[0] = fmin(lo[0], rx[j]), hi[0] = fmax(hi[0], rx[j]);
		lo[1] = fmin(lo[1], ry[j]), hi[1] = fmax(hi[1], ry[j]);
		m++;
	}
	jd->perimeter = 0;
	for (i = 0; m == v->N && i < m; i++)
		jd->perimeter += hypot(rx[(i + 1) % m] - rx[i], ry[(i + 1) % m] - ry[i]);
	jd->area = m == v->N ? fabs(mv_polygon_area(rx, ry, m)) : 0;
	jd->width_x = hi[0] - lo[0];
	jd->width_y = hi[1] - lo[1];
	jd->touch = m == v->N ? hypot(rx[1] - rx[0], ry[1] - ry[0]) : 0;
	free(rx);
	free(ry);
	return m == v->N ? 0 : mv_err_set(e, "ring: %ld points, expected N = %ld", m, v->N);
}

/* The distinct papillary roots: the ring's plane is z = 0. */
static void
roots(const verts *v, mv_judge *jd)
{
	long i;
	int r;

	jd->nroot = 0;
	for (i = 0; i < v->n; i++) {
		if (v->reg->code[i] != v->pap)
			continue;
		for (r = 0; r < jd->nroot; r++)
			if (jd->root[r][0] == v->x[i] && jd->root[r][1] == v->y[i] && jd->root[r][2] == v->z[i])
				break;
		if (r < jd->nroot || jd->nroot == MV_JUDGE_ROOTS)
			continue;
		jd->root[r][0] = v->x[i];
		jd->root[r][1] = v->y[i];
		jd->root[r][2] = v->z[i];
		jd->depth[r] = -v->z[i];
		jd->nroot++;
	}
}

/* Links far shorter than their law's length (judge.h). */
static int
collapsed(const mv_stream *s, mv_judge *jd, mv_err *e)
{
	const mv_table *v = mv_stream_table(s, "vertices"), *l = mv_stream_table(s, "links");
	mv_law *w;
	long r;

	jd->shortest = INFINITY;
	if (!l || !l->n)
		return 0;
	if (mv_force_laws(s, &w, e))
		return 1;
	for (r = 0; r < l->n; r++) {
		double ratio = w[r].len > 0 ? mv_force_length(v, l, r) / w[r].len : INFINITY;
		jd->collapsed += ratio < MV_JUDGE_SHORT;
		jd->shortest = fmin(jd->shortest, ratio);
	}
	free(w);
	return 0;
}

int
mv_judge_valve(const mv_stream *s, mv_judge *jd, mv_err *e)
{
	mv_layout L;
	verts v;

	memset(jd, 0, sizeof *jd);
	if (verts_get(s, &v, e) || ring_shape(&v, jd, e))
		return mv_err_prefix(e, "judging the valve");
	if (mv_layout_of(&L, s, v.N, e))
		return mv_err_prefix(e, "judging the valve");
	free_edge(&v, &L, 0, jd);
	free_edge(&v, &L, 1, jd);
	roots(&v, jd);
	if (mv_intersect_leaflets(s, &jd->cross, e) || collapsed(s, jd, e))
		return mv_err_prefix(e, "judging the valve");
	if (mv_info_link_stats(s, "tension", jd->tension, MV_INFO_MAXREG, &jd->ntension) > 0 ||
	    mv_info_link_stats(s, NULL, jd->length, MV_INFO_MAXREG, &jd->nlength) > 0 ||
	    mv_info_link_stats(s, "strain", jd->strain, MV_INFO_MAXREG, &jd->nstrain) > 0)
		return mv_err_set(e, "judging the valve: out of memory");
	return 0;
}
