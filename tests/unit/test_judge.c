/* test_judge.c: the numbers a tuner judges a design by, on the solved
 * reference valve at N = 32: free edges of N/2 points each, the ring's
 * shape against its polygon, six distinct papillary roots below the ring,
 * mv-info's intersection count, tension extremes per region. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "base/opt.h"
#include "stream/stream.h"
#include "design/params.h"
#include "design/ring.h"
#include "design/mesh.h"
#include "design/sparse.h"
#include "design/newton.h"
#include "design/equil.h"
#include "design/solve.h"
#include "stream/info.h"
#include "design/intersect.h"
#include "tune/judge.h"
#include "fixture.h"
#include "t.h"

/* The reference design (fixture.h) solved at 100 mmHg. */
static mv_stream *
solved(long N)
{
	mv_stream *s = fx_design(N);
	mv_solve c;
	mv_err e;

	mv_solve_defaults(&c, 20, 0);
	c.quiet = 1;
	if (s && mv_solve_stream(&c, s, 100 * MV_MMHG, &e))
		fprintf(stderr, "solved: %s\n", e.msg);
	return s;
}

static void
test_ring(const mv_judge *j, long N)
{
	mv_ring_opts ro;
	double *x = malloc((size_t)N * sizeof *x), *y = malloc((size_t)N * sizeof *y), X[3], per = 0;
	long i;

	mv_ring_defaults(&ro);
	ro.N = N;
	for (i = 0; i < N; i++) {
		mv_ring_point(&ro, mv_ring_theta(&ro, i), X);
		x[i] = X[0];
		y[i] = X[1];
	}
	for (i = 0; i < N; i++)
		per += hypot(x[(i + 1) % N] - x[i], y[(i + 1) % N] - y[i]);
	CHECK_REL(j->area, fabs(mv_polygon_area(x, y, N)), 1e-12, "ring area: the polygon's");
	CHECK_REL(j->perimeter, per, 1e-12, "ring perimeter: the polygon's");
	CHECK_REL(j->touch, hypot(x[1] - x[0], y[1] - y[0]), 1e-12, "touch distance: the ring spacing");
	CHECK(j->width_y > j->width_x && j->width_x > 2, "extents %g (septal-lateral) < %g", j->width_x,
	      j->width_y);
	free(x);
	free(y);
}

int
main(void)
{
	mv_stream *s = solved(32);
	mv_intersect x;
	mv_judge j;
	mv_err e;
	int r, k, found = 0;

	if (!s || mv_judge_valve(s, &j, &e)) {
		CHECK(0, "the valve is judged: %s", s ? e.msg : "no valve");
		return t_done();
	}
	CHECK(j.edge[0] == 16 && j.edge[1] == 16, "free edges: %ld and %ld points (N/2 each)", j.edge[0],
	      j.edge[1]);
	CHECK(j.touching[0] <= j.edge[0] && j.touching[1] <= j.edge[1] && j.touching[1] > 0,
	      "touching %ld, %ld of them", j.touching[0], j.touching[1]);
	CHECK(j.gap[0] > 0 && j.gap[0] < 1 && j.gap[1] > 0 && j.gap[1] < 1, "gaps %g, %g cm", j.gap[0],
	      j.gap[1]);
	test_ring(&j, 32);
	CHECK(j.nroot == 6, "%d distinct papillary roots (six)", j.nroot);
	for (r = 0; r < j.nroot; r++)
		found += j.depth[r] > 2.5 && j.depth[r] < 2.8 && j.depth[r] == -j.root[r][2];
	CHECK(found == j.nroot, "every root 2.5 .. 2.8 cm below the ring");
	CHECK(!mv_intersect_leaflets(s, &x, &e) && x.pairs == j.cross.pairs && x.pairs > 0,
	      "intersections: mv-info's %ld", j.cross.pairs);
	for (k = 0, found = 0; k < j.ntension; k++)
		found += !strcmp(j.tension[k].region, "ant_circ") && j.tension[k].n == 64 &&
		         j.tension[k].min > 0 && j.tension[k].min <= j.tension[k].max;
	CHECK(found == 1 && j.ntension == j.nlength && j.nstrain == 0,
	      "tension per region (%d), 64 anterior circumferential links, no strain column",
	      j.ntension);
	mv_stream_free(s);
	return t_done();
}
