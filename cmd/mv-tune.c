/* mv-tune: tune the valve's coefficients in the browser, each change
 * solved from the previous solution (see mv-tune(1)). */
#include <getopt.h>
#include <limits.h>
#include <signal.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/err.h"
#include "base/opt.h"
#include "base/cli.h"
#include "base/data.h"
#include "stream/stream.h"
#include "design/params.h"
#include "design/sparse.h"
#include "design/newton.h"
#include "design/equil.h"
#include "design/solve.h"
#include "tune/tune.h"
#include "tune/tunesrv.h"

#ifndef MV_THREEDIR
#define MV_THREEDIR "/usr/share/javascript/three"
#endif

extern char **environ;

static const char purpose[] = "tune the valve's coefficients interactively in a web page";

typedef struct {
	long N, port;
	double p;   /* dyn/cm^2 */
	const char *file, *sets[64];
	int nsets, open, quiet;
} options;

static void
usage(void)
{
	printf("usage: %s [-q] [-N n] [-p mmHg] [--params file] [--param key=value ...] "
	       "[--port P] [--open]\n"
	       "%s: %s.\n"
	       "  -N N                 mesh size, a power of two in [32, %d] (64)\n"
	       "  -p, --pressure P     load, mmHg (suffix dyn: dyn/cm^2); default 100\n"
	       "      --params FILE    coefficients on top of data/params/default.txt\n"
	       "  -P, --param K=V      override one coefficient (repeatable)\n"
	       "      --port P         listen on 127.0.0.1:P (0, the default: a free port)\n"
	       "      --open           open the page in the desktop's browser (xdg-open)\n"
	       "  -q, --quiet          no log on stderr\n"
	       "  -h, --help           this help;  -V, --version  version\n"
	       "Prints the page's address, serves until interrupted.  See mv-tune(1).\n",
	       mv_cli_name(), mv_cli_name(), purpose, MV_TUNE_MAXN);
}

/* Returns -1 to go on, else the exit status. */
static int
parse(options *o, int argc, char **argv)
{
	static const struct option longopts[] = {
		{"pressure", required_argument, NULL, 'p'}, {"params", required_argument, NULL, 'f'},
		{"param", required_argument, NULL, 'P'},    {"port", required_argument, NULL, 'o'},
		{"open", no_argument, NULL, 'O'},           {"quiet", no_argument, NULL, 'q'},
		{"help", no_argument, NULL, 'h'},           {"version", no_argument, NULL, 'V'},
		{NULL, 0, NULL, 0}};
	int c, status;

	memset(o, 0, sizeof *o);
	o->N = 64;
	o->p = 100 * MV_MMHG;
	while ((c = getopt_long(argc, argv, "N:p:P:qhV", longopts, NULL)) != -1) {
		switch (c) {
		case 'N':
			if (mv_opt_long(optarg, &o->N) || o->N < 32 || o->N > MV_TUNE_MAXN ||
			    !mv_opt_is_pow2(o->N))
				mv_cli_opterr("-N %s: expected a power of two in [32, %d]", optarg, MV_TUNE_MAXN);
			break;
		case 'p':
			if (mv_opt_pressure(optarg, &o->p))
				mv_cli_opterr("-p %s: expected a pressure in mmHg (or with suffix dyn)", optarg);
			break;
		case 'f': o->file = optarg; break;
		case 'P':
			if (o->nsets == 64)
				mv_cli_opterr("too many --param options (64 at most)");
			else
				o->sets[o->nsets++] = optarg;
			break;
		case 'o':
			mv_cli_opt_long("port", optarg, 0, 65535, &o->port);
			break;
		case 'O': o->open = 1; break;
		case 'q': o->quiet = 1; break;
		default:
			if (mv_cli_standard(c, usage, &status))
				return status;
		}
	}
	mv_cli_operand(argc, argv, 0);
	return mv_cli_opterrs() ? mv_cli_usage_status() : -1;
}

