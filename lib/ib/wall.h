/* wall.h: a static net of target points kept on the grid instead
 * (mv-fluid(7) section 2, the chamber's partition wall).
 *
 * Target points that never leave their anchors by more than a small part
 * of a cell act on the fluid through S F with F = -k D - eta dD/dt, D
 * each point's displacement.  Where D and its rate vary little over a
 * kernel's width, the force density is
 *     f_c(x) = -K_c(x) D_c(x) - H_c(x) u_c(x),
 *     K_c = S[X_anchor] k,  H_c = S[X_anchor] eta,
 * a displacement D_c per velocity node with dD_c/dt = u_c: the points'
 * stiffness spread once, at their anchors, and the points themselves
 * replaced by their nodes.  It is stepped as ib.h steps the points
 * (D at the half step from u^n, the dashpot on u^n, D^{n+1} from the
 * mean of u^n and u^{n+1}) at the cost of a few passes over the nodes
 * near the net instead of a kernel's 125 nodes per point, three times a
 * step. */
#ifndef MV_WALL_H
#define MV_WALL_H

#include "base/err.h"
#include "fluid/grid.h"
#include "stream/stream.h"

/* The table a wall is saved in (mv-format(5)): c node k eta d. */
#define MV_WALL_TABLE "wall"

typedef struct {
	long n;              /* nodes, by component then stored index */
	long start[4];       /* component c's nodes: start[c] .. start[c + 1] - 1 */
	long *node;          /* stored index into the component's arrays */
	double *k, *eta;     /* K (dyn/cm^4), H (dyn s/cm^4) */
	double *d;           /* D (cm) */
} mv_wall;

/* Static target points to make a wall of: anchors X (3 n, cm), k
 * (dyn/cm), eta (dyn s/cm); NULL arrays with n 0: none. */
typedef struct {
	long n;
	double *X, *k, *eta;
} mv_wall_points;
void mv_wall_points_free(mv_wall_points *p);

/* From np points X (3 np, cm) with stiffness k and damping eta (np
 * each; dyn/cm, dyn s/cm) spread with kernel MV_KERNEL_* on grid g at
 * rest (D = 0).  1 with e when a point cannot be spread (interact.h). */
int mv_wall_from_points(mv_wall *w, const mv_grid *g, int kernel, long np, const double *X,
                        const double *k, const double *eta, mv_err *e);
/* From table t (MV_WALL_TABLE) of a wall saved on the same grid. */
int mv_wall_from_table(mv_wall *w, const mv_grid *g, const mv_table *t, mv_err *e);
/* Into stream s as table MV_WALL_TABLE (replacing one), %.17g-exact. */
int mv_wall_save(const mv_wall *w, mv_stream *s, mv_err *e);
void mv_wall_free(mv_wall *w);
/* f_c -= (K (D + dt/2 u) + H u) / (1 + dt (H + K dt/2) / rho) at the
 * wall's nodes (u: u^n): the tether implicit in the node's own velocity,
 * as if the node's fluid alone moved (u^* = u + dt f / rho), so that it
 * is stable at any H dt / rho (1.9 at 64 x 64 x 128 with N = 256, where
 * the explicit dashpot would ring).  Where dt (H + K dt/2) / rho << 1 it
 * is the points' explicit midpoint force. */
void mv_wall_force(const mv_wall *w, double dt, double rho, double *const *u, double *const *f);
/* D += dt um, um = (u^n + u^{n+1})/2. */
void mv_wall_move(mv_wall *w, double dt, double *const *um);
/* max |D| (cm). */
double mv_wall_max_d(const mv_wall *w);
/* The largest dt (H + K dt/2) / rho over the nodes: how far the force is
 * from the explicit one. */
double mv_wall_stiffness(const mv_wall *w, double dt, double rho);

#endif
