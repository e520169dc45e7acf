/* partition.c: mv-model(7) section 7.2.  The valve ring alone would let fluid leak
 * round it; a web of stiff springs in the plane of the ring, held by
 * target points, closes the chamber around it.  Points are first
 * collected, then appended to the stream's tables in the order of
 * mv-model(7) section 7.8: rings, rays, net; ring springs, ray springs, net springs. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "stream/force.h"
#include "design/partition.h"
#include "stream/stream.h"

enum { NET_RING, NET_RAY, NET_GRID };
static const char *const region_names[] = {MV_REGION_NET_RING, MV_REGION_NET_RAY, MV_REGION_NET_GRID};

typedef struct {
	double (*p)[3];
	int *fam;
	long n, cap;
	long (*sp)[2];   /* springs, vertex indices of the whole stream */
	int *sfam;
	long ns, scap;
	long base;       /* index of the first new vertex */
} net;

/* Makes room for one more entry in the two parallel arrays *a (of asize
 * bytes) and *f (ints) holding n of cap. */
static int
reserve(void **a, size_t asize, int **f, long n, long *cap)
{
	long c = *cap ? 2 * *cap : 1024;
	void *p;
	int *q;

	if (n < *cap)
		return 0;
	if (!(p = mv_grow(*a, (size_t)c, asize)))
		return 1;
	*a = p;
	if (!(q = mv_grow(*f, (size_t)c, sizeof *q)))
		return 1;
	*f = q, *cap = c;
	return 0;
}

static long
add_point(net *w, double x, double y, int fam)
{
	void *p = w->p;
	int fail = reserve(&p, sizeof *w->p, &w->fam, w->n, &w->cap);

	w->p = p;
	if (fail)
		return -1;
	w->p[w->n][0] = x, w->p[w->n][1] = y, w->p[w->n][2] = 0;
	w->fam[w->n] = fam;
	return w->base + w->n++;
}

static int
add_spring(net *w, long a, long b, int fam)
{
	void *p = w->sp;
	int fail = reserve(&p, sizeof *w->sp, &w->sfam, w->ns, &w->scap);

	w->sp = p;
	if (fail)
		return 1;
	w->sp[w->ns][0] = a, w->sp[w->ns][1] = b;
	w->sfam[w->ns++] = fam;
	return 0;
}

static int
inside_box(double x, double y, double L)
{
	return fabs(x) < L && fabs(y) < L;
}

/* The valve's ring vertices P_j and the vertices below them, by j. */
typedef struct {
	long N;
	long *P, *Q;   /* vertex index of (j, kR) and (j, kR - 1), j = 0..N-1 */
	const double *x, *y, *z;
} ring_view;

static int
find_ring(const mv_table *v, ring_view *r, mv_err *e)
{
	const mv_col *reg = mv_table_word(v, "region");
	const double *j = mv_table_num(v, "j"), *k = mv_table_num(v, "k");
	long i, kR = 0;

	r->x = mv_table_num(v, "x"), r->y = mv_table_num(v, "y"), r->z = mv_table_num(v, "z");
	if (!reg || !j || !k)
		return mv_err_set(e, "partition: vertices need columns region, j and k");
	for (i = 0, r->N = 0; i < v->n; i++)
		if (!strcmp(mv_col_str(reg, i), MV_REGION_RING))
			r->N++, kR = (long)k[i];
	if (r->N < 3 || !(r->P = mv_alloc((size_t)r->N, sizeof *r->P)) ||
	    !(r->Q = mv_alloc((size_t)r->N, sizeof *r->Q)))
		return mv_err_set(e, r->N < 3 ? "partition: fewer than 3 ring vertices" : "out of memory");
	for (i = 0; i < r->N; i++)
		r->P[i] = r->Q[i] = -1;
	for (i = 0; i < v->n; i++) {
		long jj = (long)j[i] - 1;
		if (jj < 0 || jj >= r->N)
			continue;
		if (!strcmp(mv_col_str(reg, i), MV_REGION_RING))
			r->P[jj] = i;
		else if ((long)k[i] == kR - 1 && (!mv_table_num(v, "layer") || mv_table_num(v, "layer")[i] == 0))
			r->Q[jj] = i;
	}
	for (i = 0; i < r->N; i++)
		if (r->P[i] < 0 || r->Q[i] < 0)
			return mv_err_set(e, "partition: no vertex (j %ld, k %ld) or (j %ld, k %ld)", i + 1, kR, i + 1,
			                  kR - 1);
	return 0;
}

/* A box that cuts the ring leaves a few net points outside the valve and
 * no partition around it. */
static int
ring_in_box(const ring_view *r, const mv_partition_opts *o, double radius, mv_err *e)
{
	long j;

	for (j = 0; j < r->N; j++)
		if (!inside_box(r->x[r->P[j]], r->y[r->P[j]], o->box))
			return mv_err_set(e, "partition: box %g cm: ring vertex j %ld at (%g, %g) cm is outside it: "
			                  "expected a half-width larger than the ring (radius %g cm)", o->box, j + 1,
			                  r->x[r->P[j]], r->y[r->P[j]], radius);
	return 0;
}

