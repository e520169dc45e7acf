/* equil.h: the equilibrium equations of the design problem (paper:
 * "Discretization", "Model trees of chordae tendineae"; mv-model(7) section 5),
 * built from any stream's vertices and links.
 *
 * Unknowns: the positions of all vertices not in region ring or papillary,
 * 3 per point, in vertex order.  Residual at a point (dyn):
 *   F = sum over its links of T(L) (X_other - X)/L
 *       - p m (X_{j+1} - X_{j-1}) x (X_{k+1} - X_{k-1})   (leaflet points)
 * with T from each link's law (law.h) and m = m_j m_k, m_j = 1/2 when both
 * (j-1, k) and (j+1, k) exist, else 1 with the point itself standing in for
 * the missing neighbour (likewise m_k).  The pressure term needs the j, k
 * columns and metadata N; streams without them have p = 0 only.
 */
#ifndef MV_EQUIL_H
#define MV_EQUIL_H

#include "base/err.h"
#include "design/newton.h"
#include "stream/stream.h"

typedef struct mv_equil mv_equil;

typedef struct {
	long points;     /* free points (leaflet + tree nodes) */
	long leaflet;    /* free points carrying the pressure term */
	long fixed;      /* fixed vertices */
	long links;
	long unknowns;   /* 3 points */
} mv_equil_sizes;

/* Reads the problem from s (s is not kept). */
int mv_equil_new(mv_equil **q, const mv_stream *s, mv_err *e);
void mv_equil_free(mv_equil *q);
void mv_equil_get_sizes(const mv_equil *q, mv_equil_sizes *z);
/* The stream's positions of the unknowns into x (unknowns values). */
void mv_equil_start(const mv_equil *q, double *x);
/* The residual and Jacobian as a Newton problem (newton.h); p in dyn/cm^2. */
void mv_equil_fn(mv_equil *q, mv_newton_fn *f);
/* Damped block-Jacobi sweeps x_u -= omega D_u^-1 F_u (D_u the diagonal
 * 3 x 3 block of the Jacobian at free point u), at most `sweeps`, until a
 * sweep gains less than 1 % in |F|_2: they remove the short-wave error an
 * interpolated guess carries, which Newton's line search would otherwise
 * crawl through.  x ends at the best iterate; |F|_2 at the start and
 * there in res[0], res[1]. */
int mv_equil_smooth(mv_equil *q, double *x, double p, int sweeps, double omega, double res[2],
                    mv_err *e);
/* Writes x into s's vertices and each link's length (cm) and tension
 * (dyn) into link columns "length" and "tension".  s must be the stream q
 * was built from. */
int mv_equil_store(const mv_equil *q, const double *x, mv_stream *s, mv_err *e);

#endif
