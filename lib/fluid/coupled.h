/* coupled.h: the exact coupled Stokes step with walls (mv-fluid(7) section 3).
 * With A = rho/dt - (mu/2) L (velocity, wall parities) the step solves
 *   A u + G dp = A u*,  D u = 0
 * for the pressure increment dp by preconditioned conjugate gradients on
 * the Schur complement T = -D A^-1 G (symmetric positive semi-definite,
 * constants its null space), preconditioner T^-1 for commuting operators:
 * M^-1 = -(rho/dt) L_p^-1 + mu/2, so the first iterate is the rotational
 * projection's increment.  Each iteration: three Helmholtz solves and one
 * Poisson solve.  Stops when max |D u| <= 1e-12 sum_c max|u*_c| / h_c. */
#ifndef MV_COUPLED_H
#define MV_COUPLED_H

#include "base/err.h"
#include "fluid/fluid.h"

#define MV_COUPLED_MAXIT 50

/* u* in fl->w, p^{n-1/2} in fl->p -> u^{n+1} in fl->w, p^{n+1/2}; sets
 * fl->cg_iters.  Fails (iterations, residual) without convergence. */
int mv_coupled_solve(mv_fluid *fl, mv_err *e);

#endif
