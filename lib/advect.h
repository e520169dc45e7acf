/* advect.h: the convective term (u . grad) u on the MAC grid. */
#ifndef MV_ADVECT_H
#define MV_ADVECT_H

/* out[c] = scale (u . grad) u_c at the unknowns of component c, advective form:
 * the advecting velocity is the 2- or 4-point average of u_d at the
 * c-face, the derivative d u_c / d x_d the third-order upwind-biased
 * difference (u[-2] - 6u[-1] + 3u[0] + 2u[+1]) / 6h for a_d > 0 and its
 * mirror for a_d < 0 (central fourth order plus a |a| h^3 u'''' / 12
 * dissipation), with ghosts from the wall parities. */
void mv_advect(const mv_grid *g, double *const *u, double scale, double *const *out);
/* The same for one row (j, k) of the unknowns of component c, with the
 * Laplacian of u_c in the same pass: e = scale (u . grad) u_c + b L u_c,
 * or, where lap is not NULL, e = scale (u . grad) u_c and lap = b L u_c
 * (e, lap: whole arrays of component c; that row is written). */
void mv_advect_row(const mv_grid *g, double *const *u, double scale, double b, int c, int j, int k,
                   double *e, double *lap);

#endif
