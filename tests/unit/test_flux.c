/* test_flux: flow tables on flows with exact integrals, the paper's
 * Reynolds numbers, ring geometry, reading errors and the sound. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"
#include "t.h"
#include "tfile.h"

/* Periodic piecewise-linear flow over 0.8 s: 0 -> 300 (0.2) -> -50 (0.5) -> 0. */
static double
q_pl(double t)
{
	t = fmod(t, 0.8);
	if (t < 0.2)
		return 1500 * t;
	if (t < 0.5)
		return 300 - 350 / 0.3 * (t - 0.2);
	return -50 + 50 / 0.3 * (t - 0.5);
}

/* Periodic piecewise-linear dp: 5 until 0.4, -95 from 0.5 to 0.75. */
static double
dp_pl(double t)
{
	t = fmod(t, 0.8);
	if (t < 0.4)
		return 5;
	if (t < 0.5)
		return 5 - 1000 * (t - 0.4);
	if (t < 0.75)
		return -95;
	return -95 + 2000 * (t - 0.75);
}

/* Writes n rows of (t, dp, q) at step dt to a temporary file. */
static char *
series_file(long n, double dt, double (*dp)(double), double (*q)(double))
{
	static char path[64];
	FILE *f;
	long i;
	int fd;

	strcpy(path, "/tmp/test_flux_XXXXXX");
	if ((fd = mkstemp(path)) < 0 || !(f = fdopen(fd, "w")))
		return NULL;
	fprintf(f, "# t[s] dp[mmHg] Q[ml/s]\n");
	for (i = 0; i < n; i++)
		fprintf(f, "%.17g %.17g %.17g\n", i * dt, dp(i * dt), q(i * dt));
	fclose(f);
	return path;
}

static void
test_piecewise_linear(void)
{
	/* Zeros of Q at 0.2 + 0.3 (300/350); dp < 0 on (0.405, 0.7975). */
	double z = 0.2 + 0.3 * 300 / 350.0, pos = 30 + 300 * (z - 0.2) / 2;
	double neg = -50 * (0.5 - z) / 2 - 7.5, sys = (q_pl(0.405) - 50) / 2 * 0.095 +
	                                              (-50 + q_pl(0.7975)) / 2 * 0.2975;
	mv_flux_samples s;
	mv_flux_beat *b, sum;
	char *path = series_file(185, 0.01, dp_pl, q_pl);   /* 0 .. 1.84 s: 2.3 beats */
	long nb, used;
	mv_err e = {""};

	if (!path || mv_flux_read(&s, path, &e) || mv_flux_beats(&s, 0.8, &b, &nb, &e)) {
		CHECK(0, "piecewise-linear series: %s", e.msg);
		return;
	}
	remove(path);
	CHECK(nb == 3 && b[0].complete && b[1].complete && !b[2].complete, "2 whole beats and a partial one");
	CHECK_NEAR(b[1].total, 60, 1e-10, "beat 2 total (ml)");
	CHECK_NEAR(b[1].positive, pos, 1e-10, "beat 2 positive (ml)");
	CHECK_NEAR(b[1].negative, neg, 1e-10, "beat 2 negative (ml)");
	CHECK_NEAR(b[1].systolic, sys, 1e-10, "beat 2 systolic (ml)");
	CHECK_NEAR(b[1].forward_time, z, 1e-10, "beat 2 time with Q > 0 (s)");
	CHECK_NEAR(b[1].qmax, 300, 1e-10, "beat 2 Q_max");
	CHECK_NEAR(mv_flux_mean_lpm(&b[1]), 60 / 0.8 * 0.06, 1e-10, "beat 2 mean flow (L/min)");
	CHECK_NEAR(b[2].t1, 1.84, 1e-12, "partial beat ends with the series");
	CHECK_NEAR(b[2].total, 30 + (300 + q_pl(1.84)) / 2 * 0.04, 1e-9, "partial beat total");
	mv_flux_summary(b, nb, 1, &sum, &used);
	CHECK(used == 1, "summary skips the first and the partial (%ld)", used);
	CHECK_NEAR(sum.total, 60, 1e-10, "summary total per beat");
	CHECK_NEAR(mv_flux_forward_mean(&sum), pos / z, 1e-9, "summary mean forward flow");
	mv_flux_summary(b + 1, 2, 1, &sum, &used);   /* beat 2 and the partial one */
	CHECK(used == 0 && sum.total == 0 && isnan(sum.qmax),
	      "one beat and a partial one, skipping the first: nothing to average (%ld)", used);
	mv_flux_summary(b + 2, 1, 0, &sum, &used);
	CHECK(used == 0, "a partial beat alone: nothing to average (%ld)", used);
	free(b);
	mv_flux_free(&s);
}

