/* mv-ibsim: the incompressible fluid solver of the valve simulation, run
 * as a scene file describes (see mv-ibsim(1), mv-scene(5)). */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "mv.h"

static const char purpose[] = "simulate blood flow on a staggered grid as a scene describes";

typedef struct {
	const char *scene, *sets[64], *restart, *checkpoint, *drive, *input, *dt;
	int nsets, quiet, measure, print_scene, dump, threads_set;
	long threads, steps, ckpt_every, out_every;
} options;

static void
usage(void)
{
	printf("usage: %s --scene NAME|FILE [--set key=value ...] [-j N] [options] [STRUCTURE]\n"
	       "%s: %s.\n"
	       "  -s, --scene NAME|FILE     scene (data/scenes/NAME.scene or a path)\n"
	       "  -S, --set KEY=VALUE       override one scene key (repeatable)\n"
	       "  -j, --threads N           threads (default: all cores; 1 below 32768 cells)\n"
	       "      --drive FILE          driving pressure: mv-pressure -c series or 't dp' table\n"
	       "      --steps N             run N steps (default: to the scene's t_end)\n"
	       "      --dt SECONDS|auto     time step (auto: dt_safety x the IB stability estimate)\n"
	       "      --dump-structure      write the structure the run uses (mv stream) and exit\n"
	       "      --checkpoint-every N  write a checkpoint every N steps\n"
	       "      --checkpoint FILE     checkpoint file (default: the scene's)\n"
	       "      --restart FILE        continue from a checkpoint\n"
	       "      --output-every N      VTK snapshot every N steps\n"
	       "      --measure             FFTW_MEASURE plans (default FFTW_ESTIMATE)\n"
	       "      --print-scene         print the resolved scene and exit\n"
	       "  -q, --quiet               no progress on stderr\n"
	       "  -h, --help                this help;  -V, --version  version\n"
	       "The structure (scene key structure stream) is read from STRUCTURE or stdin.\n"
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
		{"version", no_argument, NULL, 'V'},          {"dt", required_argument, NULL, 'T'},
		{"dump-structure", no_argument, NULL, 'D'},   {NULL, 0, NULL, 0}};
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
		case 'j': count_opt("threads", optarg, 1, &o->threads), o->threads_set = 1; break;
		case 'n': count_opt("steps", optarg, 0, &o->steps); break;
		case 'c': count_opt("checkpoint-every", optarg, 0, &o->ckpt_every); break;
		case 'o': count_opt("output-every", optarg, 0, &o->out_every); break;
		case 'C': o->checkpoint = optarg; break;
		case 'r': o->restart = optarg; break;
		case 'm': o->measure = 1; break;
		case 'd': o->drive = optarg; break;
		case 'T': o->dt = optarg; break;
		case 'D': o->dump = 1; break;
		case 'p': o->print_scene = 1; break;
		case 'q': o->quiet = 1; break;
		case 'h': usage(); return 0;
		case 'V': return mv_cli_version();
		default: mv_cli_opterr("bad option");
		}
	}
	if (optind < argc)
		o->input = argv[optind++];
	if (optind < argc)
		mv_cli_opterr("unexpected operand '%s' (one structure file at most)", argv[optind]);
	if (o->dt) {
		double v;
		if (strcmp(o->dt, "auto") && (mv_opt_double(o->dt, &v) || !(v > 0)))
			mv_cli_opterr("--dt %s: expected a time step > 0 (s) or auto", o->dt);
	}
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
	if (o->drive && snprintf(sc->drive, sizeof sc->drive, "%s", o->drive) >= (int)sizeof sc->drive)
		return mv_err_set(e, "--drive: path too long");
	if (o->dt && !strcmp(o->dt, "auto"))
		sc->dt_auto = 1;
	else if (o->dt)
		mv_opt_double(o->dt, &sc->dt), sc->dt_auto = 0;
	if (o->checkpoint && snprintf(sc->checkpoint, sizeof sc->checkpoint, "%s", o->checkpoint) >=
	                         (int)sizeof sc->checkpoint)
		return mv_err_set(e, "--checkpoint: path too long");
	return mv_scene_check(sc, e);
}

