/* ibamr.h: the chamber handed to IBAMR (mv-model(7) section 7.8, mv-fluid(7)):
 * the structure of a thickened stream as IBStandardInitializer's files,
 * the drive as the Fourier file the authors' application reads, and an
 * input database for the scene, written into one directory at once. */
#ifndef MV_IBAMR_H
#define MV_IBAMR_H

#include "base/err.h"
#include "stream/force.h"
#include "drive/pressure.h"
#include "run/scene.h"
#include "stream/stream.h"

#define MV_IBAMR_PAPER_DT 1.5e-6   /* s, the paper's run (appendix) */
#define MV_IBAMR_TRACERS 1024      /* 8 x 8 x 16 passive tracers (mv-model(7) section 7.7) */

typedef struct {
	const char *name;   /* structure name, the files' stem */
	int force;          /* write into a directory that already holds files */
	double dt;          /* s; <= 0: the scene's dt, the paper's with dt_auto */
} mv_ibamr_opts;

typedef struct {
	long layers, layer_vertices, vertices, springs, targets, roots, meter_first;
	double dt;          /* the input database's */
	double last_pair;   /* max |P| the drive's last harmonic pair adds, mmHg */
} mv_ibamr_stats;

/* Writes into dir (absent, empty, or with o->force any directory) the
 * files NAME.vertex, .spring, .target, .inst, .papillary, .particles,
 * .target_positions, fourier_coeffs.txt and input3d for the structure s
 * (mv-thicken --partition: targets, partition, collagen kappa and rest)
 * as the scene sc simulates it: sc's papillary motion when it sets one,
 * the balanced start when sc says so (mv-ibsim's anchors X - F/k).  The
 * springs in the authors' order with the authors' kappa (mv-ibamr(1)).
 * s must suit sc as mv-ibsim requires (mv_chamber_check_structure) and the
 * dt be in range, or nothing is written.  All files go first into a
 * temporary directory beside dir, renamed at the end: on failure nothing
 * is left.  st may be NULL.  0 or 1. */
int mv_ibamr_write(const mv_stream *s, const mv_scene *sc, const mv_pressure_harmonics *drive,
                   const mv_ibamr_opts *o, const char *dir, mv_ibamr_stats *st, mv_err *e);

/* The drive: the series file path (mv-pressure -c), or the normal
 * scenario's series when path is NULL or "".  s is allocated. */
int mv_ibamr_drive(const char *path, mv_pressure_harmonics *s, mv_err *e);

/* The paper's papillary trapezoid (mv_force_motion_paper) a motion is:
 * shift[3] and times[5].  No motion: shift 0 and the paper's times.
 * 0, or 1 for any other motion. */
int mv_ibamr_trapezoid(const mv_motion *m, double shift[3], double times[5]);

/* max over t of |a_n cos + b_n sin| (mmHg), the last harmonic pair: what
 * a reader that drops it changes in P(t). */
double mv_ibamr_last_pair(const mv_pressure_harmonics *s);

/* Tracer q (0 ... 1023) of the scene's box: 8 x 8 x 16 cell centres,
 * x outer, z inner (mv-model(7) section 7.7), into X[3] (cm). */
void mv_ibamr_tracer(const mv_scene *sc, long q, double X[3]);

#endif
