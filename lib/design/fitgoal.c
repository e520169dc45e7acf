/* fitgoal.c: the objective of fit.h on the loaded valve: a target valve,
 * the free edges' gap to the other leaflet, tension bounds per region. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "design/equil.h"
#include "base/err.h"
#include "design/fit.h"
#include "design/fitimpl.h"
#include "design/mesh.h"
#include "stream/stream.h"

static int
region_weight(const mv_fit_goals *g, const char *region, double *w)
{
	static const char *names[MV_FIT_NW] = {MV_REGION_ANTERIOR, MV_REGION_POSTERIOR, MV_REGION_CHORDAE};
	int r;

	for (r = 0; r < MV_FIT_NW; r++)
		if (!strcmp(region, names[r])) {
			*w = g->w_target * g->w_region[r];
			return 0;
		}
	return 1;
}

/* Y and wx of the free vertices from the target's vertices. */
static int
target_setup(mv_fit *f, const mv_stream *s, const mv_fit_goals *g, mv_err *e)
{
	const mv_table *v = mv_stream_table(s, "vertices"), *t = mv_stream_table(g->target, "vertices");
	const double *tx, *ty, *tz;
	const mv_col *reg = mv_table_word(v, "region");
	long N, i, u;
	char row[96];

	if (!t || !(tx = mv_table_num(t, "x")) || !(ty = mv_table_num(t, "y")) ||
	    !(tz = mv_table_num(t, "z")))
		return mv_err_set(e, "--target: no vertices section with columns x y z");
	if (mv_meta_get(g->target, "N") && (mv_meta_long(g->target, "N", &N, e) || N != f->N))
		return mv_err_set(e, "--target: metadata N = %s, the stream's N = %ld",
		                  mv_meta_get(g->target, "N"), f->N);
	if (t->n != v->n)
		return mv_err_set(e, "--target: %ld vertices, the stream has %ld (another valve?)", t->n,
		                  v->n);
	if (!(f->Y = mv_alloc((size_t)f->n, sizeof *f->Y)) ||
	    !(f->wx = mv_alloc((size_t)f->n / 3, sizeof *f->wx)))
		return mv_err_set(e, "out of memory");
	for (i = 0; i < v->n; i++) {
		if ((u = mv_equil_unknown(f->q, i)) < 0)
			continue;
		if (region_weight(g, mv_col_str(reg, i), &f->wx[u / 3]))
			return mv_err_set(e, "%s: free vertex of region '%s': the target weighs anterior, "
			                  "posterior and chordae only", mv_table_row(v, i, row, sizeof row),
			                  mv_col_str(reg, i));
		f->Y[u] = tx[i], f->Y[u + 1] = ty[i], f->Y[u + 2] = tz[i];
	}
	return 0;
}

/* The judge's touching distance: the ring's point spacing (j = 1 to 2). */
static double
ring_spacing(const mv_table *v, const double *j)
{
	const double *x = mv_table_num(v, "x"), *y = mv_table_num(v, "y");
	const mv_col *reg = mv_table_word(v, "region");
	double p[2][2] = {{0, 0}, {0, 0}};
	long i;

	for (i = 0; i < v->n; i++)
		if (!strcmp(mv_col_str(reg, i), MV_REGION_RING) && (j[i] == 1 || j[i] == 2))
			p[(int)j[i] - 1][0] = x[i], p[(int)j[i] - 1][1] = y[i];
	return hypot(p[1][0] - p[0][0], p[1][1] - p[0][1]);
}

/* Free-edge points (the lowest of each column, judge.h) and the other
 * leaflets' points, as unknown offsets. */
static int
coapt_setup(mv_fit *f, const mv_stream *s, const mv_fit_goals *g, mv_err *e)
{
	const mv_table *v = mv_stream_table(s, "vertices");
	const double *j = mv_table_num(v, "j"), *k = mv_table_num(v, "k");
	const mv_col *reg = mv_table_word(v, "region");
	int leaf[2] = {mv_col_find(reg, MV_REGION_ANTERIOR), mv_col_find(reg, MV_REGION_POSTERIOR)}, sd;
	mv_layout L;
	long i, u;

	if (!j || !k || !mv_meta_get(s, "N"))
		return mv_err_set(e, "--coapt: not measurable on this stream: it needs the mesh "
		                     "columns j, k and metadata N");
	if (leaf[0] < 0 || leaf[1] < 0)
		return mv_err_set(e, "--coapt: not measurable on this stream: it needs vertex regions "
		                     "anterior and posterior");
	if (mv_layout_of(&L, s, f->N, e))
		return 1;
	if (!(f->edge = mv_alloc((size_t)v->n, sizeof *f->edge)) ||
	    !(f->edge_side = mv_alloc((size_t)v->n, sizeof *f->edge_side)) ||
	    !(f->other = mv_alloc((size_t)v->n, sizeof *f->other)))
		return mv_err_set(e, "out of memory");
	for (sd = 0; sd < 2; sd++)   /* other[side]: the points of leaflet !side */
		for (i = 0; i < v->n; i++)
			if (reg->code[i] == leaf[!sd] && (u = mv_equil_unknown(f->q, i)) >= 0)
				f->other[(sd ? f->nother[0] : 0) + f->nother[sd]++] = u;
	for (i = 0; i < v->n; i++)
		for (sd = 0; sd < 2; sd++)
			if (g->coapt[sd] && reg->code[i] == leaf[sd] &&
			    (long)k[i] == mv_layout_kmin(&L, (long)j[i]) &&
			    (u = mv_equil_unknown(f->q, i)) >= 0) {
				f->edge_side[f->nedge] = sd;
				f->edge[f->nedge++] = u;
			}
	f->coapt_dist = g->coapt_dist > 0 ? g->coapt_dist : ring_spacing(v, j);
	return 0;
}

