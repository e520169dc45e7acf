/* ibsim.c: a scene's run (ibsim.h).  The drive series gives the pressure
 * difference P(t) (mmHg) across the box along drive_axis; its force
 * density is -P / (box length), as in the paper's setup, so forward flow
 * (atrium to ventricle) runs toward -drive_axis. */
#include <errno.h>
#include <inttypes.h>
#include <limits.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/afile.h"
#include "run/chamber.h"
#include "run/checkpoint.h"
#include "base/clock.h"
#include "base/err.h"
#include "fluid/flows.h"
#include "fluid/fluid.h"
#include "fluid/grid.h"
#include "ib/ib.h"
#include "run/ibsim.h"
#include "ib/kernel.h"
#include "run/membrane.h"
#include "base/opt.h"
#include "stream/pvd.h"
#include "run/scene.h"
#include "drive/drive.h"
#include "run/snapshot.h"
#include "stream/stream.h"
#include "stream/vtk.h"

volatile sig_atomic_t mv_ibsim_interrupt;

/* s->cost: the structure's parts (ib.h's order), then the run's own. */
enum { COST_METER = MV_IB_NCOST, COST_STRAIGHT, COST_OUTPUT, NCOST };
_Static_assert(NCOST == MV_IBSIM_NCOST, "ibsim.h's MV_IBSIM_NCOST counts these parts");
static const char *const cost_names[NCOST] = {"force", "weights", "spread", "fluid", "interp",
                                              "wall", "meter", "straightener", "output"};

/* Box cross-section normal to axis a (cm^2, cm in 2D). */
static double
cross_section(const mv_scene *sc, int a)
{
	double area = 1;
	int d;

	for (d = 0; d < sc->dim; d++)
		if (d != a)
			area *= sc->size[d];
	return area;
}

/* ---- the diagnostics row: one table of {name, when, value} ---------- */

/* When a column is in the row. */
enum { ALWAYS, DRIVE, RING, PLANE_RING, PLANE_ONLY, WALLS, EXACT, TAYLOR_GREEN, IB, CURVES };

static int
has_walls(const mv_scene *sc)
{
	int d, w = 0;

	for (d = 0; d < sc->dim; d++)
		w |= sc->bc[d] != MV_BC_PERIODIC;
	return w;
}

static int
holds(const mv_ibsim *s, int when)
{
	switch (when) {
	case DRIVE: return s->have_drive;
	case RING: return s->ring.n > 0;
	case PLANE_RING: return s->sc.meter_axis >= 0 && s->ring.n > 0;
	case PLANE_ONLY: return s->sc.meter_axis >= 0 && !s->ring.n;
	case WALLS: return has_walls(&s->sc);
	case EXACT: return s->fl.exact;
	case TAYLOR_GREEN: return s->sc.init == MV_INIT_TAYLOR_GREEN;
	case IB: return s->ib != NULL;
	case CURVES: return s->ncurves > 0;
	default: return 1;
	}
}

static double
v_step(mv_ibsim *s, const mv_fluid_diag *dg)
{
	(void)dg;
	return (double)s->fl.step;
}

static double
v_dp(mv_ibsim *s, const mv_fluid_diag *dg)
{
	return mv_drive_eval(&s->drive, dg->t);
}

static double
v_q(mv_ibsim *s, const mv_fluid_diag *dg)
{
	(void)dg;
	return s->q_ring;
}

static double
v_cg(mv_ibsim *s, const mv_fluid_diag *dg)
{
	(void)dg;
	return s->fl.cg_iters;
}

/* The flux through the plane meter_axis = meter_at (ml/s, toward +axis). */
static double
plane_flux(mv_ibsim *s)
{
	return mv_fluid_flux(&s->fl, s->sc.meter_axis, s->meter_index);
}

/* forward flow through the plane: toward -meter_axis */
static double
v_q_plane(mv_ibsim *s, const mv_fluid_diag *dg)
{
	(void)dg;
	return -plane_flux(s);
}

static double
v_leak(mv_ibsim *s, const mv_fluid_diag *dg)
{
	return v_q_plane(s, dg) - s->q_ring;
}

static double
v_flux(mv_ibsim *s, const mv_fluid_diag *dg)
{
	(void)dg;
	return plane_flux(s);
}

static double
v_mean(mv_ibsim *s, const mv_fluid_diag *dg)
{
	(void)dg;
	return plane_flux(s) / cross_section(&s->sc, s->sc.meter_axis);
}

static double
v_tg_error(mv_ibsim *s, const mv_fluid_diag *dg)
{
	const mv_scene *sc = &s->sc;
	int a = sc->plane[0], b = sc->plane[1];

	return mv_flow_taylor_green_error(&s->fl.g, a, b, sc->init_u,
	                                  2 * M_PI * sc->init_waves / sc->size[a], sc->mu / sc->rho,
	                                  dg->t, s->fl.u);
}

