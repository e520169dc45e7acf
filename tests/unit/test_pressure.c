/* test_pressure: the driving pressures against closed forms, quadrature,
 * the smoothed triangle wave's exact series and mv-model(7) section 8. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"
#include "t.h"
#include "tfile.h"

/* Composite Simpson of p_lin(t - u) phi(u) over |u| < tau, 2n panels. */
static double
simpson_conv(const mv_pressure_curve *c, double T, double tau, double t, int n)
{
	double h = tau / n, sum = 0;
	int i;

	for (i = 0; i <= 2 * n; i++) {
		double u = -tau + i * h, phi = cos(M_PI * u / (2 * tau));
		double w = i == 0 || i == 2 * n ? 1 : i % 2 ? 4 : 2;
		sum += w * mv_pressure_linear(c, T, t - u) * phi * phi / tau;
	}
	return sum * h / 3;
}

static void
test_convolution(void)
{
	mv_pressure_points w;
	mv_pressure_curve line = {2, {0, 0.8}, {3, 11}};
	double err = 0, t;
	mv_err e = {""};

	CHECK(!mv_pressure_scenario(&w, "normal", &e), "read normal: %s", e.msg);
	/* Simpson over kinks errs by O(h^2): 2e5 panels leave ~1e-9 (the
	 * atrial curve has no jump, which would leave O(h)). */
	for (t = -0.03; t < 0.85; t += 0.0371)
		err = fmax(err, fabs(mv_pressure_smooth(&w.atrial, 0.8, 0.05, t) -
		                     simpson_conv(&w.atrial, 0.8, 0.05, t, 100000)));
	CHECK(err < 1e-7, "closed-form convolution = quadrature: max diff %.3g mmHg", err);
	/* The bump is even with unit mass: it leaves a linear piece alone. */
	CHECK_NEAR(mv_pressure_smooth(&line, 0.8, 0.05, 0.3), 6, 1e-12, "linear piece unchanged");
	CHECK_NEAR(mv_pressure_smooth(&w.atrial, 0.8, 0.05, 0.17),
	           mv_pressure_linear(&w.atrial, 0.8, 0.17), 1e-12, "straight stretch unchanged");
	/* The jump of p_ventricular at T (8 -> 0) is smoothed to its mean there. */
	CHECK_NEAR(mv_pressure_linear(&w.ventricular, 0.8, 0.8), 0, 0, "interpolant restarts at T");
	CHECK_NEAR(mv_pressure_smooth(&w.ventricular, 0.8, 0.05, 0.4),
	           mv_pressure_smooth(&w.ventricular, 0.8, 0.05, 0.4 + 5 * 0.8), 1e-11,
	           "smoothed waveform periodic");
	CHECK(fabs(mv_pressure_smooth(&w.ventricular, 0.8, 0.05, 0.8 - 1e-12) -
	           mv_pressure_smooth(&w.ventricular, 0.8, 0.05, 0.8)) < 1e-8,
	      "smoothed waveform continuous across T");
}

/* Triangle wave 0 -> 1 -> 0 over T: a_j = -4/(pi j)^2 (odd j); smoothing
 * multiplies a_j by phihat(w) = sin(w tau)/(w tau) pi^2/(pi^2 - (w tau)^2). */
static void
test_triangle(void)
{
	mv_pressure_curve tri = {3, {0, 0.4, 0.8}, {0, 1, 0}};
	mv_pressure_opts o;
	mv_pressure_harmonics s;
	double worst = 0;
	mv_err e = {""};
	int j;

	mv_pressure_defaults(&o);
	o.harmonics = 40;
	CHECK(!mv_pressure_fourier(&tri, 0.8, &o, &s, &e), "triangle series: %s", e.msg);
	CHECK_NEAR(s.a0, 0.5, 1e-13, "triangle a0");
	for (j = 1; j <= 15; j++) {
		double w = 2 * M_PI * j / 0.8, x = w * o.tau;
		double ph = sin(x) / x * M_PI * M_PI / (M_PI * M_PI - x * x);
		double a = j % 2 ? -4 / (M_PI * M_PI * j * j) * ph : 0;
		worst = fmax(worst, fmax(fabs(s.a[j - 1] - a), fabs(s.b[j - 1])));
	}
	CHECK(worst < 1e-11, "smoothed triangle a_j, b_j exact for j <= 15: max error %.3g", worst);
	mv_pressure_harmonics_free(&s);
}

