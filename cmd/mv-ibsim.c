/* mv-ibsim: the incompressible fluid solver of the valve simulation, run
 * as a scene file describes (see mv-ibsim(1), mv-scene(5)). */
#include <errno.h>
#include <fcntl.h>
#include <getopt.h>
#include <math.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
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
	       "  -j, --threads N           threads, 1 .. 1024 (default: all cores; 1 below 32768 cells)\n"
	       "      --drive FILE          driving pressure: mv-pressure -c series or 't dp' table\n"
	       "      --steps N             run N steps (default: to the scene's t_end)\n"
	       "      --dt SECONDS|auto     time step (auto: dt_factor x the IB stability estimate)\n"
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

/* libgomp fails inside its thread start-up far beyond this (-j 100000:
 * a segfault); no machine this runs on has more cores. */
#define MAX_THREADS 1024

static void
threads_opt(const char *arg, options *o)
{
	o->threads_set = 1;
	mv_cli_opt_long("threads", arg, 1, MAX_THREADS, &o->threads);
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
	int c, status;

	*o = (options){.threads = sysconf(_SC_NPROCESSORS_ONLN), .steps = -1, .ckpt_every = -1,
	               .out_every = -1};
	o->threads = o->threads < 1 ? 1 : o->threads > MAX_THREADS ? MAX_THREADS : o->threads;
	while ((c = getopt_long(argc, argv, "s:S:j:qhV", longopts, NULL)) != -1) {
		switch (c) {
		case 's': o->scene = optarg; break;
		case 'S':
			if (o->nsets == 64)
				mv_cli_opterr("too many --set options (64 at most)");
			else
				o->sets[o->nsets++] = optarg;
			break;
		case 'j': threads_opt(optarg, o); break;
		case 'n': mv_cli_opt_long("steps", optarg, 0, LONG_MAX, &o->steps); break;
		case 'c': mv_cli_opt_long("checkpoint-every", optarg, 0, LONG_MAX, &o->ckpt_every); break;
		case 'o': mv_cli_opt_long("output-every", optarg, 0, LONG_MAX, &o->out_every); break;
		case 'C': o->checkpoint = optarg; break;
		case 'r': o->restart = optarg; break;
		case 'm': o->measure = 1; break;
		case 'd': o->drive = optarg; break;
		case 'T': o->dt = optarg; break;
		case 'D': o->dump = 1; break;
		case 'p': o->print_scene = 1; break;
		case 'q': o->quiet = 1; break;
		default:
			if (mv_cli_standard(c, usage, &status))
				return status;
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
	if (!o->scene && !mv_cli_opterrs())
		mv_cli_opterr("--scene is required (e.g. --scene taylor-green)");
	return mv_cli_opterrs() ? mv_cli_usage_status() : -1;
}

static int
load_scene(const options *o, mv_scene *sc, mv_err *e)
{
	if (mv_scene_load_set(sc, o->scene, o->sets, o->nsets, e))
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
	if (sc->need_drive && !*sc->drive && !o->dump && !o->print_scene)
		return mv_err_set(e, "%s: the scene needs a drive (need_drive on): give --drive FILE, "
		                  "e.g. of mv-pressure --scenario normal -c > drive.txt (without it the "
		                  "series has no dp and mv-flux cannot read it)", sc->source);
	return mv_scene_check(sc, e);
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

/* A structure on stdin that the scene would not read is an error, not a
 * silent drop: a non-empty regular file, or a pipe with data waiting. */
static int
stdin_unread(void)
{
	struct stat sb;
	struct pollfd p = {.fd = 0, .events = POLLIN};
	char c;

	if (isatty(0) || fstat(0, &sb))
		return 0;
	if (S_ISREG(sb.st_mode))
		return sb.st_size > 0;
	if (!S_ISFIFO(sb.st_mode) && !S_ISSOCK(sb.st_mode))
		return 0;
	return poll(&p, 1, 0) == 1 && (p.revents & POLLIN) && read(0, &c, 1) == 1;
}

/* Whether a --set gives key (with its '='). */
static int
set_given(const options *o, const char *key)
{
	int i;

	for (i = 0; i < o->nsets; i++)
		if (!strncmp(o->sets[i], key, strlen(key)))
			return 1;
	return 0;
}

static int
dt_given(const options *o)
{
	return o->dt || set_given(o, "dt=") || set_given(o, "dt_auto=");
}

/* The structure: the STRUCTURE operand or stdin when the scene reads a
 * stream, or, on a restart, the one its checkpoint holds (with its dt
 * unless --dt or --set dt gives another; its checkpoint file the one it
 * goes on writing unless --checkpoint or --set checkpoint names another). */
static int
read_structure(const options *o, mv_scene *sc, mv_checkpoint *ck, mv_stream **st, mv_err *e)
{
	*st = NULL;
	if (o->restart) {
		if (o->input || stdin_unread())
			return mv_err_set(e, "--restart takes the structure from its checkpoint: give no "
			                  "STRUCTURE operand%s", o->input ? "" : " (a stream is on stdin)");
		if (mv_checkpoint_open(ck, o->restart, e))
			return 1;
		if (!dt_given(o))
			sc->dt = ck->dt, sc->dt_auto = 0;
		if (!o->checkpoint && !set_given(o, "checkpoint="))
			snprintf(sc->checkpoint, sizeof sc->checkpoint, "%s", o->restart);
		sc->start = MV_START_RELEASED;   /* the anchors are the checkpoint's */
		sc->link_max = 0;   /* checked as built; a loaded valve's links stretch */
		*st = ck->structure;
		ck->structure = NULL;
		return 0;
	}
	if (o->input)   /* an operand is the structure to use, whatever the scene makes */
		sc->structure = MV_STRUCT_STREAM;
	if (sc->structure != MV_STRUCT_STREAM) {
		if (stdin_unread())
			return mv_err_set(e, "%s: the scene makes its own structure (structure %s) and would "
			                  "ignore the stream given: set structure stream, or give none",
			                  sc->source, sc->structure == MV_STRUCT_NONE ? "none" : "generated");
		return 0;
	}
	return mv_stream_read_path(st, o->input, e);
}

/* After the run: a pipe into a scene without structure that only now
 * delivered its stream. */
static int
stdin_unread_after(const options *o)
{
	return !o->restart && !o->input && !o->dump && stdin_unread();
}

/* A signal only marks the stop (mv_ibsim_run saves the state after the
 * step); a second one, say during the checkpoint's write, is counted
 * and the save still completes. */
static void
on_signal(int sig)
{
	(void)sig;
	mv_ibsim_interrupt++;
}

/* The handler stays installed (sigaction, not signal(): glibc's System V
 * signal() under _XOPEN_SOURCE resets it after the first).  restart 0
 * while the input is read, so a read of a pipe that has not delivered
 * stops at once; 1 during the run, so no write of rows or checkpoint is
 * cut short. */
static void
catch_signals(int restart)
{
	struct sigaction sa;

	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sa.sa_flags = restart ? SA_RESTART : 0;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
}

static void
note(const char *line)
{
	mv_cli_note(0, "%s", line);
}

/* Steps to run: --steps, or to t_end from the current time. */
static int
last_step(const options *o, const mv_ibsim *s, long *last, mv_err *e)
{
	double n = o->steps >= 0 ? (double)s->fl.step + (double)o->steps
	                         : (double)s->fl.step + (s->sc.t_end - mv_fluid_time(&s->fl)) / s->fl.dt;
	if (!(n < 1e15))
		return mv_err_set(e, "t_end %g s at dt %g s is %.3g steps: too many", s->sc.t_end,
		                  s->fl.dt, n);
	*last = n < (double)s->fl.step ? s->fl.step : lround(n);
	/* 0 steps to t_end ran silently with exit 0 (a restart at its end) */
	if (o->steps < 0 && *last == s->fl.step)
		return mv_err_set(e, "%s at t = %.9g s, t_end %g s: nothing to run (a later end: --set "
		                  "t_end=T)", o->restart ? "the checkpoint is" : "the run starts",
		                  mv_fluid_time(&s->fl), s->sc.t_end);
	return 0;
}

/* start relaxed: the Newton history and the result, for the run log. */
static void
relax_report(const options *o, const mv_ibsim *s)
{
	const mv_relax_result *r = &s->relax;

	if (!r->nlog || o->quiet)
		return;
	for (int i = 0; i < r->nlog; i++)
		if (!r->log[i].start)
			mv_cli_note(0, "start relaxed: Newton step %ld |F| %.3e dyn s %g (%.2f s)",
			            r->log[i].iter, r->log[i].res, r->log[i].s, r->log[i].sec);
	if (s->relaxed)
		mv_cli_note(0, "start relaxed: %ld unknowns, %ld Newton steps, |F|_2 %.3e -> %.3e dyn "
	            "(max at a vertex %.3e), largest move %.4g cm (vertex %ld), %.2f s", r->unknowns,
	            r->iterations, r->res0, r->res, r->fmax, r->move, r->move_vertex, r->sec);
}

/* partition wall: what it replaced, for the run log. */
static void
wall_report(const options *o, const mv_ibsim *s)
{
	const mv_wall *w = s->ib ? &s->ib->wall : NULL;

	if (!w || !w->n || o->quiet)
		return;
	if (s->wall_points)
		mv_cli_note(0, "partition wall: %ld partition points and their %ld links replaced by %ld "
		            "grid nodes", s->wall_points, s->wall_links, w->n);
	mv_cli_note(0, "partition wall: %ld nodes, dt (eta + k dt/2)/rho up to %.3g (the tether "
	            "implicit in its node's velocity), max |D| %.3g cm", w->n,
	            mv_wall_stiffness(w, s->fl.dt, s->fl.rho), mv_wall_max_d(w));
}

static int
setup(const options *o, mv_scene *sc, mv_ibsim *s, mv_err *e)
{
	mv_checkpoint ck = {0};
	mv_stream *st;
	int rc;

	if (read_structure(o, sc, &ck, &st, e)) {
		mv_checkpoint_close(&ck);
		return 1;
	}
	rc = mv_fft_setup((int)o->threads, o->measure, e) || mv_ibsim_init_structure(s, sc, st, e) ||
	     (o->restart && mv_ibsim_restore(s, &ck, e));
	relax_report(o, s);   /* on a failure too: the steps say why */
	if (!rc)
		wall_report(o, s);
	if (!rc && o->restart && o->ckpt_every < 0 && !set_given(o, "checkpoint_every="))
		s->sc.checkpoint_every = s->saved_checkpoint_every;
	if (!rc && o->restart)
		mv_cli_note(o->quiet, "continuing %s from step %ld, t = %.9g s", o->restart, ck.step,
		            mv_fluid_time(&s->fl));
	if (!rc && o->restart && s->fl.dt != ck.dt)
		mv_cli_note(o->quiet, "restart with dt %g s (the checkpoint's %g s): the time goes on "
		            "from %.9g s, the first step's convection is Euler", s->fl.dt, ck.dt,
		            mv_fluid_time(&s->fl));
	mv_checkpoint_close(&ck);
	return rc;
}

/* A checkpoint file already there that this run did not start from is
 * another run's state: say so before this run replaces it. */
static void
note_old_checkpoint(const options *o, const mv_scene *sc)
{
	struct stat a, b;

	if (stat(sc->checkpoint, &a))
		return;
	if (o->restart && !stat(o->restart, &b) && a.st_dev == b.st_dev && a.st_ino == b.st_ino)
		return;
	mv_cli_note(0, "note: %s holds an earlier run's state; this run replaces it when it saves "
	            "its own", sc->checkpoint);
}

/* Is stdout a series this output goes on (a non-empty file opened to
 * append, >>)?  A restart then writes one comment line for its header. */
static int
appending(void)
{
	struct stat sb;
	int fl = fcntl(1, F_GETFL);

	return fl >= 0 && (fl & O_APPEND) && !fstat(1, &sb) && S_ISREG(sb.st_mode) && sb.st_size > 0;
}

/* The header, or on a restart appended to its series one line that says
 * where the rows go on from. */
static void
header(const options *o, const mv_ibsim *s)
{
	if (!o->restart || !appending())
		mv_ibsim_header(s, stdout, mv_cli_cmdline());
	if (o->restart)
		printf("# continued from %s at step %ld, t = %.9g s: %s\n", o->restart, s->fl.step,
		       mv_fluid_time(&s->fl), mv_cli_cmdline());
}

/* A stop before the first step: there is no state to save yet. */
static int
stopped_early(void)
{
	return mv_cli_fail("interrupted before the first step (while reading the input or setting "
	                   "up): no state to save, nothing written");
}

int
main(int argc, char **argv)
{
	options o;
	mv_scene sc;
	mv_ibsim s = {0};
	mv_stream *st;
	mv_err e;
	long last = 0;
	int rc, structured;

	mv_cli_wait_passive(argv);
	catch_signals(0);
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
	if (setup(&o, &sc, &s, &e) || mv_ibsim_interrupt) {
		mv_ibsim_free(&s);
		return mv_ibsim_interrupt ? stopped_early() : mv_cli_fail("%s", e.msg);
	}
	if (o.dump) {
		rc = mv_ibsim_structure(&s, &st, &e) || mv_stream_write(st, stdout, mv_cli_cmdline(), &e);
		mv_ibsim_free(&s);
		return rc ? mv_cli_fail("--dump-structure: %s", e.msg) : mv_cli_close_stdout();
	}
	if (last_step(&o, &s, &last, &e) || mv_ibsim_check_outputs(&s, &e)) {
		mv_ibsim_free(&s);
		return mv_cli_fail("%s", e.msg);
	}
	note_old_checkpoint(&o, &s.sc);
	if (s.dt_estimate > 0 && s.fl.dt > s.sc.dt_factor * s.dt_estimate)
		mv_cli_note(0, "warning: dt %g s is beyond the suggested %.3g s (dt_factor %g x the "
		            "explicit IB estimate %.3g s; see --dt auto)", s.fl.dt,
		            s.sc.dt_factor * s.dt_estimate, s.sc.dt_factor, s.dt_estimate);
	mv_cli_note(o.quiet, "%s: %ld steps of dt %.4g s, viscosity %s (mu dt/(rho h^2) = %.3g), %ld "
	            "threads", sc.source, last - s.fl.step, s.fl.dt,
	            s.fl.visc == MV_VISC_EXPLICIT ? "explicit" : "implicit", s.fl.visc_number, o.threads);
	s.progress = o.quiet ? NULL : note;
	if (getenv("MV_IBSIM_STOP_AFTER"))   /* a stop on a signal, at a known step (tests) */
		s.stop_after = atol(getenv("MV_IBSIM_STOP_AFTER"));
	s.save_last = s.sc.checkpoint_every || o.checkpoint || set_given(&o, "checkpoint=") || o.restart;
	catch_signals(1);
	if (mv_ibsim_interrupt) {
		mv_ibsim_free(&s);
		return stopped_early();
	}
	header(&o, &s);
	rc = (!o.restart && mv_ibsim_write_row(&s, stdout, &e)) || mv_ibsim_run(&s, last, stdout, &e);
	structured = s.ib != NULL;
	if (!o.quiet) {
		char cost[600];
		mv_ibsim_cost(&s, cost, sizeof cost);
		mv_cli_note(0, "%s", cost);
	}
	mv_ibsim_free(&s);
	mv_fft_cleanup();
	if (rc) {
		fflush(stdout);
		return mv_cli_fail("%s", e.msg);
	}
	if (!structured && stdin_unread_after(&o))
		return mv_cli_fail("the stream on stdin was not read: the scene has no structure");
	return mv_cli_close_stdout();
}
