/* test_spline: the GSL cubic splines, exactness at knots and fourth-order
 * convergence of the periodic spline of sin. */
#include <math.h>
#include <string.h>

#include "mv.h"
#include "t.h"

/* Max error of the periodic spline of sin through n + 1 knots on [0, 2 pi]. */
static double
periodic_error(int n)
{
	double x[1025], y[1025], err = 0, v;
	mv_spline *s;
	mv_err e = {""};
	int i;

	for (i = 0; i <= n; i++) {
		x[i] = 2 * M_PI * i / n;
		y[i] = i == n ? 0 : sin(x[i]);
	}
	if (mv_spline_new(&s, x, y, n + 1, MV_SPLINE_PERIODIC, &e))
		return INFINITY;
	for (i = 0; i < 10 * n; i++) {
		double t = 2 * M_PI * (i + 0.37) / (10 * n);
		if (!mv_spline_eval(s, t, &v, &e))
			err = fmax(err, fabs(v - sin(t)));
	}
	mv_spline_free(s);
	return err;
}

int
main(void)
{
	double x[5] = {0, 0.5, 1.5, 2, 3}, y[5] = {1, -2, 0.5, 4, 3}, v, e1, e2;
	mv_spline *s;
	mv_err e = {""};
	int i, ok = 1;

	CHECK(!mv_spline_new(&s, x, y, 5, MV_SPLINE_NATURAL, &e), "natural spline: %s", e.msg);
	for (i = 0; i < 5; i++)
		ok = ok && !mv_spline_eval(s, x[i], &v, &e) && fabs(v - y[i]) < 1e-14;
	CHECK(ok, "passes through its knots");
	CHECK(mv_spline_eval(s, 3.5, &v, &e) == 1 && strstr(e.msg, "x = 3.5"), "outside the knots: %s", e.msg);
	mv_spline_free(s);
	x[2] = 0.5;
	CHECK(mv_spline_new(&s, x, y, 5, MV_SPLINE_NATURAL, &e) == 1 && strstr(e.msg, "knot 2"),
	      "repeated knot refused: %s", e.msg);
	x[2] = 1.5;
	CHECK(mv_spline_new(&s, x, y, 5, MV_SPLINE_PERIODIC, &e) == 1 && strstr(e.msg, "periodic"),
	      "periodic needs y_last = y_0: %s", e.msg);
	e1 = periodic_error(32);
	e2 = periodic_error(64);
	CHECK(e1 < 1e-5, "periodic sin, 32 knots: error %.3g", e1);
	CHECK(e1 / e2 > 14 && e1 / e2 < 18, "fourth order: error ratio %.3g on halving h", e1 / e2);
	return t_done();
}