/* Extremes of dp on a fine grid, refined by golden search. */
static void
extreme(const mv_pressure_harmonics *s, int sign, double *tx, double *px)
{
	double best = -INFINITY, t, a, b, g = (sqrt(5) - 1) / 2;
	int i;

	for (t = 0; t < s->period; t += 1e-4)
		if (sign * mv_pressure_eval(s, t, NULL) > best) {
			best = sign * mv_pressure_eval(s, t, NULL);
			*tx = t;
		}
	a = *tx - 1e-4;
	b = *tx + 1e-4;
	for (i = 0; i < 60; i++) {
		double c = b - g * (b - a), d = a + g * (b - a);
		if (sign * mv_pressure_eval(s, c, NULL) > sign * mv_pressure_eval(s, d, NULL))
			b = d;
		else
			a = c;
	}
	*tx = (a + b) / 2;
	*px = mv_pressure_eval(s, *tx, NULL);
}

static void
test_scenario(const char *name, double pmax, double tmax, double pmin, double tmin, double a0)
{
	mv_pressure_points w;
	mv_pressure_opts o;
	mv_pressure_harmonics dp, pa, pv;
	double t1, p1, t2, p2;
	mv_err e = {""};

	mv_pressure_defaults(&o);
	if (mv_pressure_scenario(&w, name, &e) || mv_pressure_drive(&w, &o, &dp, &pa, &pv, &e)) {
		CHECK(0, "%s: %s", name, e.msg);
		return;
	}
	CHECK(dp.n == 600, "%s: 600 harmonics, all kept (%d)", name, dp.n);
	extreme(&dp, 1, &t1, &p1);
	extreme(&dp, -1, &t2, &p2);
	CHECK_NEAR(p1, pmax, 0.05, "max dp (mmHg)");
	CHECK_NEAR(t1, tmax, 0.002, "time of max dp (s)");
	CHECK_NEAR(p2, pmin, 0.05, "min dp (mmHg)");
	CHECK_NEAR(t2, tmin, 0.002, "time of min dp (s)");
	if (a0 == a0)
		CHECK_NEAR(dp.a0, a0, 0.005, "mean dp a0 (mmHg)");
	CHECK_NEAR(mv_pressure_eval(&dp, 0.3, NULL),
	           mv_pressure_eval(&pa, 0.3, NULL) - mv_pressure_eval(&pv, 0.3, NULL), 1e-11,
	           "series of dp = series of atrial - ventricular");
	CHECK_NEAR(mv_pressure_eval(&dp, 0.123, NULL), mv_pressure_eval(&dp, 0.123 + 7 * 0.8, NULL),
	           1e-10, "series periodic to round-off");
	mv_pressure_harmonics_free(&dp);
	mv_pressure_harmonics_free(&pa);
	mv_pressure_harmonics_free(&pv);
}

/* The atrial bump near 0.47 s is there in normal and gone without atrial
 * systole, where the smoothed atrial pressure stays at 7 mmHg. */
static void
test_no_kick(void)
{
	mv_pressure_points n, k;
	mv_err e = {""};

	if (mv_pressure_scenario(&n, "normal", &e) || mv_pressure_scenario(&k, "no-atrial-systole", &e)) {
		CHECK(0, "%s", e.msg);
		return;
	}
	CHECK(mv_pressure_smooth(&n.atrial, 0.8, 0.05, 0.47) > 15, "normal: atrial bump at 0.47 s");
	CHECK_NEAR(mv_pressure_smooth(&k.atrial, 0.8, 0.05, 0.47), 7, 1e-12, "no atrial systole: flat 7 mmHg");
}

