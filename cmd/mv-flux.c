/* mv-flux: the paper's flow table and Reynolds numbers from a flow series,
 * with the S1 sound and a plot on request (see mv-flux(1)). */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>

#include "mv.h"

static const char purpose[] = "flow table, Reynolds numbers and S1 sound from a flow series";

typedef struct {
	double period, area, rbar, rho, mu;
	const char *ring, *wav, *plot;
	int skip_first, paper;
} opts;

static void
usage(void)
{
	printf("usage: %s [options] [flow.txt]\n"
	       "%s: %s.\n"
	       "      --period T       beat length, s (0.8)\n"
	       "      --skip-first     leave the first beat out of the summary\n"
	       "      --ring FILE      ring stream giving the area and mean radius\n"
	       "      --paper-ring     the paper's area and mean radius formulas\n"
	       "      --area A         ring area, cm^2\n"
	       "      --mean-radius R  mean distance of the ring to its centre, cm\n"
	       "      --rho RHO        density, g/cm^3 (1)\n"
	       "      --mu MU          viscosity, Poise (0.04)\n"
	       "      --wav FILE       the S1 sound: systolic flow, 44.1 kHz 16-bit WAV\n"
	       "      --plot FILE      flow and cumulative flow, PNG (gnuplot)\n"
	       "  -h, --help           this help;  -V, --version  version\n"
	       "Reads rows 't[s] dp[mmHg] Q[ml/s]' from the file operand or stdin.  See mv-flux(1).\n",
	       mv_cli_name(), mv_cli_name(), purpose);
}

/* A positive number option, or an option error. */
static void
positive(const char *name, const char *arg, double *v, const char *unit)
{
	if (mv_opt_double(arg, v) || !(*v > 0))
		mv_cli_opterr("--%s %s: expected a number > 0 (%s)", name, arg, unit);
}

/* Parses the options into o; returns -1 to go on, else the exit status. */
static int
parse(int argc, char **argv, opts *o)
{
	static const struct option longopts[] = {
		{"period", required_argument, NULL, 'T'},      {"skip-first", no_argument, NULL, 's'},
		{"ring", required_argument, NULL, 'r'},        {"paper-ring", no_argument, NULL, 'P'},
		{"area", required_argument, NULL, 'A'},        {"mean-radius", required_argument, NULL, 'R'},
		{"rho", required_argument, NULL, 'd'},         {"mu", required_argument, NULL, 'm'},
		{"wav", required_argument, NULL, 'w'},         {"plot", required_argument, NULL, 'p'},
		{"help", no_argument, NULL, 'h'},              {"version", no_argument, NULL, 'V'},
		{NULL, 0, NULL, 0}};
	int c;

	while ((c = getopt_long(argc, argv, "hV", longopts, NULL)) != -1) {
		switch (c) {
		case 'T': positive("period", optarg, &o->period, "s"); break;
		case 's': o->skip_first = 1; break;
		case 'r': o->ring = optarg; break;
		case 'P': o->paper = 1; break;
		case 'A': positive("area", optarg, &o->area, "cm^2"); break;
		case 'R': positive("mean-radius", optarg, &o->rbar, "cm"); break;
		case 'd': positive("rho", optarg, &o->rho, "g/cm^3"); break;
		case 'm': positive("mu", optarg, &o->mu, "Poise"); break;
		case 'w': o->wav = optarg; break;
		case 'p': o->plot = optarg; break;
		case 'h': usage(); return 0;
		case 'V': return mv_cli_version();
		default: mv_cli_opterr("bad option");
		}
	}
	if (argc - optind > 1)
		mv_cli_opterr("at most one input file");
	return mv_cli_opterrs() ? mv_cli_usage_status() : -1;
}

/* The ring geometry: default ring, a ring stream or the paper's formulas
 * (of that ring's radius and dip), then --area and --mean-radius. */
