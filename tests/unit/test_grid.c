/* test_grid: the row kernels of the MAC grid (L, D, G and the advective
 * term, whose vector loops skip the neighbour tables on plain x ranges
 * and pad rows with their ghosts) agree with a point-by-point evaluation
 * of the same formulas through the tables, for every staggering and
 * boundary kind, in 2D and 3D, on rows shorter than the plain margins
 * and longer than one advection pass; points that are no unknowns are
 * left alone. */
#include <stdlib.h>

#include "mv.h"
#include "t.h"

#define NB(s, d, o, i) ((s)->nb[d][((o) + 2) * (s)->m[d] + (i)])
#define SG(s, d, o, i) ((s)->sg[d][((o) + 2) * (s)->m[d] + (i)])

static const double untouched = 7.25;

static double
rnd(uint64_t *s)
{
	return mv_num_uniform(s) - 0.5;
}

/* Stored index and axis indices of point q of s. */
static void
ijk_of(const mv_stag *s, long q, int *ijk)
{
	ijk[0] = (int)(q % s->m[0]);
	ijk[1] = (int)(q / s->st[1] % s->m[1]);
	ijk[2] = (int)(q / s->st[2]);
}

static int
is_unknown(const mv_stag *s, const int *ijk)
{
	int d;

	for (d = 0; d < 3; d++)
		if (ijk[d] < s->lo[d] || ijk[d] >= s->lo[d] + s->cnt[d])
			return 0;
	return 1;
}

/* L u at point q through the tables. */
static double
lap_ref(const mv_grid *g, const mv_stag *s, const double *u, long q, const int *ijk)
{
	double v = 0;
	int d;

	for (d = 0; d < g->dim; d++)
		v += (SG(s, d, -1, ijk[d]) * u[q + NB(s, d, -1, ijk[d])] - 2 * u[q] +
		      SG(s, d, 1, ijk[d]) * u[q + NB(s, d, 1, ijk[d])]) / (g->h[d] * g->h[d]);
	return v;
}

/* (u . grad) u_c at point q of component c through the tables (advect.h). */
static double
advect_ref(const mv_grid *g, double *const *u, int c, long q, const int *ijk)
{
	const mv_stag *s = &g->u[c];
	const double *uc = u[c];
	double v = 0;
	int d;

	for (d = 0; d < g->dim; d++) {
		const mv_stag *sd = &g->u[d];
		double a = uc[q], w[5];
		int o;
		if (d != c) {
			long qd = ijk[0] + ijk[1] * sd->st[1] + ijk[2] * sd->st[2];
			long oc = NB(sd, c, -1, ijk[c]), od = NB(sd, d, 1, ijk[d]);
			a = 0.25 * (u[d][qd] + u[d][qd + oc] + u[d][qd + od] + u[d][qd + oc + od]);
		}
		for (o = -2; o <= 2; o++)
			w[o + 2] = SG(s, d, o, ijk[d]) * uc[q + NB(s, d, o, ijk[d])];
		v += (a * (-w[4] + 8 * w[3] - 8 * w[1] + w[0]) +
		      fabs(a) * (w[4] - 4 * w[3] + 6 * w[2] - 4 * w[1] + w[0])) /
		     (12 * g->h[d]);
	}
	return v;
}

/* Worst |got - want| over the unknowns of s relative to max |want|, and
 * whether every other point still holds the sentinel. */
static double
compare(const mv_stag *s, const double *got, const double *want, int *kept)
{
	double worst = 0, big = 0;
	long q;

	*kept = 1;
	for (q = 0; q < s->size; q++) {
		int ijk[3];
		ijk_of(s, q, ijk);
		if (!is_unknown(s, ijk)) {
			*kept &= got[q] == untouched;
			continue;
		}
		worst = fmax(worst, fabs(got[q] - want[q]));
		big = fmax(big, fabs(want[q]));
	}
	return big > 0 ? worst / big : worst;
}

static void
fill(const mv_stag *s, double *v, uint64_t *seed, int zero_walls)
{
	long q;

	for (q = 0; q < s->size; q++) {
		int ijk[3];
		ijk_of(s, q, ijk);
		v[q] = zero_walls && !is_unknown(s, ijk) ? 0 : 1 + rnd(seed);
	}
}

static void
sentinel(const mv_stag *s, double *v)
{
	long q;

	for (q = 0; q < s->size; q++)
		v[q] = untouched;
}

