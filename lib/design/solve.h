/* solve.h: the design's solve driver, shared by the solving programs
 * and the tuner: Newton's method (newton.h) on the equilibrium equations
 * (equil.h) with a sparse matrix of the options' ordering, strategy and
 * factorization; the stream solved in place; the nested iteration.  It
 * writes its progress and summary lines on stderr through mv_cli_note
 * (quiet: none), it never exits. */
#ifndef MV_SOLVE_H
#define MV_SOLVE_H

#include "base/err.h"
#include "design/equil.h"
#include "design/newton.h"
#include "design/sparse.h"
#include "stream/stream.h"

typedef struct {
	mv_newton_opts nw;
	int ordering, strategy;   /* MV_ORDER_*, MV_STRAT_* */
	int factor;               /* MV_FACTOR_* (auto) */
	long refine;              /* UMFPACK iterative refinement steps (2) */
	int quiet;
	int smooth;               /* block-Jacobi sweeps on the guess before Newton (0) */
} mv_solve;

/* Defaults: the recipe of newton.h, with these continuation settings. */
void mv_solve_defaults(mv_solve *c, long maxcont, double p_easy);
/* A matrix of order n for the Newton steps, with c's ordering, strategy,
 * refinement and factorization; NULL when out of memory. */
mv_sparse *mv_solve_matrix(const mv_solve *c, long n);
/* Solves F(x; p) = 0 for the problem q with progress on stderr, then the
 * summary lines; x in: start, out: solution. */
int mv_solve_run(mv_solve *c, mv_equil *q, double p, double *x, mv_newton_result *r, mv_err *e);
/* Builds the problem from s, solves at p (progress on stderr) and stores
 * the solution into s: positions, link columns length and tension,
 * metadata pressure, residual, iterations. */
int mv_solve_stream(mv_solve *c, mv_stream *s, double p, mv_err *e);
/* The nested iteration of nested.h (mv_nested) with the program's
 * options for the coarse solves and a line per level on stderr; c->smooth
 * set for the solve of s itself. */
int mv_solve_nested(mv_solve *c, mv_stream *s, double p, long nmin, int strict, mv_err *e);

#endif
