/* snapshot.c: legacy-format VTK snapshots at cell centres.  Velocity is the
 * average of a cell's two faces; the vorticity's d u_b / d x_a is the
 * central difference along a averaged over the cell's two b-faces, with
 * ghosts from the wall parities (second order). */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "base/afile.h"
#include "base/err.h"
#include "fluid/fluid.h"
#include "fluid/grid.h"
#include "run/snapshot.h"

#define NB(s, d, o, i) ((s)->nb[d][((o) + 2) * (s)->m[d] + (i)])
#define SG(s, d, o, i) ((s)->sg[d][((o) + 2) * (s)->m[d] + (i)])

static long
index_of(const mv_stag *s, const int *ijk)
{
	return ijk[0] + ijk[1] * s->st[1] + ijk[2] * s->st[2];
}

/* u_b at the centre of cell ijk. */
static double
centre(const mv_fluid *fl, int b, const int *ijk)
{
	const mv_stag *s = &fl->g.u[b];
	long q = index_of(s, ijk);

	return 0.5 * (fl->u[b][q] + fl->u[b][q + NB(s, b, 1, ijk[b])]);
}

/* d u_b / d x_a at the centre of cell ijk (a != b, both < dim). */
static double
deriv(const mv_fluid *fl, int a, int b, const int *ijk)
{
	const mv_stag *s = &fl->g.u[b];
	long q0 = index_of(s, ijk), q;
	double sum = 0;
	int f, i = ijk[a];

	for (f = 0; f < 2; f++) {
		q = q0 + (f ? NB(s, b, 1, ijk[b]) : 0);
		sum += SG(s, a, 1, i) * fl->u[b][q + NB(s, a, 1, i)] - SG(s, a, -1, i) * fl->u[b][q + NB(s, a, -1, i)];
	}
	return sum / (4 * fl->g.h[a]);
}

static void
vorticity(const mv_fluid *fl, const int *ijk, double *w)
{
	w[0] = w[1] = 0;
	if (fl->g.dim == 3) {
		w[0] = deriv(fl, 1, 2, ijk) - deriv(fl, 2, 1, ijk);
		w[1] = deriv(fl, 2, 0, ijk) - deriv(fl, 0, 2, ijk);
	}
	w[2] = deriv(fl, 0, 1, ijk) - deriv(fl, 1, 0, ijk);
}

/* Visits the cells of the selection in VTK order (x fastest). */
static void
each_cell(const mv_fluid *fl, const int *from, const int *to, FILE *f, int what)
{
	int ijk[3], c;

	for (ijk[2] = from[2]; ijk[2] < to[2]; ijk[2]++)
		for (ijk[1] = from[1]; ijk[1] < to[1]; ijk[1]++)
			for (ijk[0] = from[0]; ijk[0] < to[0]; ijk[0]++) {
				double v[3] = {0, 0, 0};
				if (what == 0) {
					for (c = 0; c < fl->g.dim; c++)
						v[c] = centre(fl, c, ijk);
				} else if (what == 2) {
					vorticity(fl, ijk, v);
				} else {
					fprintf(f, "%.9g\n", fl->p[index_of(&fl->g.p, ijk)]);
					continue;
				}
				fprintf(f, "%.9g %.9g %.9g\n", v[0], v[1], v[2]);
			}
}

int
mv_snapshot_write(const mv_fluid *fl, const char *path, int axis, double at, mv_err *e)
{
	const mv_grid *g = &fl->g;
	int from[3] = {0, 0, 0}, to[3], d;
	long cells = 1;
	mv_afile a;
	FILE *f;

	for (d = 0; d < 3; d++)
		to[d] = g->n[d];
	if (axis >= 0) {
		int i = (int)floor((at - g->lo[axis]) / g->h[axis]);
		from[axis] = i < 0 ? 0 : i >= g->n[axis] ? g->n[axis] - 1 : i;
		to[axis] = from[axis] + 1;
	}
	for (d = 0; d < 3; d++)
		cells *= to[d] - from[d];
	/* through a temporary name: a kill or a full disk leaves no half file */
	if (mv_afile_open(&a, path, e))
		return 1;
	f = a.f;
	fprintf(f, "# vtk DataFile Version 3.0\nmv-ibsim step %ld t %.17g\nASCII\nDATASET STRUCTURED_POINTS\n",
	        fl->step, mv_fluid_time(fl));
	fprintf(f, "DIMENSIONS %d %d %d\nORIGIN", to[0] - from[0], to[1] - from[1], to[2] - from[2]);
	for (d = 0; d < 3; d++)
		fprintf(f, " %.17g", d < g->dim ? g->lo[d] + (from[d] + 0.5) * g->h[d] : 0.0);
	fprintf(f, "\nSPACING %.17g %.17g %.17g\nPOINT_DATA %ld\nVECTORS velocity double\n", g->h[0],
	        g->h[1], g->dim == 3 ? g->h[2] : 1.0, cells);
	each_cell(fl, from, to, f, 0);
	fprintf(f, "SCALARS pressure double 1\nLOOKUP_TABLE default\n");
	each_cell(fl, from, to, f, 1);
	fprintf(f, "VECTORS vorticity double\n");
	each_cell(fl, from, to, f, 2);
	return mv_afile_commit(&a, 0, e);
}
