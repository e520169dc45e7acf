/* test_partition: MODEL.md 7.2 on the remeshed collagen fixture: ring and
 * Cartesian counts (they depend on the ring and ds only) against the
 * table of MODEL.md, spring constants, rays inside the box in z = 0. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fixture.h"
#include "t.h"

#define TAU 2.4240430545454545e6
#define RADIUS 2.1885241

static void
test_counts(long N, long ring_pts, long net_pts, long net_springs)
{
	mv_stream *s = fx_collagen(N);
	mv_partition_opts o = {0, 3, 0};
	mv_partition_stats st;
	mv_err e;
	mv_table *v, *l;
	long nv, nl, r, bad = 0;
	double kmin = INFINITY, kmax = 0;

	mv_remesh_default_ds(s, &o.ds, &e);
	mv_remesh_split(s, o.ds, NULL, &e);
	v = mv_stream_table(s, "vertices"), l = mv_stream_table(s, "links");
	nv = v->n, nl = l->n;
	CHECK(!mv_partition_add(s, &o, &st, &e), "N %ld: partition builds", N);
	CHECK(st.ring_points == ring_pts && st.ring_springs == ring_pts, "N %ld: %ld ring points and springs (got %ld, %ld)",
	      N, ring_pts, st.ring_points, st.ring_springs);
	CHECK(st.net_points == net_pts && st.net_springs == net_springs, "N %ld: Cartesian %ld points, %ld springs (got %ld, %ld)",
	      N, net_pts, net_springs, st.net_points, st.net_springs);
	CHECK(st.ray_points == st.ray_springs && st.ray_points >= N, "N %ld: one spring per ray point (%ld)", N, st.ray_points);
	CHECK(v->n == nv + st.ring_points + st.ray_points + st.net_points, "vertices appended");
	CHECK(l->n == nl + st.ring_springs + st.ray_springs + st.net_springs, "springs appended");
	for (r = nv; r < v->n; r++)
		bad += mv_table_num(v, "z")[r] != 0 || fabs(mv_table_num(v, "x")[r]) >= 3 || fabs(mv_table_num(v, "y")[r]) >= 3 ||
		       strncmp(mv_col_str(mv_table_word(v, "region"), r), "net_", 4);
	CHECK(bad == 0, "N %ld: every partition point in z = 0 inside the box, region net_* (%ld bad)", N, bad);
	for (r = nl; r < l->n; r++) {
		const char *reg = mv_col_str(mv_table_word(l, "region"), r);
		double k = mv_table_num(l, "kappa")[r], R = mv_table_num(l, "rest")[r];
		if (strcmp(reg, "net_ring")) {   /* rays and net are spaced by ds exactly */
			kmin = fmin(kmin, k), kmax = fmax(kmax, k);
			bad += fabs(R - o.ds) > 1e-12;
		}
		bad += fabs(k * R - TAU / (double)N) > 1e-6 * TAU / (double)N || fabs(mv_force_length(v, l, r) - R) > 1e-14 ||
		       strcmp(mv_col_str(mv_table_word(l, "law"), r), "linear");
	}
	CHECK(bad == 0, "N %ld: springs linear, at rest, kappa = (tau/N)/R", N);
	CHECK_REL(kmin, 1.7628247e5, 1e-7, "ray and net springs: kappa = tau/(2 pi r) at R = ds");
	CHECK_REL(kmax, TAU / (2 * M_PI * RADIUS), 1e-12, "  (max)");
	mv_stream_free(s);
}

/* On the initial guess the last radial link is vertical, so both ray
 * rules give the outward normal: the rays coincide. */
static void
test_rays(void)
{
	mv_stream *a = fx_collagen(32), *b = fx_collagen(32);
	mv_partition_opts o = {0.2, 3, 0};
	mv_partition_stats sa, sb;
	mv_err e;

	mv_partition_add(a, &o, &sa, &e);
	o.paper_rays = 1;
	mv_partition_add(b, &o, &sb, &e);
	CHECK(sa.ray_points == sb.ray_points && sa.ray_points > 0, "vertical last links: run and paper rays agree (%ld, %ld)",
	      sa.ray_points, sb.ray_points);
	mv_stream_free(a), mv_stream_free(b);
}

int
main(void)
{
	test_counts(32, 32, 38, 54);
	test_counts(64, 192, 319, 557);
	test_counts(128, 896, 1814, 3435);
	test_rays();
	return t_done();
}
