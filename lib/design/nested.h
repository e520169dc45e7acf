/* nested.h: nested iteration for the design equations (paper: appendix
 * "Solutions to equations of equilibrium for various N"; mv-model(7)
 * section 5): the valve is solved at N/2, N/4, ... down to nmin, each
 * level from the coarser solution interpolated (uv.h) and smoothed, so
 * the solve at N starts close to its solution.  The meshes of the coarse
 * levels are rebuilt from the stream's ring metadata and the default
 * coefficients; a stream they do not rebuild (made with --params) would
 * be another valve there, so it gets no nested iteration. */
#ifndef MV_NESTED_H
#define MV_NESTED_H

#include "base/err.h"
#include "design/newton.h"
#include "stream/stream.h"

/* Sweeps on an interpolated guess: 30 take |F| down about 15-fold at
 * N = 256 from the N = 128 solution, where more gain little. */
#define MV_NESTED_SWEEPS 30

/* What the caller does for mv_nested: solve the stream m (a coarse
 * level) at p in place with the Newton options nw, after smooth
 * block-Jacobi sweeps on its guess (0 at the coarsest level, which starts
 * from the mesh's own guess); and hear of each level solved (its N, m
 * with the solve's metadata residual and iterations, wall seconds) or,
 * with why not NULL, why the stream (N its own) gets no nested iteration
 * (report may be NULL). */
typedef struct {
	int (*solve)(void *ctx, mv_stream *m, double p, const mv_newton_opts *nw, int smooth,
	             mv_err *e);
	void (*report)(void *ctx, long N, const mv_stream *m, double seconds, const char *why);
	void *ctx;
} mv_nested_ops;

/* Solves the levels below the N of s (metadata N) down to nmin with
 * nw's options made coarse (a guess needs no digits below the levels'
 * difference, 1e-2 cm: stop at |F| < 1 dyn, no polish, no stall) and
 * leaves s at the N/2 solution interpolated; *levels gets the number of
 * levels solved (0: s untouched, because N/2 < nmin or, unless strict,
 * the mesh is not rebuilt; strict refuses that).  0, or 1 with e. */
int mv_nested(mv_stream *s, double p, long nmin, int strict, const mv_newton_opts *nw,
              const mv_nested_ops *ops, int *levels, mv_err *e);

#endif
