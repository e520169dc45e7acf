/* ibamr.c: mv-model(7) section 7.5-7.8.  The authors ran the chamber on IBAMR; a
 * run past one machine is best handed back to it.  IBStandardInitializer
 * reads a structure NAME from NAME.vertex (count, x y z), NAME.spring
 * (count, i j kappa rest function), NAME.target (count, i k eta; each
 * target anchored where its vertex starts) and NAME.inst (the flow
 * meter); the authors' application adds NAME.papillary (the moving
 * roots) and reads the drive as a Fourier file.  Everything is written
 * in mv-model(7) section 7.8's order and number formats, so files can be
 * compared line by line with the authors': the stream's order, but for the
 * partition's springs (spring_order). */
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/err.h"
#include "stream/force.h"
#include "fluid/grid.h"
#include "run/ibamr.h"
#include "run/chamber.h"
#include "ib/kernel.h"
#include "stream/law.h"
#include "base/opt.h"
#include "drive/pressure.h"
#include "design/relax.h"
#include "run/scene.h"
#include "stream/stream.h"

#define FMT_FILE_NAME 32   /* longest fixed file name suffix */

/* The stream's structure as the writers read it. */
typedef struct {
	const mv_table *v, *l;
	const double *x, *y, *z, *layer, *j, *k, *a, *b, *kappa, *rest;
	const mv_col *vreg, *lreg, *law;
	mv_targets tg;        /* anchors as the scene starts them */
	double *X;            /* 3 per vertex: the stream's x y z, or start relaxed's */
	long N, layers;
	int collagen;         /* the collagen law of the stream, -1 none */
	double lambda, estar;
} model;

/* ---- reading and checking ----------------------------------------- */

static int
region_is(const mv_col *c, long i, const char *w)
{
	return !strcmp(mv_col_str(c, i), w);
}

static int
has_suffix(const char *s, const char *suf)
{
	size_t n = strlen(s), m = strlen(suf);

	return n >= m && !strcmp(s + n - m, suf);
}

static int
columns(model *m, const mv_stream *s, mv_err *e)
{
	m->v = mv_stream_table(s, "vertices"), m->l = mv_stream_table(s, "links");
	if (!m->v || !m->l)
		return mv_err_set(e, "expected vertices and links sections (the stream of mv-thicken)");
	m->x = mv_table_num(m->v, "x"), m->y = mv_table_num(m->v, "y"), m->z = mv_table_num(m->v, "z");
	m->j = mv_table_num(m->v, "j"), m->k = mv_table_num(m->v, "k");
	m->layer = mv_table_num(m->v, "layer");
	m->vreg = mv_table_word(m->v, "region");
	if (!m->x || !m->y || !m->z || !m->vreg || !m->j || !m->k)
		return mv_err_set(e, "vertices: expected columns x y z region j k");
	m->a = mv_table_num(m->l, "a"), m->b = mv_table_num(m->l, "b");
	m->lreg = mv_table_word(m->l, "region"), m->law = mv_table_word(m->l, "law");
	if (!m->a || !m->b || !m->lreg || !m->law)
		return mv_err_set(e, "links: expected columns a b region law");
	m->kappa = mv_table_num(m->l, "kappa"), m->rest = mv_table_num(m->l, "rest");
	if (!m->kappa || !m->rest)
		return mv_err_set(e, "links: no column %s: the springs need their stiffness kappa and rest "
		                  "length (mv-constitute writes them for the collagen law)",
		                  m->kappa ? "rest" : "kappa");
	if (m->v->n + MV_IBAMR_TRACERS > INT_MAX || m->l->n > INT_MAX)
		return mv_err_set(e, "%ld vertices, %ld links: IBAMR's indices are int", m->v->n, m->l->n);
	return 0;
}

/* Every link is linear or one collagen law with kappa, rest > 0. */
static int
laws(model *m, const mv_stream *s, mv_err *e)
{
	char row[80];
	long r;

	m->collagen = -1;
	for (r = 0; r < m->l->n; r++) {
		int w = mv_law_code(mv_col_str(m->law, r));
		if (w == MV_LAW_LINEAR)
			continue;
		if (w != MV_LAW_COLLAGEN && w != MV_LAW_COLLAGEN_RUN)
			return mv_err_set(e, "%s (region %s): law %s: IBAMR gets linear and collagen springs "
			                  "only (run mv-constitute first)", mv_table_row(m->l, r, row, sizeof row),
			                  mv_col_str(m->lreg, r), mv_col_str(m->law, r));
		if (m->collagen >= 0 && w != m->collagen)
			return mv_err_set(e, "%s: law %s beside %s: one collagen law per run (spring function 1)",
			                  mv_table_row(m->l, r, row, sizeof row), mv_law_name(w),
			                  mv_law_name(m->collagen));
		if (!(m->kappa[r] > 0) || !(m->rest[r] > 0))
			return mv_err_set(e, "%s (region %s): collagen kappa %g, rest %g: expected > 0 (the "
			                  "collagen columns of mv-constitute)", mv_table_row(m->l, r, row, sizeof row),
			                  mv_col_str(m->lreg, r), m->kappa[r], m->rest[r]);
		m->collagen = w;
	}
	/* the defaults of mv-format(5), as the force of mv-ibsim takes them */
	m->lambda = MV_COLLAGEN_LAMBDA, m->estar = MV_COLLAGEN_ESTAR;
	if (m->collagen == MV_LAW_COLLAGEN &&
	    (mv_meta_double_or(s, "lambda", MV_COLLAGEN_LAMBDA, &m->lambda, e) ||
	     mv_meta_double_or(s, "estar", MV_COLLAGEN_ESTAR, &m->estar, e)))
		return mv_err_prefix(e, "the collagen law");
	return 0;
}

