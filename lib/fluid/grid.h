/* grid.h: the staggered (MAC) grid in 2D or 3D.
 *
 * A box of n[d] cells of width h[d] per axis, x fastest in memory.
 * Velocity component c lives on the faces normal to axis c (face i at
 * lo + i h), pressure at cell centres (lo + (i + 1/2) h).  Per axis the
 * boundary is periodic or a wall (no-slip or free-slip; normal velocity 0).
 * Along a wall axis the normal component stores faces 0..n (the wall
 * faces hold 0 and are no unknowns); everything else stores n points.
 * Neighbours two deep are tabulated with the ghost parity the boundary
 * implies (odd for no-slip tangential and for normal velocity, even for
 * pressure and free-slip tangential), so stencils never branch on walls;
 * the row kernels that read the tables are in grid_rows.h (private).
 * The transform kinds and eigenvalues of the 1D second difference per
 * unknown follow mv-fluid(7) section 3.
 */
#ifndef MV_GRID_H
#define MV_GRID_H

#include "base/err.h"

enum { MV_BC_PERIODIC, MV_BC_NOSLIP, MV_BC_FREESLIP };

typedef struct {
	int face;          /* axis the points are staggered on; -1: cell centres */
	int m[3];          /* stored points per axis (1 on unused axes) */
	long st[3];        /* strides in doubles; st[0] = 1 */
	long size;         /* m[0] m[1] m[2] */
	int lo[3], cnt[3]; /* unknowns along axis d: lo[d] .. lo[d] + cnt[d] - 1 */
	long *nb[3];       /* nb[d][(o + 2) m[d] + i]: offset to neighbour o = -2..2 */
	double *sg[3];     /* its parity factor */
	int kf[3], kb[3];  /* forward and backward FFT kinds per axis */
	double *lam[3];    /* eigenvalue of the 1D second difference, per unknown */
	double norm;       /* product of the logical transform sizes */
	int px[5][5][2];   /* px[olo + 2][ohi + 2]: stored x range [px[0], px[1]) where
	                      the x neighbours olo..ohi are all the plain strides with
	                      parity +1 (no table or copy needed) */
	unsigned char *flat[3]; /* flat[d][i]: so are the neighbours -2..2 along d of i */
	int gx_at[4];      /* x ghosts -2, -1, m[0], m[0] + 1: the stored index and */
	double gx_sg[4];   /* parity they mirror (from the tables) */
} mv_stag;

typedef struct {
	int dim, n[3], bc[3];
	double h[3], lo[3];
	mv_stag u[3];      /* velocity components 0..dim-1 */
	mv_stag p;         /* cell centres: pressure, divergence */
} mv_grid;

/* Builds the grid: dim 2 or 3, n[d] >= 4 cells, h[d] > 0.  0 or 1 with e. */
int mv_grid_init(mv_grid *g, int dim, const int *n, const double *h, const double *lo,
                 const int *bc, mv_err *e);
void mv_grid_free(mv_grid *g);
/* A zeroed array for one staggering (mv_fft_alloc), freed with
 * mv_grid_dealloc. */
double *mv_grid_alloc(const mv_stag *s);
/* Frees an array of mv_grid_alloc (NULL: nothing). */
void mv_grid_dealloc(double *a);
/* The stored index *to and parity *sign of index t (any) along an axis
 * of n cells with boundary bc: face says whether the points are the
 * faces along it (0 .. n stored at a wall), par the parity across a wall
 * of points that are not (-1 no-slip velocity, 1 pressure and free-slip).
 * Periodic axes wrap; walls reflect, once. */
void mv_grid_mirror(int bc, int face, int n, double par, int t, int *to, double *sign);
/* Coordinate along axis d of stored index i of staggering s. */
double mv_grid_coord(const mv_grid *g, const mv_stag *s, int d, int i);
/* Coordinate v (cm) along periodic axis d wrapped into [lo, lo + n h). */
double mv_grid_wrap(const mv_grid *g, int d, double v);
/* Number of unknowns of s, and a row decomposition for loops: rows are
 * the unknown (j, k) pairs; base index and j, k of row r. */
long mv_grid_rows(const mv_stag *s);
long mv_grid_row(const mv_stag *s, long r, int *j, int *k);
/* out = L u (the 5- or 7-point Laplacian with the boundary parities) at
 * the unknowns of s; other points of out are untouched. */
void mv_grid_lap(const mv_grid *g, const mv_stag *s, const double *u, double *out);
/* out = a out + b L u at the unknowns of s (one pass). */
void mv_grid_lap_axpy(const mv_grid *g, const mv_stag *s, const double *u, double a, double b,
                      double *out);
/* div = D u at cell centres (units of u per cm). */
void mv_grid_div(const mv_grid *g, double *const *u, double *div);
/* out_c += scale G_c p at the unknowns of component c. */
void mv_grid_grad_add(const mv_grid *g, int c, const double *p, double scale, double *out);
/* max |v| over the unknowns of s, and where (stored i, j, k). */
double mv_grid_absmax(const mv_stag *s, const double *v, int *where);

#endif
