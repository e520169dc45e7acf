/* grid_rows.h: the grid's row kernels, private to the solver modules
 * (grid, stokes, advect, fluid): the stencils of grid.h on the x rows of
 * a staggering, the padded row copies and neighbourhoods they read, and
 * the threads' share of rows.  Not part of the public API (mv.h). */
#ifndef MV_GRID_ROWS_H
#define MV_GRID_ROWS_H

#include <omp.h>

#include "fluid/grid.h"

/* This thread's share [r0, r1) of rows 0 .. rows - 1 inside a parallel
 * region: contiguous, in thread order (static, so the same each call). */
static inline void
mv_thread_rows(long rows, long *r0, long *r1)
{
	long nt = omp_get_num_threads(), id = omp_get_thread_num();

	*r0 = rows * id / nt, *r1 = rows * (id + 1) / nt;
}

/* A parallel loop over the rows of unknowns of s: axis indices j, k (int).
 * Usage: MV_GRID_FOR_ROWS (s, j, k) { kernel_row(..., j, k, ...); } */
#define MV_GRID_FOR_ROWS(s, j, k)                                                     \
	_Pragma("omp parallel for schedule(static)")                                      \
	for (long j##_row = 0; j##_row < mv_grid_rows(s); j##_row++)                      \
		for (int j = (s)->lo[1] + (int)(j##_row % (s)->cnt[1]),                       \
		         k = (s)->lo[2] + (int)(j##_row / (s)->cnt[1]), j##_once = 1;         \
		     j##_once; j##_once = 0)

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
/* The spans of [0, n) that are whole vectors of 4 (2 in SSE2): [from[s],
 * to[s]) for s below the count returned (1 or 2).  A row whose length is
 * no multiple of 4 has its last 4 points done twice instead of a scalar
 * tail: only for loops whose outputs are none of their inputs (then the
 * second time writes the same bits). */
static inline int
mv_row_spans(int n, int *from, int *to)
{
	int tail = n % 4;

	from[0] = 0;
	if (tail == 0 || n < 4) {
		to[0] = n;
		return 1;
	}
	to[0] = n - tail, from[1] = n - 4, to[1] = n;
	return 2;
}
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

#endif
