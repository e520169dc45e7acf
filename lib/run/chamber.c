/* chamber.c: the valve in its chamber (chamber.h): the structure checked
 * against the scene, the ring meter, the starts and the papillary motion. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "design/relax.h"
#include "fluid/fluid.h"
#include "ib/ib.h"
#include "ib/meter.h"
#include "run/chamber.h"
#include "run/scene.h"
#include "stream/force.h"
#include "stream/stream.h"

/* ---- the structure against the scene -------------------------------- */

static int
has_region(const mv_table *t, const char *region)
{
	mv_col *r = t ? mv_table_word(t, "region") : NULL;

	return r && mv_col_find(r, region) >= 0;
}

/* The longest valve link must be at most link_max cells: a longer one
 * lets fluid through the structure between its points.  The partition
 * (regions net_*) is not remeshed: its outer rings' links reach 1.06 h at
 * every resolution of mv-model(7) section 7.2, and every one of its points is held
 * by a target. */
static int
check_links(const mv_scene *sc, const mv_stream *st, double h, mv_err *e)
{
	const mv_table *v = mv_stream_table(st, "vertices"), *l = mv_stream_table(st, "links");
	long r, worst = -1;
	double lmax = 0;

	if (!(sc->link_max > 0) || !l)
		return 0;
	mv_col *reg = mv_table_word(l, "region");

	for (r = 0; r < l->n; r++) {
		double len;
		if (reg && !strncmp(mv_col_str(reg, r), "net_", 4))
			continue;
		len = mv_force_length(v, l, r);
		if (len > lmax)
			lmax = len, worst = r;
	}
	if (lmax > sc->link_max * h) {
		char row[80];
		return mv_err_set(e, "%s: %s (region %s) is %.4g cm long, more than link_max %g x h = "
		                  "%.4g cm: the structure does not suit this grid; remesh it for the "
		                  "grid, mv-remesh --dx %g", sc->source,
		                  mv_table_row(l, worst, row, sizeof row),
		                  reg ? mv_col_str(reg, worst) : "?", lmax, sc->link_max,
		                  sc->link_max * h, h);
	}
	return 0;
}

/* The stream's box (metadata box: the half width of x and y) must be the
 * scene's. */
static int
check_box(const mv_scene *sc, const mv_stream *st, mv_err *e)
{
	double b;
	int d;

	if (!mv_meta_get(st, "box") || sc->dim != 3)
		return 0;
	if (mv_meta_double(st, "box", &b, e))
		return mv_err_prefix(e, "structure");
	for (d = 0; d < 2; d++)
		if (fabs(sc->lo[d] + b) > 1e-9 * b || fabs(sc->size[d] - 2 * b) > 1e-9 * b)
			return mv_err_set(e, "%s: the structure's partition fills the box [-%g, %g]^2 "
			                  "(metadata box %g) but the scene's box is [%g, %g] in %c", sc->source,
			                  b, b, b, sc->lo[d], sc->lo[d] + sc->size[d], "xy"[d]);
	return 0;
}

int
mv_chamber_check_structure(const mv_scene *sc, const mv_stream *st, mv_err *e)
{
	if (sc->need_partition && !has_region(mv_stream_table(st, "vertices"), MV_REGION_NET_RING))
		return mv_err_set(e, "%s: the structure has no partition (vertices of region net_ring): "
		                  "without it the flow goes round the valve; build it with mv-thicken "
		                  "--partition", sc->source);
	if ((sc->need_partition || sc->meter_ring) && !mv_stream_table(st, "targets"))
		return mv_err_set(e, "%s: the structure has no targets: nothing holds the ring and the "
		                  "partition (mv-thicken writes them)", sc->source);
	return check_links(sc, st, mv_scene_grid_h(sc), e) || check_box(sc, st, e);
}

/* ---- the ring meter -------------------------------------------------- */

/* The meter: layer 0's partition ring 1, the first N vertices of region
 * net_ring (N the ring's point count, metadata N), in ring order. */
int
mv_chamber_meter_find(mv_chamber_meter *m, const mv_ib *ib, const char *source, mv_err *e)
{
	const mv_stream *st = ib->s;
	const mv_table *v = mv_stream_table(st, "vertices");
	mv_col *reg = mv_table_word(v, "region");
	const double *layer = mv_table_num(v, "layer");
	int code = reg ? mv_col_find(reg, MV_REGION_NET_RING) : -1;
	long N, i, k = 0;

	if (code < 0 || mv_meta_long(st, "N", &N, e) || N < 3)
		return mv_err_set(e, "%s: meter_ring: the structure has no partition ring (region "
		                  "net_ring) and ring size N: build it with mv-thicken --partition",
		                  source);
	m->v = mv_alloc((size_t)N, sizeof *m->v);
	m->X = mv_alloc(3 * (size_t)N, sizeof *m->X);
	m->U = mv_alloc(3 * (size_t)N, sizeof *m->U);
	if (!m->v || !m->X || !m->U)
		return mv_err_set(e, "meter: out of memory");
	for (i = 0; i < v->n && k < N; i++)
		if (reg->code[i] == code && (!layer || layer[i] == 0))
			m->v[k++] = i;
	if (k < N)
		return mv_err_set(e, "%s: meter_ring: %ld net_ring vertices in layer 0, the ring has N = "
		                  "%ld", source, k, N);
	m->n = N;
	return 0;
}