/* The partition (ring 1 of every layer holds the meter) and N. */
static int
partition(model *m, const mv_stream *s, mv_err *e)
{
	long i, nring = 0;
	double L = 0;

	for (i = 0; i < m->v->n; i++)
		nring += region_is(m->vreg, i, MV_REGION_NET_RING);
	if (!nring)
		return mv_err_set(e, "the structure has no partition (vertices of region net_ring): the "
		                  "chamber needs it around the ring; build it with mv-thicken --partition");
	if (mv_meta_long(s, "N", &m->N, e) || m->N < 3)
		return m->N < 3 ? mv_err_set(e, "metadata N %ld: expected >= 3", m->N) : 1;
	m->layers = 1;
	for (i = 0; m->layer && i < m->v->n; i++)
		L = fmax(L, m->layer[i]);
	m->layers += (long)L;
	return 0;
}

static int
targets(model *m, const mv_stream *s, mv_err *e)
{
	long i;

	if (!mv_stream_table(s, "targets") || !mv_stream_table(s, "targets")->n)
		return mv_err_set(e, "the structure has no targets: nothing holds the ring, the roots and "
		                  "the partition (mv-thicken writes them)");
	if (mv_force_targets_read(s, &m->tg, e))
		return 1;
	for (i = 0; i < 3 * m->tg.n; i++)
		if (m->tg.V[i] != 0)
			return mv_err_set(e, "targets row %ld: a target velocity vx vy vz: IBAMR's targets stand "
			                  "still (only the papillary motion moves them)", i / 3 + 1);
	return 0;
}

/* The scene's papillary motion replaces the stream's, as mv-ibsim does;
 * the roots move when the stream marks none. */
static int
scene_motion(model *m, const mv_scene *sc, mv_err *e)
{
	mv_targets *t = &m->tg;
	mv_motion mo;
	long i;

	if (isnan(sc->papillary_shift[0]))
		return 0;
	if (mv_force_motion_paper(sc->papillary_shift, sc->papillary_times, &mo, e))
		return mv_err_prefix(e, "%s: papillary_shift, papillary_times", sc->source);
	mv_force_motion_free(&t->motion);
	t->motion = mo;
	if (!t->moving) {
		if (!(t->moving = mv_alloc((size_t)t->n, sizeof *t->moving)))
			return mv_err_set(e, "out of memory");
		for (i = 0; i < t->n; i++)
			t->moving[i] = region_is(m->vreg, t->v[i], MV_REGION_PAPILLARY);
	}
	return 0;
}

/* The vertices' positions X[3i + d] (cm), the stream's. */
static int
positions(model *m, mv_err *e)
{
	long n = m->v->n;

	if (!(m->X = mv_alloc(3 * (size_t)n, sizeof *m->X)))
		return mv_err_set(e, "out of memory");
	for (long i = 0; i < n; i++)
		m->X[3 * i] = m->x[i], m->X[3 * i + 1] = m->y[i], m->X[3 * i + 2] = m->z[i];
	return 0;
}

/* start balanced (mv-ibsim): each anchor where its spring balances the
 * link force on its vertex, X_t = X - F/k with k summed over the
 * vertex's targets, so the structure starts at rest. */
static int
balance(model *m, const mv_law *w, double t0, mv_err *e)
{
	long n = m->v->n, i;
	double *F = mv_alloc(3 * (size_t)n, sizeof *F), *ks = mv_alloc((size_t)n, sizeof *ks);
	double d0[3], u0[3];
	int d, rc = 1;

	if (!F || !ks) {
		rc = mv_err_set(e, "out of memory");
		goto out;
	}
	if (mv_force_links_at(m->l, w, n, m->X, F, NULL, NULL, e))
		goto out;
	for (i = 0; i < m->tg.n; i++)
		ks[m->tg.v[i]] += m->tg.k[i];
	for (i = 0; i < m->tg.n; i++) {
		long v = m->tg.v[i];
		if (!(ks[v] > 0))
			continue;
		mv_force_target_at(&m->tg, i, t0, d0, u0);
		for (d = 0; d < 3; d++)
			m->tg.X0[3 * i + d] += m->X[3 * v + d] - F[3 * v + d] / ks[v] - d0[d];
	}
	rc = 0;
out:
	free(F), free(ks);
	return rc;
}

/* The scene's start: balanced moves the anchors, relaxed the vertices
 * (mv-ibsim's, relax.h). */
static int
start(model *m, const mv_stream *s, const mv_scene *sc, mv_err *e)
{
	mv_relax_result r;
	mv_law *w = NULL;
	int rc = 0;

	if (sc->start == MV_START_RELEASED)
		return 0;
	if (mv_force_laws(s, &w, e))
		rc = 1;
	else if (sc->start == MV_START_BALANCED)
		rc = balance(m, w, sc->t_start, e);
	else
		rc = mv_relax(m->l, w, m->v->n, &m->tg, sc->t_start, m->X, &r, e);
	free(w);
	return rc ? mv_err_prefix(e, "start %s", mv_scene_start_name(sc->start)) : 0;
}

static int
load(model *m, const mv_stream *s, const mv_scene *sc, mv_err *e)
{
	memset(m, 0, sizeof *m);
	if (sc->dim != 3)
		return mv_err_set(e, "%s: dim %d: the IBAMR chamber is three-dimensional", sc->source, sc->dim);
	if (sc->partition == MV_PARTITION_WALL)
		return mv_err_set(e, "%s: partition wall has no IBAMR form: the files hold the partition as "
		                  "the authors' target points (partition points)", sc->source);
	return columns(m, s, e) || laws(m, s, e) || partition(m, s, e) || targets(m, s, e) ||
	       mv_chamber_check_structure(sc, s, e) || scene_motion(m, sc, e) || positions(m, e) ||
	       start(m, s, sc, e);
}

/* ---- the structure files (mv-model(7) section 7.8) ------------------- */

void
mv_ibamr_tracer(const mv_scene *sc, long q, double X[3])
{
	long idx[3] = {q / 128, q / 16 % 8, q % 16}, per[3] = {8, 8, 16};
	int d;

	for (d = 0; d < 3; d++)
		X[d] = sc->lo[d] + ((double)idx[d] + 0.5) * sc->size[d] / (double)per[d];
}

