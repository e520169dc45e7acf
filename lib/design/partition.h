/* partition.h: the springs that hold the chamber's plane z = 0 around the
 * valve ring (mv-model(7) section 7.2; paper, appendix "Simulation setup"). */
#ifndef MV_PARTITION_H
#define MV_PARTITION_H

#include "base/err.h"
#include "stream/stream.h"

typedef struct {
	double ds;       /* spacing of every family (cm) */
	double box;      /* box half-width L in x and y (cm; 3) */
	int paper_rays;  /* ray direction of the paper instead of the run's */
} mv_partition_opts;

typedef struct {
	long rings, ring_points, ray_points, net_points;
	long ring_springs, ray_springs, net_springs;
} mv_partition_stats;

/* Appends to a valve stream (ring vertices with columns j, k) the three
 * spring families of mv-model(7) section 7.2, all in z = 0 and none joined to the
 * valve except the rays, which start at the ring vertices:
 *   rings (region net_ring): max(1, floor((L - r)/ds)) rings, ring m the
 *     points P_j + (m - 1) ds P_j/|P_j| (P_j the ring vertices), springs
 *     (j, j+1) and (N, 1) within each ring;
 *   rays (net_ray): from each P_j = X(j, kR) in steps of ds along the
 *     direction the last radial link X(j, kR-1) -> P_j turned into z = 0
 *     (run: (rho - a) n - 2 b t; paper: rho n - b t), while inside the box;
 *   net (net_grid): the Cartesian points (-L + (i - 1/2) ds, -L + (k - 1/2)
 *     ds, 0) outside the polygon P_j + 4 ds P_j/|P_j|, springs to the +x
 *     and +y neighbours.
 * Points are kept while max(|x|, |y|) < L.  Springs are linear links
 * (law linear, kind net) with rest = their placed length R and kappa =
 * (tau/N)/R (the total over the layers).  st may be NULL. */
int mv_partition_add(mv_stream *s, const mv_partition_opts *o, mv_partition_stats *st, mv_err *e);

/* The most net points a side, ceil(2 L/ds): twice the cells of a grid
 * with dx = 2 ds, here a 2048-cell one, far beyond any run. */
#define MV_PARTITION_MAXSIDE 4096

#endif