static double
v_umax_ib(mv_ibsim *s, const mv_fluid_diag *dg)
{
	double m = 0;
	long i;

	(void)dg;
	for (i = 0; i < 3 * s->ib->n; i++)
		m = fmax(m, fabs(s->ib->U[i]));
	return m;
}

static double
v_area(mv_ibsim *s, const mv_fluid_diag *dg)
{
	(void)dg;
	return mv_ib_area(s->ib, 0, 1, (int)s->ncurves);
}

static double
v_jump(mv_ibsim *s, const mv_fluid_diag *dg)
{
	double h = s->fl.g.h[0];

	(void)dg;
	return mv_ib_pressure_jump(s->ib, &s->fl, (0.5 * mv_kernel_support(s->sc.kernel) + 1) * h);
}

/* The row's columns in their order: a run has those whose when holds;
 * value NULL: the fluid's diagnostic at diag in mv_fluid_diag. */
#define DIAG(name, field) {name, ALWAYS, NULL, offsetof(mv_fluid_diag, field)}
static const struct {
	const char *name;
	int when;
	double (*value)(mv_ibsim *s, const mv_fluid_diag *dg);
	size_t diag;
} column[] = {
	{"step", ALWAYS, v_step, 0},
	DIAG("t", t),
	{"dp", DRIVE, v_dp, 0},
	{"Q", RING, v_q, 0},
	{"Q_plane", PLANE_RING, v_q_plane, 0},
	{"leak", PLANE_RING, v_leak, 0},
	DIAG("ke", ke),
	DIAG("umax", umax),
	DIAG("divmax", divmax),
	DIAG("cfl", cfl),
	{"slip", WALLS, NULL, offsetof(mv_fluid_diag, slip)},
	{"cg_iters", EXACT, v_cg, 0},
	{"tg_error", TAYLOR_GREEN, v_tg_error, 0},
	{"flux", PLANE_ONLY, v_flux, 0},
	{"mean", PLANE_ONLY, v_mean, 0},
	{"umax_ib", IB, v_umax_ib, 0},
	{"area", CURVES, v_area, 0},
	{"jump", CURVES, v_jump, 0},
};
#define NCOLUMN (sizeof column / sizeof column[0])
_Static_assert(NCOLUMN <= MV_IBSIM_MAXCOL, "mv_ibsim.col holds every column");

static void
columns(mv_ibsim *s)
{
	size_t k;

	s->ncol = 0;
	for (k = 0; k < NCOLUMN; k++)
		if (holds(s, column[k].when)) {
			s->col_id[s->ncol] = (int)k;
			s->col[s->ncol++] = column[k].name;
		}
}

void
mv_ibsim_row(mv_ibsim *s, double *vals)
{
	mv_fluid_diag dg;
	int i;

	mv_fluid_diag_get(&s->fl, &dg);
	for (i = 0; i < s->ncol; i++) {
		int k = s->col_id[i];
		vals[i] = column[k].value ? column[k].value(s, &dg)
		                          : *(const double *)((const char *)&dg + column[k].diag);
	}
}

/* The structure the scene asks for into *st: the generated one (unless
 * st is already one: a restart's), the stream st, or none (NULL). */
static int
structure_source(mv_ibsim *s, mv_stream **st, mv_err *e)
{
	const mv_scene *sc = &s->sc;

	if (sc->structure >= MV_STRUCT_MEMBRANE && !*st) {
		if (mv_membrane_build(sc, st, &s->ncurves, e)) {
			mv_stream_free(*st);
			*st = NULL;
			return 1;
		}
	} else if (sc->structure == MV_STRUCT_STREAM && !*st) {
		return mv_err_set(e, "%s: structure stream: no input stream", sc->source);
	} else if (sc->structure == MV_STRUCT_NONE && *st) {
		mv_stream_free(*st);
		*st = NULL;
		return mv_err_set(e, "%s: the scene has no structure (structure none) but one was "
		                  "given: refusing to drop it (use a scene with structure stream)",
		                  sc->source);
	}
	return 0;
}

/* partition wall: the partition's points out of st into *w, unless st
 * is a checkpoint's, whose wall is its table. */
static int
structure_wall(mv_ibsim *s, mv_stream *st, mv_wall_points *w, mv_err *e)
{
	int saved = mv_stream_table(st, MV_WALL_TABLE) != NULL;

	if (s->sc.partition != MV_PARTITION_WALL)
		return saved ? mv_err_set(e, "%s: the structure holds a partition wall (table %s, a "
		                          "checkpoint's): run it with partition wall", s->sc.source,
		                          MV_WALL_TABLE) : 0;
	if (saved)
		return mv_chamber_wall_check(st, e) ? mv_err_prefix(e, "%s: partition wall", s->sc.source) : 0;
	if (mv_chamber_wall_split(st, w, &s->wall_links, e))
		return mv_err_prefix(e, "%s: partition wall", s->sc.source);
	return 0;
}