static void
write_vertex(FILE *f, const model *m, const mv_scene *sc)
{
	double X[3];
	long i;

	fprintf(f, "%ld\n", m->v->n + MV_IBAMR_TRACERS);
	for (i = 0; i < m->v->n; i++)
		fprintf(f, "%.14f\t %.14f\t %.14f\n", m->X[3 * i], m->X[3 * i + 1], m->X[3 * i + 2]);
	for (i = 0; i < MV_IBAMR_TRACERS; i++) {
		mv_ibamr_tracer(sc, i, X);
		fprintf(f, "%.14f\t %.14f\t %.14f\n", X[0], X[1], X[2]);
	}
}

/* The plotting flag's state: the ring of each layer-0 partition ring
 * vertex (from 1), the ray of the last ray spring seen. */
typedef struct {
	long *ring, ray, sl, sm;
} flags;

static int
every(long i, long s)
{
	return s == 1 || i % s == 1;
}

static long
layer_of(const model *m, long i)
{
	return m->layer ? (long)m->layer[i] : 0;
}

/* mv-model(7) section 7.8: chordae; circumferential rows k and radial columns j
 * every s_l; in layer 0 rings m every s_m and rays j every s_l. */
static int
spring_flag(const model *m, flags *fl, long r)
{
	const char *reg = mv_col_str(m->lreg, r);
	long a = (long)m->a[r], b = (long)m->b[r];

	if (!strncmp(reg, "leaf_", 5) || !strncmp(reg, "tree_", 5))
		return 1;
	if (has_suffix(reg, "_circ"))
		return every((long)fmax(m->k[a], m->k[b]), fl->sl);
	if (has_suffix(reg, "_rad"))
		return every((long)fmax(m->j[a], m->j[b]), fl->sl);
	if (layer_of(m, a) != 0)
		return 0;
	if (!strcmp(reg, MV_REGION_NET_RING))
		return every(fl->ring[a], fl->sm);
	if (!strcmp(reg, MV_REGION_NET_RAY)) {
		if (region_is(m->vreg, a, MV_REGION_RING) || region_is(m->vreg, b, MV_REGION_RING))
			fl->ray = (long)(region_is(m->vreg, a, MV_REGION_RING) ? m->j[a] : m->j[b]);
		return every(fl->ray, fl->sl);
	}
	return 0;
}

/* ---- the springs' order (mv-model(7) section 7.8) -------------------- */

enum { S_VALVE, S_RING, S_RAY, S_GRID, S_KINDS };

static int
spring_kind(const model *m, long r)
{
	const char *reg = mv_col_str(m->lreg, r);

	return !strcmp(reg, MV_REGION_NET_RING) ? S_RING : !strcmp(reg, MV_REGION_NET_RAY) ? S_RAY
	       : mv_region_is_net(reg) ? S_GRID : S_VALVE;
}

static int
on_partition(const model *m, long i)
{
	return mv_region_is_net(mv_col_str(m->vreg, i));
}

/* A tie belongs to its upper layer, as in the stream. */
static long
spring_layer(const model *m, long r)
{
	return layer_of(m, (long)fmax(m->a[r], m->b[r]));
}

typedef struct {
	const model *m;
	long *order, q, *next;   /* next[v]: the ray spring whose lower end is partition vertex v */
	char *kind, *done;
} sorter;

static void
take(sorter *t, long r)
{
	t->order[t->q++] = r;
	t->done[r] = 1;
}

static void
take_kind(sorter *t, long c, int kind)
{
	long r;

	for (r = 0; r < t->m->l->n; r++)
		if (!t->done[r] && t->kind[r] == kind && spring_layer(t->m, r) == c)
			take(t, r);
}

/* Each ray whole: from its spring at the leaflet ring vertex outward,
 * along increasing indices; then any ray spring no ring vertex reaches. */
static void
take_rays(sorter *t, long c)
{
	const model *m = t->m;
	long r, x;

	for (r = 0; r < m->l->n; r++)
		if (t->kind[r] == S_RAY && spring_layer(m, r) == c && !on_partition(m, (long)fmin(m->a[r], m->b[r])))
			for (x = r; x >= 0 && !t->done[x]; x = t->next[(long)fmax(m->a[x], m->b[x])])
				take(t, x);
	take_kind(t, c, S_RAY);
}

/* The authors' order, per layer: the valve's springs and the ties in the
 * stream's order, the partition's rings, each ray whole, the Cartesian
 * net.  mv-thicken keeps each ray's first spring (it starts at a valve
 * vertex) with the valve's; the simulation's order stays the stream's. */
static int
spring_order(const model *m, long *order, mv_err *e)
{
	sorter t = {m, order, 0, mv_alloc((size_t)m->v->n, sizeof *t.next),
	            mv_alloc((size_t)m->l->n, 1), mv_alloc((size_t)m->l->n, 1)};
	long r, c, i;

	if (!t.next || !t.kind || !t.done) {
		free(t.next), free(t.kind), free(t.done);
		return mv_err_set(e, "out of memory");
	}
	for (i = 0; i < m->v->n; i++)
		t.next[i] = -1;
	for (r = m->l->n - 1; r >= 0; r--) {
		long lo = (long)fmin(m->a[r], m->b[r]);
		t.kind[r] = (char)spring_kind(m, r);
		if (t.kind[r] == S_RAY && on_partition(m, lo))
			t.next[lo] = r;   /* the first such spring in the stream's order */
	}
	for (c = 0; c < m->layers; c++) {
		take_kind(&t, c, S_VALVE);
		take_kind(&t, c, S_RING);
		take_rays(&t, c);
		take_kind(&t, c, S_GRID);
	}
	free(t.next), free(t.kind), free(t.done);
	return t.q == m->l->n ? 0 : mv_err_set(e, "%ld of %ld springs in layers 0 .. %ld: a spring's "
	                                        "layer column is out of range", t.q, m->l->n, m->layers - 1);
}

