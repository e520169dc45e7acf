/* mv-flux: the paper's flow table and Reynolds numbers from a flow series,
 * with the S1 sound and a plot on request (see mv-flux(1)). */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "mv.h"

static const char purpose[] = "flow table, Reynolds numbers and S1 sound from a flow series";

typedef struct {
	double period, area, rbar, rho, mu, slice;
	const char *ring, *wav, *plot;
	int skip_first, paper;
	const char *input;
} opts;

static void
usage(void)
{
	printf("usage: %s [options] [flow.txt]\n"
	       "%s: %s.\n"
	       "      --period T       beat length, s (0.8)\n"
	       "      --skip-first     leave the first beat out of the summary\n"
	       "      --slices W       instead of the table, the volume in each W s of every beat\n"
	       "      --ring FILE      ring stream giving the area and mean radius\n"
	       "      --paper-ring     the paper's area and mean radius formulas\n"
	       "      --area A         ring area, cm^2\n"
	       "      --mean-radius R  mean distance of the ring to its centre, cm\n"
	       "      --rho RHO        density, g/cm^3 (1)\n"
	       "      --mu MU          viscosity, Poise (0.04)\n"
	       "      --wav FILE       the S1 sound: systolic flow, 44.1 kHz 16-bit WAV\n"
	       "      --plot FILE      flow and cumulative flow, PNG (gnuplot)\n"
	       "  -h, --help           this help;  -V, --version  version\n"
	       "Reads the file operand or stdin: a header line '# t dp Q' names the columns\n"
	       "(t in s, dp in mmHg, Q in ml/s; in any order among others), then rows.\n"
	       "See mv-flux(1).\n",
	       mv_cli_name(), mv_cli_name(), purpose);
}

/* Parses the options into o; returns -1 to go on, else the exit status. */
static int
parse(int argc, char **argv, opts *o)
{
	static const struct option longopts[] = {
		{"period", required_argument, NULL, 'T'},      {"skip-first", no_argument, NULL, 's'},
		{"slices", required_argument, NULL, 'W'},
		{"ring", required_argument, NULL, 'r'},        {"paper-ring", no_argument, NULL, 'P'},
		{"area", required_argument, NULL, 'A'},        {"mean-radius", required_argument, NULL, 'R'},
		{"rho", required_argument, NULL, 'd'},         {"mu", required_argument, NULL, 'm'},
		{"wav", required_argument, NULL, 'w'},         {"plot", required_argument, NULL, 'p'},
		{"help", no_argument, NULL, 'h'},              {"version", no_argument, NULL, 'V'},
		{NULL, 0, NULL, 0}};
	int c, status;

	while ((c = getopt_long(argc, argv, "hV", longopts, NULL)) != -1) {
		switch (c) {
		case 'T': mv_cli_opt_positive("period", optarg, "s", &o->period); break;
		case 's': o->skip_first = 1; break;
		case 'W': mv_cli_opt_positive("slices", optarg, "s", &o->slice); break;
		case 'r': o->ring = optarg; break;
		case 'P': o->paper = 1; break;
		case 'A': mv_cli_opt_positive("area", optarg, "cm^2", &o->area); break;
		case 'R': mv_cli_opt_positive("mean-radius", optarg, "cm", &o->rbar); break;
		case 'd': mv_cli_opt_positive("rho", optarg, "g/cm^3", &o->rho); break;
		case 'm': mv_cli_opt_positive("mu", optarg, "Poise", &o->mu); break;
		case 'w': o->wav = optarg; break;
		case 'p': o->plot = optarg; break;
		default:
			if (mv_cli_standard(c, usage, &status))
				return status;
		}
	}
	o->input = mv_cli_operand(argc, argv, 1);
	if (o->plot && strpbrk(o->plot, "\"\\\n"))    /* it goes into a gnuplot string */
		mv_cli_opterr("--plot %s: the name holds a quote, backslash or newline", o->plot);
	if (o->slice > 0 && o->period > 0 && o->slice > o->period)   /* both given and valid */
		mv_cli_opterr("--slices %g: expected at most the period %g s", o->slice, o->period);
	else if (o->slice > 0 && !(o->period / o->slice <= MV_FLUX_MAXSLICES))
		mv_cli_opterr("--slices %g: %.3g slices a beat of %g s, at most %d", o->slice,
		              o->period / o->slice, o->period, MV_FLUX_MAXSLICES);
	if (o->wav && o->plot && !strcmp(o->wav, o->plot))
		mv_cli_opterr("--wav and --plot name the same file %s", o->wav);
	return mv_cli_opterrs() ? mv_cli_usage_status() : -1;
}