/* The structure st (taken), checked against the scene, as s->ib. */
static int
structure_attach(mv_ibsim *s, mv_stream *st, mv_err *e)
{
	mv_wall_points w = {0};
	int rc = mv_chamber_check_structure(&s->sc, st, e) || structure_wall(s, st, &w, e);

	if (!rc && !(s->ib = mv_alloc(1, sizeof *s->ib)))
		rc = mv_err_set(e, "out of memory");
	if (rc) {
		mv_stream_free(st);
		mv_wall_points_free(&w);
		return 1;
	}
	s->wall_points = w.n;
	if (mv_ib_init(s->ib, st, s->sc.dim, e)) {
		mv_wall_points_free(&w);
		return 1;
	}
	mv_ib_wall_points(s->ib, &w);
	return 0;
}

/* A generated structure come back as a stream keeps its diagnostics. */
static int
structure_curves(mv_ibsim *s, mv_err *e)
{
	double c;

	if (s->ncurves || !mv_meta_get(s->ib->s, "curves"))
		return 0;
	if (mv_meta_double(s->ib->s, "curves", &c, e) || !(c >= 1))
		return mv_err_set(e, "structure: metadata curves: expected a count >= 1");
	s->ncurves = (long)c;
	return 0;
}

static int
structure_start(mv_ibsim *s, mv_err *e)
{
	if (s->sc.start == MV_START_BALANCED)
		return mv_chamber_balance(s->ib, s->sc.t_start, e);
	if (s->sc.start == MV_START_RELAXED) {
		if (mv_chamber_relax(s->ib, &s->sc, &s->relax, e))
			return 1;
		s->relaxed = 1;
	}
	return 0;
}

/* The explicit IB estimate at the positions the run starts from; with
 * dt_auto the run's dt. */
static int
choose_dt(mv_ibsim *s, mv_err *e)
{
	const mv_scene *sc = &s->sc;

	s->dt_estimate = mv_ib_dt_estimate(s->ib, sc->rho, mv_scene_grid_h(sc), sc->dim, &s->dt_limit);
	if (sc->dt_auto) {
		if (!isfinite(s->dt_estimate))
			return mv_err_set(e, "dt auto: the structure has no stiffness to estimate from");
		s->sc.dt = sc->dt_factor * s->dt_estimate;
	}
	return 0;
}

/* The structure's steps, whose order matters: the scene's motion before
 * the start (balanced and relaxed solve at the motion's t_start
 * anchors), the start before the dt estimate (made where the run
 * starts), and all of it before the fluid, which is built with that dt. */
static int
structure(mv_ibsim *s, mv_stream *st, mv_err *e)
{
	const mv_scene *sc = &s->sc;

	if (structure_source(s, &st, e))
		return 1;
	if (!st)
		return 0;
	if (structure_attach(s, st, e))
		return 1;
	if (!isnan(sc->papillary_shift[0]) && mv_chamber_motion(s->ib, sc, &s->motion_replaced, e))
		return mv_err_prefix(e, "%s: papillary_shift, papillary_times", sc->source);
	return structure_curves(s, e) || structure_start(s, e) || choose_dt(s, e) ||
	       (sc->meter_ring && mv_chamber_meter_find(&s->ring, s->ib, sc->source, e));
}

/* Q through the valve ring at the current state into s->q_ring (none
 * without the meter). */
static int
ring_flux(mv_ibsim *s, mv_err *e)
{
	return s->ring.n &&
	       mv_chamber_ring_flux(&s->ring, s->ib, &s->fl, s->sc.drive_axis, &s->q_ring, e);
}

int
mv_ibsim_init(mv_ibsim *s, const mv_scene *sc, mv_err *e)
{
	return mv_ibsim_init_structure(s, sc, NULL, e);
}

static void
initial_field(mv_ibsim *s)
{
	const mv_scene *sc = &s->sc;
	int a = sc->plane[0], b = sc->plane[1];

	if (sc->init == MV_INIT_TAYLOR_GREEN)
		mv_flow_taylor_green(&s->fl.g, a, b, sc->init_u, 2 * M_PI * sc->init_waves / sc->size[a],
		                     sc->mu / sc->rho, 0, s->fl.u);
	else if (sc->init == MV_INIT_SHEAR_LAYER)
		mv_flow_shear_layer(&s->fl.g, a, b, sc->init_u, sc->init_delta, sc->init_eps, s->fl.u);
}