/* What the authors' application reads as kappa: for a collagen spring
 * (function 1) the k its registered function multiplies by 4643.4, so the
 * C^1 law's kappa, which holds that factor, is divided by it; the run's
 * law holds k itself.  Linear springs: kappa in dyn/cm, as IBAMR's. */
static double
file_kappa(const model *m, long r)
{
	return mv_law_code(mv_col_str(m->law, r)) == MV_LAW_COLLAGEN ? m->kappa[r] / MV_COLLAGEN_RUN_FACTOR
	                                                              : m->kappa[r];
}

static int
write_spring(FILE *f, const model *m, mv_err *e)
{
	flags fl = {mv_alloc((size_t)m->v->n, sizeof *fl.ring), 0, m->N / 128, m->N / 32};
	long *order = mv_alloc((size_t)m->l->n, sizeof *order), s, i, q = 0;

	if (!fl.ring || !order || spring_order(m, order, e)) {
		free(fl.ring), free(order);
		return fl.ring && order ? 1 : mv_err_set(e, "out of memory");
	}
	fl.sl = fl.sl < 1 ? 1 : fl.sl, fl.sm = fl.sm < 1 ? 1 : fl.sm;
	for (i = 0; i < m->v->n; i++)
		if (region_is(m->vreg, i, MV_REGION_NET_RING) && layer_of(m, i) == 0)
			fl.ring[i] = q++ / m->N + 1;
	fprintf(f, "%ld\n", m->l->n);
	for (s = 0; s < m->l->n; s++) {
		long r = order[s], a = (long)m->a[r], b = (long)m->b[r];
		int fcn = mv_law_code(mv_col_str(m->law, r)) != MV_LAW_LINEAR;
		fprintf(f, "%ld\t %ld\t %.14f\t %.14f\t %d\t # %d\n", a < b ? a : b, a < b ? b : a,
		        file_kappa(m, r), m->rest[r], fcn, spring_flag(m, &fl, r));
	}
	free(fl.ring), free(order);
	return 0;
}

static void
write_target(FILE *f, const model *m)
{
	long i;

	fprintf(f, "%ld\n", m->tg.n);
	for (i = 0; i < m->tg.n; i++)
		fprintf(f, "%ld\t %.14f\t %.14f\n", m->tg.v[i], m->tg.k[i], m->tg.eta[i]);
}

/* Not an IBStandardInitializer file: the anchors at t = 0 (IBAMR anchors
 * each target at its vertex's first position, which the balanced start
 * moves). */
static void
write_positions(FILE *f, const model *m)
{
	const double *X = m->tg.X0;
	long i;

	fprintf(f, "%ld\n", m->tg.n);
	for (i = 0; i < m->tg.n; i++)
		fprintf(f, "%ld\t %.14f\t %.14f\t %.14f\n", m->tg.v[i], X[3 * i], X[3 * i + 1], X[3 * i + 2]);
}

/* One block per layer, its partition ring 1 in j order; IBAMR reads the
 * first (mv-model(7) section 7.6). */
static long
write_inst(FILE *f, const model *m)
{
	long c, i, q, first = -1;

	for (c = 0; c < m->layers; c++) {
		fprintf(f, "1 # num meters in file\nmeter_0 # name\n%ld # number of meter points\n", m->N);
		for (i = 0, q = 0; i < m->v->n && q < m->N; i++)
			if (layer_of(m, i) == c && region_is(m->vreg, i, MV_REGION_NET_RING)) {
				if (first < 0)
					first = i;
				fprintf(f, "%ld 0 %ld\n", i, q++);
			}
	}
	return first;
}

int
mv_ibamr_trapezoid(const mv_motion *mo, double shift[3], double times[5])
{
	static const double paper[5] = {0, 0.1, 0.46, 0.5, 0.8};
	const double *t = mo->t, *d = mo->d;
	long o = mo->n == 6, i;
	int ok = mo->n == 5 || mo->n == 6;

	for (i = 0; i < 5; i++)
		times[i] = mo->n ? t[i + o] : paper[i];
	for (i = 0; i < 3; i++) {
		shift[i] = mo->n ? d[3 * (1 + o) + i] : 0;
		if (!mo->n)
			continue;
		ok = ok && d[i] == 0 && d[3 * o + i] == 0 && d[3 * (2 + o) + i] == shift[i] &&
		     d[3 * (3 + o) + i] == 0 && d[3 * (4 + o) + i] == 0;
	}
	return mo->n && !ok;
}

/* The roots (mv-model(7) section 7.5): the moving targets, or without motion the
 * targets at papillary vertices; each with its anchor. */
static int
write_papillary(FILE *f, const model *m, long *roots, mv_err *e)
{
	double shift[3], times[5];
	long i;

	if (mv_ibamr_trapezoid(&m->tg.motion, shift, times))
		return mv_err_set(e, "motion: not the paper's papillary trapezoid (mv-thicken "
		                  "--papillary-shift/--papillary-times): the .papillary file holds only it");
	for (i = 0, *roots = 0; i < m->tg.n; i++)
		*roots += m->tg.moving ? m->tg.moving[i] : region_is(m->vreg, m->tg.v[i], MV_REGION_PAPILLARY);
	fprintf(f, "%ld\n%.15g %.15g %.15g\n%.15g %.15g %.15g %.15g %.15g\n", *roots, shift[0], shift[1],
	        shift[2], times[0], times[1], times[2], times[3], times[4]);
	for (i = 0; i < m->tg.n; i++)
		if (m->tg.moving ? m->tg.moving[i] : region_is(m->vreg, m->tg.v[i], MV_REGION_PAPILLARY))
			fprintf(f, "%ld\t %.14f\t %.14f\t %.14f\n", m->tg.v[i], m->tg.X0[3 * i],
			        m->tg.X0[3 * i + 1], m->tg.X0[3 * i + 2]);
	return 0;
}

