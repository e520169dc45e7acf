/* stokes.h: fast solves on the MAC grid: (a - b L) y = x on the unknowns
 * of one staggering, by the real-to-real transforms that diagonalise L
 * (mv-fluid(7) section 3).  Poisson is a = 0, b = -1; its null mode (periodic
 * or Neumann constants) is set to zero. */
#ifndef MV_STOKES_H
#define MV_STOKES_H

#include "base/err.h"
#include "fluid/grid.h"

/* Solves (a - b L) y = x in place on the unknowns of s; other points of x
 * are untouched.  Fails only if FFTW cannot plan. */
int mv_stokes_solve(const mv_grid *g, const mv_stag *s, double *x, double a, double b,
                    mv_err *e);
/* Forward or backward transform of the unknown block of s in place. */
int mv_stokes_transform(const mv_grid *g, const mv_stag *s, double *x, int forward, mv_err *e);

#endif
