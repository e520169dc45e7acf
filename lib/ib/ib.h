/* ib.h: the immersed structure and the explicit midpoint IB step (mv-fluid(7)
 * section 2, the paper's runs):
 *   X~ = X^n + dt U^n,  X^{n+1/2} = (X^n + X~)/2
 *   F = links + targets at X^{n+1/2}, t^{n+1/2} (dashpots use U^n)
 *   f += S[X^{n+1/2}] F;  fluid step u^n -> u^{n+1}
 *   U^{n+1/2} = J[X^{n+1/2}] (u^n + u^{n+1})/2   (the spread's weights)
 *   X^{n+1} = X^n + dt U^{n+1/2};  U^{n+1} = J[X^{n+1}] u^{n+1}
 * S and J are the paper's (interact.h) or, after mv_ib_divfree, the
 * divergence-free pair of dfib.h (2D doubly periodic).
 * The structure is an mv stream: vertices x y z, links of any law of
 * law.h, an optional targets section (force.h). */
#ifndef MV_IB_H
#define MV_IB_H

#include "ib/dfib.h"
#include "base/err.h"
#include "fluid/fluid.h"
#include "stream/force.h"
#include "fluid/grid.h"
#include "ib/interact.h"
#include "ib/wall.h"
#include "stream/law.h"
#include "stream/stream.h"

/* The parts of a step whose wall time mv_ib_step adds up. */
enum { MV_IB_COST_FORCE, MV_IB_COST_WEIGHTS, MV_IB_COST_SPREAD, MV_IB_COST_FLUID,
       MV_IB_COST_INTERP, MV_IB_COST_WALL, MV_IB_NCOST };

typedef struct mv_ib {
	mv_stream *s;              /* the structure (owned); x y z kept in step by mv_ib_sync */
	const mv_table *links;     /* NULL: no links */
	long n;                    /* vertices */
	mv_law *law;
	mv_targets tg;
	mv_interact it;
	mv_dfib *df;               /* NULL: the standard S and J of it */
	double *X, *U, *Xh, *F, *Ua, *T, *L;   /* 3n, except T, L: one per link */
	double *um[3];             /* grid: u^n, then (u^n + u^{n+1})/2 (mv_ib_attach) */
	mv_wall wall;              /* static target points kept on the grid (wall.h); n 0: none */
	mv_wall_points wall_points;   /* until mv_ib_attach: the points it is made of */
	double time;               /* of X and U (s) */
	double cost[MV_IB_NCOST];  /* seconds spent in each part of the steps so far */
} mv_ib;

/* The structure of stream s (taken: freed by mv_ib_free, also on
 * failure) in dim 2 or 3 (z ignored in 2D). */
int mv_ib_init(mv_ib *ib, mv_stream *s, int dim, mv_err *e);
/* Couples it to grid g (kept by pointer) with kernel MV_KERNEL_*; margin:
 * cm points must keep from walls. */
int mv_ib_attach(mv_ib *ib, const mv_grid *g, int kernel, double margin, mv_err *e);
/* Before mv_ib_attach: static target points that are not vertices of the
 * structure, to act as a wall on the grid (wall.h); taken (*p emptied).
 * Without them mv_ib_attach makes the wall of the stream's table
 * MV_WALL_TABLE (a checkpoint's), if it has one. */
void mv_ib_wall_points(mv_ib *ib, mv_wall_points *p);
/* Puts the wall's state into the stream as table MV_WALL_TABLE (a
 * checkpoint's restart state; none: nothing). */
int mv_ib_wall_save(mv_ib *ib, mv_err *e);
/* After mv_ib_attach: spread and interpolate with dfib.h instead (1 with
 * e unless the grid is 2D and doubly periodic). */
int mv_ib_divfree(mv_ib *ib, mv_err *e);
void mv_ib_free(mv_ib *ib);
/* U^0 = J[X^0] u (call once the fluid holds its initial field). */
int mv_ib_start(mv_ib *ib, mv_fluid *fl, mv_err *e);
/* Net Lagrangian force F at positions X, time t, velocities U (or NULL);
 * link tensions and lengths into ib->T, ib->L. */
int mv_ib_force(mv_ib *ib, const double *X, const double *U, double t, double *F, mv_err *e);
/* One step of the structure and the fluid; fl->f must hold the other
 * body forces of the step (S F is added to it). */
int mv_ib_step(mv_ib *ib, mv_fluid *fl, mv_err *e);
/* Copies X into the stream's x y z, U into vertex columns ux uy uz
 * (cm/s) and the time into metadata time, and adds columns tension (dyn)
 * and length (cm) to the links: for output, and as restart state (%.17g
 * numbers read back exactly). */
int mv_ib_sync(mv_ib *ib, mv_err *e);
/* Takes U and the time back from the stream's ux uy uz and time (X came
 * from x y z at mv_ib_init): a run restarted from a synced structure
 * continues bit for bit. */
int mv_ib_restore(mv_ib *ib, mv_err *e);
/* Enclosed area (cm^2) of the closed curves the links trace in the
 * plane (a, b), divided by ncurves: 1/2 sum (x_a y_b - x_b y_a). */
double mv_ib_area(const mv_ib *ib, int a, int b, int ncurves);
/* Mean pressure inside minus outside the structure in the plane of axes
 * 0, 1: cells nearer the centroid than the nearest point minus band
 * against cells farther than the farthest point plus band (dyn/cm^2).
 * With the divergence-free coupling, whose fluid pressure carries none of
 * the structure's load, the pressure is the fluid's plus that load's
 * (the gradient part of the paper's spread of the last step's force). */
double mv_ib_pressure_jump(mv_ib *ib, const mv_fluid *fl, double band);
/* The explicit stability estimate dt = min_i sqrt(m_i / (4 K_i)): K_i the
 * stiffness dT/dL (and target k) at vertex i, m_i = rho h^d (ds_i/h)^(d-1)
 * the fluid mass a point of spacing ds_i carries (s). */
typedef struct {
	long vertex;         /* the limiting vertex, from 0; -1: none */
	double k_total;      /* its stiffness K_i (dyn/cm) */
	double k_targets;    /* of it, its target springs' */
	char kind[32];       /* the link kind with the largest share ("none") */
	double k_kind;       /* that share */
} mv_ib_dt_limit;
/* lim (may be NULL): where the estimate comes from. */
double mv_ib_dt_estimate(const mv_ib *ib, double rho, double h, int dim, mv_ib_dt_limit *lim);

#endif