static int
geometry(const opts *o, mv_flux_ring *g, mv_err *e)
{
	mv_ring_opts ro;
	mv_stream *s = NULL;
	int rc = 0;

	mv_ring_defaults(&ro);
	if (o->ring && mv_stream_read_path(&s, o->ring, e))
		return 1;
	if (s && o->paper)
		rc = mv_meta_double(s, "radius", &ro.radius, e) || mv_meta_double(s, "dip", &ro.dip, e);
	else if (s)
		rc = mv_flux_ring_stream(s, g, e);
	mv_stream_free(s);
	if (rc)
		return mv_err_prefix(e, "%s", o->ring);
	if (o->paper)
		mv_flux_ring_paper(ro.radius, ro.dip, g);
	else if (!o->ring)
		mv_flux_ring_exact(&ro, g);
	if (o->area > 0)
		g->area = o->area;
	if (o->rbar > 0)
		g->rbar = o->rbar;
	g->rho = o->rho;
	g->mu = o->mu;
	return 0;
}

static void
row(const char *label, const mv_flux_beat *b, const mv_flux_ring *g)
{
	double qf = mv_flux_forward_mean(b);

	printf("%s %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g %.10g\n", label, b->t0,
	       b->t1, b->total, b->positive, b->negative, b->systolic, mv_flux_mean_lpm(b), b->qmax, qf,
	       mv_flux_reynolds(g, b->qmax), mv_flux_reynolds(g, qf));
}

static void
table(const opts *o, const mv_flux_beat *b, long nb, const mv_flux_beat *sum, long used,
      const mv_flux_ring *g)
{
	long k;

	printf("# %s\n# period %g s; ring area %.6g cm^2, mean radius %.6g cm; rho %g g/cm^3, mu %g P\n"
	       "# beat t0[s] t1[s] total[ml] positive[ml] negative[ml] systolic[ml] mean[L/min]"
	       " Qmax[ml/s] Qfwd[ml/s] Re_max Re_avg\n",
	       mv_cli_cmdline(), o->period, g->area, g->rbar, g->rho, g->mu);
	for (k = 0; k < nb; k++) {
		char label[32];

		if (!b[k].complete)
			printf("# partial beat: %.6g s of %g, left out of the summary\n", b[k].duration, o->period);
		snprintf(label, sizeof label, "%ld", k + 1);
		row(label, &b[k], g);
	}
	printf("# summary: mean per beat over %ld complete beat%s%s; Qmax the largest\n", used,
	       used == 1 ? "" : "s", o->skip_first ? " after the first" : "");
	row("all", sum, g);
}

/* The side outputs: sound and plot. */
static int
extras(const opts *o, const mv_flux_series *s, mv_err *e)
{
	double *x;
	long n;
	int rc;

	if (o->wav) {
		if (mv_flux_sound(s, 44100, &x, &n, e))
			return 1;
		rc = mv_wav_write(o->wav, x, n, 44100, e);
		free(x);
		if (rc)
			return 1;
	}
	return o->plot ? mv_flux_plot(s, o->plot, e) : 0;
}

int
main(int argc, char **argv)
{
	opts o = {0.8, 0, 0, 1, 0.04, NULL, NULL, NULL, 0, 0};
	mv_flux_series s;
	mv_flux_beat *b = NULL, sum;
	mv_flux_ring g;
	mv_err e;
	long nb, used;
	int rc;

	mv_cli_init(argc, argv);
	if ((rc = parse(argc, argv, &o)) >= 0)
		return rc;
	if (geometry(&o, &g, &e) || mv_flux_read(&s, optind < argc ? argv[optind] : NULL, &e))
		return mv_cli_fail("%s", e.msg);
	rc = mv_flux_beats(&s, o.period, &b, &nb, &e) ||
	     mv_flux_summary(b, nb, o.skip_first, &sum, &used, &e) || extras(&o, &s, &e);
	if (!rc)
		table(&o, b, nb, &sum, used, &g);
	free(b);
	mv_flux_free(&s);
	if (rc)
		return mv_cli_fail("%s", e.msg);
	return mv_cli_close_stdout();
}
