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
/* The constants of mv_advect_pass for scale and b below: made once, not
 * per row pass (their six divisions were a sixth of a pass's time on a
 * 32-point row). */
typedef struct {
	/* scale / (48 h_d): the stencil's 1/12 times the 1/4 of the four-point
	 * advecting velocity; b / h_d^2 (h = 1 on an unused axis) */
	double ih[3], ih2[3];
} mv_advect_coef;
void mv_advect_coef_init(const mv_grid *g, double scale, double b, mv_advect_coef *co);
/* The same for one pass of row (j, k) of the unknowns of component c (x
 * indices t0 .. t0 + len - 1, len <= MV_ROW_CHUNK), with the Laplacian of
 * u_c in the same loop: e[i] = scale (u . grad) u_c + b L u_c at x index
 * t0 + i, or, where lap is not NULL, e[i] = scale (u . grad) u_c and
 * lap[i] = b L u_c (so e and lap may be buffers of the pass). */
void mv_advect_pass(const mv_grid *g, double *const *u, const mv_advect_coef *co, int c, int j,
                    int k, int t0, int len, double *e, double *lap);

#endif
