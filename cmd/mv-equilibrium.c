/* mv-equilibrium: the design solve: the closed, pressure-loaded valve from
 * the stream of mv-mesh, by Newton's method (see mv-equilibrium(1)). */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"

static const char purpose[] = "solve the valve's equations of equilibrium under a pressure load";

typedef struct {
	double p;              /* dyn/cm^2 */
	mv_newton_opts nw;
	int ordering, strategy, quiet, check;
	long seed;
	const char *input, *guess;
} options;

static void
usage(void)
{
	printf("usage: %s [-q] [-p mmHg | --pressure-dyn P] [options] [mesh.mv]\n"
	       "%s: %s.\n"
	       "  -p, --pressure P            load, mmHg (suffix dyn: dyn/cm^2); default 100\n"
	       "      --pressure-dyn P        load in dyn/cm^2\n"
	       "      --tol F                 converged when |F| < F dyn (1e-3)\n"
	       "      --rtol R                or when |F| < R |F0| (0: off)\n"
	       "      --polish N              steps after convergence, at most (10)\n"
	       "      --stall F               once converged, stop when a step gains < F (0: off)\n"
	       "      --max-iter N            Newton steps per pressure, at most (100)\n"
	       "      --max-halvings N        line search down to s = 2^-N (20)\n"
	       "      --line-search first|best  first decrease (default) or best halving\n"
	       "      --max-continuations N   continuation solves, at most (20)\n"
	       "      --easy-pressure P       continuation start, mmHg (0)\n"
	       "      --ordering amd|metis|cholmod|best|none   UMFPACK ordering (amd)\n"
	       "      --strategy auto|symmetric|unsymmetric    UMFPACK strategy (auto)\n"
	       "      --guess FILE            start from a solution at another N (interpolated)\n"
	       "      --check-jacobian        print the Taylor test (eps, error), no solve\n"
	       "      --seed N                random direction of the Taylor test (1)\n"
	       "  -q, --quiet                 no progress on stderr\n"
	       "  -h, --help                  this help;  -V, --version  version\n"
	       "Reads the mesh stream from the file operand or stdin.  See mv-equilibrium(1).\n",
	       mv_cli_name(), mv_cli_name(), purpose);
}

static void
opt_count(const char *name, const char *arg, long lo, long *v)
{
	if (mv_opt_long(arg, v) || *v < lo)
		mv_cli_opterr("--%s %s: expected an integer >= %ld", name, arg, lo);
}

static void
opt_positive(const char *name, const char *arg, int zero_ok, double *v)
{
	if (mv_opt_double(arg, v) || *v < 0 || (!zero_ok && *v == 0))
		mv_cli_opterr("--%s %s: expected a %s number", name, arg,
		              zero_ok ? "non-negative" : "positive");
}

static void
opt_word(const char *name, const char *arg, int code, int *v)
{
	if (code < 0)
		mv_cli_opterr("--%s %s: unknown value", name, arg);
	else
		*v = code;
}

/* Long-only options: their codes. */
enum { O_PDYN = 256, O_TOL, O_RTOL, O_POLISH, O_STALL, O_MAXIT, O_HALVE, O_LINE, O_CONT, O_EASY,
       O_ORDER, O_STRAT, O_CHECK, O_SEED, O_GUESS };

