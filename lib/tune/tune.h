/* tune.h: a tuning session of the design problem: one solved valve that
 * changes with its coefficients, each change solved from the previous
 * solution (paper, "Values of coefficients": the authors' tool changed
 * one parameter in a converged solution and used the previous solution
 * as the initial guess).
 *
 * A design is N, the load p and a parameter set.  The session keeps the
 * solved valve (the stream of mv-mesh with the solution of
 * mv-equilibrium stored in it) and a history of designs and their
 * solutions for undo and redo.  A change that fails leaves the session
 * as it was.
 */
#ifndef MV_TUNE_H
#define MV_TUNE_H

#include <stdio.h>

#include "base/err.h"
#include "stream/stream.h"
#include "design/params.h"
#include "design/sparse.h"
#include "design/newton.h"
#include "design/equil.h"
#include "design/solve.h"
#include "design/constitute.h"

/* N of a design: a power of two in [32, MV_TUNE_MAXN] (256: about 3 s a
 * solve, past that nothing is interactive). */
#define MV_TUNE_MAXN 256
/* Designs kept for undo, the oldest dropped first. */
#define MV_TUNE_HISTORY 64

typedef struct {
	long N;
	double p;        /* load, dyn/cm^2 */
	mv_params par;   /* every coefficient of the parameter file */
} mv_tune_design;

typedef struct {
	long iterations;    /* Newton steps, all stages */
	long stages;        /* solves: 1, more when the change was taken in steps */
	double res;         /* |F|_2 of the solution, dyn */
	double seconds;     /* wall time of the change */
	int warm;           /* 1: started from the previous solution */
	char changed[512];  /* "alpha_ant 1.75 -> 1.8375; ..." or "start" */
} mv_tune_info;

typedef struct mv_tune mv_tune;

/* The options mv-tune solves with: the defaults of mv-equilibrium but
 * stop at |F| < 1e-3 dyn (no polish), GMRES on the last factors (20
 * iterations at most), no iterative refinement; 4 to 5 times faster at
 * N = 64 to 128 than the recipe, from the mesh or warm
 * (bench/results/tune.txt). */
void mv_tune_defaults(mv_solve *so);
/* Checks d (N in range; the coefficients the mesh needs), solves it from
 * the mesh's own initial guess with the options so (its continuation in
 * pressure included; so->quiet is ignored: the session never prints). */
int mv_tune_new(mv_tune **t, const mv_tune_design *d, const mv_solve *so, mv_err *e);
void mv_tune_free(mv_tune *t);
/* Solves d from the current solution: the whole change at once, and on
 * failure in steps from the current design toward d (every coefficient
 * and p interpolated linearly), a failed step divided by 4, a passed one
 * doubled, at most MV_TUNE_STAGES solves; when that fails too, from the
 * mesh's own guess (another branch of solutions may start there).  A new
 * N starts from the current solution interpolated (mv_uv_guess).  Success drops the redo history; d equal
 * to the current design changes nothing. */
#define MV_TUNE_STAGES 16
int mv_tune_change(mv_tune *t, const mv_tune_design *d, mv_err *e);
/* Back to the previous design and its solution, or forward again; 1 with
 * e when there is none. */
int mv_tune_undo(mv_tune *t, mv_err *e);
int mv_tune_redo(mv_tune *t, mv_err *e);
int mv_tune_undos(const mv_tune *t);
int mv_tune_redos(const mv_tune *t);
/* Counts the changes, undos and redos (0 after the first solve). */
long mv_tune_rev(const mv_tune *t);
const mv_tune_design *mv_tune_current(const mv_tune *t);
/* What the last change, undo or redo did: an undo or redo names the
 * step it took ("N 256 -> 32") and solved nothing (iterations, stages 0). */
const mv_tune_info *mv_tune_last(const mv_tune *t);
/* The solved valve: vertices, links with length and tension, metadata
 * pressure, residual, iterations. */
const mv_stream *mv_tune_valve(const mv_tune *t);
/* The unloaded valve of mv-constitute for the current one: the collagen
 * law o assigned, solved at p = 0 by a tangent continuation from the
 * load, strain column added.  *out is the caller's. */
int mv_tune_unloaded(mv_tune *t, const mv_constitute_opts *o, mv_stream **out, mv_err *e);
/* Writes the design's coefficients as a parameter file mv-mesh --params
 * reads back, with a comment naming N, p and the pipeline that rebuilds
 * the valve. */
int mv_tune_write_params(const mv_tune_design *d, FILE *f, mv_err *e);

#endif