/* A series shorter than a beat is one partial beat, its volumes the
 * series': 0 .. 0.3 s of the piecewise-linear flow. */
static void
test_partial_only(void)
{
	mv_flux_samples s;
	mv_flux_beat *b, sum;
	char *path = series_file(31, 0.01, dp_pl, q_pl);
	long nb = 0, used = 1;
	mv_err e = {""};

	if (!path || mv_flux_read(&s, path, &e) || mv_flux_beats(&s, 0.8, &b, &nb, &e)) {
		CHECK(0, "a partial series: %s", e.msg);
		return;
	}
	remove(path);
	CHECK(nb == 1 && !b[0].complete, "0.3 s of a 0.8 s beat: one partial beat (%ld)", nb);
	CHECK_NEAR(b[0].t0, 0, 1e-15, "its span starts with the series");
	CHECK_NEAR(b[0].t1, 0.3, 1e-12, "and ends with it");
	CHECK_NEAR(b[0].qmax, 300, 1e-10, "its Qmax");
	CHECK_NEAR(b[0].positive, 30 + (300 + q_pl(0.3)) / 2 * 0.1, 1e-9, "its forward volume");
	mv_flux_summary(b, nb, 0, &sum, &used);
	CHECK(used == 0, "no complete beat to average (%ld)", used);
	free(b);
	mv_flux_free(&s);
}

static double
q_sin(double t)
{
	return 100 * sin(2 * M_PI * t / 0.8) + 50;
}

static double
dp_cos(double t)
{
	return cos(2 * M_PI * t / 0.8);
}

static void
test_sinusoid(void)
{
	/* Q < 0 for phase in (7 pi/6, 11 pi/6); dp < 0 for phase in (pi/2, 3 pi/2). */
	double k = 0.8 / (2 * M_PI), neg = k * (-100 * sqrt(3) + 50 * 2 * M_PI / 3);
	double sys = k * (100 * (cos(M_PI / 2) - cos(3 * M_PI / 2)) + 50 * M_PI);
	mv_flux_samples s;
	mv_flux_beat *b;
	char *path = series_file(16001, 1e-4, dp_cos, q_sin);
	long nb;
	mv_err e = {""};

	if (!path || mv_flux_read(&s, path, &e) || mv_flux_beats(&s, 0.8, &b, &nb, &e)) {
		CHECK(0, "sinusoid: %s", e.msg);
		return;
	}
	remove(path);
	CHECK(nb == 2 && b[1].complete, "two beats");
	CHECK_NEAR(b[0].total, 40, 1e-9, "total: trapezoid exact over a period");
	CHECK_REL(b[0].negative, neg, 1e-6, "negative part (O(dt^2) at the zeros)");
	CHECK_REL(b[1].positive, 40 - neg, 1e-6, "positive part");
	CHECK_REL(b[0].systolic, sys, 1e-6, "systolic (dp < 0)");
	CHECK_REL(b[0].forward_time, 0.8 * 2 / 3, 1e-7, "forward time 2/3 of the beat");
	CHECK_REL(b[0].qmax, 150, 1e-7, "Q_max");
	free(b);
	mv_flux_free(&s);
}

/* Slices of 0.15 s of the sinusoid (the sixth [0.75, 0.8]), against
 * k 100 (cos wa - cos wb) + 50 (b - a); samples every 3 ms, so no slice
 * boundary falls on a sample. */