static void
header(const mv_ibsim *s)
{
	const mv_fluid *fl = &s->fl;
	int i;

	printf("# %s\n# scene %s\n# viscosity %s (mu dt / (rho h^2) = %.3g), convection %s\n",
	       mv_cli_cmdline(), s->sc.source, fl->visc == MV_VISC_EXPLICIT ? "explicit" : "implicit",
	       fl->visc_number, fl->convect ? "on" : "off");
	if (s->ib)
		printf("# structure: %ld points, kernel %s, dt %.6g s, IB stability estimate %.6g s\n",
		       s->ib->n, mv_kernel_name(s->sc.kernel), fl->dt, s->dt_estimate);
	if (s->ib && s->ib->df)
		printf("# interpolation divfree: the spread force is divergence-free; dp adds the "
		       "structure's load L^-1 D S F to the fluid's pressure\n");
	putchar('#');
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

/* The structure at step n as OUTPUT_n.mv (mv stream) and OUTPUT_n.vtk. */
static int
write_structure(mv_ibsim *s, long n, mv_err *e)
{
	char path[600];
	int fmt, rc = 0;

	if (mv_ib_sync(s->ib, e))
		return 1;
	for (fmt = 0; fmt < 2 && !rc; fmt++) {
		FILE *f;
		snprintf(path, sizeof path, "%s_%06ld.%s", s->sc.output, n, fmt ? "vtk" : "mv");
		if (!(f = fopen(path, "w")))
			return mv_err_set(e, "%s: %s", path, strerror(errno));
		rc = fmt ? mv_vtk_write(s->ib->s, f, MV_VTK_LEGACY, e)
		         : mv_stream_write(s->ib->s, f, mv_cli_cmdline(), e);
		if (fclose(f) && !rc)
			rc = mv_err_set(e, "%s: %s", path, strerror(errno));
	}
	return rc;
}

/* The structure's restart state beside the checkpoint, CHECKPOINT.mv,
 * written atomically like the checkpoint. */
static int
checkpoint_structure(mv_ibsim *s, mv_err *e)
{
	char path[600], tmp[610];
	FILE *f;
	int rc;

	if (!s->ib)
		return 0;
	snprintf(path, sizeof path, "%s.mv", s->sc.checkpoint);
	snprintf(tmp, sizeof tmp, "%s.tmp", path);
	if (mv_ib_sync(s->ib, e) || mv_meta_set(s->ib->s, "dt", "%.17g", s->fl.dt))
		return 1;
	if (!(f = fopen(tmp, "w")))
		return mv_err_set(e, "%s: %s", tmp, strerror(errno));
	rc = mv_stream_write(s->ib->s, f, mv_cli_cmdline(), e);
	if (fclose(f) && !rc)
		rc = mv_err_set(e, "%s: %s", tmp, strerror(errno));
	if (!rc && rename(tmp, path))
		rc = mv_err_set(e, "%s: %s", path, strerror(errno));
	if (rc)
		remove(tmp);
	return rc;
}

static long
cells(const mv_scene *sc)
{
	long c = 1;
	int d;

	for (d = 0; d < sc->dim; d++)
		c *= sc->n[d];
	return c;
}

/* Reads the structure stream when the scene asks for one (a restart: the
 * one its checkpoint left). */
static int
read_structure(const options *o, mv_scene *sc, mv_stream **st, mv_err *e)
{
	char path[600];

	*st = NULL;
	if (o->input)
		sc->structure = MV_STRUCT_STREAM;
	if (sc->structure == MV_STRUCT_NONE)
		return 0;
	if (!o->restart)
		return sc->structure == MV_STRUCT_STREAM ? mv_stream_read_path(st, o->input, e) : 0;
	/* a restart takes the structure (and dt) its checkpoint left */
	snprintf(path, sizeof path, "%s.mv", o->restart);
	if (mv_stream_read_path(st, path, e) || mv_meta_double(*st, "dt", &sc->dt, e)) {
		mv_stream_free(*st);
		*st = NULL;
		return mv_err_prefix(e, "--restart: structure");
	}
	sc->structure = MV_STRUCT_STREAM;
	sc->dt_auto = 0;
	return 0;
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
		if (s->ib && sc->structure_every && n % sc->structure_every == 0 &&
		    write_structure(s, n, e))
			return 1;
		if (sc->checkpoint_every && n % sc->checkpoint_every == 0 &&
		    (mv_checkpoint_write(&s->fl, sc->checkpoint, e) || checkpoint_structure(s, e)))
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
	mv_stream *st;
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
	if (!o.threads_set && cells(&sc) < 32768)
		o.threads = 1;   /* small grids: thread start-up and barriers cost more than they save */
	if (read_structure(&o, &sc, &st, &e))
		return mv_cli_fail("%s", e.msg);
	if (mv_fft_setup((int)o.threads, o.measure, &e) || mv_ibsim_init_structure(&s, &sc, st, &e) ||
	    (o.restart && mv_checkpoint_read(&s.fl, o.restart, &e)) ||
	    (o.restart && s.ib && mv_ib_restore(s.ib, &e)) ||
	    (o.dump && s.ib && mv_ib_sync(s.ib, &e))) {
		mv_ibsim_free(&s);
		return mv_cli_fail("%s", e.msg);
	}
	if (o.dump) {
		rc = s.ib ? mv_stream_write(s.ib->s, stdout, mv_cli_cmdline(), &e)
		          : mv_err_set(&e, "--dump-structure: the scene has no structure");
		mv_ibsim_free(&s);
		return rc ? mv_cli_fail("%s", e.msg) : mv_cli_close_stdout();
	}
	sc.dt = s.sc.dt;
	if (s.dt_estimate > 0 && sc.dt > sc.dt_safety * s.dt_estimate)
		mv_cli_note(0, "warning: dt %g s is beyond the suggested %.3g s (dt_safety %g x the "
		            "explicit IB estimate %.3g s; see --dt auto)", sc.dt,
		            sc.dt_safety * s.dt_estimate, sc.dt_safety, s.dt_estimate);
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
