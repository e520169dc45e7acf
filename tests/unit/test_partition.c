/* test_partition: mv-model(7) section 7.2 on the remeshed collagen fixture: ring and
 * Cartesian counts (they depend on the ring and ds only) against the
 * table of mv-model(7), spring constants, rays inside the box in z = 0. */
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

static long
vertex_at(const mv_table *v, long j, long k)
{
	long i;

	for (i = 0; i < v->n; i++)
		if (mv_table_num(v, "j")[i] == j && mv_table_num(v, "k")[i] == k)
			return i;
	return -1;
}

/* Tilt the last radial link of column 1: v = Q - P = a n + b t + c z.
 * The first ray point is P + ds e/|e| with e = (rho - a) n - 2 b t (run)
 * or rho n - b t (paper), rho = sqrt(a^2 + c^2). */
static void
test_ray_rule(int paper)
{
	mv_stream *s = fx_collagen(32);
	mv_table *v = mv_stream_table(s, "vertices");
	mv_partition_opts o = {0.2, 3, paper};
	mv_err e;
	double *x = mv_table_num(v, "x"), *y = mv_table_num(v, "y"), *z = mv_table_num(v, "z");
	long P = vertex_at(v, 1, 18), Q = vertex_at(v, 1, 17), P2 = vertex_at(v, 2, 18), PN = vertex_at(v, 32, 18), i;
	double tx, ty, tl, n[2], t[2], a = 0.03, b = 0.02, c = -0.1, rho = hypot(a, c);
	double ea = paper ? rho : rho - a, eb = paper ? -b : -2 * b, ex, ey, el;

	CHECK(P >= 0 && Q >= 0 && P2 >= 0 && PN >= 0 && !strcmp(mv_col_str(mv_table_word(v, "region"), P), "ring"),
	      "ring row kR = 18 at N = 32");
	if (P < 0 || Q < 0 || P2 < 0 || PN < 0) {
		mv_stream_free(s);
		return;
	}
	tx = x[P2] - x[PN], ty = y[P2] - y[PN], tl = hypot(tx, ty);
	n[0] = ty / tl, n[1] = -tx / tl, t[0] = tx / tl, t[1] = ty / tl;
	ex = ea * n[0] + eb * t[0], ey = ea * n[1] + eb * t[1], el = hypot(ex, ey);
	x[Q] = x[P] + a * n[0] + b * t[0];
	y[Q] = y[P] + a * n[1] + b * t[1];
	z[Q] = z[P] + c;
	mv_partition_add(s, &o, NULL, &e);
	v = mv_stream_table(s, "vertices");
	for (i = 0; i < v->n && strcmp(mv_col_str(mv_table_word(v, "region"), i), "net_ray"); i++)
		;
	CHECK_NEAR(mv_table_num(v, "x")[i], mv_table_num(v, "x")[P] + 0.2 * ex / el, 1e-14,
	           paper ? "paper ray: x of the first point" : "run ray: x of the first point");
	CHECK_NEAR(mv_table_num(v, "y")[i], mv_table_num(v, "y")[P] + 0.2 * ey / el, 1e-14, "  and y");
	mv_stream_free(s);
}

int
main(void)
{
	test_counts(32, 32, 38, 54);
	test_counts(64, 192, 319, 557);
	test_counts(128, 896, 1814, 3435);
	test_rays();
	test_ray_rule(0);
	test_ray_rule(1);
	return t_done();
}
