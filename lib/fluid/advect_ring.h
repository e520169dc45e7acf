/* advect_ring.h: the advection by bands of rows, private to advect and
 * the fluid's predictor: a ring of padded planes of u and the band's
 * convective term.  Not part of the public API (mv.h). */
#ifndef MV_ADVECT_RING_H
#define MV_ADVECT_RING_H

#include "fluid/grid.h"

/* The constants of mv_advect_band for scale and b below: made once a
 * step, not per call. */
typedef struct {
	/* scale / (48 h_d): the stencil's 1/12 times the 1/4 of the four-point
	 * advecting velocity; b / h_d^2 (h = 1 on an unused axis) */
	double ih[3], ih2[3];
} mv_advect_coef;
void mv_advect_coef_init(const mv_grid *g, double scale, double b, mv_advect_coef *co);
/* Padded copies of the velocity for mv_advect_band: per component the
 * planes k - 2 .. k + 2 (3D; the plane in 2D) of the rows j0 - 2 .. j1 + 1,
 * ghosts of the wall and periodic tables and their parities filled in,
 * with one row stride for all components.  So a band's stencils and
 * velocity averages are constant offsets (no tables, copies or parities
 * per row), and each plane is copied once per band, not read five times. */
typedef struct {
	int stride;        /* doubles per row of every slot: the widest x row + 4 */
	int planes;        /* slots per component: 5 (3D) or 1 (2D) */
	int j0, j1;        /* the band: slot row r holds stored row j0 - 2 + r */
	double *slot[3][5];
	int at[3][5];      /* plane a slot holds (INT_MIN: none) */
} mv_advect_ring;
/* Its stride, and the doubles a ring for bands of up to band rows needs. */
int mv_advect_ring_stride(const mv_grid *g);
long mv_advect_ring_doubles(const mv_grid *g, int band);
void mv_advect_ring_init(mv_advect_ring *ring, const mv_grid *g, int band, double *mem);
/* Makes ring hold planes k - 2 .. k + 2 of band [j0, j1) of u (copying the
 * planes it lacks: one per call as k steps by one). */
void mv_advect_ring_load(mv_advect_ring *ring, const mv_grid *g, double *const *u, int j0, int j1,
                         int k);
/* For rows ja .. jb - 1 (within the ring's band) of component c at plane
 * k: e[(j - ja) stride + i - lo] = scale (u . grad) u_c + b L u_c at x index
 * i = lo .. lo + cnt - 1 of the unknowns (co made with scale, b), or, where
 * lap is not NULL, e the first and lap the second; the entries between
 * rows are overwritten with garbage. */
void mv_advect_band(const mv_grid *g, const mv_advect_ring *ring, const mv_advect_coef *co, int c,
                    int k, int ja, int jb, double *e, double *lap);

#endif
