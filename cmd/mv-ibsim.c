/* mv-ibsim: the incompressible fluid solver of the valve simulation, run
 * as a scene file describes (see mv-ibsim(1), mv-scene(5)). */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <unistd.h>

#include "mv.h"

static const char purpose[] = "simulate blood flow on a staggered grid as a scene describes";

typedef struct {
	const char *scene, *sets[64], *restart, *checkpoint, *drive;
	int nsets, quiet, measure, print_scene;
	long threads, steps, ckpt_every, out_every;
} options;

static void
usage(void)
{
	printf("usage: %s --scene NAME|FILE [--set key=value ...] [-j N] [options]\n"
	       "%s: %s.\n"
	       "  -s, --scene NAME|FILE     scene (data/scenes/NAME.scene or a path)\n"
	       "  -S, --set KEY=VALUE       override one scene key (repeatable)\n"
	       "  -j, --threads N           threads (default: all cores)\n"
	       "      --drive FILE          driving pressure: mv-pressure -c series or 't dp' table\n"
	       "      --steps N             run N steps (default: to the scene's t_end)\n"
	       "      --checkpoint-every N  write a checkpoint every N steps\n"
	       "      --checkpoint FILE     checkpoint file (default: the scene's)\n"
	       "      --restart FILE        continue from a checkpoint\n"
	       "      --output-every N      VTK snapshot every N steps\n"
	       "      --measure             FFTW_MEASURE plans (default FFTW_ESTIMATE)\n"
	       "      --print-scene         print the resolved scene and exit\n"
	       "  -q, --quiet               no progress on stderr\n"
	       "  -h, --help                this help;  -V, --version  version\n"
	       "Writes a diagnostics time series on stdout.  See mv-ibsim(1).\n",
	       mv_cli_name(), mv_cli_name(), purpose);
}

static int
count_opt(const char *name, const char *arg, long min, long *v)
{
	if (mv_opt_long(arg, v) || *v < min) {
		mv_cli_opterr("--%s %s: expected a whole number >= %ld", name, arg, min);
		return 1;
	}
	return 0;
}

/* Returns -1 to go on, else the exit status. */
static int
parse(int argc, char **argv, options *o)
{
	static const struct option longopts[] = {
		{"scene", required_argument, NULL, 's'},      {"set", required_argument, NULL, 'S'},
		{"threads", required_argument, NULL, 'j'},    {"steps", required_argument, NULL, 'n'},
		{"checkpoint-every", required_argument, NULL, 'c'}, {"checkpoint", required_argument, NULL, 'C'},
		{"restart", required_argument, NULL, 'r'},    {"output-every", required_argument, NULL, 'o'},
		{"drive", required_argument, NULL, 'd'},
		{"measure", no_argument, NULL, 'm'},          {"print-scene", no_argument, NULL, 'p'},
		{"quiet", no_argument, NULL, 'q'},            {"help", no_argument, NULL, 'h'},
		{"version", no_argument, NULL, 'V'},          {NULL, 0, NULL, 0}};
	int c;

	*o = (options){.threads = sysconf(_SC_NPROCESSORS_ONLN), .steps = -1, .ckpt_every = -1,
	               .out_every = -1};
	if (o->threads < 1)
		o->threads = 1;
	while ((c = getopt_long(argc, argv, "s:S:j:qhV", longopts, NULL)) != -1) {
		switch (c) {
		case 's': o->scene = optarg; break;
		case 'S':
			if (o->nsets == 64)
				mv_cli_opterr("too many --set options (64 at most)");
			else
				o->sets[o->nsets++] = optarg;
			break;
		case 'j': count_opt("threads", optarg, 1, &o->threads); break;
		case 'n': count_opt("steps", optarg, 0, &o->steps); break;
		case 'c': count_opt("checkpoint-every", optarg, 0, &o->ckpt_every); break;
		case 'o': count_opt("output-every", optarg, 0, &o->out_every); break;
		case 'C': o->checkpoint = optarg; break;
		case 'r': o->restart = optarg; break;
		case 'd': o->drive = optarg; break;
		case 'm': o->measure = 1; break;
		case 'p': o->print_scene = 1; break;
		case 'q': o->quiet = 1; break;
		case 'h': usage(); return 0;
		case 'V': return mv_cli_version();
		default: mv_cli_opterr("bad option");
		}
	}
	if (optind < argc)
		mv_cli_opterr("unexpected operand '%s' (the structure comes in a later version)", argv[optind]);
	if (!o->scene)
		mv_cli_opterr("--scene is required (e.g. --scene taylor-green)");
	return mv_cli_opterrs() ? mv_cli_usage_status() : -1;
}

