/* advect.c: upwind-biased advective-form convection on the MAC grid.
 * Second order overall (the velocity average is), third order in the
 * derivative, and dissipative enough to stay bounded at Re ~ 3000 on
 * coarse grids (the paper's run used upwind PPM in advective form).
 *
 * Per row the points whose x neighbours are plain strides run one
 * direction at a time as vector loops with every offset a row constant;
 * the few points near x boundaries read the neighbour tables. */
#include <math.h>

#include "mv.h"

/* x86-64: the vector loops also in an AVX2 version picked at load time
 * (no FMA, so results are the same bits as the SSE2 version). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__)
#define MV_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MV_SIMD_CLONES
#endif

/* One axis' neighbour offsets and parities at one point (o = -2..2). */
typedef struct {
	long off[5];
	double sg[5];
} nbrs;

static const nbrs plain = {{-2, -1, 0, 1, 2}, {1, 1, 1, 1, 1}};

static inline void
nbrs_at(const mv_stag *s, int d, int i, nbrs *n)
{
	int o;

	for (o = 0; o < 5; o++) {
		n->off[o] = s->nb[d][o * s->m[d] + i];
		n->sg[o] = s->sg[d][o * s->m[d] + i];
	}
}

/* a d u / d x_d at q, upwind-biased by the sign of a (ih = 1 / 12h). */
static inline double
upwind(const double *u, long q, const nbrs *n, double a, double ih)
{
	double um2 = n->sg[0] * u[q + n->off[0]], um1 = n->sg[1] * u[q + n->off[1]], u0 = u[q];
	double up1 = n->sg[3] * u[q + n->off[3]], up2 = n->sg[4] * u[q + n->off[4]];
	double cen = -up2 + 8 * up1 - 8 * um1 + um2;
	double dis = up2 - 4 * up1 + 6 * u0 - 4 * um1 + um2;

	return ih * (a * cen + fabs(a) * dis);
}

/* One row of component c: the neighbours along y, z (row constants) and,
 * per advecting direction d, where u_d sits: the advecting velocity at
 * x index i is own[i] (d = c) or the average of ad[i], ad[i + o1],
 * ad[i + o2], ad[i + o1 + o2]; x offsets o1, o2 hold their interior
 * values (-1, +1) and are looked up near x boundaries. */
typedef struct {
	nbrs along[3];
	const double *ad[3];
	long o1[3], o2[3];
	double ih[3];
	int i0, i1;    /* the plain x range */
} row;

/* The advecting velocity of direction d at x index i (boundary points). */
static double
advecting(const mv_grid *g, const row *rw, int c, int d, int i)
{
	const mv_stag *sd = &g->u[d];
	const double *ad = rw->ad[d];
	long o1 = c ? rw->o1[d] : sd->nb[0][1 * sd->m[0] + i];
	long o2 = d ? rw->o2[d] : sd->nb[0][3 * sd->m[0] + i];

	return 0.25 * (ad[i] + ad[i + o1] + ad[i + o2] + ad[i + o1 + o2]);
}

/* The upwind term of direction d at plain x index i: the advecting
 * velocity is u_c itself when d = c, else the 4-point average of u_d. */
