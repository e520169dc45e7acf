/* advect.h: the convective term (u . grad) u on the MAC grid.  The
 * band-wise form the fluid step fuses (the ring of padded planes) is in
 * advect_ring.h (private). */
#ifndef MV_ADVECT_H
#define MV_ADVECT_H

#include "fluid/grid.h"

/* out[c] = scale (u . grad) u_c at the unknowns of component c, advective form:
 * the advecting velocity is the 2- or 4-point average of u_d at the
 * c-face, the derivative d u_c / d x_d the third-order upwind-biased
 * difference (u[-2] - 6u[-1] + 3u[0] + 2u[+1]) / 6h for a_d > 0 and its
 * mirror for a_d < 0 (central fourth order plus a |a| h^3 u'''' / 12
 * dissipation), with ghosts from the wall parities.  1 if out of memory. */
int mv_advect(const mv_grid *g, double *const *u, double scale, double *const *out);

#endif