/* Series of normal dp: truncation, aliasing, evaluation paths, files. */
static void
test_series(void)
{
	mv_pressure_points w;
	mv_pressure_opts o;
	mv_pressure_harmonics s, s2, s3, r;
	mv_pressure_table tab;
	double trunc = 0, trunc2 = 0, naive = 0, alias = 0, tb = 0, deriv = 0, t;
	char path[] = "/tmp/test_pressure_XXXXXX";
	mv_err e = {""};
	FILE *f;
	int j, fd, same = 1;

	mv_pressure_defaults(&o);
	if (mv_pressure_scenario(&w, "normal", &e) || mv_pressure_drive(&w, &o, &s, NULL, NULL, &e)) {
		CHECK(0, "%s", e.msg);
		return;
	}
	o.samples *= 2;
	mv_pressure_drive(&w, &o, &s2, NULL, NULL, &e);
	o.samples /= 2;
	o.harmonics = 150;
	mv_pressure_drive(&w, &o, &s3, NULL, NULL, &e);
	for (j = 0; j < s.n; j++)
		alias = fmax(alias, fmax(fabs(s.a[j] - s2.a[j]), fabs(s.b[j] - s2.b[j])));
	CHECK(alias < 1e-12, "coefficients independent of the sample count: %.3g", alias);
	for (t = 0; t < 0.8; t += 0.8 / 4099) {
		double ex = mv_pressure_smooth(&w.atrial, 0.8, 0.05, t) -
		            mv_pressure_smooth(&w.ventricular, 0.8, 0.05, t), d, h = 1e-6;
		trunc = fmax(trunc, fabs(mv_pressure_eval(&s, t, &d) - ex));
		trunc2 = fmax(trunc2, fabs(mv_pressure_eval(&s3, t, NULL) - ex));
		naive = fmax(naive, fabs(mv_pressure_eval(&s, t, NULL) - mv_pressure_eval_naive(&s, t)));
		deriv = fmax(deriv, fabs(d - (mv_pressure_eval(&s, t + h, NULL) -
		                              mv_pressure_eval(&s, t - h, NULL)) / (2 * h)));
	}
	CHECK(trunc < 1e-5, "600 harmonics: truncation error %.3g mmHg", trunc);
	CHECK(trunc2 / trunc > 40, "truncation error falls like n^-3 (150 -> 600: %.3g, 64 for order 3)",
	      trunc2 / trunc);
	CHECK(naive < 1e-11, "recurrence = sin/cos per harmonic: %.3g mmHg", naive);
	CHECK(deriv < 1e-3, "derivative = central difference: %.3g mmHg/s", deriv);
	CHECK(!mv_pressure_table_build(&s, 65536, &tab, &e), "table: %s", e.msg);
	for (t = -0.8; t < 2.4; t += 0.8 / 6011)
		tb = fmax(tb, fabs(mv_pressure_table_eval(&tab, t) - mv_pressure_eval(&s, t, NULL)));
	CHECK(tb < 1e-10, "Hermite table = series: %.3g mmHg", tb);
	mv_pressure_table_free(&tab);

	fd = mkstemp(path);
	f = fd >= 0 ? fdopen(fd, "w") : NULL;
	CHECK(f && !mv_pressure_harmonics_write(&s, f, &e) && !fclose(f), "series written");
	CHECK(!mv_pressure_harmonics_read(&r, path, &e), "series read back: %s", e.msg);
	same = r.n == s.n && r.period == s.period && r.a0 == s.a0;
	for (j = 0; same && j < s.n; j++)
		same = r.a[j] == s.a[j] && r.b[j] == s.b[j];
	CHECK(same, "series file round trip is exact");
	remove(path);
	mv_pressure_harmonics_free(&r);
	mv_pressure_harmonics_free(&s);
	mv_pressure_harmonics_free(&s2);
	mv_pressure_harmonics_free(&s3);
}

/* Reads text as a points file; returns the status, message in e. */
static int
read_points(const char *text, mv_err *e)
{
	char path[] = "/tmp/test_points_XXXXXX";
	mv_pressure_points w;
	int rc;

	if (t_tmpfile(path, text))
		return -1;
	rc = mv_pressure_read(&w, path, e);
	remove(path);
	return rc;
}

