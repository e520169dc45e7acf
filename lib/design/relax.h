/* relax.h: the immersed structure's static equilibrium under its own
 * forces, links and target springs, with the fluid at rest: the start
 * relaxed of the chamber (mv-ibsim(1)), the paper's anchors (the stream's
 * vertices) without the kick their unbalanced springs give the fluid at
 * step 1.
 *
 * Solves F(X) = sum over links T(L) e + sum over targets k (X_t - X) = 0
 * for the positions of every vertex that has a link or a target, the
 * anchors X_t at time t held: F is minus the gradient of the energy of
 * links and springs, and each Newton step d = K^-1 F takes the assembled
 * stiffness K = -dF/dX (the link blocks T' e e^T + (T/L)(I - e e^T) of
 * equil.h, each made positive semi-definite, plus k I per target; a
 * Cholesky factorization) with a line search on the energy.  Converged
 * once |F|_2 falls below 1e-12 of its start, then polished while a step
 * still halves |F|, to the rounding floor, so that a fluid started at
 * rest stays at rest to rounding.  At most 100 steps.
 */
#ifndef MV_RELAX_H
#define MV_RELAX_H

#include "base/err.h"
#include "stream/force.h"
#include "stream/law.h"
#include "design/newton.h"
#include "stream/stream.h"

#define MV_RELAX_LOG 64   /* Newton steps kept for the report */

typedef struct {
	long unknowns;          /* 3 x the vertices solved for */
	long iterations, factorizations;
	double res0, res;       /* |F|_2 at the start and the end (dyn) */
	double fmax;            /* largest |F| at a vertex at the end (dyn) */
	double move;            /* largest vertex displacement (cm) */
	long move_vertex;       /* where (from 0) */
	double sec;             /* wall seconds of the solve */
	int nlog;               /* steps in log (the first MV_RELAX_LOG) */
	mv_newton_step log[MV_RELAX_LOG];
} mv_relax_result;

/* X (3 nv, cm) in: the start, out: the equilibrium, for links l with laws
 * w (l may be NULL: no links) and the targets tg at time t (s).  On
 * failure X is left as it was and e names the step and the reason. */
int mv_relax(const mv_table *l, const mv_law *w, long nv, const mv_targets *tg, double t,
             double *X, mv_relax_result *r, mv_err *e);

#endif