int
mv_ibsim_init_structure(mv_ibsim *s, const mv_scene *sc0, mv_stream *st, mv_err *e)
{
	const mv_scene *sc = &s->sc;
	mv_fluid_opts o;

	memset(s, 0, sizeof *s);
	s->sc = *sc0;
	if (mv_scene_check(sc, e)) {
		mv_stream_free(st);
		return 1;
	}
	if (sc->meter_ring && sc->structure != MV_STRUCT_STREAM) {
		mv_stream_free(st);
		return mv_err_set(e, "%s: meter_ring needs structure stream (the valve of mv-thicken "
		                  "--partition)", sc->source);
	}
	if (structure(s, st, e))
		return 1;
	mv_scene_fluid_opts(sc, &o);
	if (mv_fluid_init(&s->fl, &o, e))
		return 1;
	s->fl.t_base = sc->t_start;
	initial_field(s);
	if (*sc->drive) {
		if (mv_drive_read(&s->drive, sc->drive, e))
			return mv_err_prefix(e, "--drive");
		s->have_drive = 1;
	}
	if (sc->meter_axis >= 0) {
		int m = sc->meter_axis, n = sc->n[m];
		long i = lround((sc->meter_at - sc->lo[m]) / (sc->size[m] / n));
		s->meter_index = (int)(sc->bc[m] == MV_BC_PERIODIC ? (i % n + n) % n : i < 1 ? 1 : i >= n ? n - 1 : i);
	}
	if (s->ib && (mv_ib_attach(s->ib, &s->fl.g, sc->kernel, sc->wall_margin, e) ||
	              (sc->interpolation == MV_INTERP_DIVFREE && mv_ib_divfree(s->ib, e)) ||
	              mv_ib_start(s->ib, &s->fl, e)))
		return 1;
	if (ring_flux(s, e))
		return 1;
	columns(s);
	return 0;
}

void
mv_ibsim_free(mv_ibsim *s)
{
	mv_fluid_free(&s->fl);
	mv_drive_free(&s->drive);
	if (s->ib) {
		mv_ib_free(s->ib);
		free(s->ib);
		s->ib = NULL;
	}
	mv_chamber_meter_free(&s->ring);
	mv_pvd_free(&s->field_index);
	mv_pvd_free(&s->valve_index);
}

/* The straightener's target mean velocity along the drive axis: the ring
 * flux of the last step over the cross-section (the paper's run), or the
 * box mean (NAN). */
static double
straightener_mean(const mv_ibsim *s)
{
	if (s->sc.straightener_flux != MV_STRAIGHT_RING || !s->ring.n)
		return NAN;
	return -s->q_ring / cross_section(&s->sc, s->sc.drive_axis);
}

int
mv_ibsim_step(mv_ibsim *s, mv_err *e)
{
	const mv_scene *sc = &s->sc;
	double t0 = mv_clock_now(), t1;
	int d;

	for (d = 0; d < sc->dim; d++)
		s->fl.force[d] = sc->force[d];
	if (s->have_drive) {
		double th = s->fl.t_base + ((double)(s->fl.step - s->fl.step_base) + 0.5) * sc->dt;
		s->fl.force[sc->drive_axis] -= mv_drive_eval(&s->drive, th) * MV_MMHG / sc->size[sc->drive_axis];
	}
	if (sc->straightener || s->ib)
		mv_fluid_clear_force(&s->fl);
	if (sc->straightener)
		mv_fluid_straightener(&s->fl, sc->drive_axis, sc->straightener_at,
		                      sc->straightener_eta > 0 ? sc->straightener_eta : sc->rho / (4 * sc->dt),
		                      straightener_mean(s));
	t1 = mv_clock_now();
	s->cost[COST_STRAIGHT] += t1 - t0;
	if (s->ib ? mv_ib_step(s->ib, &s->fl, e) : mv_fluid_step(&s->fl, e))
		return 1;
	t0 = mv_clock_now();
	if (!s->ib)
		s->cost[MV_IB_COST_FLUID] += t0 - t1;
	if (ring_flux(s, e))
		return 1;
	s->cost[COST_METER] += mv_clock_now() - t0;
	s->cost_steps++;
	return 0;
}

/* Which vertex and which of its elements the dt estimate comes from, at
 * the positions the run starts from. */
static void
dt_limit_line(const mv_ibsim *s, FILE *f)
{
	const mv_ib_dt_limit *l = &s->dt_limit;
	/* links without a kind column are of kind "links": not "its links links" */
	const int kindless = !strcmp(l->kind, "links");

	if (l->vertex >= 0)
		fprintf(f, "# dt estimate limited at vertex %ld: stiffness %.4g dyn/cm, %.0f %% from "
		           "its targets, %.0f %% from its %s%slinks\n",
		        l->vertex + 1, l->k_total, 100 * l->k_targets / l->k_total,
		        100 * l->k_kind / l->k_total, kindless ? "" : l->kind, kindless ? "" : " ");
}