/* The design of the options: defaults, the file, the overrides. */
static int
design(const options *o, mv_tune_design *d, mv_err *e)
{
	int i;

	d->N = o->N;
	d->p = o->p;
	if (mv_params_defaults(&d->par, e) || (o->file && mv_params_read(&d->par, o->file, 0, e)))
		return 1;
	for (i = 0; i < o->nsets; i++)
		if (mv_params_set(&d->par, o->sets[i], e))
			return 1;
	return 0;
}

static void
log_line(void *ctx, const char *line)
{
	const options *o = ctx;

	mv_cli_note(o->quiet, "%s", line);
}

/* The page's folder: data/tune, wherever the data are. */
static int
page_dir(char *buf, size_t size, mv_err *e)
{
	if (mv_data_path("tune/index.html", buf, size, e))
		return 1;
	*strrchr(buf, '/') = 0;
	return 0;
}

static void
open_page(const char *url)
{
	const char *browser = getenv("BROWSER");
	char *argv[3] = {(char *)(browser && *browser ? browser : "xdg-open"), (char *)url, NULL};
	pid_t pid;

	signal(SIGCHLD, SIG_IGN);   /* the browser's launcher is reaped, never waited for */
	if (posix_spawnp(&pid, argv[0], NULL, NULL, argv, environ))
		mv_cli_note(0, "--open: cannot run %s; open %s by hand", argv[0], url);
}

/* Serves t until SIGINT, SIGTERM or SIGHUP. */
static int
serve(const options *o, mv_tune *t, mv_err *e)
{
	char cwd[PATH_MAX], pages[PATH_MAX], url[64];
	mv_tunesrv_opts so = {0};
	mv_tunesrv *srv;
	sigset_t set;
	int sig;

	if (!getcwd(cwd, sizeof cwd))
		return mv_err_set(e, "the start directory: cannot name it");
	if (page_dir(pages, sizeof pages, e))
		return 1;
	so.port = (int)o->port;
	so.savedir = cwd;
	so.pagedir = pages;
	so.threedir = MV_THREEDIR;
	so.provenance = mv_cli_cmdline();
	so.log = log_line;
	so.logctx = (void *)o;
	/* the server's threads inherit the mask: the signals come to sigwait */
	sigemptyset(&set);
	sigaddset(&set, SIGINT);
	sigaddset(&set, SIGTERM);
	sigaddset(&set, SIGHUP);
	pthread_sigmask(SIG_BLOCK, &set, NULL);
	if (mv_tunesrv_start(&srv, t, &so, e))
		return 1;
	snprintf(url, sizeof url, "http://127.0.0.1:%d/", mv_tunesrv_port(srv));
	printf("%s\n", url);
	fflush(stdout);
	if (o->open)
		open_page(url);
	sigwait(&set, &sig);
	mv_tunesrv_stop(srv);
	mv_cli_note(o->quiet, "stopped (signal %d)", sig);
	return 0;
}

int
main(int argc, char **argv)
{
	options o;
	mv_tune_design d;
	mv_solve so;
	mv_tune *t = NULL;
	mv_err e;
	int rc;

	mv_cli_init(argc, argv);
	if ((rc = parse(&o, argc, argv)) >= 0)
		return rc;
	if (design(&o, &d, &e))
		return mv_cli_fail("%s", e.msg);
	mv_tune_defaults(&so);
	if (mv_tune_new(&t, &d, &so, &e))
		return mv_cli_fail("N = %ld: %s", d.N, e.msg);
	mv_cli_note(o.quiet, "N = %ld solved: %ld steps, |F| %.3g dyn, %.3f s", d.N,
	            mv_tune_last(t)->iterations, mv_tune_last(t)->res, mv_tune_last(t)->seconds);
	rc = serve(&o, t, &e);
	mv_tune_free(t);
	if (rc)
		return mv_cli_fail("%s", e.msg);
	return mv_cli_close_stdout();
}
