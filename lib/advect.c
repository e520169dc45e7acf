/* advect.c: upwind-biased advective-form convection on the MAC grid.
 * Second order overall (the velocity average is), third order in the
 * derivative, and dissipative enough to stay bounded at Re ~ 3000 on
 * coarse grids (the paper's run used upwind PPM in advective form). */
#include <math.h>

#include "mv.h"

/* One axis' neighbour offsets and parities at one point (o = -2..2). */
typedef struct {
	long off[5];
	double sg[5];
} nbrs;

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

/* Per row: where the advecting component d sits relative to u_c. */
typedef struct {
	long base;     /* index in u_d of the row's i = 0 point */
	long oc, od;   /* offsets: -1 cell along c, +1 face along d (row constants) */
} cross_row;

static void
component(const mv_grid *g, double *const *u, double scale, double *out, int c)
{
	const mv_stag *s = &g->u[c];
	long r, rows = mv_grid_rows(s);
	double ih[3];
	int d;

	for (d = 0; d < 3; d++)
		ih[d] = scale / (12 * g->h[d]);
#pragma omp parallel for schedule(static)
	for (r = 0; r < rows; r++) {
		int i, ijk[3], dd;
		long base = mv_grid_row(s, r, &ijk[1], &ijk[2]);
		nbrs along[3], plain = {{-2, -1, 0, 1, 2}, {1, 1, 1, 1, 1}};
		cross_row cr[3];
		const double *uc = u[c];
		for (dd = 1; dd < g->dim; dd++)
			nbrs_at(s, dd, ijk[dd], &along[dd]);
		for (dd = 0; dd < g->dim; dd++) {
			const mv_stag *sd = &g->u[dd];
			if (dd == c)
				continue;
			cr[dd].base = ijk[1] * sd->st[1] + ijk[2] * sd->st[2];
			cr[dd].oc = c ? sd->nb[c][1 * sd->m[c] + ijk[c]] : 0;
			cr[dd].od = dd ? sd->nb[dd][3 * sd->m[dd] + ijk[dd]] : 0;
		}
		for (i = s->lo[0]; i < s->lo[0] + s->cnt[0]; i++) {
			long q = base + i;
			double v = 0;
			/* away from the x boundary the x neighbours are plain strides */
			int inner = i >= 2 && i < s->m[0] - 2;
			if (inner)
				along[0] = plain;
			else
				nbrs_at(s, 0, i, &along[0]);
			for (dd = 0; dd < g->dim; dd++) {
				double a;
				if (dd == c) {
					a = uc[q];
				} else {
					const mv_stag *sd = &g->u[dd];
					const double *ud = u[dd];
					long qd = cr[dd].base + i;
					long oc = c ? cr[dd].oc : inner ? -1 : sd->nb[0][1 * sd->m[0] + i];
					long od = dd ? cr[dd].od : inner ? 1 : sd->nb[0][3 * sd->m[0] + i];
					a = 0.25 * (ud[qd] + ud[qd + oc] + ud[qd + od] + ud[qd + oc + od]);
				}
				v += upwind(uc, q, &along[dd], a, ih[dd]);
			}
			out[q] = v;
		}
	}
}

void
mv_advect(const mv_grid *g, double *const *u, double scale, double *const *out)
{
	int c;

	for (c = 0; c < g->dim; c++)
		component(g, u, scale, out[c], c);
}
