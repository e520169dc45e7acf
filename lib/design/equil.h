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
/* For the coefficients' derivatives (fit.h).  A link's tension law
 * coefficients (law.h: tmax and lscale of a decreasing law) replaced. */
void mv_equil_set_law(mv_equil *q, long link, double k, double len);
void mv_equil_law_get(const mv_equil *q, long link, double *k, double *len);
/* The offset of vertex v's unknowns in x (3 per point), -1 when fixed. */
long mv_equil_unknown(const mv_equil *q, long v);
/* Link l at x: its length, tension and dT/dL. */
void mv_equil_link(const mv_equil *q, const double *x, long l, double *L, double *T,
                   double *dT);
/* The residual is F = sum over links of T_l g_l, g_l = e_l at end a and
 * -e_l at end b (e_l the unit vector a to b, fixed ends dropped):
 * w_l = lam . g_l for every link (gather), and F += sum c_l g_l
 * (scatter). */
void mv_equil_gather(const mv_equil *q, const double *x, const double *lam, double *w);
void mv_equil_scatter(const mv_equil *q, const double *x, const double *c, double *F);
/* Writes x into s's vertices and each link's length (cm) and tension
 * (dyn) into link columns "length" and "tension".  s must be the stream q
 * was built from. */
int mv_equil_store(const mv_equil *q, const double *x, mv_stream *s, mv_err *e);

#endif