/* The sum of n values. */
static double
row_sum(const double *v, long n)
{
	double sum = 0;

	for (long j = 0; j < n; j++)
		sum += v[j];
	return sum;
}

static void
test_slices(void)
{
	double k = 0.8 / (2 * M_PI), w = 2 * M_PI / 0.8, *v = NULL;
	mv_flux_samples s;
	mv_flux_beat *b;
	char *path = series_file(801, 0.003, dp_cos, q_sin);   /* 0 .. 2.4 s: 3 beats */
	long nb, ns = 0, j;
	mv_err e = {""};

	if (!path || mv_flux_read(&s, path, &e) || mv_flux_beats(&s, 0.8, &b, &nb, &e)) {
		CHECK(0, "slices: %s", e.msg);
		return;
	}
	remove(path);
	CHECK(!mv_flux_slices(&s, b, nb, 1, 0.8, 0.15, &v, &ns, &e) && ns == 6, "6 slices of 0.15 s (%s)", e.msg);
	for (j = 0; v && j < ns; j++) {
		double a = 0.15 * (double)j, c = fmin(a + 0.15, 0.8);
		double exact = k * 100 * (cos(w * a) - cos(w * c)) + 50 * (c - a);

		/* the trapezoid's error: h^2/12 |Q''| per unit time, about 1.6e-3 ml a slice */
		CHECK(fabs(v[1 * ns + j] - exact) < 2e-3, "beat 2, slice %ld: %.6f ml, exact %.6f", j + 1,
		      v[1 * ns + j], exact);
		CHECK(fabs(v[nb * ns + j] - (v[1 * ns + j] + v[2 * ns + j]) / 2) < 1e-12,
		      "summary slice %ld: the mean of beats 2 and 3", j + 1);
	}
	if (v)
		CHECK_NEAR(row_sum(v, ns), b[0].total, 1e-10, "beat 1's slices add up to its total");
	free(v);
	v = NULL;
	CHECK(mv_flux_slices(&s, b, nb, 0, 0.8, 0.9, &v, &ns, &e) && strstr(e.msg, "at most the period"),
	      "a slice wider than the period is refused (%s)", e.msg);
	v = NULL;
	CHECK(!mv_flux_slices(&s, b, 1, 1, 0.8, 0.1, &v, &ns, &e) && ns == 8 && isnan(v[ns]),
	      "no beat to average: a mean of nan (%s)", e.msg);
	if (v)
		CHECK_NEAR(row_sum(v, ns), b[0].total, 1e-10, "... and beat 1's slices, adding up to its total");
	free(v);
	free(b);
	mv_flux_free(&s);
}

static void
test_reynolds(void)
{
	mv_flux_ring g;
	mv_ring_opts o;

	mv_ring_defaults(&o);
	mv_flux_ring_paper(o.radius, o.dip, &g);
	g.rho = 1;
	g.mu = 0.04;
	CHECK_NEAR(g.area, 10.99, 0.005, "paper's ring area (cm^2)");
	CHECK_NEAR(g.rbar, 1.78, 0.005, "paper's mean radius (cm)");
	CHECK_NEAR(mv_flux_reynolds(&g, 334.5), 2706, 0.5, "paper's Re_max");
	CHECK_NEAR(mv_flux_reynolds(&g, 122.2), 988, 1, "paper's Re_avg");
	g.area = 10.99;
	g.rbar = 1.78;
	CHECK_REL(mv_flux_reynolds(&g, 334.5), 2706, 2e-3, "Re_max with the rounded A, rbar");
	mv_flux_ring_exact(&o, &g);
	CHECK_NEAR(g.area, 10.2575, 1e-4, "continuous ring area (mv-model(7) section 1)");
	CHECK_NEAR(g.rbar, 1.8733, 1e-4, "continuous ring mean distance (mv-model(7) section 1)");
}