#define TERM(d, own, nb)                                                                   \
	upwind(uc, i, nb, (own) ? uc[i]                                                       \
	                        : 0.25 * (ad##d[i] + ad##d[i + o1##d] + ad##d[i + o2##d] +      \
	                                  ad##d[i + o1##d + o2##d]),                           \
	       ih##d)

/* The plain x range of one row, all directions in one vector loop; c and
 * dim are constants where it is called, so the loop specialises. */
static inline __attribute__((always_inline)) void
interior_loop(const row *rw, const double *uc, double *out, int c, int dim)
{
	const double *ad0 = rw->ad[0], *ad1 = rw->ad[1], *ad2 = rw->ad[2];
	long o10 = rw->o1[0], o20 = rw->o2[0], o11 = rw->o1[1], o21 = rw->o2[1];
	long o12 = rw->o1[2], o22 = rw->o2[2];
	double ih0 = rw->ih[0], ih1 = rw->ih[1], ih2 = rw->ih[2];
	nbrs y = rw->along[1], z = dim == 3 ? rw->along[2] : plain;

#pragma omp simd
	for (int i = rw->i0; i < rw->i1; i++) {
		double v = 0;
		v += TERM(0, c == 0, &plain);
		v += TERM(1, c == 1, &y);
		if (dim == 3)
			v += TERM(2, c == 2, &z);
		out[i] = v;
	}
}

MV_SIMD_CLONES static void
interior(const mv_grid *g, const row *rw, const double *uc, double *out, int c)
{
	if (g->dim == 2) {
		if (c == 0)
			interior_loop(rw, uc, out, 0, 2);
		else
			interior_loop(rw, uc, out, 1, 2);
	} else if (c == 0) {
		interior_loop(rw, uc, out, 0, 3);
	} else if (c == 1) {
		interior_loop(rw, uc, out, 1, 3);
	} else {
		interior_loop(rw, uc, out, 2, 3);
	}
}

/* The row description of component c at (j, k). */
static void
row_init(const mv_grid *g, double *const *u, double scale, int c, int j, int k, row *rw)
{
	const mv_stag *s = &g->u[c];
	int d, ijk[3] = {0, j, k};

	mv_grid_plain_x(s, -2, 2, &rw->i0, &rw->i1);
	for (d = 0; d < 3; d++)
		rw->ih[d] = scale / (12 * g->h[d]);
	for (d = 1; d < g->dim; d++)
		nbrs_at(s, d, ijk[d], &rw->along[d]);
	for (d = 0; d < g->dim; d++) {
		const mv_stag *sd = &g->u[d];
		int a, b;
		rw->ad[d] = u[d] + j * sd->st[1] + k * sd->st[2];
		rw->o1[d] = c ? sd->nb[c][1 * sd->m[c] + ijk[c]] : -1;
		rw->o2[d] = d ? sd->nb[d][3 * sd->m[d] + ijk[d]] : 1;
		if (d == c || (c && d))
			continue;
		/* the x offset of u_d (-1 for c = 0, +1 for d = 0) plain too */
		mv_grid_plain_x(sd, c ? 1 : -1, c ? 1 : -1, &a, &b);
		rw->i0 = a > rw->i0 ? a : rw->i0;
		rw->i1 = b < rw->i1 ? b : rw->i1;
	}
	rw->i1 = rw->i1 < rw->i0 ? rw->i0 : rw->i1;
}

void
mv_advect_row(const mv_grid *g, double *const *u, double scale, int c, int j, int k, double *out)
{
	const mv_stag *s = &g->u[c];
	long base = j * s->st[1] + k * s->st[2];
	const double *uc = u[c] + base;
	double *orow = out + base;
	int i, dd, end = s->lo[0] + s->cnt[0];
	row rw;

	row_init(g, u, scale, c, j, k, &rw);
	interior(g, &rw, uc, orow, c);
	MV_GRID_FOR_OUTSIDE (i, s->lo[0], end, rw.i0, rw.i1) {
		double v = 0;
		nbrs_at(s, 0, i, &rw.along[0]);
		for (dd = 0; dd < g->dim; dd++) {
			double a = dd == c ? uc[i] : advecting(g, &rw, c, dd, i);
			v += upwind(uc, i, &rw.along[dd], a, rw.ih[dd]);
		}
		orow[i] = v;
	}
}

void
mv_advect(const mv_grid *g, double *const *u, double scale, double *const *out)
{
	int c;

	for (c = 0; c < g->dim; c++) {
		const mv_stag *s = &g->u[c];
		long r, rows = mv_grid_rows(s);
#pragma omp parallel for schedule(static)
		for (r = 0; r < rows; r++) {
			int j, k;
			mv_grid_row(s, r, &j, &k);
			mv_advect_row(g, u, scale, c, j, k, out[c]);
		}
	}
}
