/* meter.h: the flow meter on the valve ring (mv-fluid(7) section 6, IBAMR's
 * instrument method).  The closed polygon of the ring's perimeter points
 * is covered by a web of small patches: rings k = 0 .. n_web - 1 of quads
 * between each perimeter edge and the centroid, the last ring triangles.
 * The flux is the sum over the patches of u . dA, u interpolated
 * trilinearly (not with the IB kernel) at the patch's bimedian point, less
 * the flux the moving polygon sweeps.  The patches' dA are the exact
 * vector areas of their loops, so they sum to the polygon's vector area:
 * a uniform flow gives w . A to round-off, planar or not.  The sign
 * follows the polygon's order (right-hand normal: counter-clockwise seen
 * from +z gives +z). */
#ifndef MV_METER_H
#define MV_METER_H

#include "base/err.h"
#include "fluid/grid.h"

/* Trilinear (bilinear in 2D) interpolation at x (cm, 3 values; z unused in
 * 2D) of staggered velocity component c stored in uc on grid g, honouring
 * the grid's boundaries: periodic axes wrap; at walls the normal
 * component's wall faces count as 0 and tangential components take the
 * ghost parity of no-slip (odd) or free-slip (even).  c < dim.  A point
 * beyond a wall is moved onto it; a non-finite x gives NaN. */
double mv_meter_trilinear(const mv_grid *g, int c, const double *uc, const double *x);
/* Volume flux (cm^3/s) through the closed polygon P[0..n-1] (3n
 * coordinates, cm) by the web of patches (n_web = 2 ceil(r_max / h), h the
 * smallest grid spacing, at least 1), u[c] the velocity components
 * (components >= dim count as 0), minus the flux swept by the moving
 * polygon when UP (3n, the perimeter points' velocities, cm/s) is not
 * NULL.  area (NULL or 3 values) gets the polygon's vector area (the sum
 * of the patches' dA, cm^2).  No allocation.  0, or 1 with e (n < 3,
 * non-finite input, a point outside a wall, a ring wider than the box). */
int mv_meter_flux(const mv_grid *g, double *const *u, long n, const double *P, const double *UP,
                  double *flux, double area[3], mv_err *e);

#endif