/* ---- the drive ------------------------------------------------------ */

int
mv_ibamr_drive(const char *path, mv_pressure_harmonics *s, mv_err *e)
{
	mv_pressure_points *w;
	mv_pressure_opts po;
	int rc;

	if (path && *path)
		return mv_pressure_harmonics_read(s, path, e);
	if (!(w = mv_alloc(1, sizeof *w)))
		return mv_err_set(e, "out of memory");
	mv_pressure_defaults(&po);
	rc = mv_pressure_scenario(w, "normal", e) || mv_pressure_drive(w, &po, s, NULL, NULL, e);
	free(w);
	return rc;
}

double
mv_ibamr_last_pair(const mv_pressure_harmonics *s)
{
	/* the max over t of a_n cos + b_n sin */
	return s->n < 1 ? 0 : hypot(s->a[s->n - 1], s->b[s->n - 1]);
}

/* The authors' reader takes a count N, the period, a0, then N - 1 pairs:
 * N counts a0, so n + 1 keeps all n harmonics (mv-model(7) section 8). */
static void
write_fourier(FILE *f, const mv_pressure_harmonics *s)
{
	int j;

	fprintf(f, "%d\n%.17g\n%.17g\n", s->n + 1, s->period, s->a0);
	for (j = 0; j < s->n; j++)
		fprintf(f, "%.17g %.17g\n", s->a[j], s->b[j]);
}

/* ---- the input database -------------------------------------------- */

static const char *const delta_names[MV_NKERNELS] = {"IB_3", "IB_4", "IB_5", "IB_6"};

/* Steps per interval: the scene's when it sets one, else every t s. */
static long
interval(long scene_steps, double t, double dt)
{
	long n = lround(t / dt);

	return scene_steps > 0 ? scene_steps : n < 1 ? 1 : n;
}

static void
input_parameters(FILE *f, const mv_scene *sc, double dt)
{
	int d;

	fprintf(f, "// physical parameters (cgs)\nMU  = %.17g\nRHO = %.17g\nMMHG_TO_CGS = %.9f\n\n", sc->mu,
	        sc->rho, MV_MMHG);
	fprintf(f, "// grid: the scene's box and cells\n");
	for (d = 0; d < 3; d++)
		fprintf(f, "N_%c = %d\n", "XYZ"[d], sc->n[d]);
	for (d = 0; d < 3; d++)
		fprintf(f, "DX_%c = %.17g\n", "XYZ"[d], sc->size[d] / sc->n[d]);
	fprintf(f, "\n// time stepping\nSTART_TIME = %.17g\nEND_TIME   = %.17g\nDT         = %.17g\n", sc->t_start,
	        sc->t_end, dt);
	fprintf(f, "DELTA_FUNCTION      = \"%s\"\nSOLVER_TYPE         = \"STAGGERED\"\n"
	        "TIME_STEPPING_TYPE  = \"MIDPOINT_RULE\"   // mv-fluid(7) section 2\n"
	        "NUM_CYCLES          = 1\nCONVECTIVE_TS_TYPE  = \"ADAMS_BASHFORTH\"\n"
	        "CONVECTIVE_OP_TYPE  = \"PPM\"\nCONVECTIVE_FORM     = \"ADVECTIVE\"\n"
	        "CREEPING_FLOW       = %s\nNORMALIZE_PRESSURE  = FALSE\nCFL_MAX             = 0.3\n"
	        "ERROR_ON_DT_CHANGE  = TRUE\nENABLE_LOGGING      = TRUE\n\n",
	        delta_names[sc->kernel], sc->convection ? "FALSE" : "TRUE");
}

/* Robin coefficients a u + b du/dn = g per face: no-slip a = 1, free
 * slip a = 1 for the normal component and b = 1 for the others. */
static void
input_bcs(FILE *f, const mv_scene *sc)
{
	int c, face;

	fprintf(f, "VelocityInitialConditions {\n   function_0 = \"0.0\"\n   function_1 = \"0.0\"\n"
	        "   function_2 = \"0.0\"\n}\n\n");
	for (c = 0; c < 3; c++) {
		fprintf(f, "VelocityBcCoefs_%d {   // faces 0-3 the walls in x and y; z is periodic\n", c);
		for (face = 0; face < 6; face++) {
			int axis = face / 2, slip = sc->bc[axis] == MV_BC_FREESLIP && axis != c;
			if (sc->bc[axis] == MV_BC_PERIODIC)
				continue;
			fprintf(f, "   acoef_function_%d = \"%s\"\n   bcoef_function_%d = \"%s\"\n"
			        "   gcoef_function_%d = \"0.0\"\n", face, slip ? "0.0" : "1.0", face,
			        slip ? "1.0" : "0.0", face);
		}
		fprintf(f, "}\n\n");
	}
}

static void
input_integrators(FILE *f, const mv_ibamr_opts *o)
{
	fprintf(f, "IBHierarchyIntegrator {\n   start_time          = START_TIME\n"
	        "   end_time            = END_TIME\n   grow_dt             = 1.0\n"
	        "   num_cycles          = NUM_CYCLES\n   regrid_cfl_interval = 0.5\n"
	        "   dt_max              = DT\n   error_on_dt_change  = ERROR_ON_DT_CHANGE\n"
	        "   time_stepping_type  = TIME_STEPPING_TYPE\n   enable_logging      = ENABLE_LOGGING\n}\n\n");
	fprintf(f, "IBMethod {\n   delta_fcn      = DELTA_FUNCTION\n   enable_logging = ENABLE_LOGGING\n}\n\n");
	fprintf(f, "IBStandardInitializer {\n   max_levels      = 1\n   structure_names = \"%s\"\n"
	        "   %s {\n      level_number = 0\n   }\n}\n\n", o->name, o->name);
}

/* The staggered Stokes solver: FGMRES preconditioned by the projection
 * method, multigrid on the velocity and pressure subproblems. */