void
mv_ibsim_header(const mv_ibsim *s, FILE *f, const char *cmdline)
{
	const mv_fluid *fl = &s->fl;
	int i;

	fprintf(f, "# %s\n# scene %s\n# viscosity %s (mu dt / (rho h^2) = %.3g), convection %s\n",
	        cmdline, s->sc.source, fl->visc == MV_VISC_EXPLICIT ? "explicit" : "implicit",
	        fl->visc_number, fl->convect ? "on" : "off");
	if (s->ib)
		fprintf(f, "# structure: %ld points, kernel %s, dt %.6g s, IB stability estimate %.6g s\n",
		        s->ib->n, mv_kernel_name(s->sc.kernel), fl->dt, s->dt_estimate);
	if (s->ib)
		dt_limit_line(s, f);
	if (s->ib && s->ib->wall.n)
		fprintf(f, "# partition wall: %ld grid nodes hold the partition (its points but ring 1 of "
		        "each layer, kept as points)\n", s->ib->wall.n);
	if (s->ib && s->ib->df)
		fprintf(f, "# interpolation divfree: the spread force is divergence-free; jump adds the "
		           "structure's load L^-1 D S F to the fluid's pressure\n");
	if (s->have_drive || s->ring.n)
		fprintf(f, "# units: t s, dp = p_atrial - p_ventricular mmHg, Q ml/s (forward, atrium to "
		           "ventricle, > 0)%s\n", s->ring.n ? "; Q through the valve ring" : "");
	if (s->ring.n && s->sc.meter_axis >= 0)
		fprintf(f, "# Q_plane: forward flux through the plane %c = %g cm; leak = Q_plane - Q\n",
		        "xyz"[s->sc.meter_axis], s->sc.meter_at);
	fputc('#', f);
	for (i = 0; i < s->ncol; i++)
		fprintf(f, " %s", s->col[i]);
	fputc('\n', f);
	fflush(f);
}

int
mv_ibsim_write_row(mv_ibsim *s, FILE *f, mv_err *e)
{
	double v[MV_IBSIM_MAXCOL];
	int i;

	mv_ibsim_row(s, v);
	for (i = 0; i < s->ncol; i++)
		fprintf(f, i ? " %.10g" : "%.0f", v[i] + 0.0);   /* + 0.0: -0 (a zero flux) as 0 */
	fputc('\n', f);
	if (fflush(f) || ferror(f))
		return mv_err_set(e, "writing the series: %s", strerror(errno));
	return 0;
}

/* ---- state and checkpoints ------------------------------------------- */

/* The run's scalars in a checkpoint: the ring's flux (the next step's
 * straightener keeps it) and checkpoint_every (a restart goes on with
 * it).  A checkpoint written before the flux's copy for the straightener
 * went (it was always the flux) has OLD_NSTATE: flux, copy, every. */
enum { NSTATE = 2, OLD_NSTATE = 3 };
/* The drive's numbers as one hash (0: no drive): a restart with another
 * drive would join two scenarios in one series. */
static uint64_t
drive_hash(const mv_ibsim *s)
{
	const mv_drive *d = &s->drive;
	const mv_pressure_harmonics *f = &d->fs;
	uint64_t h = MV_CHECKPOINT_HASH_START;

	if (!s->have_drive)
		return 0;
	if (d->fourier) {
		h = mv_checkpoint_hash(h, &f->period, sizeof f->period);
		h = mv_checkpoint_hash(h, &f->a0, sizeof f->a0);
		h = mv_checkpoint_hash(h, f->a, (size_t)f->n * sizeof *f->a);
		return mv_checkpoint_hash(h, f->b, (size_t)f->n * sizeof *f->b);
	}
	h = mv_checkpoint_hash(h, d->t, (size_t)d->n * sizeof *d->t);
	return mv_checkpoint_hash(h, d->v, (size_t)d->n * sizeof *d->v);
}

/* A generated structure's keys: a restart takes the structure from its
 * checkpoint, so keys that would make another one must be the run's. */
static size_t
generator_keys(const mv_scene *sc, char *buf, size_t size)
{
	if (sc->structure < MV_STRUCT_MEMBRANE)
		return (size_t)snprintf(buf, size, " structure=%s",
		                        sc->structure == MV_STRUCT_NONE ? "none" : "stream");
	return (size_t)snprintf(buf, size, " structure=%s ds=%.17g layers=%ld spacing=%.17g "
	                        "radius=%.17g,%.17g centre=%.17g,%.17g,%.17g stiffness=%.17g",
	                        sc->structure == MV_STRUCT_MEMBRANE ? "membrane"
	                        : sc->structure == MV_STRUCT_ELLIPSE ? "ellipse" : "cylinder",
	                        sc->ds, sc->layers, sc->spacing, sc->radius[0], sc->radius[1],
	                        sc->centre[0], sc->centre[1], sc->centre[2], sc->stiffness);
}