void
mv_chamber_meter_free(mv_chamber_meter *m)
{
	free(m->v), free(m->X), free(m->U);
	*m = (mv_chamber_meter){0};
}

/* Flux through the ring polygon (ml/s, forward > 0) at the structure's
 * current positions and velocities, minus what the moving ring sweeps. */
int
mv_chamber_ring_flux(mv_chamber_meter *m, const mv_ib *ib, const mv_fluid *fl, int drive_axis,
                     double *q, mv_err *e)
{
	double flux, area[3];
	long i;
	int d;

	for (i = 0; i < m->n; i++)
		for (d = 0; d < 3; d++) {
			m->X[3 * i + d] = ib->X[3 * m->v[i] + d];
			m->U[3 * i + d] = ib->U[3 * m->v[i] + d];
		}
	if (mv_meter_flux(&fl->g, fl->u, m->n, m->X, m->U, &flux, area, e))
		return mv_err_prefix(e, "t = %.9g s: ring meter", mv_fluid_time(fl));
	if (!m->sign)   /* forward is toward -drive_axis: orient by the first area */
		m->sign = area[drive_axis] > 0 ? -1 : 1;
	*q = m->sign * flux;
	return 0;
}

/* ---- the starts and the motion -------------------------------------- */

/* start balanced: each target's anchor where its spring balances the
 * link force on its vertex at the start, X_t = X - F/k (k summed over
 * the vertex's targets), so the structure starts at rest with the fluid. */
int
mv_chamber_balance(mv_ib *ib, double t_start, mv_err *e)
{
	mv_targets *tg = &ib->tg;
	double *ksum = mv_alloc((size_t)ib->n, sizeof *ksum), d0[3], v0[3];
	long i;
	int d;

	if (!ksum)
		return mv_err_set(e, "structure: out of memory");
	memset(ib->F, 0, 3 * (size_t)ib->n * sizeof *ib->F);
	if (ib->law && mv_force_links_at(ib->links, ib->law, ib->n, ib->X, ib->F, NULL, NULL, e)) {
		free(ksum);
		return mv_err_prefix(e, "start balanced");
	}
	for (i = 0; i < tg->n; i++)
		ksum[tg->v[i]] += tg->k[i];
	for (i = 0; i < tg->n; i++) {
		long v = tg->v[i];
		if (!(ksum[v] > 0))
			continue;
		mv_force_target_at(tg, i, t_start, d0, v0);
		for (d = 0; d < 3; d++)   /* move the anchor at the start, d0, onto X - F/k */
			tg->X0[3 * i + d] += ib->X[3 * v + d] - ib->F[3 * v + d] / ksum[v] - d0[d];
	}
	free(ksum);
	return 0;
}

/* start relaxed: the anchors stay where the stream puts them (the
 * paper's: on the vertices) and the structure moves to its static
 * equilibrium with them at t_start (relax.h), so the first step starts at
 * rest without the balanced start's moved anchors. */
int
mv_chamber_relax(mv_ib *ib, const mv_scene *sc, mv_relax_result *r, mv_err *e)
{
	if (mv_relax(ib->links, ib->law, ib->n, &ib->tg, sc->t_start, ib->X, r, e))
		return mv_err_prefix(e, "%s: start relaxed (start balanced and released solve nothing)",
		                     sc->source);
	return 0;
}

static int
same_motion(const mv_motion *a, const mv_motion *b)
{
	return a->n == b->n && !memcmp(a->t, b->t, (size_t)a->n * sizeof *a->t) &&
	       !memcmp(a->d, b->d, 3 * (size_t)a->n * sizeof *a->d);
}

/* The scene's papillary_shift and papillary_times replace the stream's
 * motion; without a moving column the papillary roots' targets move.
 * Written back into the stream, so dumps and checkpoints carry it. */
int
mv_chamber_motion(mv_ib *ib, const mv_scene *sc, int *replaced, mv_err *e)
{
	mv_targets *tg = &ib->tg;
	const mv_table *v = mv_stream_table(ib->s, "vertices");
	mv_col *reg = mv_table_word(v, "region");
	int root = reg ? mv_col_find(reg, MV_REGION_PAPILLARY) : -1;
	mv_motion m;
	long i;

	if (mv_force_motion_paper(sc->papillary_shift, sc->papillary_times, &m, e))
		return 1;
	*replaced = tg->motion.n > 0 && !same_motion(&tg->motion, &m);
	mv_force_motion_free(&tg->motion);
	tg->motion = m;
	if (!tg->moving) {
		if (root < 0 || !(tg->moving = mv_alloc((size_t)tg->n, sizeof *tg->moving)))
			return mv_err_set(e, "no papillary roots (vertices of region papillary) to move");
		for (i = 0; i < tg->n; i++)
			tg->moving[i] = reg->code[tg->v[i]] == root;
	}
	return mv_force_targets_write_motion(tg, ib->s, e);
}