static void
input_solver(FILE *f)
{
	static const char *const fac =
		"      num_pre_sweeps  = 0\n      num_post_sweeps = 3\n"
		"      prolongation_method = \"%s\"\n      restriction_method  = \"%s\"\n"
		"      coarse_solver_type  = \"HYPRE_LEVEL_SOLVER\"\n"
		"      coarse_solver_rel_residual_tol = 1.0e-12\n"
		"      coarse_solver_abs_residual_tol = 1.0e-50\n"
		"      coarse_solver_max_iterations = 1\n"
		"      coarse_solver_db {\n         solver_type = \"%s\"\n"
		"         num_pre_relax_steps  = 2\n         num_post_relax_steps = 2\n"
		"         enable_logging = FALSE\n      }\n";

	fprintf(f, "   stokes_solver_type  = \"PETSC_KRYLOV_SOLVER\"\n"
	        "   stokes_precond_type = \"PROJECTION_PRECONDITIONER\"\n"
	        "   stokes_solver_db {\n      ksp_type = \"fgmres\"\n      rel_residual_tol = 1.0e-12\n"
	        "      max_iterations = 25\n   }\n"
	        "   velocity_solver_type  = \"PETSC_KRYLOV_SOLVER\"\n"
	        "   velocity_precond_type = \"POINT_RELAXATION_FAC_PRECONDITIONER\"\n"
	        "   velocity_solver_db {\n      ksp_type = \"richardson\"\n      max_iterations = 1\n   }\n"
	        "   velocity_precond_db {\n");
	fprintf(f, fac, "CONSTANT_REFINE", "CONSERVATIVE_COARSEN", "Split");
	fprintf(f, "   }\n   pressure_solver_type  = \"PETSC_KRYLOV_SOLVER\"\n"
	        "   pressure_precond_type = \"POINT_RELAXATION_FAC_PRECONDITIONER\"\n"
	        "   pressure_solver_db {\n      ksp_type = \"richardson\"\n      max_iterations = 1\n   }\n"
	        "   pressure_precond_db {\n");
	fprintf(f, fac, "LINEAR_REFINE", "CONSERVATIVE_COARSEN", "PFMG");
	fprintf(f, "   }\n");
}

static void
input_fluid(FILE *f)
{
	fprintf(f, "INSStaggeredHierarchyIntegrator {\n   mu                            = MU\n"
	        "   rho                           = RHO\n   start_time                    = START_TIME\n"
	        "   end_time                      = END_TIME\n   grow_dt                       = 1.0\n"
	        "   convective_time_stepping_type = CONVECTIVE_TS_TYPE\n"
	        "   convective_op_type            = CONVECTIVE_OP_TYPE\n"
	        "   convective_difference_form    = CONVECTIVE_FORM\n"
	        "   viscous_time_stepping_type    = \"TRAPEZOIDAL_RULE\"\n"
	        "   creeping_flow                 = CREEPING_FLOW\n"
	        "   normalize_pressure            = NORMALIZE_PRESSURE\n   cfl                           = CFL_MAX\n"
	        "   dt_max                        = DT\n   tag_buffer                    = 1\n"
	        "   output_U = TRUE\n   output_P = TRUE\n   output_F = FALSE\n   output_Omega = TRUE\n"
	        "   output_Div_U = FALSE\n   enable_logging = ENABLE_LOGGING\n");
	input_solver(f);
	fprintf(f, "}\n\n");
}

static void
input_main(FILE *f, const mv_scene *sc, const mv_ibamr_opts *o, double dt)
{
	int d;

	fprintf(f, "Main {\n   solver_type = SOLVER_TYPE\n   log_file_name = \"%s.log\"\n   log_all_nodes = FALSE\n"
	        "   viz_writer = \"VisIt\"\n   viz_dump_interval = %ld\n   viz_dump_dirname = \"viz_%s\"\n"
	        "   visit_number_procs_per_file = 1\n   restart_dump_interval = %ld\n"
	        "   restart_dump_dirname = \"restart_%s\"\n   data_dump_interval = 0\n"
	        "   timer_dump_interval = 0\n}\n\n", o->name, interval(sc->output_every, 1e-3, dt), o->name,
	        interval(sc->checkpoint_every, 0.08, dt), o->name);
	fprintf(f, "CartesianGeometry {\n   domain_boxes = [ (0,0,0), (N_X - 1,N_Y - 1,N_Z - 1) ]\n   x_lo = ");
	for (d = 0; d < 3; d++)
		fprintf(f, "%.17g%s", sc->lo[d], d < 2 ? ", " : "\n   x_up = ");
	for (d = 0; d < 3; d++)
		fprintf(f, "%.17g%s", sc->lo[d] + sc->size[d], d < 2 ? ", " : "\n   periodic_dimension = ");
	for (d = 0; d < 3; d++)
		fprintf(f, "%d%s", sc->bc[d] == MV_BC_PERIODIC, d < 2 ? ", " : "\n}\n\n");
	fprintf(f, "GriddingAlgorithm {\n   max_levels = 1\n   largest_patch_size {\n      level_0 = 512, 512, 512\n"
	        "   }\n   smallest_patch_size {\n      level_0 = 8, 8, 8\n   }\n"
	        "   efficiency_tolerance = 0.80e0\n   combine_efficiency   = 0.80e0\n}\n\n"
	        "StandardTagAndInitialize {\n   tagging_method = \"GRADIENT_DETECTOR\"\n}\n\n"
	        "LoadBalancer {\n   bin_pack_method     = \"SPATIAL\"\n   max_workload_factor = 1\n}\n\n"
	        "TimerManager {\n   print_exclusive = FALSE\n   print_total     = TRUE\n"
	        "   print_threshold = 0.1\n   timer_list      = \"IBAMR::*::*\",\"IBTK::*::*\",\"*::*::*\"\n}\n\n");
}

/* What the authors' application adds to IBAMR: the drive, the
 * straightener, the meter, the moving roots, the collagen law. */
