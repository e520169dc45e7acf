/* mv-constitute: the collagen law for a loaded valve and the unloaded
 * (p = 0) configuration it implies (see mv-constitute(1)). */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"

static const char purpose[] = "assign the collagen law to a loaded valve and solve for it unloaded";

typedef struct {
	mv_constitute_opts law;
	mv_solve so;
	double p;      /* the unloaded pressure, dyn/cm^2 (0) */
	int no_relax;  /* write the loaded valve with the new law, no solve */
	const char *input;
} options;

static void
usage(const void *ctx)
{
	const options *o = ctx;

	printf("usage: %s [-q] [--law collagen|collagen_run|paper|run] [--strain E0] [options] [loaded.mv]\n"
	       "%s: %s.\n"
	       "      --law collagen|collagen_run  the paper's C^1 law (default; also: paper)\n"
	       "                              or the run's affine variant (also: run)\n"
	       "      --strain E0             design strain of every link (%g)\n"
	       "      --lambda L              exponential rate of the collagen law (%g)\n"
	       "      --estar E, --recruit E  strain where the law turns linear (%g)\n"
	       "      --pressure-dyn P        pressure of the solve, dyn/cm^2 (0)\n"
	       "      --tangent N             continuation from the design pressure in N\n"
	       "                              tangent-predicted steps at first (%ld; 0: off)\n"
	       "      --no-relax              write the loaded valve with the new law (no solve)\n",
	       mv_cli_name(), mv_cli_name(), purpose, o->law.strain, o->law.lambda, o->law.estar,
	       o->so.nw.track);
	mv_clisolve_usage(&o->so);
	printf("  -h, --help                  this help;  -V, --version  version\n"
	       "Reads the stream of mv-equilibrium from the file operand or stdin.  See "
	       "mv-constitute(1).\n");
}

enum { O_LAW = 256, O_STRAIN, O_LAMBDA, O_ESTAR, O_PDYN, O_TANGENT, O_NORELAX };

static void
one_option(void *ctx, int c, const char *arg)
{
	options *o = ctx;

	if (mv_clisolve_option(&o->so, c, arg))
		return;
	switch (c) {
	/* the ranges keep kappa and rest lengths meaningful: a strain of 1e300
	 * gives rests of 1e-300, a lambda of 5000 an infinite unit tension */
	case O_LAW:
		/* "paper" and "run" are the names for the two laws */
		o->law.law = !strcmp(arg, "paper") ? MV_LAW_COLLAGEN
		             : !strcmp(arg, "run") ? MV_LAW_COLLAGEN_RUN : mv_law_code(arg);
		if (o->law.law != MV_LAW_COLLAGEN && o->law.law != MV_LAW_COLLAGEN_RUN)
			mv_cli_opterr("--law %s: expected collagen (paper) or collagen_run (run)", arg);
		break;
	case O_STRAIN:
		if (mv_opt_double(arg, &o->law.strain) || !(o->law.strain > 0 && o->law.strain <= 1))
			mv_cli_opterr("--strain %s: expected a number in (0, 1]", arg);
		break;
	case O_LAMBDA:
		if (mv_opt_double(arg, &o->law.lambda) || !(o->law.lambda > 0 && o->law.lambda <= 1000))
			mv_cli_opterr("--lambda %s: expected a number in (0, 1000]", arg);
		break;
	case O_ESTAR:
		if (mv_opt_double(arg, &o->law.estar) || !(o->law.estar > 0 && o->law.estar <= 1))
			mv_cli_opterr("--estar %s: expected a number in (0, 1]", arg);
		break;
	case O_PDYN:
		if (mv_opt_double(arg, &o->p))
			mv_cli_opterr("--pressure-dyn %s: expected a number (dyn/cm^2)", arg);
		break;
	case O_TANGENT:
		mv_cli_opt_long("tangent", arg, 0, LONG_MAX, &o->so.nw.track);
		break;
	case O_NORELAX:
		o->no_relax = 1;
		break;
	default: mv_cli_badopt(c);
	}
}

/* 0 run, 1 stop (help, version: stdout to close), 2 usage error. */
static int
parse(options *o, int argc, char **argv)
{
	static const struct option longopts[] = {
		{"law", required_argument, NULL, O_LAW},
		{"strain", required_argument, NULL, O_STRAIN},
		{"lambda", required_argument, NULL, O_LAMBDA},
		{"estar", required_argument, NULL, O_ESTAR},
		{"recruit", required_argument, NULL, O_ESTAR},
		{"pressure-dyn", required_argument, NULL, O_PDYN},
		{"tangent", required_argument, NULL, O_TANGENT},
		{"no-relax", no_argument, NULL, O_NORELAX},
		{"help", no_argument, NULL, 'h'},
		{"version", no_argument, NULL, 'V'},
		MV_CLISOLVE_LONGOPTS,
		{NULL, 0, NULL, 0}};

	memset(o, 0, sizeof *o);
	mv_constitute_defaults(&o->law);
	/* the unloaded solve's continuation: from 10 mmHg, at most 6 steps */
	mv_solve_defaults(&o->so, 6, 10 * MV_MMHG);
	/* not the recipe (43 damped steps at N = 512) but one tangent step and
	 * inexact Newton: the recipe's valve to round-off, 3 to 4 times faster
	 * (bench/results/solvers.txt); --tangent 0 --stall 0 --krylov 0
	 * --refine 2 is the recipe */
	o->so.nw.track = 1;
	o->so.nw.stall = 2;
	o->so.nw.krylov = 20;
	o->so.refine = 0;
	return mv_clisolve_parse(argc, argv, "qhV", longopts, one_option, usage, o, &o->input);
}

static int
unloaded(options *o, mv_stream *s, mv_err *e)
{
	/* the loaded stream is an equilibrium of the new law at its pressure */
	if (o->no_relax)
		return mv_constitute_assign(s, &o->law, e) || mv_constitute_strain(s, e);
	/* the continuation (on by default) starts at the design pressure: a
	 * stream without it is not mv-equilibrium's, whatever --tangent says */
	if (o->so.nw.track > 0 && mv_meta_double(s, "pressure", &o->so.nw.p_from, e))
		return mv_err_prefix(e, "expected the loaded valve of mv-equilibrium, which records its design "
		                     "pressure (a stream of mv-mesh?)");
	return mv_constitute_assign(s, &o->law, e) || mv_solve_stream(&o->so, s, o->p, e) ||
	       mv_constitute_strain(s, e);
}

int
main(int argc, char **argv)
{
	options o;
	mv_stream *s = NULL;
	mv_err e;
	int rc;

	mv_cli_init(argc, argv);
	if ((rc = parse(&o, argc, argv)))
		return rc == 1 ? mv_cli_close_stdout() : mv_cli_usage_status();
	rc = mv_stream_read_path(&s, o.input, &e) || unloaded(&o, s, &e) ||
	     mv_stream_write(s, stdout, mv_cli_cmdline(), &e);
	mv_stream_free(s);
	if (rc)
		return mv_cli_fail("%s", e.msg);
	return mv_cli_close_stdout();
}
