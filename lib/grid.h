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
 * pressure and free-slip tangential), so stencils never branch on walls.
 * The transform kinds and eigenvalues of the 1D second difference per
 * unknown follow IB.md section 3.
 */
#ifndef MV_GRID_H
#define MV_GRID_H

#include <omp.h>

#include "err.h"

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
/* A zeroed array for one staggering (mv_fft_alloc). */
double *mv_grid_alloc(const mv_stag *s);
/* Coordinate along axis d of stored index i of staggering s. */
double mv_grid_coord(const mv_grid *g, const mv_stag *s, int d, int i);
/* Coordinate v (cm) along periodic axis d wrapped into [lo, lo + n h). */
double mv_grid_wrap(const mv_grid *g, int d, double v);
/* Number of unknowns of s, and a row decomposition for loops: rows are
 * the unknown (j, k) pairs; base index and j, k of row r. */
long mv_grid_rows(const mv_stag *s);
/* This thread's share [r0, r1) of rows 0 .. rows - 1 inside a parallel
 * region: contiguous, in thread order (static, so the same each call). */
static inline void
mv_thread_rows(long rows, long *r0, long *r1)
{
	long nt = omp_get_num_threads(), id = omp_get_thread_num();

	*r0 = rows * id / nt, *r1 = rows * (id + 1) / nt;
}
long mv_grid_row(const mv_stag *s, long r, int *j, int *k);
/* A parallel loop over the unknowns of s: stored index q (long), axis
 * indices i (long), j, k (int), x fastest.  Usage:
 *   MV_GRID_FOR (s, q, i, j, k) { out[q] = ...; } */