void
mv_ibsim_physics(const mv_ibsim *s, char *buf, size_t size)
{
	const mv_scene *sc = &s->sc;
	size_t len;

	len = (size_t)snprintf(buf, size, "kernel=%s interpolation=%s drive=%016" PRIx64
	                       " drive_axis=%d force=%.17g,%.17g,%.17g straightener=%d "
	                       "straightener_at=%.17g straightener_eta=%.17g straightener_flux=%d "
	                       "meter_ring=%d wall_margin=%.17g points=%ld",
	                       mv_kernel_name(sc->kernel),
	                       sc->interpolation == MV_INTERP_DIVFREE ? "divfree" : "standard",
	                       drive_hash(s), sc->drive_axis, sc->force[0], sc->force[1], sc->force[2],
	                       sc->straightener, sc->straightener_at, sc->straightener_eta,
	                       sc->straightener_flux, sc->meter_ring, sc->wall_margin,
	                       s->ib ? s->ib->n : 0);
	if (len < size && sc->partition == MV_PARTITION_WALL)   /* absent: points, as before the key */
		len += (size_t)snprintf(buf + len, size - len, " partition=wall");
	if (len < size)
		generator_keys(sc, buf + len, size - len);
}

/* The value of key in a physics line ("key=value ..."), its length in *n;
 * NULL when the line has no such key. */
static const char *
physics_value(const char *line, const char *key, size_t klen, size_t *n)
{
	const char *p = line;

	for (; *p; p += strcspn(p, " "), p += *p == ' ')
		if (!strncmp(p, key, klen) && p[klen] == '=') {
			*n = strcspn(p + klen + 1, " ");
			return p + klen + 1;
		}
	return NULL;
}

/* "key (the checkpoint's a, this run's b)" for each key whose values
 * differ between physics lines ck and run, into buf; returns their count. */
static int
physics_diff(const char *ck, const char *run, char *buf, size_t size)
{
	const char *p = ck;
	size_t len = 0;
	int n = 0;

	buf[0] = 0;
	for (; *p && len < size; p += strcspn(p, " "), p += *p == ' ') {
		size_t klen = strcspn(p, "= "), na = 0, nb = 0;
		const char *a = physics_value(ck, p, klen, &na), *b = physics_value(run, p, klen, &nb);
		if (a && b && na == nb && !strncmp(a, b, na))
			continue;
		n++;
		len += (size_t)snprintf(buf + len, size - len, "%s%.*s (the checkpoint's %.*s, this "
		                        "run's %.*s)", len ? ", " : "", (int)klen, p, (int)na,
		                        a ? a : "", (int)(b ? nb : 4), b ? b : "none");
	}
	return n;
}

int
mv_ibsim_structure(mv_ibsim *s, mv_stream **st, mv_err *e)
{
	*st = NULL;
	if (!s->ib)
		return mv_err_set(e, "the scene has no structure");
	if (mv_ib_sync(s->ib, e))
		return 1;
	*st = s->ib->s;
	return 0;
}

int
mv_ibsim_checkpoint(mv_ibsim *s, const char *path, mv_err *e)
{
	char run[1024];
	double state[NSTATE] = {s->q_ring, (double)s->sc.checkpoint_every};
	mv_stream *st = NULL;
	int rc;

	mv_ibsim_physics(s, run, sizeof run);
	if (s->ib && (mv_ibsim_structure(s, &st, e) || mv_ib_wall_save(s->ib, e)))
		return 1;
	rc = mv_checkpoint_write(&s->fl, run, state, NSTATE, st, path, e);
	if (st)
		mv_stream_remove_table(st, MV_WALL_TABLE);   /* the frames and output leave it out */
	return rc;
}

int
mv_ibsim_restore(mv_ibsim *s, const mv_checkpoint *ck, mv_err *e)
{
	char run[1024], diff[1500];
	double every;

	mv_ibsim_physics(s, run, sizeof run);
	if (strcmp(run, ck->run)) {
		int n = physics_diff(ck->run, run, diff, sizeof diff);
		if (!n)
			return mv_err_set(e, "--restart %s: checkpoint of another run: its physics '%s', "
			                  "this run's '%s'", ck->path, ck->run, run);
		return mv_err_set(e, "--restart %s: checkpoint of another run: %s differ%s (give the "
		                  "run's own --drive, scene and keys)", ck->path, diff, n > 1 ? "" : "s");
	}
	if (ck->nstate != NSTATE && !(ck->nstate == OLD_NSTATE && ck->state[1] == ck->state[0]))
		return mv_err_set(e, "--restart %s: %d state values, expected %d (or %d, the second the "
		                  "first)", ck->path, ck->nstate, NSTATE, OLD_NSTATE);
	every = ck->state[ck->nstate - 1];
	if (!(every >= 0 && every <= (double)LONG_MAX))
		return mv_err_set(e, "--restart %s: checkpoint_every %g: expected a step count >= 0",
		                  ck->path, every);
	/* the motion is the run's, kept in its structure like the anchors */
	if (s->motion_replaced)
		return mv_err_set(e, "--restart %s: papillary_shift and papillary_times are not the "
		                  "checkpoint's papillary motion (give them as the run did, or not at all)",
		                  ck->path);
	if (mv_checkpoint_load(ck, &s->fl, e) || (s->ib && mv_ib_restore(s->ib, e)))
		return 1;
	if (s->ib && s->ib->time != mv_fluid_time(&s->fl))
		return mv_err_set(e, "--restart %s: the structure's time %.17g s is not the fluid's "
		                  "%.17g s", ck->path, s->ib->time, mv_fluid_time(&s->fl));
	s->q_ring = ck->state[0];
	s->saved_checkpoint_every = (long)every;
	return 0;
}

