/* mv-pressure: the driving pressures of a scenario as a table or as the
 * Fourier series of P = p_atrial - p_ventricular (see mv-pressure(1)). */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mv.h"

static const char purpose[] = "smoothed driving pressures and their Fourier series";

typedef struct {
	const char *scenario, *points;
	mv_pressure_opts p;
	double dt, beats;
	int coefficients, exact;
} opts;

static void
usage(void)
{
	printf("usage: %s [--scenario name | --points file] [options]\n"
	       "%s: %s.\n"
	       "  -s, --scenario NAME   normal (default), low, high, no-atrial-systole\n"
	       "  -p, --points FILE     pressure points of your own (format: mv-pressure(1))\n"
	       "      --smooth TAU      half-width of the cos^2 bump, s (0.05; 0: none)\n"
	       "  -n, --harmonics N     harmonics of the series (600)\n"
	       "      --samples M       FFT samples per period (65536)\n"
	       "  -c, --coefficients    write the series of dp: T, a0, then a_j b_j\n"
	       "      --dt DT           table step, s (0.001)\n"
	       "      --beats B         table length in periods (1)\n"
	       "      --exact           tabulate the smoothed waveform, not its series\n"
	       "  -h, --help            this help;  -V, --version  version\n"
	       "Writes '# t[s] p_atrial[mmHg] p_ventricular[mmHg] dp[mmHg]' rows.  See mv-pressure(1).\n",
	       mv_cli_name(), mv_cli_name(), purpose);
}

/* Parses the options into o; returns -1 to go on, else the exit status. */
static int
parse(int argc, char **argv, opts *o)
{
	static const struct option longopts[] = {
		{"scenario", required_argument, NULL, 's'}, {"points", required_argument, NULL, 'p'},
		{"smooth", required_argument, NULL, 't'},   {"harmonics", required_argument, NULL, 'n'},
		{"samples", required_argument, NULL, 'm'},  {"coefficients", no_argument, NULL, 'c'},
		{"dt", required_argument, NULL, 'd'},       {"beats", required_argument, NULL, 'b'},
		{"exact", no_argument, NULL, 'x'},          {"help", no_argument, NULL, 'h'},
		{"version", no_argument, NULL, 'V'},        {NULL, 0, NULL, 0}};
	long v;
	int c, status;

	while ((c = getopt_long(argc, argv, "s:p:n:chV", longopts, NULL)) != -1) {
		switch (c) {
		case 's': o->scenario = optarg; break;
		case 'p': o->points = optarg; break;
		case 't':
			if (mv_opt_double(optarg, &o->p.tau) || o->p.tau < 0)
				mv_cli_opterr("--smooth %s: expected a half-width >= 0 (s)", optarg);
			break;
		case 'n':
			if (!mv_cli_opt_long("harmonics", optarg, 0, 1000000, &v))
				o->p.harmonics = (int)v;
			break;
		case 'm':
			mv_cli_opt_long("samples", optarg, 4, 1L << 26, &o->p.samples);
			break;
		case 'c': o->coefficients = 1; break;
		case 'd':
			if (mv_opt_double(optarg, &o->dt) || !(o->dt > 0))
				mv_cli_opterr("--dt %s: expected a step > 0 (s)", optarg);
			break;
		case 'b':
			if (mv_opt_double(optarg, &o->beats) || !(o->beats > 0))
				mv_cli_opterr("--beats %s: expected a number of periods > 0", optarg);
			break;
		case 'x': o->exact = 1; break;
		default:
			if (mv_cli_standard(c, usage, &status))
				return status;
		}
	}
	if (o->scenario && o->points)
		mv_cli_opterr("--scenario and --points exclude each other");
	if (o->coefficients && o->exact)
		mv_cli_opterr("--coefficients and --exact exclude each other");
	mv_cli_operand(argc, argv, 0);
	return mv_cli_opterrs() ? mv_cli_usage_status() : -1;
}

/* The table rows t = k dt, k = 0..K, over the requested beats. */
static int
write_table(const opts *o, const mv_pressure_points *w, const mv_pressure_harmonics *pa,
            const mv_pressure_harmonics *pv)
{
	double steps = o->beats * w->period / o->dt;
	long k, K = (long)floor(steps * (1 + 1e-12));

	if (steps > 1e8)
		return mv_cli_fail("%.3g rows: more than 1e8 (raise --dt or lower --beats)", steps);
	printf("# %s\n# t[s] p_atrial[mmHg] p_ventricular[mmHg] dp[mmHg]\n", mv_cli_cmdline());
	for (k = 0; k <= K; k++) {
		double t = (double)k * o->dt, a, v;

		if (o->exact) {
			a = mv_pressure_smooth(&w->atrial, w->period, o->p.tau, t);
			v = mv_pressure_smooth(&w->ventricular, w->period, o->p.tau, t);
		} else {
			a = mv_pressure_eval(pa, t, NULL);
			v = mv_pressure_eval(pv, t, NULL);
		}
		printf("%.10g %.10g %.10g %.10g\n", t, a, v, a - v);
	}
	return 0;
}

int
main(int argc, char **argv)
{
	opts o = {NULL, NULL, {0, 0, 0}, 1e-3, 1, 0, 0};
	mv_pressure_points w;
	mv_pressure_harmonics dp = {0}, pa = {0}, pv = {0};
	mv_err e;
	int rc;

	mv_cli_init(argc, argv);
	mv_pressure_defaults(&o.p);
	if ((rc = parse(argc, argv, &o)) >= 0)
		return rc;
	if (o.points ? mv_pressure_read(&w, o.points, &e)
	             : mv_pressure_scenario(&w, o.scenario ? o.scenario : "normal", &e))
		return mv_cli_fail("%s", e.msg);
	if (!o.exact && mv_pressure_drive(&w, &o.p, &dp, &pa, &pv, &e))
		return mv_cli_fail("%s", e.msg);
	if (o.exact && o.p.tau > w.period / 2)
		return mv_cli_fail("--smooth %g: expected at most period/2 = %g s", o.p.tau, w.period / 2);
	if (o.coefficients) {
		printf("# %s\n", mv_cli_cmdline());
		rc = mv_pressure_harmonics_write(&dp, stdout, &e) ? mv_cli_fail("%s", e.msg) : 0;
	} else {
		rc = write_table(&o, &w, &pa, &pv);
	}
	mv_pressure_harmonics_free(&dp);
	mv_pressure_harmonics_free(&pa);
	mv_pressure_harmonics_free(&pv);
	return rc ? rc : mv_cli_close_stdout();
}