static void
one_grid(int dim, const int *n, const int *bc, const char *name)
{
	double h[3] = {0.1, 0.13, 0.07}, lo[3] = {0, 0, 0}, *u[3] = {NULL}, *out[3] = {NULL};
	double *ref[3] = {NULL}, *p, *div, *dref, tol = 1e-14, err;
	uint64_t seed = 12345;
	mv_grid g;
	mv_err e;
	long q;
	int c, kept;

	if (mv_grid_init(&g, dim, n, h, lo, bc, &e)) {
		CHECK(0, "%s: grid: %s", name, e.msg);
		return;
	}
	for (c = 0; c < dim; c++) {
		u[c] = mv_grid_alloc(&g.u[c]), out[c] = mv_grid_alloc(&g.u[c]);
		ref[c] = mv_grid_alloc(&g.u[c]);
		fill(&g.u[c], u[c], &seed, 1);   /* wall faces hold 0, as in the solver */
	}
	p = mv_grid_alloc(&g.p), div = mv_grid_alloc(&g.p), dref = mv_grid_alloc(&g.p);
	fill(&g.p, p, &seed, 0);
	for (c = 0; c < dim; c++) {
		const mv_stag *s = &g.u[c];
		for (q = 0; q < s->size; q++) {
			int ijk[3];
			ijk_of(s, q, ijk);
			ref[c][q] = is_unknown(s, ijk) ? lap_ref(&g, s, u[c], q, ijk) : 0;
		}
		sentinel(s, out[c]);
		mv_grid_lap(&g, s, u[c], out[c]);
		err = compare(s, out[c], ref[c], &kept);
		CHECK(err <= tol && kept, "%s: L u_%d matches the tables (rel err %.3g, others kept %d)",
		      name, c, err, kept);
		/* out = 2 out - 0.5 L u on top of the sentinel's unknowns */
		for (q = 0; q < s->size; q++)
			ref[c][q] = 2 * untouched - 0.5 * ref[c][q];
		sentinel(s, out[c]);
		mv_grid_lap_axpy(&g, s, u[c], 2, -0.5, out[c]);
		err = compare(s, out[c], ref[c], &kept);
		CHECK(err <= tol && kept, "%s: 2 out - L u_%d / 2 (rel err %.3g)", name, c, err);
		for (q = 0; q < s->size; q++) {
			int ijk[3];
			long pq;
			ijk_of(s, q, ijk);
			pq = ijk[0] + ijk[1] * g.p.st[1] + ijk[2] * g.p.st[2];
			ref[c][q] = untouched;
			if (is_unknown(s, ijk))
				ref[c][q] += 0.3 / g.h[c] * (p[pq] - p[pq + NB(&g.p, c, -1, ijk[c])]);
		}
		sentinel(s, out[c]);
		mv_grid_grad_add(&g, c, p, 0.3, out[c]);
		err = compare(s, out[c], ref[c], &kept);
		CHECK(err <= tol && kept, "%s: u_%d += 0.3 G_%d p (rel err %.3g)", name, c, c, err);
	}
	for (q = 0; q < g.p.size; q++) {
		int ijk[3];
		ijk_of(&g.p, q, ijk);
		dref[q] = 0;
		for (c = 0; c < dim; c++) {
			const mv_stag *s = &g.u[c];
			long qc = ijk[0] + ijk[1] * s->st[1] + ijk[2] * s->st[2];
			dref[q] += (u[c][qc + NB(s, c, 1, ijk[c])] - u[c][qc]) / g.h[c];
		}
	}
	sentinel(&g.p, div);
	mv_grid_div(&g, u, div);
	err = compare(&g.p, div, dref, &kept);
	CHECK(err <= tol, "%s: D u matches the tables (rel err %.3g)", name, err);
	for (c = 0; c < dim; c++) {
		const mv_stag *s = &g.u[c];
		for (q = 0; q < s->size; q++) {
			int ijk[3];
			ijk_of(s, q, ijk);
			ref[c][q] = is_unknown(s, ijk) ? advect_ref(&g, u, c, q, ijk) : untouched;
		}
		sentinel(s, out[c]);
	}
	CHECK(!mv_advect(&g, u, 1, out), "%s: mv_advect ran", name);
	for (c = 0; c < dim; c++) {
		err = compare(&g.u[c], out[c], ref[c], &kept);
		CHECK(err <= tol && kept, "%s: (u . grad) u_%d matches the tables (rel err %.3g)", name,
		      c, err);
	}
	for (c = 0; c < dim; c++)
		mv_fft_free(u[c]), mv_fft_free(out[c]), mv_fft_free(ref[c]);
	mv_fft_free(p), mv_fft_free(div), mv_fft_free(dref);
	mv_grid_free(&g);
}

int
main(void)
{
	static const int kinds[][3] = {
		{MV_BC_PERIODIC, MV_BC_PERIODIC, MV_BC_PERIODIC},
		{MV_BC_NOSLIP, MV_BC_NOSLIP, MV_BC_PERIODIC},
		{MV_BC_FREESLIP, MV_BC_PERIODIC, MV_BC_NOSLIP},
		{MV_BC_PERIODIC, MV_BC_FREESLIP, MV_BC_NOSLIP},
	};
	static const char *kname[] = {"periodic", "no-slip x y", "free-slip x", "walls y z"};
	/* x rows: 4 (no plain interior), 9, and 300 (beyond one 256-point pass) */
	static const int n2[][3] = {{4, 5, 1}, {9, 6, 1}, {300, 4, 1}};
	static const int n3[][3] = {{4, 5, 6}, {9, 6, 5}, {261, 4, 4}};
	char name[96];
	int b, m;

	for (b = 0; b < 4; b++)
		for (m = 0; m < 3; m++) {
			snprintf(name, sizeof name, "2D %dx%d %s", n2[m][0], n2[m][1], kname[b]);
			one_grid(2, n2[m], kinds[b], name);
			snprintf(name, sizeof name, "3D %dx%dx%d %s", n3[m][0], n3[m][1], n3[m][2], kname[b]);
			one_grid(3, n3[m], kinds[b], name);
		}
	mv_fft_cleanup();
	return t_done();
}