static void
test_bad_points(void)
{
	mv_err e = {""};

	CHECK(read_points("period 1\natrial\n0 1\n0.5 2\nventricular\n0 0\n", &e) == 0, "good file: %s", e.msg);
	CHECK(read_points("period 1\natrial\n0 1\n0.5 2\n0.4 3\nventricular\n0 0\n", &e) == 1 &&
	      strstr(e.msg, ":5: time 0.4 does not follow 0.5"), "decreasing time named: %s", e.msg);
	CHECK(read_points("period 1\natrial\n0 x\n", &e) == 1 && strstr(e.msg, ":3: expected a finite"),
	      "bad number named: %s", e.msg);
	CHECK(read_points("period 1\natrial\n0 1\n", &e) == 1 && strstr(e.msg, "no ventricular"),
	      "missing block: %s", e.msg);
	CHECK(read_points("atrial\n0 1\nventricular\n0 1\n", &e) == 1 && strstr(e.msg, "period"),
	      "missing period: %s", e.msg);
	CHECK(read_points("period 1\natrial\n0 1\n1.5 2\nventricular\n0 1\n", &e) == 1 &&
	      strstr(e.msg, "outside"), "point past the period: %s", e.msg);
	CHECK(read_points("period 1\nnonsense\n", &e) == 1 && strstr(e.msg, ":2: expected"),
	      "unknown keyword: %s", e.msg);
	CHECK(mv_pressure_scenario(NULL, "Bad/name", &e) == 1 && strstr(e.msg, "expected normal"),
	      "bad scenario name: %s", e.msg);
}

/* Reads text as a series file; returns the status, message in e. */
static int
read_series(const char *text, mv_pressure_harmonics *s, mv_err *e)
{
	char path[] = "/tmp/test_series_XXXXXX";
	int rc;

	if (t_tmpfile(path, text))
		return -1;
	rc = mv_pressure_harmonics_read(s, path, e);
	remove(path);
	return rc;
}

static void
test_bad_series(void)
{
	mv_pressure_harmonics s;
	mv_err e = {""};

	CHECK(read_series("# c\n0.5\n2\n1 0\n0 1\n", &s, &e) == 0 && s.n == 2 && s.period == 0.5,
	      "hand-written series: %s", e.msg);
	if (s.n == 2) {
		/* 2 + cos(4 pi t) + sin(8 pi t) at t = 1/16: 2 + cos(pi/4) + sin(pi/2). */
		CHECK_NEAR(mv_pressure_eval(&s, 1.0 / 16, NULL), 3 + sqrt(0.5), 1e-14, "evaluated");
		mv_pressure_harmonics_free(&s);
	}
	CHECK(read_series("0.5\n2\n1\n", &s, &e) == 1 && strstr(e.msg, ":3: expected a_j b_j"),
	      "odd pair: %s", e.msg);
	CHECK(read_series("-1\n2\n", &s, &e) == 1 && strstr(e.msg, ":1: expected the period"),
	      "negative period: %s", e.msg);
	CHECK(read_series("0.5\n", &s, &e) == 1 && strstr(e.msg, "expected the period and a0"),
	      "no a0: %s", e.msg);
	CHECK(read_series("0.5\n2\n1 inf\n", &s, &e) == 1 && strstr(e.msg, ":3: expected a finite"),
	      "inf: %s", e.msg);
}

int
main(void)
{
	test_convolution();
	test_triangle();
	test_scenario("normal", 15.1, 0.025, -116.3, 0.689, -28.95);
	test_scenario("low", 9.1, 0.027, -55.3, 0.703, NAN);
	test_scenario("high", 15.2, 0.027, -243.4, 0.7075, NAN);
	test_scenario("no-atrial-systole", 15.1, 0.025, -116.3, 0.689, NAN);
	test_no_kick();
	test_series();
	test_bad_points();
	test_bad_series();
	return t_done();
}