#define MV_GRID_FOR(s, q, i, j, k)                                                    \
	_Pragma("omp parallel for schedule(static)")                                      \
	for (long q##_row = 0; q##_row < mv_grid_rows(s); q##_row++)                      \
		for (int j = (s)->lo[1] + (int)(q##_row % (s)->cnt[1]),                       \
		         k = (s)->lo[2] + (int)(q##_row / (s)->cnt[1]), q##_once = 1;         \
		     q##_once; q##_once = 0)                                                  \
			for (long i = (s)->lo[0], q = j * (s)->st[1] + k * (s)->st[2] + (s)->lo[0]; \
			     i < (s)->lo[0] + (s)->cnt[0]; i++, q++)

/* A parallel loop over the rows of unknowns of s: axis indices j, k (int).
 * Usage: MV_GRID_FOR_ROWS (s, j, k) { kernel_row(..., j, k, ...); } */
#define MV_GRID_FOR_ROWS(s, j, k)                                                     \
	_Pragma("omp parallel for schedule(static)")                                      \
	for (long j##_row = 0; j##_row < mv_grid_rows(s); j##_row++)                      \
		for (int j = (s)->lo[1] + (int)(j##_row % (s)->cnt[1]),                       \
		         k = (s)->lo[2] + (int)(j##_row / (s)->cnt[1]), j##_once = 1;         \
		     j##_once; j##_once = 0)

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
/* For functions with vector loops: on x86-64 also an AVX2 version, picked
 * at load time (no FMA, so it gives the same bits as the SSE2 one); needs
 * glibc's ifunc (mv.h includes stdio.h first, which defines __GLIBC__).
 * GCC only: clang 14 names the dispatcher of an external function
 * "name.ifunc", so other files' calls to it do not link. */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__GLIBC__) && \
    !defined(__SANITIZE_ADDRESS__)
#define MV_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MV_SIMD_CLONES
#endif

/* Row kernels: the stencils above on the unknowns of x rows of s (of
 * component c for the gradient, of the cells for D), for sweeps that fuse
 * several of them; each is one vector loop per pass of a row.  out = a
 * out + b L u on one pass of row (j, k): x indices t0 .. t0 + len - 1,
 * out[i] at x index t0 + i. */
void mv_grid_lap_pass(const mv_grid *g, const mv_stag *s, const double *u, int j, int k, int t0,
                      int len, double a, double b, double *out);
/* (D u on the cell rows [r0, r1): j = r mod ny, k = r / ny) */
void mv_grid_div_rows(const mv_grid *g, double *const *u, long r0, long r1, double *div);
/* out_c += scale G_c p on the rows of unknowns of component c among the
 * cell rows [r0, r1) (cell row r: j = r mod ny, k = r / ny). */
void mv_grid_grad_add_rows(const mv_grid *g, int c, const double *p, double scale, long r0, long r1,
                           double *out);

/* Row kernels work in passes of at most MV_ROW_CHUNK x points, so the row
 * copies of a pass (MV_ROW_PAD doubles: two ghosts either side) fit on
 * the stack. */
enum { MV_ROW_CHUNK = 256, MV_ROW_PAD = MV_ROW_CHUNK + 4 };
/* LOOP(from, to) over [0, n) in spans that are whole vectors of 4 (2 in
 * SSE2): a row whose length is no multiple of 4 has its last 4 points
 * done twice instead of a scalar tail.  Only for loops whose outputs are
 * none of their inputs (then the second time writes the same bits). */
#define MV_ROW_SPANS(n, LOOP)                       \
	do {                                            \
		int tail_ = (n) % 4;                        \
		if (tail_ == 0 || (n) < 4) {                \
			LOOP(0, (n));                           \
		} else {                                    \
			LOOP(0, (n) - tail_);                   \
			LOOP((n) - 4, (n));                     \
		}                                           \
	} while (0)
/* The stored index and parity of index t (-2 .. m[d] + 1) along axis d of
 * s: t itself inside, else the point the tables mirror or wrap it to. */
void mv_grid_ghost(const mv_stag *s, int d, int t, int *to, double *sign);
/* r with r[i + o] = the x neighbour o of point t0 + i of the row (row:
 * its x index 0) for o = olo..ohi (-2..2), i = 0..len-1: the row itself
 * where those are plain strides, else a copy padded with the ghosts of
 * the x tables in buf. */
void mv_grid_pad_row(const mv_stag *s, const double *row, int t0, int len, double *buf);
static inline const double *
mv_grid_row_x(const mv_stag *s, const double *row, int t0, int len, int olo, int ohi, double *buf)
{
	const int *r = s->px[olo + 2][ohi + 2];

	if (r[0] <= t0 && t0 + len <= r[1])
		return row + t0;
	mv_grid_pad_row(s, row, t0, len, buf);
	return buf + 2;
}
/* The neighbours up to depth deep (1 or 2) of the x points t0 + i, i =
 * 0..len-1, of row (j, k) of u on s, parities applied: x[i + o] along x,
 * y[o + 2][i] along y, z[o + 2][i] along z (3D); y[2] = z[2] = the row.
 * So no loop over them branches on walls or multiplies by parities. */
typedef struct {
	const double *x, *y[5], *z[5];
} mv_nbhd;
enum { MV_NBHD_BUFS = 9 };   /* padded x row, up to 4 mirrored rows per axis */
void mv_grid_nbhd_walls(const mv_grid *g, const mv_stag *s, const double *r, int j, int k,
                        int len, int deep, double (*buf)[MV_ROW_PAD], mv_nbhd *n);
static inline void
mv_grid_nbhd(const mv_grid *g, const mv_stag *s, const double *u, int j, int k, int t0, int len,
             int deep, double (*buf)[MV_ROW_PAD], mv_nbhd *n)
{
	const double *r = u + j * s->st[1] + k * s->st[2];
	long sy = s->st[1], sz = g->dim == 3 ? s->st[2] : 0;   /* z stays the row in 2D */

	n->x = mv_grid_row_x(s, r, t0, len, -deep, deep, buf[0]);
	r += t0;
	if (!s->flat[1][j] || (g->dim == 3 && !s->flat[2][k])) {
		mv_grid_nbhd_walls(g, s, r, j, k, len, deep, buf + 1, n);
		return;
	}
	n->y[0] = r - 2 * sy, n->y[1] = r - sy, n->y[2] = r, n->y[3] = r + sy, n->y[4] = r + 2 * sy;
	n->z[0] = r - 2 * sz, n->z[1] = r - sz, n->z[2] = r, n->z[3] = r + sz, n->z[4] = r + 2 * sz;
}
/* The second difference, in the one order every Laplacian uses. */
static inline double
mv_grid_d2(double um, double u0, double up)
{
	return um - 2 * u0 + up;
}
/* The pressures either side of the x points t0 + i of face row (j, k) of
 * component c: G_c p there is (hi[i] - lo[i]) / h_c (buf: a row copy). */
static inline void
mv_grid_grad_rows(const mv_grid *g, int c, const double *p, int j, int k, int t0, int len,
                  double *buf, const double **hi, const double **lo)
{
	const mv_stag *ps = &g->p;
	const double *pr = p + j * ps->st[1] + k * ps->st[2];

	if (c == 0) {   /* the cell at x - 1: wraps on a periodic axis */
		*hi = mv_grid_row_x(ps, pr, t0, len, -1, 0, buf);
		*lo = *hi - 1;
	} else {   /* the neighbour -1 along c from the tables */
		*hi = pr + t0;
		*lo = *hi + ps->nb[c][1 * ps->m[c] + (c == 1 ? j : k)];
	}
}
/* max |v| over the unknowns of s, and where (stored i, j, k). */
double mv_grid_absmax(const mv_stag *s, const double *v, int *where);

#endif
