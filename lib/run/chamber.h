/* chamber.h: the valve in its chamber (data/scenes/chamber.scene), the
 * part of a run that knows the stream's region names: what the scene asks
 * of a structure stream, the valve ring meter, the balanced and relaxed
 * starts and the scene's papillary motion.  ibsim.c runs any scene and
 * calls these where the scene asks for them. */
#ifndef MV_CHAMBER_H
#define MV_CHAMBER_H

#include "base/err.h"
#include "design/relax.h"
#include "fluid/fluid.h"
#include "ib/ib.h"
#include "run/scene.h"
#include "stream/stream.h"

/* The valve ring meter (meter_ring on): layer 0's partition ring 1. */
typedef struct {
	long n;              /* its vertices, 0: no meter */
	long *v;             /* their indices, in ring order */
	double *X, *U;       /* their positions and velocities (3 n) */
	double sign;         /* +-1: Q forward (toward -drive_axis); 0 until the first flux */
} mv_chamber_meter;

/* What the scene asks of a structure stream st: the partition and targets
 * (need_partition, meter_ring), valve links at most link_max cells of the
 * finest spacing, the stream's box (metadata box) the scene's.  mv-ibamr
 * applies it too, so IBAMR gets only what mv-ibsim would run. */
int mv_chamber_check_structure(const mv_scene *sc, const mv_stream *st, mv_err *e);
/* The meter of ib's stream: the first N vertices of region net_ring in
 * layer 0 (N its metadata N); source names the scene in messages. */
int mv_chamber_meter_find(mv_chamber_meter *m, const mv_ib *ib, const char *source, mv_err *e);
void mv_chamber_meter_free(mv_chamber_meter *m);
/* Q through the ring polygon (ml/s, forward > 0) at ib's current
 * positions and velocities in fl, minus what the moving ring sweeps. */
int mv_chamber_ring_flux(mv_chamber_meter *m, const mv_ib *ib, const mv_fluid *fl, int drive_axis,
                         double *q, mv_err *e);
/* start balanced: each target's anchor where its spring balances the link
 * force on its vertex at t_start, X_t = X - F/k. */
int mv_chamber_balance(mv_ib *ib, double t_start, mv_err *e);
/* start relaxed: the structure moved to its static equilibrium with its
 * anchors at sc->t_start (relax.h), the report in *r. */
int mv_chamber_relax(mv_ib *ib, const mv_scene *sc, mv_relax_result *r, mv_err *e);
/* The scene's papillary_shift and papillary_times as ib's motion, written
 * back into its stream; *replaced: they differ from the stream's own. */
int mv_chamber_motion(mv_ib *ib, const mv_scene *sc, int *replaced, mv_err *e);

/* partition wall: the partition's vertices but ring 1 of each layer
 * (mv_chamber_meter_find's ring and its copies) taken out of st with
 * their links and targets; *w gets their anchors, k and eta for
 * mv_ib_wall_points, *links_dropped the links with an end among them. */
int mv_chamber_wall_split(mv_stream *st, mv_wall_points *w, long *links_dropped, mv_err *e);
/* A stream with a saved wall (table wall, a checkpoint's) must hold no
 * partition vertex but ring 1's: else the wall would hold them twice. */
int mv_chamber_wall_check(const mv_stream *st, mv_err *e);

#endif