static void
input_application(FILE *f, const model *m, const mv_scene *sc, const mv_ibamr_opts *o, double dt,
                  double last)
{
	double eta = sc->straightener_eta > 0 ? sc->straightener_eta : sc->rho / (4 * dt);
	int ax = sc->drive_axis;

	fprintf(f, "// the chamber's application (not stock IBAMR; see mv-ibamr(1))\nmvtools {\n"
	        "   structure_name        = \"%s\"\n   fourier_coeffs_file   = \"fourier_coeffs.txt\""
	        "   // P = p_atrial - p_ventricular, mmHg\n"
	        "   // a reader that drops the last harmonic pair changes P by %.3g mmHg at most\n"
	        "   body_force_axis       = %d\n   body_force_per_mmHg   = %.17g   // f = -P MMHG_TO_CGS / L\n",
	        o->name, last, ax, -MV_MMHG / sc->size[ax]);
	fprintf(f, "   papillary_file        = \"%s.papillary\"\n"
	        "   target_positions_file = \"%s.target_positions\"   // anchors at t = 0 (start %s)\n",
	        o->name, o->name, mv_scene_start_name(sc->start));
	fprintf(f, "   straightener          = %s\n   straightener_center   = %.17g\n"
	        "   straightener_half_width = DX_%c\n   straightener_eta      = %.17g   // rho/(4 dt) unless set\n"
	        "   straightener_flux     = \"%s\"   // mean velocity Q/A, Q the last step's\n"
	        "   straightener_area     = %.17g\n",
	        sc->straightener ? "TRUE" : "FALSE", sc->straightener_at, "XYZ"[ax], eta,
	        sc->straightener_flux == MV_STRAIGHT_RING ? "ring" : "mean",
	        sc->size[(ax + 1) % 3] * sc->size[(ax + 2) % 3]);
	fprintf(f, "   meter                 = %s   // meter_0 of %s.inst: the valve ring's flux\n"
	        "   collagen_function     = 1\n   collagen_law          = \"%s\"\n"
	        "   collagen_lambda       = %.17g\n   collagen_estar        = %.17g\n}\n",
	        sc->meter_ring ? "TRUE" : "FALSE", o->name,
	        m->collagen < 0 ? "none" : mv_law_name(m->collagen), m->lambda, m->estar);
}

static void
write_input(FILE *f, const model *m, const mv_scene *sc, const mv_ibamr_opts *o, double dt, double last)
{
	fprintf(f, "// IBAMR input database for the structure %s in the scene %s, written by\n"
	        "// mv-ibamr.  Run: mpiexec -n P ./main3d input3d\n\n", o->name, sc->source);
	input_parameters(f, sc, dt);
	input_bcs(f, sc);
	input_integrators(f, o);
	input_fluid(f);
	input_main(f, sc, o, dt);
	input_application(f, m, sc, o, dt, last);
}

/* ---- the directory, written at once --------------------------------- */

enum { F_VERTEX, F_SPRING, F_TARGET, F_INST, F_PAPILLARY, F_PARTICLES, F_POSITIONS, F_FOURIER,
       F_INPUT, NFILES };
static const char *const suffix[NFILES] = {".vertex", ".spring", ".target", ".inst", ".papillary",
                                           ".particles", ".target_positions", NULL, NULL};
static const char *const fixed[NFILES] = {[F_FOURIER] = "fourier_coeffs.txt", [F_INPUT] = "input3d"};

static int
file_name(char *buf, size_t size, const char *name, int i)
{
	int n = suffix[i] ? snprintf(buf, size, "%s%s", name, suffix[i]) : snprintf(buf, size, "%s", fixed[i]);

	return n < 0 || (size_t)n >= size;
}

/* 0 absent, 1 an empty directory, 2 a directory with entries; -1 with e
 * set for anything else. */
static int
dir_state(const char *dir, mv_err *e)
{
	struct stat sb;
	struct dirent *d;
	DIR *h;
	int n = 0;

	if (stat(dir, &sb))
		return errno == ENOENT ? 0 : (mv_err_set(e, "%s: %s", dir, strerror(errno)), -1);
	if (!S_ISDIR(sb.st_mode))
		return mv_err_set(e, "%s: exists and is not a directory", dir), -1;
	if (!(h = opendir(dir)))
		return mv_err_set(e, "%s: %s", dir, strerror(errno)), -1;
	while ((d = readdir(h)))
		n += strcmp(d->d_name, ".") && strcmp(d->d_name, "..");
	closedir(h);
	return n ? 2 : 1;
}

/* A temporary directory beside dir, so the final renames stay on one
 * file system. */
static int
make_tmp(const char *dir, char *tmp, size_t size, mv_err *e)
{
	const char *slash = strrchr(dir, '/');
	mode_t mask;
	int n = slash ? snprintf(tmp, size, "%.*s/.%s.tmpXXXXXX", (int)(slash - dir), dir, slash + 1)
	              : snprintf(tmp, size, ".%s.tmpXXXXXX", dir);

	if (n < 0 || (size_t)n >= size)
		return mv_err_set(e, "%s: path too long", dir);
	if (!mkdtemp(tmp))
		return mv_err_set(e, "%s: cannot make a temporary directory beside it: %s", dir, strerror(errno));
	mask = umask(077);   /* mkdtemp's 0700 would become DIR's: give it mkdir's */
	umask(mask);
	chmod(tmp, 0777 & ~mask);
	return 0;
}

static void
remove_tmp(const char *tmp, const char *name)
{
	char path[PATH_MAX], f[PATH_MAX];
	int i;

	for (i = 0; i < NFILES; i++)
		if (!file_name(f, sizeof f, name, i) && snprintf(path, sizeof path, "%s/%s", tmp, f) < (int)sizeof path)
			unlink(path);
	rmdir(tmp);
}

typedef struct {
	const model *m;
	const mv_scene *sc;
	const mv_pressure_harmonics *drive;
	const mv_ibamr_opts *o;
	mv_ibamr_stats *st;
} job;