static void
one_option(options *o, int c, const char *arg)
{
	long v;

	switch (c) {
	case 'p':
		if (mv_opt_pressure(arg, &o->p))
			mv_cli_opterr("-p %s: expected a pressure in mmHg (or with suffix dyn)", arg);
		break;
	case O_PDYN:
		if (mv_opt_double(arg, &o->p))
			mv_cli_opterr("--pressure-dyn %s: expected a number (dyn/cm^2)", arg);
		break;
	case O_TOL: opt_positive("tol", arg, 0, &o->nw.tol); break;
	case O_RTOL: opt_positive("rtol", arg, 1, &o->nw.rtol); break;
	case O_POLISH: opt_count("polish", arg, 0, &o->nw.polish); break;
	case O_STALL: opt_positive("stall", arg, 1, &o->nw.stall); break;
	case O_MAXIT: opt_count("max-iter", arg, 1, &o->nw.maxit); break;
	case O_CONT: opt_count("max-continuations", arg, 0, &o->nw.maxcont); break;
	case O_SEED: opt_count("seed", arg, 0, &o->seed); break;
	case O_HALVE:
		opt_count("max-halvings", arg, 0, &v);
		o->nw.maxhalve = v > 60 ? 60 : (int)v;
		break;
	case O_EASY:
		if (mv_opt_pressure(arg, &o->nw.p_easy))
			mv_cli_opterr("--easy-pressure %s: expected a pressure in mmHg", arg);
		break;
	case O_LINE:
		opt_word("line-search", arg,
		         !strcmp(arg, "first") ? MV_LINE_FIRST : !strcmp(arg, "best") ? MV_LINE_BEST : -1,
		         &o->nw.line);
		break;
	case O_ORDER: opt_word("ordering", arg, mv_sparse_ordering_code(arg), &o->ordering); break;
	case O_STRAT: opt_word("strategy", arg, mv_sparse_strategy_code(arg), &o->strategy); break;
	case O_CHECK: o->check = 1; break;
	case O_GUESS: o->guess = arg; break;
	case 'q': o->quiet = 1; break;
	default: mv_cli_opterr("bad option");
	}
}

/* 0 run, 1 stop with status 0 (help, version), 2 usage error. */
static int
parse(options *o, int argc, char **argv)
{
	static const struct option longopts[] = {
		{"pressure", required_argument, NULL, 'p'},
		{"pressure-dyn", required_argument, NULL, O_PDYN},
		{"tol", required_argument, NULL, O_TOL},
		{"rtol", required_argument, NULL, O_RTOL},
		{"polish", required_argument, NULL, O_POLISH},
		{"stall", required_argument, NULL, O_STALL},
		{"max-iter", required_argument, NULL, O_MAXIT},
		{"max-halvings", required_argument, NULL, O_HALVE},
		{"line-search", required_argument, NULL, O_LINE},
		{"max-continuations", required_argument, NULL, O_CONT},
		{"easy-pressure", required_argument, NULL, O_EASY},
		{"ordering", required_argument, NULL, O_ORDER},
		{"strategy", required_argument, NULL, O_STRAT},
		{"check-jacobian", no_argument, NULL, O_CHECK},
		{"seed", required_argument, NULL, O_SEED},
		{"guess", required_argument, NULL, O_GUESS},
		{"quiet", no_argument, NULL, 'q'},
		{"help", no_argument, NULL, 'h'},
		{"version", no_argument, NULL, 'V'},
		{NULL, 0, NULL, 0}};
	int c;

	memset(o, 0, sizeof *o);
	o->p = 100 * MV_MMHG;
	o->seed = 1;
	mv_newton_defaults(&o->nw);
	while ((c = getopt_long(argc, argv, "p:qhV", longopts, NULL)) != -1) {
		if (c == 'h') {
			usage();
			return 1;
		}
		if (c == 'V') {
			mv_cli_version();
			return 1;
		}
		one_option(o, c, optarg);
	}
	if (argc - optind > 1)
		mv_cli_opterr("at most one input file");
	o->input = optind < argc ? argv[optind] : NULL;
	return mv_cli_opterrs() ? 2 : 0;
}

static void
log_step(void *ctx, const mv_newton_step *st)
{
	const options *o = ctx;

	if (st->start)
		mv_cli_note(o->quiet, "p = %.9g dyn/cm^2 (%.6g mmHg): %4ld %.6e", st->p,
		            st->p / MV_MMHG, st->iter, st->res);
	else
		mv_cli_note(o->quiet, "%4ld %.6e %-12.9g %.4f", st->iter, st->res, st->s, st->sec);
}