/* A side output (--wav, --plot) is made under a temporary name beside
 * the one asked for and renamed into place when all went well: a kill or
 * a full disk never leaves a truncated file under that name.  Making the
 * temporary file first also checks, before any work, that its directory
 * exists and takes files. */
typedef struct {
	const char *opt;   /* the option */
	mv_afile a;        /* a.tmp: the temporary file, written by name */
} side_file;

static int
side_open(side_file *f, const char *opt, const char *path, mv_err *e)
{
	struct stat st;

	f->opt = opt;
	f->a.path = path;
	f->a.tmp[0] = 0;
	f->a.f = NULL;
	if (!path)
		return 0;
	if (!stat(path, &st) && S_ISDIR(st.st_mode))
		return mv_err_set(e, "--%s %s: is a directory", opt, path);
	if (mv_afile_open(&f->a, path, e))
		return mv_err_prefix(e, "--%s %s", opt, path);
	fclose(f->a.f);   /* its writers (the WAV writer, gnuplot) open it by name */
	f->a.f = NULL;
	return 0;
}

static int
side_commit(side_file *f, mv_err *e)
{
	return mv_afile_commit(&f->a, 0, e) ? mv_err_prefix(e, "--%s", f->opt) : 0;
}

/* A degenerate ring (collinear vertices, radius 0) has no Reynolds number. */
static int
ring_usable(const opts *o, const mv_flux_ring *g, mv_err *e)
{
	if (isfinite(g->area) && g->area > 0 && isfinite(g->rbar) && g->rbar > 0)
		return 0;
	return mv_err_set(e, "%s: ring area %g cm^2, mean radius %g cm: expected both finite and > 0 "
	                  "(a degenerate ring has no Reynolds number)",
	                  o->ring ? o->ring : MV_REGION_RING, g->area, g->rbar);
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
	return ring_usable(o, g, e);
}

/* What the program computes before it writes anything. */
typedef struct {
	mv_flux_samples s;
	mv_flux_beat *b, sum;
	long nb, used;
	double *slices;    /* --slices: (nb + 1) x nslice volumes */
	long nslice;
	mv_flux_ring g;
} result;

enum { NCOL = 11 };
static const char *const colname[NCOL] = {
	"t0[s]", "t1[s]", "total[ml]", "positive[ml]", "negative[ml]", "systolic[ml]",
	"mean[L/min]", "Qmax[ml/s]", "Qfwd[ml/s]", "Re_max", "Re_avg"};

/* The numbers of one row of the table. */
static void
values(const mv_flux_beat *b, const mv_flux_ring *g, double v[NCOL])
{
	double qf = mv_flux_forward_mean(b);

	v[0] = b->t0;
	v[1] = b->t1;
	v[2] = b->total;
	v[3] = b->positive;
	v[4] = b->negative;
	v[5] = b->systolic;
	v[6] = mv_flux_mean_lpm(b);
	v[7] = b->qmax;
	v[8] = qf;
	v[9] = mv_flux_reynolds(g, b->qmax);
	v[10] = mv_flux_reynolds(g, qf);
}