static int
load_scene(const options *o, mv_scene *sc, mv_err *e)
{
	int i;

	if (mv_scene_load(sc, o->scene, e))
		return 1;
	for (i = 0; i < o->nsets; i++)
		if (mv_scene_set(sc, o->sets[i], e))
			return 1;
	if (o->ckpt_every >= 0)
		sc->checkpoint_every = o->ckpt_every;
	if (o->out_every >= 0)
		sc->output_every = o->out_every;
	if (o->checkpoint && snprintf(sc->checkpoint, sizeof sc->checkpoint, "%s", o->checkpoint) >=
	                         (int)sizeof sc->checkpoint)
		return mv_err_set(e, "--checkpoint: path too long");
	if (o->drive && snprintf(sc->drive, sizeof sc->drive, "%s", o->drive) >= (int)sizeof sc->drive)
		return mv_err_set(e, "--drive: path too long");
	return mv_scene_check(sc, e);
}

static void
header(const mv_ibsim *s)
{
	const mv_fluid *fl = &s->fl;
	int i;

	printf("# %s\n# scene %s\n# viscosity %s (mu dt / (rho h^2) = %.3g), convection %s\n#",
	       mv_cli_cmdline(), s->sc.source, fl->visc == MV_VISC_EXPLICIT ? "explicit" : "implicit",
	       fl->visc_number, fl->convect ? "on" : "off");
	for (i = 0; i < s->ncol; i++)
		printf(" %s", s->col[i]);
	putchar('\n');
}

static void
row(mv_ibsim *s)
{
	double v[MV_IBSIM_MAXCOL];
	int i;

	mv_ibsim_row(s, v);
	for (i = 0; i < s->ncol; i++)
		printf(i ? " %.10g" : "%.0f", v[i]);
	putchar('\n');
}

/* Step, guard, write rows, snapshots and checkpoints up to step last. */
static int
run(mv_ibsim *s, long last, int quiet, mv_err *e)
{
	const mv_scene *sc = &s->sc;
	double t0 = mv_clock_now(), tnote = t0;
	long first = s->fl.step;
	char path[600];

	while (s->fl.step < last) {
		long n;
		if (mv_ibsim_step(s, e) || mv_fluid_guard(&s->fl, sc->cfl_max, e))
			return 1;
		n = s->fl.step;
		if ((sc->diag_every && n % sc->diag_every == 0) || n == last)
			row(s);
		if (sc->output_every && n % sc->output_every == 0) {
			snprintf(path, sizeof path, "%s_%06ld.vtk", sc->output, n);
			if (mv_snapshot_write(&s->fl, path, sc->output_axis, sc->output_at, e))
				return 1;
		}
		if (sc->checkpoint_every && n % sc->checkpoint_every == 0 &&
		    mv_checkpoint_write(&s->fl, sc->checkpoint, e))
			return 1;
		if (!quiet && mv_clock_now() - tnote > 2) {
			double rate = (n - first) / (mv_clock_now() - t0);
			tnote = mv_clock_now();
			mv_cli_note(quiet, "step %ld/%ld, t = %.6g s, %.3g steps/s, ETA %.0f s", n, last,
			            mv_fluid_time(&s->fl), rate, (last - n) / rate);
		}
	}
	return 0;
}

int
main(int argc, char **argv)
{
	options o;
	mv_scene sc;
	mv_ibsim s = {0};
	mv_err e;
	long last;
	int rc;

	mv_cli_init(argc, argv);
	if ((rc = parse(argc, argv, &o)) >= 0)
		return rc;
	if (load_scene(&o, &sc, &e))
		return mv_cli_fail("%s", e.msg);
	if (o.print_scene) {
		mv_scene_print(&sc, stdout, "");
		return mv_cli_close_stdout();
	}
	if (mv_fft_setup((int)o.threads, o.measure, &e) || mv_ibsim_init(&s, &sc, &e) ||
	    (o.restart && mv_checkpoint_read(&s.fl, o.restart, &e))) {
		mv_ibsim_free(&s);
		return mv_cli_fail("%s", e.msg);
	}
	last = o.steps >= 0 ? s.fl.step + o.steps : lround(sc.t_end / sc.dt);
	mv_cli_note(o.quiet, "%s: %ld steps, viscosity %s (mu dt/(rho h^2) = %.3g), %ld threads",
	            sc.source, last - s.fl.step, s.fl.visc == MV_VISC_EXPLICIT ? "explicit" : "implicit",
	            s.fl.visc_number, o.threads);
	header(&s);
	if (!o.restart)
		row(&s);
	rc = run(&s, last, o.quiet, &e);
	mv_ibsim_free(&s);
	mv_fft_cleanup();
	if (rc) {
		fflush(stdout);
		return mv_cli_fail("%s", e.msg);
	}
	return mv_cli_close_stdout();
}