static int
add_rings(net *w, const ring_view *r, const mv_partition_opts *o, double radius, mv_partition_stats *st)
{
	long nr = (long)floor((o->box - radius) / o->ds), m, j;

	st->rings = nr = nr < 1 ? 1 : nr;
	for (m = 0; m < nr; m++) {
		long first = -1, prev = -1, id = -1;
		for (j = 0; j < r->N; j++) {
			double px = r->x[r->P[j]], py = r->y[r->P[j]], rho = hypot(px, py);
			double x = px + (double)m * o->ds * px / rho, y = py + (double)m * o->ds * py / rho;
			id = inside_box(x, y, o->box) ? add_point(w, x, y, NET_RING) : -2;
			if (id == -1)
				return 1;
			if (id >= 0 && prev >= 0 && add_spring(w, prev, id, NET_RING))
				return 1;
			if (j == 0)
				first = id;
			prev = id;
		}
		if (first >= 0 && id >= 0 && add_spring(w, id, first, NET_RING))
			return 1;
	}
	return 0;
}

/* Direction of ray j in z = 0 (unit vector). */
static void
ray_direction(const ring_view *r, long j, int paper, double d[2])
{
	long jn = (j + 1) % r->N, jp = (j + r->N - 1) % r->N, P = r->P[j], Q = r->Q[j];
	double tx = r->x[r->P[jn]] - r->x[r->P[jp]], ty = r->y[r->P[jn]] - r->y[r->P[jp]], tl = hypot(tx, ty);
	double n[2] = {ty / tl, -tx / tl}, t[2] = {tx / tl, ty / tl};
	double vx = r->x[Q] - r->x[P], vy = r->y[Q] - r->y[P], c = r->z[Q] - r->z[P];
	double a = vx * n[0] + vy * n[1], b = vx * t[0] + vy * t[1], rho = hypot(a, c), el;

	if (paper)
		d[0] = rho * n[0] - b * t[0], d[1] = rho * n[1] - b * t[1];
	else
		d[0] = (rho - a) * n[0] - 2 * b * t[0], d[1] = (rho - a) * n[1] - 2 * b * t[1];
	el = hypot(d[0], d[1]);
	d[0] /= el, d[1] /= el;
}

static int
add_rays(net *w, const ring_view *r, const mv_partition_opts *o)
{
	long j;

	for (j = 0; j < r->N; j++) {
		double d[2], x = r->x[r->P[j]], y = r->y[r->P[j]];
		long prev = r->P[j], id;
		ray_direction(r, j, o->paper_rays, d);
		for (x += o->ds * d[0], y += o->ds * d[1]; inside_box(x, y, o->box);
		     x += o->ds * d[0], y += o->ds * d[1]) {
			if ((id = add_point(w, x, y, NET_RAY)) < 0 || add_spring(w, prev, id, NET_RAY))
				return 1;
			prev = id;
		}
	}
	return 0;
}

/* Even-odd crossing test of (x, y) against the polygon (px, py) of n. */
static int
in_polygon(const double *px, const double *py, long n, double x, double y)
{
	long i, j;
	int in = 0;

	for (i = 0, j = n - 1; i < n; j = i++)
		if ((py[i] > y) != (py[j] > y) && x < (px[j] - px[i]) * (y - py[i]) / (py[j] - py[i]) + px[i])
			in = !in;
	return in;
}

static int
add_grid(net *w, const ring_view *r, const mv_partition_opts *o)
{
	long nc = (long)ceil(2 * o->box / o->ds), i, k, *id;
	double *px = mv_alloc((size_t)r->N, sizeof *px), *py = mv_alloc((size_t)r->N, sizeof *py);
	int rc = 1;

	if (!(id = mv_alloc((size_t)(nc * nc), sizeof *id)) || !px || !py)
		goto out;
	for (i = 0; i < r->N; i++) {
		double x = r->x[r->P[i]], y = r->y[r->P[i]], rho = hypot(x, y);
		px[i] = x + 4 * o->ds * x / rho, py[i] = y + 4 * o->ds * y / rho;
	}
	for (k = 0; k < nc; k++)
		for (i = 0; i < nc; i++) {
			double x = -o->box + ((double)i + 0.5) * o->ds, y = -o->box + ((double)k + 0.5) * o->ds;
			id[k * nc + i] = inside_box(x, y, o->box) && !in_polygon(px, py, r->N, x, y)
			                     ? add_point(w, x, y, NET_GRID) : -2;
			if (id[k * nc + i] == -1)
				goto out;
		}
	for (k = 0; k < nc; k++)
		for (i = 0; i < nc; i++) {
			long a = id[k * nc + i];
			if (a < 0)
				continue;
			if ((i + 1 < nc && id[k * nc + i + 1] >= 0 && add_spring(w, a, id[k * nc + i + 1], NET_GRID)) ||
			    (k + 1 < nc && id[(k + 1) * nc + i] >= 0 && add_spring(w, a, id[(k + 1) * nc + i], NET_GRID)))
				goto out;
		}
	rc = 0;
out:
	free(id), free(px), free(py);
	return rc;
}