static int
finite_row(const char *what, const mv_flux_beat *b, const mv_flux_ring *g, mv_err *e)
{
	double v[NCOL];
	int k;

	values(b, g, v);
	for (k = 0; k < NCOL; k++)
		if (!isfinite(v[k]))
			return mv_err_set(e, "%s: %s is %g, not a number the table can hold (flows too large?)",
			                  what, colname[k], v[k]);
	return 0;
}

/* Every number of the table is finite, or no table is written. */
static int
finite_table(const result *r, mv_err *e)
{
	char what[32];
	long k;

	for (k = 0; k < r->nb; k++) {
		snprintf(what, sizeof what, "beat %ld", k + 1);
		if (finite_row(what, &r->b[k], &r->g, e))
			return 1;
	}
	return r->used ? finite_row("summary", &r->sum, &r->g, e) : 0;
}

/* The summary's comment: what it averages, or why there is no row. */
static void
summary_note(const opts *o, const result *r, const char *qmax)
{
	const char *after = o->skip_first ? " after the first" : "";

	if (!r->used)
		printf("# summary: none, no complete beat%s: the rows above are all the series holds\n",
		       after);
	else
		printf("# summary: mean per beat over %ld complete beat%s%s%s\n", r->used,
		       r->used == 1 ? "" : "s", after, qmax);
}

static void
row(const char *label, const mv_flux_beat *b, const mv_flux_ring *g)
{
	double v[NCOL];
	int k;

	values(b, g, v);
	printf("%s", label);
	for (k = 0; k < NCOL; k++)
		printf(" %.10g", v[k]);
	putchar('\n');
}

static void
table(const opts *o, const result *r)
{
	const mv_flux_ring *g = &r->g;
	long k;

	printf("# %s\n# period %g s; ring area %.6g cm^2, mean radius %.6g cm; rho %g g/cm^3, mu %g P\n"
	       "# beat",
	       mv_cli_cmdline(), o->period, g->area, g->rbar, g->rho, g->mu);
	for (k = 0; k < NCOL; k++)
		printf(" %s", colname[k]);
	putchar('\n');
	for (k = 0; k < r->nb; k++) {
		char label[32];

		if (!r->b[k].complete)
			printf("# partial beat: %.6g s of %g, left out of the summary\n", r->b[k].duration,
			       o->period);
		snprintf(label, sizeof label, "%ld", k + 1);
		row(label, &r->b[k], g);
	}
	summary_note(o, r, "; Qmax the largest");
	if (r->used)
		row("all", &r->sum, g);
}

/* Every volume of the slice table is finite, or none is written. */
static int
finite_slices(const result *r, mv_err *e)
{
	long k, j;

	for (k = 0; k < r->nb + (r->used > 0); k++)
		for (j = 0; j < r->nslice; j++) {
			double v = r->slices[k * r->nslice + j];
			char what[32] = "summary";

			if (k < r->nb)
				snprintf(what, sizeof what, "beat %ld", k + 1);
			if (isinf(v) || (isnan(v) && (k == r->nb || r->b[k].complete)))
				return mv_err_set(e, "%s, slice %ld: volume %g, not a number the table can hold "
				                  "(flows too large?)", what, j + 1, v);
		}
	return 0;
}

/* --slices: a row of volumes per beat, then their mean. */
static void
slice_table(const opts *o, const result *r)
{
	long k, j;

	printf("# %s\n# period %g s; volume through the ring, ml, in slices of %g s from each beat's "
	       "start:\n#",
	       mv_cli_cmdline(), o->period, o->slice);
	for (j = 0; j < r->nslice; j++)
		printf(" v%ld [%g, %g]", j + 1, (double)j * o->slice,
		       j + 1 < r->nslice ? (double)(j + 1) * o->slice : o->period);
	printf(" s\n# beat");
	for (j = 0; j < r->nslice; j++)
		printf(" v%ld[ml]", j + 1);
	putchar('\n');
	for (k = 0; k <= r->nb; k++) {
		if (k == r->nb)
			summary_note(o, r, "");
		if (k == r->nb && !r->used)
			break;
		if (k == r->nb)
			printf("all");
		else if (!r->b[k].complete)
			printf("# partial beat: %.6g s of %g, left out of the summary (nan: a slice it does "
			       "not reach)\n%ld", r->b[k].duration, o->period, k + 1);
		else
			printf("%ld", k + 1);
		for (j = 0; j < r->nslice; j++)
			printf(" %.10g", r->slices[k * r->nslice + j]);
		putchar('\n');
	}
}