static void
test_ring_stream(void)
{
	mv_ring_opts o;
	mv_stream *s;
	mv_flux_ring g, ex;
	mv_err e = {""};

	mv_ring_defaults(&o);
	o.N = 256;
	mv_flux_ring_exact(&o, &ex);
	if (mv_ring_build(&o, &s, &e) || mv_flux_ring_stream(s, &g, &e)) {
		CHECK(0, "ring stream: %s", e.msg);
		return;
	}
	CHECK_REL(g.area, ex.area, 2e-3, "polygon area of 256 points ~ continuous area");
	CHECK_NEAR(g.rbar, 1.8706, 2e-4, "mean distance by arc length (1.8706 cm)");
	mv_stream_free(s);
}

/* Reads text as a flow series into s; returns the status, message in e. */
static int
read_series(const char *text, mv_flux_samples *s, mv_err *e)
{
	char path[] = "/tmp/test_flux_XXXXXX";
	int rc;

	if (t_tmpfile(path, text))
		return -1;
	rc = mv_flux_read(s, path, e);
	remove(path);
	return rc;
}

/* The status of reading text, message in e. */
static int
read_text(const char *text, mv_err *e)
{
	mv_flux_samples s;
	int rc = read_series(text, &s, e);

	if (!rc)
		mv_flux_free(&s);
	return rc;
}

static void
test_columns_by_name(void)
{
	mv_flux_samples s;
	mv_err e = {""};

	if (read_series("# mv-ibsim --scene chamber\n# step Q ke t dp\n# a = 1 comment\n"
	                "0 2 9 0 1\n25 3 9 0.1 -4 # trailing\n\n50 5 9 0.2 6\n", &s, &e)) {
		CHECK(0, "series of named columns: %s", e.msg);
		return;
	}
	CHECK(s.n == 3, "three rows (%ld)", s.n);
	CHECK(s.t[1] == 0.1 && s.dp[1] == -4 && s.q[1] == 3, "t, dp, Q by name: %g %g %g", s.t[1], s.dp[1],
	      s.q[1]);
	CHECK(s.t[2] == 0.2 && s.dp[2] == 6 && s.q[2] == 5, "last row: %g %g %g", s.t[2], s.dp[2], s.q[2]);
	mv_flux_free(&s);
	CHECK(read_text("# t[s] dp[mmHg] Q[cm^3/s]\n0 1 2\n0.1 1 2\n", &e) == 0, "units in brackets: %s", e.msg);
}

static void
test_bad_input(void)
{
	mv_err e = {""};

	CHECK(read_text("# t dp Q\n0 1 2\n0.2 1 2\n0.1 1 2\n", &e) == 1 && strstr(e.msg, ":4: time 0.1"),
	      "non-monotone time: %s", e.msg);
	CHECK(read_text("# t dp Q\n0 1 2\n0.1 1 2\n0.1 1 2\n", &e) == 1 && strstr(e.msg, "must increase"),
	      "repeated time: %s", e.msg);
	CHECK(read_text("# t dp Q\n0 1 2\n0.1 1\n", &e) == 1 &&
	      strstr(e.msg, ":3: expected 3 columns as the header of line 1 names (t dp Q), got 2"),
	      "short row: %s", e.msg);
	CHECK(read_text("# t dp Q\n0 1 2\n0.1 1 2 99\n", &e) == 1 && strstr(e.msg, ":3: expected 3 columns"),
	      "long row: %s", e.msg);
	CHECK(read_text("# t dp Q\n0 1 2\n0.1 nan 2\n", &e) == 1 &&
	      strstr(e.msg, ":3: column 2 (dp): expected a finite number, got 'nan'"), "NaN: %s", e.msg);
	CHECK(read_text("0 1 2\n0.1 1 2\n", &e) == 1 &&
	      strstr(e.msg, ":1: no header names the columns: expected a line '# t dp Q'"), "no header: %s", e.msg);
	CHECK(read_text("# t dp Q\n# step t ke umax\n0 0 1 2\n1 0.1 1 2\n", &e) == 1 &&
	      strstr(e.msg, ":2: header names no column 'dp' or 'Q' (columns: step t ke umax)"),
	      "the last line of names is the header: %s", e.msg);
	CHECK(read_text("# t dp dp Q\n0 1 1 2\n0.1 1 1 2\n", &e) == 1 && strstr(e.msg, "'dp' twice"),
	      "dp twice: %s", e.msg);
	CHECK(read_text("# t[ms] dp Q\n0 1 2\n0.1 1 2\n", &e) == 1 && strstr(e.msg, "'t[ms]': t is read in s"),
	      "t in ms: %s", e.msg);
	CHECK(read_text("# t dp Q\n0 1 2\n", &e) == 1 && strstr(e.msg, "at least two"), "one row: %s", e.msg);
}