/* Every word column of row r set to w (region and law set after). */
static int
set_words(mv_table *t, long r, const char *w)
{
	int c;

	for (c = 0; c < t->ncol; c++)
		if (t->col[c].is_word && mv_col_set(&t->col[c], r, w))
			return 1;
	return 0;
}

static int
append(mv_stream *s, const net *w, double tau, double N)
{
	mv_table *v = mv_stream_table(s, "vertices"), *l = mv_stream_table(s, "links");
	long nv = v->n, nl = l->n, i;

	if (mv_table_add_num(l, "kappa") < 0 || mv_table_add_num(l, "rest") < 0 ||
	    mv_table_resize(v, nv + w->n) || mv_table_resize(l, nl + w->ns))
		return 1;
	for (i = 0; i < w->n; i++) {
		mv_table_num(v, "x")[nv + i] = w->p[i][0];
		mv_table_num(v, "y")[nv + i] = w->p[i][1];
		if (set_words(v, nv + i, region_names[w->fam[i]]))
			return 1;
	}
	for (i = 0; i < w->ns; i++) {
		long a = w->sp[i][0], b = w->sp[i][1], r = nl + i;
		double R;
		mv_table_num(l, "a")[r] = (double)a;
		mv_table_num(l, "b")[r] = (double)b;
		R = mv_force_length(v, l, r);
		mv_table_num(l, "rest")[r] = R;
		mv_table_num(l, "kappa")[r] = tau * (1 / N) / R;
		if (set_words(l, r, "net") || mv_col_set(mv_table_word(l, "region"), r, region_names[w->sfam[i]]) ||
		    mv_col_set(mv_table_word(l, "law"), r, "linear"))
			return 1;
	}
	return 0;
}

static void
count(const net *w, mv_partition_stats *st)
{
	long i;

	for (i = 0; i < w->n; i++)
		*(w->fam[i] == NET_RING ? &st->ring_points : w->fam[i] == NET_RAY ? &st->ray_points : &st->net_points) += 1;
	for (i = 0; i < w->ns; i++)
		*(w->sfam[i] == NET_RING ? &st->ring_springs : w->sfam[i] == NET_RAY ? &st->ray_springs
		                                                                        : &st->net_springs) += 1;
}

int
mv_partition_add(mv_stream *s, const mv_partition_opts *o, mv_partition_stats *stp, mv_err *e)
{
	mv_table *v = mv_stream_table(s, "vertices"), *l = mv_stream_table(s, "links");
	mv_partition_stats st;
	ring_view r = {0, NULL, NULL, NULL, NULL, NULL};
	net w;
	double radius, tau, N;
	int rc;

	memset(&st, 0, sizeof st);
	memset(&w, 0, sizeof w);
	if (!v || !l || !mv_table_word(l, "law") || !mv_table_word(l, "region"))
		return mv_err_set(e, "partition: expected vertices and links (with region and law)");
	if (!(o->ds > 0) || !(o->box > 0))
		return mv_err_set(e, "partition: ds %g, box %g: expected > 0", o->ds, o->box);
	/* checked as a double: the counts are cast to long, and --box 1e300
	 * went on until the memory ran out */
	if (!(2 * o->box / o->ds <= MV_PARTITION_MAXSIDE))
		return mv_err_set(e, "partition: box %g cm at ds %g cm is %.6g net points a side: more than "
		                  "%d (box too large, or ds too small?)", o->box, o->ds, ceil(2 * o->box / o->ds),
		                  MV_PARTITION_MAXSIDE);
	if (mv_meta_double(s, "radius", &radius, e) || mv_meta_double(s, "tau", &tau, e) ||
	    mv_meta_double(s, "N", &N, e))
		return mv_err_prefix(e, "partition");
	w.base = v->n;
	rc = find_ring(v, &r, e);
	if (!rc)
		rc = ring_in_box(&r, o, radius, e);
	if (!rc && (add_rings(&w, &r, o, radius, &st) || add_rays(&w, &r, o) || add_grid(&w, &r, o) ||
	            append(s, &w, tau, N)))
		rc = mv_err_set(e, "out of memory");
	if (!rc) {
		count(&w, &st);
		rc = mv_meta_set_double(s, "box", o->box) ? mv_err_set(e, "out of memory") : 0;
	}
	if (!rc && stp)
		*stp = st;
	free(r.P), free(r.Q), free(w.p), free(w.fam), free(w.sp), free(w.sfam);
	return rc;
}