/* The S1 sound into the temporary file of --wav. */
static int
sound(const mv_flux_samples *s, const side_file *f, mv_err *e)
{
	double *x;
	long n;
	int rc;

	if (!f->a.path)
		return 0;
	if (mv_flux_sound(s, 44100, &x, &n, e))
		return 1;
	rc = mv_wav_write(f->a.tmp, x, n, 44100, e);
	free(x);
	return rc ? mv_err_prefix(e, "--wav %s", f->a.path) : 0;
}

/* Writes the rows "t Q cumulative" for the plot.  Long series are cut to
 * 4096 buckets, each giving its lowest and highest Q in time order: the
 * picture keeps every spike and gnuplot draws in a second. */
static void
plot_points(FILE *gp, const mv_flux_samples *s, const double *cum)
{
	const long nb = 4096;
	long b, i;

	if (s->n <= 4 * nb) {
		for (i = 0; i < s->n; i++)
			fprintf(gp, "%.9g %.9g %.9g\n", s->t[i], s->q[i], cum[i]);
		return;
	}
	for (b = 0; b < nb; b++) {
		long lo = b * s->n / nb, hi = (b + 1) * s->n / nb, imin = lo, imax = lo, k;

		for (i = lo; i < hi; i++) {
			imin = s->q[i] < s->q[imin] ? i : imin;
			imax = s->q[i] > s->q[imax] ? i : imax;
		}
		for (k = 0; k < 2; k++) {
			i = (k == 0) == (imin < imax) ? imin : imax;
			fprintf(gp, "%.9g %.9g %.9g\n", s->t[i], s->q[i], cum[i]);
		}
	}
}

/* What pclose said of gnuplot: 0, or 1 with e. */
static int
gnuplot_status(int st, const char *png, mv_err *e)
{
	if (st == -1)
		return mv_err_set(e, "plot: no exit status from gnuplot: %s", strerror(errno));
	if (WIFSIGNALED(st))
		return mv_err_set(e, "plot: gnuplot killed by signal %d writing %s", WTERMSIG(st), png);
	if (WEXITSTATUS(st) == 127)
		return mv_err_set(e, "plot: cannot run gnuplot (exit status 127: is it installed?)");
	if (WEXITSTATUS(st))
		return mv_err_set(e, "plot: gnuplot failed writing %s (exit status %d)", png, WEXITSTATUS(st));
	return 0;
}

/* Whether path ends as a whole PNG does, in its IEND chunk: gnuplot may
 * exit 0 having written nothing, or part. */