/* The Taylor test table on stdout. */
static int
check_jacobian(const options *o, mv_newton_fn *f, const double *x, mv_sparse *J, mv_err *e)
{
	double eps[8], err[8], *psi = mv_alloc((size_t)f->n, sizeof *psi);
	int i, rc;

	if (!psi)
		return mv_err_set(e, "out of memory");
	for (i = 0; i < 8; i++)
		eps[i] = i == 0 ? 0.1 : eps[i - 1] / 10;
	mv_newton_random(psi, f->n, (unsigned long)o->seed);
	rc = mv_newton_taylor(f, x, o->p, psi, 8, eps, err, J, e);
	for (i = 0; !rc && i < 8; i++)
		printf("%.0e %.6e\n", eps[i], err[i]);
	free(psi);
	return rc;
}

static void
summary(const options *o, const mv_newton_result *r, const mv_sparse *J)
{
	mv_sparse_stats st;

	mv_sparse_get_stats(J, &st);
	mv_cli_note(o->quiet,
	            "converged: |F| %.6e dyn in %ld iterations (%ld continuation solves); "
	            "unknowns %ld nnz(J) %ld nnz(L+U) %.0f flops %.3g ordering %s",
	            r->res, r->iterations, r->continuations, st.n, st.nnz, st.lu_nnz, st.flops,
	            mv_sparse_ordering_name(st.ordering_used));
	mv_cli_note(o->quiet,
	            "seconds: assembly %.4f symbolic %.4f (x%ld) numeric %.4f (x%ld) solve %.4f "
	            "line-search %.4f total %.4f",
	            r->t_assemble, st.t_symbolic, st.nsymbolic, st.t_numeric, st.nnumeric, st.t_solve,
	            r->t_line, r->t_total);
}

/* Solves and stores the result into s. */
static int
solve(options *o, mv_equil *q, mv_newton_fn *f, double *x, mv_sparse *J, mv_stream *s,
      mv_err *e)
{
	mv_newton_result r;

	o->nw.report = log_step;
	o->nw.rctx = o;
	if (mv_newton_solve(f, x, o->p, &o->nw, J, &r, e) || mv_equil_store(q, x, s, e))
		return 1;
	summary(o, &r, J);
	mv_meta_set_double(s, "pressure", o->p);
	mv_meta_set(s, "residual", "%.6e", r.res);
	mv_meta_set(s, "iterations", "%ld", r.iterations);
	return 0;
}

/* The initial guess from another resolution's solution (--guess). */
static int
start_from(const char *path, mv_stream *s, mv_err *e)
{
	mv_stream *g = NULL;
	int rc;

	if (mv_stream_read_path(&g, path, e))
		return 1;
	rc = mv_uv_guess(g, s, e) && mv_err_prefix(e, "--guess %s", path);
	mv_stream_free(g);
	return rc;
}

int
main(int argc, char **argv)
{
	options o;
	mv_stream *s = NULL;
	mv_equil *q = NULL;
	mv_sparse *J = NULL;
	mv_newton_fn f;
	mv_err e;
	double *x = NULL;
	int rc;

	mv_cli_init(argc, argv);
	if ((rc = parse(&o, argc, argv)))
		return rc == 1 ? 0 : mv_cli_usage_status();
	if (mv_stream_read_path(&s, o.input, &e) || (o.guess && start_from(o.guess, s, &e)) ||
	    mv_equil_new(&q, s, &e)) {
		mv_stream_free(s);
		return mv_cli_fail("%s", e.msg);
	}
	mv_equil_fn(q, &f);
	if (!(x = mv_alloc((size_t)f.n, sizeof *x)) ||
	    !(J = mv_sparse_new(f.n, o.ordering, o.strategy)))
		rc = mv_err_set(&e, "out of memory");
	else {
		mv_equil_start(q, x);
		rc = o.check ? check_jacobian(&o, &f, x, J, &e)
		             : solve(&o, q, &f, x, J, s, &e) ||
		                   mv_stream_write(s, stdout, mv_cli_cmdline(), &e);
	}
	free(x);
	mv_sparse_free(J);
	mv_equil_free(q);
	mv_stream_free(s);
	if (rc)
		return mv_cli_fail("%s", e.msg);
	return mv_cli_close_stdout();
}