static int
write_one(FILE *f, int i, const job *j, mv_err *e)
{
	const model *m = j->m;

	switch (i) {
	case F_VERTEX: write_vertex(f, m, j->sc); return 0;
	case F_SPRING: return write_spring(f, m, e);
	case F_TARGET: write_target(f, m); return 0;
	case F_INST: j->st->meter_first = write_inst(f, m); return 0;
	case F_PAPILLARY: return write_papillary(f, m, &j->st->roots, e);
	case F_PARTICLES: fprintf(f, "%d\n", MV_IBAMR_TRACERS); return 0;
	case F_POSITIONS: write_positions(f, m); return 0;
	case F_FOURIER: write_fourier(f, j->drive); return 0;
	default: write_input(f, m, j->sc, j->o, j->st->dt, j->st->last_pair); return 0;
	}
}

static int
write_files(const char *tmp, const job *j, mv_err *e)
{
	char path[PATH_MAX], f[PATH_MAX];
	FILE *fp;
	int i, rc;

	for (i = 0; i < NFILES; i++) {
		if (file_name(f, sizeof f, j->o->name, i) ||
		    snprintf(path, sizeof path, "%s/%s", tmp, f) >= (int)sizeof path)
			return mv_err_set(e, "%s: name too long", j->o->name);
		if (!(fp = fopen(path, "w")))
			return mv_err_set(e, "%s: %s", path, strerror(errno));
		rc = write_one(fp, i, j, e);
		if (ferror(fp) | fclose(fp))
			return rc ? 1 : mv_err_set(e, "%s: write error", path);
		if (rc)
			return 1;
	}
	return 0;
}

/* Into an absent or empty dir the whole directory moves at once; into a
 * full one (force) each file does, and the rest of dir is left alone. */
static int
commit(const char *tmp, const char *dir, int state, const char *name, mv_err *e)
{
	char from[PATH_MAX], to[PATH_MAX], f[PATH_MAX];
	int i;

	if (state < 2)
		return rename(tmp, dir) ? mv_err_set(e, "%s: %s", dir, strerror(errno)) : 0;
	for (i = 0; i < NFILES; i++) {
		if (file_name(f, sizeof f, name, i) || snprintf(from, sizeof from, "%s/%s", tmp, f) >= (int)sizeof from ||
		    snprintf(to, sizeof to, "%s/%s", dir, f) >= (int)sizeof to)
			return mv_err_set(e, "%s: name too long", dir);
		if (rename(from, to))
			return mv_err_set(e, "%s: %s", to, strerror(errno));
	}
	rmdir(tmp);
	return 0;
}

static int
prepare(const char *dir, const mv_ibamr_opts *o, int *state, mv_err *e)
{
	if (!o->name || !*o->name || strchr(o->name, '/') || o->name[0] == '.')
		return mv_err_set(e, "name '%s': expected a file name stem (no '/', not starting with '.')",
		                  o->name ? o->name : "");
	if ((*state = dir_state(dir, e)) < 0)
		return 1;
	if (*state == 2 && !o->force)
		return mv_err_set(e, "%s: the directory exists and is not empty (--force writes into it)", dir);
	return 0;
}

/* IBAMR's step: within the run, fine enough for the drive the
 * application samples every step (two samples per period of its top
 * harmonic), and few enough steps for IBAMR's int counters over the run
 * and over the 0.08 s restart interval. */
static int
check_dt(const mv_scene *sc, const mv_pressure_harmonics *drive, const mv_ibamr_opts *o, double dt,
         mv_err *e)
{
	const char *from = o->dt > 0 ? "--dt" : sc->dt_auto ? "the paper's dt" : "the scene's dt";
	double run = sc->t_end - sc->t_start, span = fmax(run, 0.08);

	if (run > 0 && dt > run)
		return mv_err_set(e, "%s %g s: longer than the run (t_end - t_start = %g s): expected at most "
		                  "that", from, dt, run);
	if (drive->n > 0 && dt > drive->period / (2.0 * drive->n))
		return mv_err_set(e, "%s %g s: the application samples the drive every step, and its %d "
		                  "harmonics of the %g s period need dt <= period/(2 n) = %.4g s", from, dt,
		                  drive->n, drive->period, drive->period / (2.0 * drive->n));
	if (!(span / dt <= INT_MAX))
		return mv_err_set(e, "%s %g s: %.4g steps in %g s: more than IBAMR's int step counters hold "
		                  "(%d)", from, dt, span / dt, span, INT_MAX);
	return 0;
}

int
mv_ibamr_write(const mv_stream *s, const mv_scene *sc, const mv_pressure_harmonics *drive,
               const mv_ibamr_opts *o, const char *dir, mv_ibamr_stats *stp, mv_err *e)
{
	mv_ibamr_stats st = {0};
	char tmp[PATH_MAX];
	job j = {NULL, sc, drive, o, &st};
	model m;
	int state, rc;

	st.dt = o->dt > 0 ? o->dt : sc->dt_auto ? MV_IBAMR_PAPER_DT : sc->dt;
	if (check_dt(sc, drive, o, st.dt, e) || prepare(dir, o, &state, e))
		return 1;
	rc = load(&m, s, sc, e);
	j.m = &m;
	st.last_pair = mv_ibamr_last_pair(drive);
	if (!rc && !(rc = make_tmp(dir, tmp, sizeof tmp, e))) {
		rc = write_files(tmp, &j, e) || commit(tmp, dir, state, o->name, e);
		if (rc)
			remove_tmp(tmp, o->name);
	}
	if (!rc) {
		st.layers = m.layers, st.vertices = m.v->n + MV_IBAMR_TRACERS;
		st.layer_vertices = m.v->n / m.layers, st.springs = m.l->n, st.targets = m.tg.n;
		if (stp)
			*stp = st;
	}
	mv_force_targets_free(&m.tg);
	free(m.X);
	return rc;
}