/* ---- the time loop and its outputs ----------------------------------- */

static int
write_field(mv_ibsim *s, long n, mv_err *e)
{
	char path[600];

	snprintf(path, sizeof path, "%s_field_%06ld.vtk", s->sc.output, n);
	return mv_snapshot_write(&s->fl, path, s->sc.output_axis, s->sc.output_at, e) ||
	       mv_pvd_add(&s->field_index, mv_fluid_time(&s->fl), path, e);
}

/* The structure at step n as OUTPUT_valve_n.mv (mv stream) and .vtp. */
static int
write_valve(mv_ibsim *s, long n, mv_err *e)
{
	char path[600];
	mv_stream *st;
	int fmt, rc = 0;
	mv_afile a;

	if (mv_ibsim_structure(s, &st, e))
		return 1;
	for (fmt = 0; fmt < 2 && !rc; fmt++) {
		snprintf(path, sizeof path, "%s_valve_%06ld.%s", s->sc.output, n, fmt ? "vtp" : "mv");
		if (mv_afile_open(&a, path, e))
			return 1;
		rc = fmt ? mv_vtk_write(st, a.f, MV_VTK_XML, e) : mv_stream_write(st, a.f, "mv-ibsim", e);
		rc = mv_afile_commit(&a, rc, e);
	}
	return rc || mv_pvd_add(&s->valve_index, mv_fluid_time(&s->fl), path, e);
}

/* Can a file named prefix.tmp be made (the directory exists, is writable)? */
static int
probe(const char *prefix, const char *key, mv_err *e)
{
	mv_afile a;

	if (mv_afile_open(&a, prefix, e)) {
		size_t n = strlen(e->msg);
		snprintf(e->msg + n, sizeof e->msg - n, " (scene key %s)", key);
		return 1;
	}
	mv_afile_drop(&a);
	return 0;
}

int
mv_ibsim_check_outputs(const mv_ibsim *s, mv_err *e)
{
	const mv_scene *sc = &s->sc;

	if (!*sc->checkpoint && sc->checkpoint_every)
		return mv_err_set(e, "%s: checkpoint_every %ld with checkpoint none: no file to write",
		                  sc->source, sc->checkpoint_every);
	/* whether or not checkpoint_every asks: a signal saves the state there */
	return (*sc->checkpoint &&
	        probe(sc->checkpoint, "checkpoint, --checkpoint: where a stop saves the state", e)) ||
	       ((sc->output_every || sc->structure_every) && probe(sc->output, "output", e));
}

static int
open_indexes(mv_ibsim *s, mv_err *e)
{
	char path[600];
	double keep = s->fl.step ? mv_fluid_time(&s->fl) + 0.5 * s->fl.dt : 0;

	snprintf(path, sizeof path, "%s_field.pvd", s->sc.output);
	if (s->sc.output_every && !*s->field_index.path && mv_pvd_open(&s->field_index, path, keep, e))
		return 1;
	snprintf(path, sizeof path, "%s_valve.pvd", s->sc.output);
	return s->sc.structure_every && s->ib && !*s->valve_index.path &&
	       mv_pvd_open(&s->valve_index, path, keep, e);
}

/* Rows, snapshots and checkpoints due at the current step. */
static int
outputs(mv_ibsim *s, long last, FILE *rows, mv_err *e)
{
	const mv_scene *sc = &s->sc;
	long n = s->fl.step;

	if (((sc->diag_every && n % sc->diag_every == 0) || n == last) && mv_ibsim_write_row(s, rows, e))
		return 1;
	if (sc->output_every && n % sc->output_every == 0 && write_field(s, n, e))
		return 1;
	if (s->ib && sc->structure_every && n % sc->structure_every == 0 && write_valve(s, n, e))
		return 1;
	if (sc->checkpoint_every && n % sc->checkpoint_every == 0 &&
	    mv_ibsim_checkpoint(s, sc->checkpoint, e))
		return 1;
	return 0;
}