/* ---- the partition as a wall (partition wall) ----------------------- */

/* keep[i] = 0 for the partition vertices that become the wall: every
 * vertex of a net_* region except the first N of net_ring in each layer
 * (ring 1, which holds the meter and meets the leaflet's ring). */
static int
wall_vertices(const mv_stream *st, unsigned char *keep, long *nwall, mv_err *e)
{
	const mv_table *v = mv_stream_table(st, "vertices");
	mv_col *reg = mv_table_word(v, "region");
	const double *layer = mv_table_num(v, "layer");
	int ring = reg ? mv_col_find(reg, MV_REGION_NET_RING) : -1;
	long N, i, seen[64] = {0};

	if (ring < 0 || !layer || mv_meta_long(st, "N", &N, e) || N < 3)
		return mv_err_set(e, "the structure has no layered partition (vertices of region net_ring, "
		                  "column layer, metadata N): build it with mv-thicken --partition");
	*nwall = 0;
	for (i = 0; i < v->n; i++) {
		int c = reg->code[i];
		long l = (long)layer[i];
		keep[i] = 1;
		if (c < 0 || !mv_region_is_net(reg->dict[c]))
			continue;
		if (!(l >= 0 && l < 64 && layer[i] == (double)l))
			return mv_err_set(e, "vertex %ld: layer %g: expected a whole number 0..63", i, layer[i]);
		if (c == ring && seen[l] < N) {
			seen[l]++;
			continue;
		}
		keep[i] = 0, (*nwall)++;
	}
	return 0;
}

/* The anchors, k and eta of the wall's vertices (keep 0) from their
 * targets: each must have one that does not move. */
static int
wall_anchors(const mv_stream *st, const unsigned char *keep, long nwall, mv_wall_points *w,
             mv_err *e)
{
	mv_targets tg;
	long j, n = 0, nv = mv_stream_table(st, "vertices")->n;
	unsigned char *held = mv_alloc((size_t)nv, 1);

	w->X = mv_alloc(3 * (size_t)nwall, sizeof *w->X);
	w->k = mv_alloc((size_t)nwall, sizeof *w->k);
	w->eta = mv_alloc((size_t)nwall, sizeof *w->eta);
	if (!held || !w->X || !w->k || !w->eta) {
		free(held);
		return mv_err_set(e, "partition wall: out of memory");
	}
	if (mv_force_targets_read(st, &tg, e)) {
		free(held);
		return mv_err_prefix(e, "partition wall");
	}
	for (j = 0; j < tg.n && n < nwall; j++) {
		long v = tg.v[j];
		if (keep[v] || held[v])
			continue;
		if ((tg.moving && tg.moving[j]) || tg.V[3 * j] || tg.V[3 * j + 1] || tg.V[3 * j + 2]) {
			mv_force_targets_free(&tg), free(held);
			return mv_err_set(e, "partition wall: vertex %ld of the partition has a moving "
			                  "target: only a static net can be a wall", v);
		}
		held[v] = 1;
		memcpy(w->X + 3 * n, tg.X0 + 3 * j, 3 * sizeof *w->X);
		w->k[n] = tg.k[j], w->eta[n++] = tg.eta[j];
	}
	mv_force_targets_free(&tg), free(held);
	if (n < nwall)
		return mv_err_set(e, "partition wall: %ld of the partition's %ld vertices have no "
		                  "target: nothing would hold them", nwall - n, nwall);
	w->n = n;
	return 0;
}

/* *keep (allocated) and *nwall of wall_vertices. */
static int
wall_mask(const mv_stream *st, unsigned char **keep, long *nwall, mv_err *e)
{
	const mv_table *v = mv_stream_table(st, "vertices");

	*keep = v ? mv_alloc((size_t)v->n, 1) : NULL;
	if (!*keep)
		return mv_err_set(e, "%s", v ? "out of memory" : "no vertices");
	return wall_vertices(st, *keep, nwall, e);
}

int
mv_chamber_wall_split(mv_stream *st, mv_wall_points *w, long *links_dropped, mv_err *e)
{
	unsigned char *keep;
	long nwall;
	int rc;

	*w = (mv_wall_points){0};
	rc = wall_mask(st, &keep, &nwall, e) || wall_anchors(st, keep, nwall, w, e) ||
	     mv_stream_keep_vertices(st, keep, links_dropped, e);
	free(keep);
	return rc;
}

int
mv_chamber_wall_check(const mv_stream *st, mv_err *e)
{
	unsigned char *keep;
	long nwall = 0;
	int rc = wall_mask(st, &keep, &nwall, e);

	free(keep);
	if (!rc && nwall)
		return mv_err_set(e, "the structure has a saved wall (table wall) and %ld partition "
		                  "vertices beyond ring 1: it would hold them twice", nwall);
	return rc;
}