/* Q from +1e308 to -1e308 (and dp likewise): the integrals near DBL_MAX
 * are right, not lost to an overflowing difference. */
static void
test_huge(void)
{
	mv_flux_samples s;
	mv_flux_beat *b;
	long nb;
	mv_err e = {""};

	if (read_series("# t dp Q\n0 1e308 1e308\n2 -1e308 -1e308\n", &s, &e) ||
	    mv_flux_beats(&s, 1, &b, &nb, &e)) {
		CHECK(0, "huge series: %s", e.msg);
		return;
	}
	CHECK(nb == 2, "two beats of 1 s (%ld)", nb);
	CHECK_REL(b[0].positive, 5e307, 1e-12, "beat 1: Q 1e308 -> 0, positive");
	CHECK_REL(b[0].total, 5e307, 1e-12, "beat 1 total");
	CHECK_REL(b[1].negative, -5e307, 1e-12, "beat 2: Q 0 -> -1e308, negative");
	CHECK_REL(b[1].systolic, -5e307, 1e-12, "beat 2: all systolic");
	CHECK_NEAR(b[0].systolic, 0, 0, "beat 1: dp > 0 all through");
	free(b);
	mv_flux_free(&s);
	if (read_series("# t dp Q\n0 1e308 1e308\n1 -1e308 -1e308\n", &s, &e) ||
	    mv_flux_beats(&s, 1, &b, &nb, &e)) {
		CHECK(0, "huge series: %s", e.msg);
		return;
	}
	CHECK_REL(b[0].positive, 2.5e307, 1e-12, "one piece through zero: positive");
	CHECK_REL(b[0].negative, -2.5e307, 1e-12, "negative");
	CHECK_NEAR(b[0].forward_time, 0.5, 1e-15, "forward half the time");
	CHECK_REL(b[0].systolic, -2.5e307, 1e-12, "systolic: the second half");
	free(b);
	mv_flux_free(&s);
}

static double
q_tone(double t)
{
	return 3 * sin(2 * M_PI * 200 * t) + 7;
}

static double
dp_half(double t)
{
	return 0.05 - t;
}

static void
test_sound(void)
{
	mv_flux_samples s;
	char *path = series_file(1001, 1e-4, dp_half, q_tone);
	double *x = NULL, err = 0, zero = 0;
	long n = 0, k;
	mv_err e = {""};

	if (!path || mv_flux_read(&s, path, &e) || mv_flux_sound(&s, 44100, &x, &n, &e)) {
		CHECK(0, "sound: %s", e.msg);
		return;
	}
	remove(path);
	CHECK(n == 4411, "0.1 s at 44.1 kHz: %ld samples", n);
	for (k = 0; k < n; k++) {
		double t = k / 44100.0;
		if (t <= 0.05)
			zero = fmax(zero, fabs(x[k]));
		else if (t < 0.0999)
			err = fmax(err, fabs(x[k] * 10 - q_tone(t)));
	}
	CHECK(zero == 0, "silent while dp >= 0");
	CHECK(err < 1e-3, "systolic flow / peak (10 ml/s), spline error %.3g", err);
	free(x);
	mv_flux_free(&s);
}

int
main(void)
{
	test_piecewise_linear();
	test_partial_only();
	test_sinusoid();
	test_slices();
	test_reynolds();
	test_ring_stream();
	test_columns_by_name();
	test_bad_input();
	test_huge();
	test_sound();
	return t_done();
}