static void
progress(mv_ibsim *s, long first, long last, double t0, double *tnote)
{
	char line[200];
	double now = mv_clock_now(), rate;
	long n = s->fl.step;

	if (!s->progress || now - *tnote < 2)
		return;
	rate = (double)(n - first) / (now - t0);
	*tnote = now;
	snprintf(line, sizeof line, "step %ld/%ld, t = %.6g s, %.3g steps/s, ETA %.0f s", n, last,
	         mv_fluid_time(&s->fl), rate, (double)(last - n) / rate);
	if (s->ring.n)
		snprintf(line + strlen(line), sizeof line - strlen(line), ", Q = %.4g ml/s", s->q_ring);
	s->progress(line);
}

/* A stop on a signal: the state as it is now, in the checkpoint, named
 * by its full path (a scene's default is relative to where the run was
 * started). */
static int
interrupted(mv_ibsim *s, mv_err *e)
{
	const mv_scene *sc = &s->sc;
	double t = mv_fluid_time(&s->fl);
	char *full;

	if (!*sc->checkpoint)
		return mv_err_set(e, "interrupted at step %ld, t = %.9g s; state not saved (checkpoint "
		                  "none)", s->fl.step, t);
	if (mv_ibsim_checkpoint(s, sc->checkpoint, e))
		return mv_err_prefix(e, "interrupted at step %ld, t = %.9g s; checkpoint failed (%s, if "
		                     "there, is an earlier state, not this one's)", s->fl.step, t,
		                     sc->checkpoint);
	full = realpath(sc->checkpoint, NULL);
	mv_err_set(e, "interrupted at step %ld, t = %.9g s; state saved in %s (continue with "
	           "--restart %s and the run's other options)", s->fl.step, t,
	           full ? full : sc->checkpoint, full ? full : sc->checkpoint);
	free(full);
	return 1;
}

void
mv_ibsim_cost(const mv_ibsim *s, char *buf, size_t size)
{
	double total = 0, c[NCOST];
	size_t len = 0;
	int k;

	for (k = 0; k < NCOST; k++) {
		c[k] = s->cost[k] + (s->ib && k < MV_IB_NCOST ? s->ib->cost[k] : 0);
		total += c[k];
	}
	len = (size_t)snprintf(buf, size, "cost per step over %ld steps: %.3g ms", s->cost_steps,
	                       s->cost_steps ? 1e3 * total / (double)s->cost_steps : 0.0);
	for (k = 0; k < NCOST && len < size && s->cost_steps && total > 0; k++)
		if (c[k] > 0)
			len += (size_t)snprintf(buf + len, size - len, ", %s %.3g ms (%.1f %%)",
			                        cost_names[k], 1e3 * c[k] / (double)s->cost_steps,
			                        100 * c[k] / total);
}

/* The fluid's guard after a step, its time in the fluid's cost. */
static int
guard(mv_ibsim *s, mv_err *e)
{
	double t0 = mv_clock_now();
	int rc = mv_fluid_guard(&s->fl, s->sc.cfl_max, e);

	s->cost[MV_IB_COST_FLUID] += mv_clock_now() - t0;
	return rc;
}

int
mv_ibsim_run(mv_ibsim *s, long last, FILE *rows, mv_err *e)
{
	double t0 = mv_clock_now(), tnote = t0, t_out;
	long first = s->fl.step;

	if (open_indexes(s, e))
		return 1;
	/* a run that blows up early still leaves a state to restart from */
	if (s->sc.checkpoint_every && s->fl.step == 0 && mv_ibsim_checkpoint(s, s->sc.checkpoint, e))
		return 1;
	while (s->fl.step < last) {
		if (mv_ibsim_step(s, e) || guard(s, e))
			return s->sc.checkpoint_every
			               ? mv_err_prefix(e, "unstable (the last good checkpoint, %s, is kept; "
			                               "restart from it with a smaller --dt)", s->sc.checkpoint)
			               : 1;
		t_out = mv_clock_now();
		if (outputs(s, last, rows, e))
			return 1;
		s->cost[COST_OUTPUT] += mv_clock_now() - t_out;
		if (mv_ibsim_interrupt || (s->stop_after > 0 && s->fl.step == s->stop_after))
			return interrupted(s, e);
		progress(s, first, last, t0, &tnote);
	}
	/* the end is where a continued run starts (unless just written) */
	if (s->save_last && *s->sc.checkpoint && s->fl.step > first &&
	    !(s->sc.checkpoint_every && s->fl.step % s->sc.checkpoint_every == 0))
		return mv_ibsim_checkpoint(s, s->sc.checkpoint, e);
	return 0;
}
