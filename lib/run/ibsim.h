/* ibsim.h: one run as a scene describes it: the fluid, its initial field,
 * the structure, the drive and straightener, the meters, the diagnostics
 * row, and the time loop with its outputs (rows, snapshots, checkpoints),
 * so a whole run is one library call.  What the valve in its chamber
 * needs beyond that (region names, the ring meter, the starts) is
 * chamber.h's. */
#ifndef MV_IBSIM_H
#define MV_IBSIM_H

#include <signal.h>
#include <stdio.h>

#include "run/chamber.h"
#include "run/checkpoint.h"
#include "base/err.h"
#include "fluid/fluid.h"
#include "ib/ib.h"
#include "stream/pvd.h"
#include "design/relax.h"
#include "run/scene.h"
#include "drive/drive.h"
#include "stream/stream.h"

#define MV_IBSIM_MAXCOL 20
/* Parts of a run's wall time (mv_ibsim_cost): the structure's
 * MV_IB_NCOST (ib.h's order), then the meter, the straightener and the
 * outputs. */
#define MV_IBSIM_NCOST (MV_IB_NCOST + 3)

typedef struct {
	mv_scene sc;
	mv_fluid fl;
	mv_drive drive;
	int have_drive, meter_index, ncol;
	const char *col[MV_IBSIM_MAXCOL];   /* the diagnostics row's column names */
	int col_id[MV_IBSIM_MAXCOL];        /* and their entries in ibsim.c's table */
	mv_ib *ib;                 /* the immersed structure (ib.h), NULL: none */
	long ncurves;              /* closed curves of a generated structure */
	double dt_estimate;        /* explicit IB stability estimate (s), 0: none */
	mv_ib_dt_limit dt_limit;   /* where the estimate comes from */
	int motion_replaced;       /* the scene's papillary keys changed the stream's motion */
	int relaxed;               /* start relaxed was solved: relax holds its report */
	mv_relax_result relax;
	mv_chamber_meter ring;     /* the valve ring meter (meter_ring on) */
	long wall_points, wall_links;   /* partition wall: the points and links it replaced */
	double q_ring;             /* Q after the last step (ml/s, forward > 0): the
	                              next step's straightener keeps it */
	/* wall seconds per part over the steps of mv_ibsim_run (MV_IBSIM_NCOST) */
	double cost[MV_IBSIM_NCOST];
	long cost_steps;
	/* outputs of mv_ibsim_run */
	mv_pvd field_index, valve_index;
	void (*progress)(const char *line);   /* NULL: quiet */
	long stop_after;           /* > 0: stop as on a signal after this step (tests) */
	int save_last;             /* write a checkpoint at the end of mv_ibsim_run too */
	long saved_checkpoint_every;   /* the checkpoint's checkpoint_every (mv_ibsim_restore) */
} mv_ibsim;

/* Set (by a signal handler) to stop mv_ibsim_run after the current step
 * with a checkpoint. */
extern volatile sig_atomic_t mv_ibsim_interrupt;

/* Builds the fluid and its initial field; reads the drive series. */
int mv_ibsim_init(mv_ibsim *s, const mv_scene *sc, mv_err *e);
/* The same with the structure: the scene's generated one, or st (taken;
 * the scene's structure must be "stream" then, or a generated one that
 * st is: a checkpoint's).  In this order: checks that the structure
 * suits the scene (mv_chamber_check_structure), applies the scene's
 * papillary motion, starts balanced or relaxed (at the motion's t_start
 * positions), estimates dt there (with dt_auto the scene's dt becomes
 * dt_factor x the estimate, s->sc.dt), finds the ring meter; then builds
 * the fluid with that dt. */
int mv_ibsim_init_structure(mv_ibsim *s, const mv_scene *sc, mv_stream *st, mv_err *e);
void mv_ibsim_free(mv_ibsim *s);
/* Sets the uniform force for t^{n+1/2} and takes one step (the midpoint
 * IB step of ib.h when there is a structure). */
int mv_ibsim_step(mv_ibsim *s, mv_err *e);
/* The diagnostics of the current state, in the order of s->col. */
void mv_ibsim_row(mv_ibsim *s, double *vals);
/* The "#" header: command line, scene, numerics, column names. */
void mv_ibsim_header(const mv_ibsim *s, FILE *f, const char *cmdline);
/* One row, flushed. */
int mv_ibsim_write_row(mv_ibsim *s, FILE *f, mv_err *e);

/* The run's physics as one line of key=value words (the drive's numbers
 * as a hash, a generated structure's keys); a checkpoint must match it. */
void mv_ibsim_physics(const mv_ibsim *s, char *buf, size_t size);
/* Writes the whole run state to path (checkpoint.h). */
int mv_ibsim_checkpoint(mv_ibsim *s, const char *path, mv_err *e);
/* Takes the state of checkpoint ck (its structure already given to
 * mv_ibsim_init_structure): fluid, structure velocities and time, meter,
 * saved_checkpoint_every; its physics line must be this run's (else the
 * message names the keys that differ). */
int mv_ibsim_restore(mv_ibsim *s, const mv_checkpoint *ck, mv_err *e);
/* Steps to step last, writing a row every diag_every steps (and the
 * last) to rows, snapshots and checkpoints as the scene says (and one at
 * the end with save_last); stops with a checkpoint on mv_ibsim_interrupt.  On a blow-up it stops saying
 * where and when; the last good checkpoint stays. */
int mv_ibsim_run(mv_ibsim *s, long last, FILE *rows, mv_err *e);
/* Where the time of the run's steps went: "fluid 12.3 ms (40 %), force
 * ..." per step, into buf. */
void mv_ibsim_cost(const mv_ibsim *s, char *buf, size_t size);
/* Checks before any work that the run's output files can be written,
 * the checkpoint's whether or not checkpoint_every asks for one. */
int mv_ibsim_check_outputs(const mv_ibsim *s, mv_err *e);
/* The structure at the current step as an mv stream (synced). */
int mv_ibsim_structure(mv_ibsim *s, mv_stream **st, mv_err *e);

#endif
