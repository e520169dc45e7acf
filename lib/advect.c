/* advect.c: upwind-biased advective-form convection on the MAC grid.
 * Second order overall (the velocity average is), third order in the
 * derivative, and dissipative enough to stay bounded at Re ~ 3000 on
 * coarse grids (the paper's run used upwind PPM in advective form). */
#include <math.h>

#include "mv.h"

#define NB(s, d, o, i) ((s)->nb[d][((o) + 2) * (s)->m[d] + (i)])
#define SG(s, d, o, i) ((s)->sg[d][((o) + 2) * (s)->m[d] + (i)])

/* The value of neighbour o of q along axis d (axis index i). */
static inline double
at(const mv_stag *s, int d, const double *u, long q, int i, int o)
{
	return SG(s, d, o, i) * u[q + NB(s, d, o, i)];
}

/* a d u / d x_d, upwind-biased by the sign of a. */
static inline double
upwind(const mv_stag *s, int d, const double *u, long q, int i, double a, double h)
{
	double um2 = at(s, d, u, q, i, -2), um1 = at(s, d, u, q, i, -1), u0 = u[q];
	double up1 = at(s, d, u, q, i, 1), up2 = at(s, d, u, q, i, 2);
	double cen = (-up2 + 8 * up1 - 8 * um1 + um2) / (12 * h);
	double dis = (up2 - 4 * up1 + 6 * u0 - 4 * um1 + um2) / (12 * h);

	return a * cen + fabs(a) * dis;
}

/* u_d averaged to the c-face at axis indices ijk (d != c). */
static inline double
cross(const mv_grid *g, double *const *u, int c, int d, const int *ijk)
{
	const mv_stag *s = &g->u[d];
	long q = ijk[0] + ijk[1] * s->st[1] + ijk[2] * s->st[2];
	long oc = NB(s, c, -1, ijk[c]), od = NB(s, d, 1, ijk[d]);

	return 0.25 * (u[d][q] + u[d][q + oc] + u[d][q + od] + u[d][q + oc + od]);
}

void
mv_advect(const mv_grid *g, double *const *u, double *const *out)
{
	int c;

	for (c = 0; c < g->dim; c++) {
		const mv_stag *s = &g->u[c];
		long r, rows = mv_grid_rows(s);
#pragma omp parallel for schedule(static)
		for (r = 0; r < rows; r++) {
			int i, d, ijk[3];
			long base = mv_grid_row(s, r, &ijk[1], &ijk[2]);
			for (i = s->lo[0]; i < s->lo[0] + s->cnt[0]; i++) {
				long q = base + i;
				double v = 0;
				ijk[0] = i;
				for (d = 0; d < g->dim; d++) {
					double a = d == c ? u[c][q] : cross(g, u, c, d, ijk);
					v += upwind(s, d, u[c], q, ijk[d], a, g->h[d]);
				}
				out[c][q] = v;
			}
		}
	}
}
