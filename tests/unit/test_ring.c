/* test_ring: the valve ring of mv-model(7) section 1. */
#include <stdlib.h>

#include "mv.h"
#include "t.h"

static mv_stream *
ring(long N)
{
	mv_ring_opts o;
	mv_stream *s;
	mv_err e;

	mv_ring_defaults(&o);
	o.N = N;
	return mv_ring_build(&o, &s, &e) ? NULL : s;
}

static double
area(long N)
{
	mv_stream *s = ring(N);
	mv_table *v = mv_stream_table(s, "vertices");
	double a = mv_polygon_area(mv_table_num(v, "x"), mv_table_num(v, "y"), v->n);

	mv_stream_free(s);
	return a;
}

static void
check_points(void)
{
	mv_stream *s = ring(32);
	mv_table *v = mv_stream_table(s, "vertices");
	const double *x = mv_table_num(v, "x"), *y = mv_table_num(v, "y"), *z = mv_table_num(v, "z");
	const double *th = mv_table_num(v, "theta");
	long i, k, unmatched = 0, at_axis = 0;

	CHECK(v->n == 32, "N = 32 gives 32 points");
	CHECK_NEAR(x[0], 0.4564792305187820, 1e-14, "X_1.x");
	CHECK_NEAR(y[0], -2.113951949646040, 1e-14, "X_1.y");
	CHECK_NEAR(x[16], 0.09757266552330368, 1e-14, "X_17.x");
	CHECK_NEAR(y[16], 2.186188889639685, 1e-14, "X_17.y");
	CHECK_NEAR(x[31], 0.09757266552330229, 1e-14, "X_32.x");
	CHECK_NEAR(y[31], -2.186188889639685, 1e-14, "X_32.y");
	for (i = 0; i < v->n; i++) {
		double best = 1;
		for (k = 0; k < v->n; k++) {
			double d = fabs(x[k] - x[i]) + fabs(y[k] + y[i]) + fabs(z[k] - z[i]);
			best = d < best ? d : best;
		}
		unmatched += best > 1e-12;
		at_axis += fabs(sin(th[i])) < 1e-3;
	}
	CHECK(unmatched == 0, "ring symmetric under y -> -y (%ld points unmatched)", unmatched);
	CHECK(at_axis == 0, "no point at theta = 0 or pi (%ld)", at_axis);
	mv_stream_free(s);
}

static void
check_area(void)
{
	mv_ring_opts o;
	double exact, e1, e2, order;
	long N;

	mv_ring_defaults(&o);
	exact = mv_ring_area_exact(&o);
	CHECK_NEAR(exact, 10.2575, 5e-5, "continuous ring area r^2 (pi - 4 dip/3)");
	for (N = 64; N <= 1024; N *= 2) {
		e1 = exact - area(N);
		e2 = exact - area(2 * N);
		order = log2(e1 / e2);
		CHECK(order > 1.9 && order < 2.1, "area error order %.3f in 1/N at N = %ld (errors %.3g, %.3g)",
		      order, N, e1, e2);
	}
	CHECK_NEAR(area(4096), exact, 1e-5, "polygon area at N = 4096");
}

int
main(void)
{
	long N;

	check_points();
	check_area();
	for (N = 4; N <= 512; N *= 2) {
		mv_stream *s = ring(N);
		CHECK(s && mv_stream_table(s, "vertices")->n == N, "N = %ld points", N);
		mv_stream_free(s);
	}
	return t_done();
}
