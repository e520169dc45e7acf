/* interact.h: immersed boundary spreading and interpolation on the MAC
 * grid (mv-fluid(7) section 1; the paper's section 5):
 *   f_c(x) = sum_p F_pc delta_h(x - X_p)        (spread, S)
 *   U_pc   = sum_x u_c(x) delta_h(x - X_p) h^d   (interpolate, J)
 * each velocity component on the nodes of its own staggering, delta_h the
 * product of 1D kernels divided by h^d.  Periodic axes wrap; across a wall
 * nodes are odd images (S = E^T S0 with the ghost extension E: the normal
 * component and no-slip tangential velocity flip sign, free-slip tangential
 * keeps it, wall faces hold 0), so S and J are adjoint to round-off:
 * <S F, u>_h = <F, J u>.  Weights are computed once per configuration
 * (mv_interact_prepare, in parallel) and shared by spread and interpolate:
 * per point and axis one set for the nodes on its faces (the component
 * normal to it) and one for its centres (the others).  Points are sorted
 * by their grid row, last axis slowest (weights stored in that order).
 * Spreading splits the y planes among the threads, each adding the
 * contributions to its own planes in slot order, so every node sums its
 * terms in the serial loop's order: the result is bit for bit that of
 * mv_interact_spread_serial, for any thread count. */
#ifndef MV_INTERACT_H
#define MV_INTERACT_H

#include "base/err.h"
#include "fluid/grid.h"

#define MV_INTERACT_PAD 8

typedef struct {
	const mv_grid *g;
	int kind, sup[3];          /* kernel; nodes per axis (1 on unused axes) */
	int box5;                  /* IB_5 in 3D: the written-out loops */
	double margin;             /* cm a point must keep from a wall */
	long np, cap;
	int *first;                /* [(i 3 + d) 2 + f]: first node along d (+ PAD), slot i;
	                              f = 1: face set, 0: centre set */
	double *w;                 /* [((i 3 + d) 2 + f) MAXW + j]: kernel weight, image sign */
	long *base;                /* [i 3 + c] (not IB_5 in 3D): offset of the first node of slot i, c,
	                              when its support is plain on every axis; else -1 */
	long *order;               /* slot i is point order[i] */
	long *rowslot;             /* the slots of row key r = y + n_1 z (cells):
	                              rowslot[r] .. rowslot[r+1]-1 */
	double *x;                 /* work: wrapped positions [3p + d] */
	long *cell;                /* work: row key of point p */
	long *count;               /* work: the sort's row counts, per thread */
	int ncount;                /* threads count has room for */
	int *map[3][3];            /* map[c][d][i + PAD]: stored offset of node i along d, component c */
	int *to[3][2];             /* to[d][f][i + PAD]: stored index of node i along d, set f */
	double *sgn[3][2];         /* its image sign: 1, -1, or 0 on a wall face */
	unsigned char *plain[3][2];   /* 1: nodes i .. i + sup - 1 are consecutive, sign 1 */
} mv_interact;

/* Tables for grid g (kept by pointer) and kernel kind (MV_KERNEL_*). */
int mv_interact_init(mv_interact *it, const mv_grid *g, int kind, mv_err *e);
void mv_interact_free(mv_interact *it);
/* Weights of np points X[3p + d] (cm; z unused in 2D).  1 with e naming
 * the point when one is not finite, lies outside the box across a wall,
 * or is closer than it->margin to a wall. */
int mv_interact_prepare(mv_interact *it, long np, const double *X, mv_err *e);
/* f[c] += S F_c (dyn/cm^3) for F[3p + c] (dyn), binned and parallel. */
void mv_interact_spread(const mv_interact *it, const double *F, double *const *f);
/* The same sum in one serial loop over the slots (one thread). */
void mv_interact_spread_serial(const mv_interact *it, const double *F, double *const *f);
/* U[3p + c] = J u[c] (cm/s) at the prepared points (components >= dim
 * untouched). */
void mv_interact_interp(const mv_interact *it, double *const *u, double *U);

#endif
