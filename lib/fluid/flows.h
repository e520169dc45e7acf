/* flows.h: initial fields and exact solutions on the MAC grid. */
#ifndef MV_FLOWS_H
#define MV_FLOWS_H

#include "fluid/grid.h"

/* Taylor-Green vortex in the plane of axes a, b (a != b < dim):
 *   u_a = -U cos(k xa) sin(k xb) E,  u_b = U sin(k xa) cos(k xb) E,
 *   E = exp(-2 nu k^2 t),  other components 0,
 * sampled at each component's faces into out[0..dim-1]. */
void mv_flow_taylor_green(const mv_grid *g, int a, int b, double U, double k, double nu, double t,
                          double *const *out);
/* max over components and faces of |u - TG(t)|. */
double mv_flow_taylor_green_error(const mv_grid *g, int a, int b, double U, double k, double nu,
                                  double t, double *const *u);
/* Doubly periodic shear layer (Bell, Colella and Glaz 1989) in the plane
 * of axes a, b over box length L: u_a = U tanh((yb - L/4)/delta) for yb <=
 * L/2, U tanh((3L/4 - yb)/delta) above; u_b = eps U sin(2 pi xa / L),
 * with coordinates relative to the box's lower corner. */
void mv_flow_shear_layer(const mv_grid *g, int a, int b, double U, double delta, double eps,
                         double *const *out);

#endif