static int
png_complete(const char *path)
{
	static const unsigned char iend[8] = {'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
	unsigned char b[8];
	FILE *f = fopen(path, "rb");
	int ok = f && !fseek(f, -8, SEEK_END) && fread(b, 1, 8, f) == 8 && !memcmp(b, iend, 8);

	if (f)
		fclose(f);
	return ok;
}

/* Runs gnuplot to draw into f's temporary file.  Its standard output goes
 * to /dev/null, never into the table (gnuplot writes the PNG there when
 * it cannot open the file); SIGPIPE is ignored meanwhile so that a
 * gnuplot that dies is reported by its status. */
static int
gnuplot(const mv_flux_samples *s, const double *cum, const side_file *f, mv_err *e)
{
	void (*old)(int) = signal(SIGPIPE, SIG_IGN);
	FILE *gp = popen("exec gnuplot >/dev/null", "w");
	int bad, rc;

	if (!gp) {
		signal(SIGPIPE, old);
		return mv_err_set(e, "plot: cannot run gnuplot: %s", strerror(errno));
	}
	fprintf(gp, "set terminal pngcairo size 1000,600\nset output \"%s\"\n"
	            "set xlabel 't (s)'\nset ylabel 'flow (ml/s)'\nset y2label 'cumulative flow (ml)'\n"
	            "set ytics nomirror\nset y2tics\nset grid\nset key top left\n$d << EOD\n", f->a.tmp);
	plot_points(gp, s, cum);
	fprintf(gp, "EOD\nplot $d using 1:2 with lines title 'flow', "
	            "$d using 1:3 axes x1y2 with lines title 'cumulative flow'\n");
	bad = ferror(gp);
	rc = gnuplot_status(pclose(gp), f->a.path, e);
	signal(SIGPIPE, old);
	if (!rc && bad)
		rc = mv_err_set(e, "plot: writing to gnuplot failed");
	if (!rc && !png_complete(f->a.tmp))
		rc = mv_err_set(e, "plot: gnuplot exited 0 but wrote no whole PNG for %s", f->a.path);
	return rc;
}

/* Flow and cumulative flow against time into the temporary file of --plot. */
static int
plot(const mv_flux_samples *s, const side_file *f, mv_err *e)
{
	double *cum;
	long i;
	int rc;

	if (!f->a.path)
		return 0;
	if (!(cum = mv_alloc((size_t)s->n, sizeof *cum)))
		return mv_err_set(e, "plot: out of memory");
	mv_flux_cumulative(s, cum);
	for (i = 0; i < s->n && isfinite(cum[i]); i++)
		;
	rc = i < s->n ? mv_err_set(e, "plot: the cumulative flow overflows at t = %g s", s->t[i])
	              : gnuplot(s, cum, f, e);
	free(cum);
	return rc;
}

/* Everything but the writing of the table and the renaming of the files. */
static int
work(const opts *o, const side_file *wav, const side_file *png, result *r, mv_err *e)
{
	return geometry(o, &r->g, e) || mv_flux_read(&r->s, o->input, e) ||
	       mv_flux_beats(&r->s, o->period, &r->b, &r->nb, e) ||
	       (mv_flux_summary(r->b, r->nb, o->skip_first, &r->sum, &r->used), finite_table(r, e)) ||
	       (o->slice > 0 && (mv_flux_slices(&r->s, r->b, r->nb, o->skip_first, o->period, o->slice,
	                                        &r->slices, &r->nslice, e) || finite_slices(r, e))) ||
	       sound(&r->s, wav, e) || plot(&r->s, png, e);
}

int
main(int argc, char **argv)
{
	opts o = {0.8, 0, 0, 1, 0.04, 0, NULL, NULL, NULL, 0, 0, NULL};
	side_file wav = {0}, png = {0};
	result r;
	mv_err e;
	int rc;

	memset(&r, 0, sizeof r);
	mv_cli_init(argc, argv);
	if ((rc = parse(argc, argv, &o)) >= 0)
		return rc;
	/* The output paths first, so that a bad one fails before any work. */
	rc = side_open(&wav, "wav", o.wav, &e) || side_open(&png, "plot", o.plot, &e) ||
	     work(&o, &wav, &png, &r, &e) || side_commit(&wav, &e) || side_commit(&png, &e);
	mv_afile_drop(&wav.a);
	mv_afile_drop(&png.a);
	if (!rc && o.slice > 0)
		slice_table(&o, &r);
	else if (!rc)
		table(&o, &r);
	free(r.slices);
	free(r.b);
	mv_flux_free(&r.s);
	if (rc)
		return mv_cli_fail("%s", e.msg);
	return mv_cli_close_stdout();
}