static int
tension_setup(mv_fit *f, const mv_stream *s, const mv_fit_goals *g, mv_err *e)
{
	const mv_table *t = mv_stream_table(s, "links");
	const mv_col *reg = mv_table_word(t, "region");
	long l;
	int r, code;

	if (!reg)
		return mv_err_set(e, "--tension: not measurable on this stream: its links have no "
		                     "region column");
	if (!(f->lreg = mv_alloc((size_t)f->nl, sizeof *f->lreg)))
		return mv_err_set(e, "out of memory");
	for (l = 0; l < f->nl; l++)
		f->lreg[l] = -1;
	for (r = 0; r < g->ntension; r++) {
		if ((code = mv_col_find(reg, g->tension[r].region)) < 0)
			return mv_err_set(e, "--tension %s: not measurable on this stream: no link of that "
			                  "region", g->tension[r].region);
		for (l = 0; l < f->nl; l++)
			if (reg->code[l] == code)
				f->lreg[l] = r;
	}
	return 0;
}

int
mv_fit_goals_setup(mv_fit *f, const mv_stream *s, const mv_fit_goals *g, mv_err *e)
{
	f->goals = *g;
	if (!g->target && !g->coapt[0] && !g->coapt[1] && !g->ntension)
		return mv_err_set(e, "no goal: give a target valve, free edges to meet or tension "
		                     "bounds");
	return (g->target && target_setup(f, s, g, e)) ||
	       ((g->coapt[0] || g->coapt[1]) && coapt_setup(f, s, g, e)) ||
	       (g->ntension && tension_setup(f, s, g, e));
}

static double
target_term(mv_fit *f)
{
	double phi = 0, d, d2;
	long u;
	int c;

	f->r.misfit = 0;
	for (u = 0; u < f->n / 3; u++) {
		for (c = 0, d2 = 0; c < 3; c++) {
			d = f->x[3 * u + c] - f->Y[3 * u + c];
			f->g[3 * u + c] += f->wx[u] * d;
			d2 += d * d;
		}
		phi += 0.5 * f->wx[u] * d2;
		f->r.misfit = fmax(f->r.misfit, sqrt(d2));
	}
	return phi;
}

static double
dist(const double *a, const double *b)
{
	return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
	            (a[2] - b[2]) * (a[2] - b[2]));
}

/* Free-edge point a's hinge (d - dist)^2 / 2 to its nearest other point. */
static double
coapt_point(mv_fit *f, long a, int sd)
{
	const long *o = f->other + (sd ? f->nother[0] : 0);
	double best = INFINITY, d, h, w = f->goals.w_coapt;
	long i, b = -1;
	int c;

	for (i = 0; i < f->nother[sd]; i++)
		if ((d = dist(f->x + a, f->x + o[i])) < best)
			best = d, b = o[i];
	if (b < 0 || !(best > f->coapt_dist))
		return 0;
	h = best - f->coapt_dist;
	for (c = 0; c < 3; c++) {
		d = w * h * (f->x[a + c] - f->x[b + c]) / best;
		f->g[a + c] += d;
		f->g[b + c] -= d;
	}
	return 0.5 * w * h * h;
}

static double
tension_term(mv_fit *f, const double *s, double *gs)
{
	const mv_fit_tension *b;
	double phi = 0, ex, sc, dphi;
	long l;
	int i;

	for (l = 0; l < f->nl; l++) {
		f->c[l] = 0;
		if (f->lreg[l] < 0)
			continue;
		b = &f->goals.tension[f->lreg[l]];
		ex = f->T[l] > b->hi ? f->T[l] - b->hi : f->T[l] < b->lo ? f->T[l] - b->lo : 0;
		if (ex == 0)
			continue;
		sc = isfinite(b->hi) ? b->hi : b->lo;
		dphi = f->goals.w_tension * ex / (sc * sc);
		phi += 0.5 * dphi * ex;
		for (i = 0; i < f->m; i++)
			gs[i] += dphi * mv_fit_dtension(f, l, i, s);
		f->c[l] = -dphi * f->dT[l];   /* dL/dX_a = -e_l */
	}
	mv_equil_scatter(f->q, f->x, f->c, f->g);
	return phi;
}

double
mv_fit_objective(mv_fit *f, const double *s, double *gs)
{
	double phi = 0;
	long i;

	memset(f->g, 0, (size_t)f->n * sizeof *f->g);
	if (f->goals.target)
		phi += target_term(f);
	for (i = 0; i < f->nedge; i++)
		phi += coapt_point(f, f->edge[i], f->edge_side[i]);
	if (f->goals.ntension)
		phi += tension_term(f, s, gs);
	return phi;
}
