/* mv-equilibrium: the design solve: the closed, pressure-loaded valve from
 * the stream of mv-mesh, by Newton's method (see mv-equilibrium(1)). */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"

static const char purpose[] = "solve the valve's equations of equilibrium under a pressure load";

typedef struct {
	double p;              /* dyn/cm^2 */
	mv_solve so;
	int check, recipe;
	long seed, nested;   /* nested: coarsest N of the nested iteration (0: off) */
	const char *input, *guess;
	/* which of the options the fast route sets were given */
	int given_tol, given_polish, given_krylov, given_refine, given_nested;
} options;

/* The fast route, the default: nested iteration from N = 32, stop at
 * 1e-6 dyn with no polish, GMRES on the last factors instead of
 * refinement.  The same solution as the recipe's (within 1e-13 cm at
 * N = 512, bench/results/solvers.txt) in a third of the time. */
enum { FAST_NESTED = 32, FAST_POLISH = 0, FAST_KRYLOV = 20, FAST_REFINE = 0 };
static const double FAST_TOL = 1e-6;

static void
usage(const void *ctx)
{
	const options *o = ctx;
	mv_solve r;

	mv_solve_defaults(&r, 20, 0);   /* the recipe */
	printf("usage: %s [-q] [-p mmHg | --pressure-dyn P] [options] [mesh.mv]\n"
	       "%s: %s.\n"
	       "  -p, --pressure P            load, mmHg (suffix dyn: dyn/cm^2); default 100\n"
	       "      --pressure-dyn P        load in dyn/cm^2\n",
	       mv_cli_name(), mv_cli_name(), purpose);
	mv_clisolve_usage(&o->so);
	printf("      --recipe                the reference run's recipe instead of the fast\n"
	       "                              route: --nested 0 --tol %g --polish %ld --krylov %ld\n"
	       "                              --refine %ld (each of these given wins)\n"
	       "      --guess FILE            start from a solution at another N (interpolated)\n"
	       "      --nested N0             solve at N0, 2 N0, ... N/2 first, each solution the\n"
	       "                              next one's guess (0: off; %ld)\n",
	       r.nw.tol, r.nw.polish, r.nw.krylov, r.refine, o->nested);
	printf(
	       "      --check-jacobian        print the Taylor test (eps, error), no solve\n"
	       "      --seed N                random direction of the Taylor test (1)\n"
	       "  -h, --help                  this help;  -V, --version  version\n"
	       "Reads the mesh stream from the file operand or stdin.  See mv-equilibrium(1).\n");
}

enum { O_PDYN = 256, O_CHECK, O_SEED, O_GUESS, O_NESTED, O_RECIPE };

static void
one_option(void *ctx, int c, const char *arg)
{
	options *o = ctx;

	o->given_tol |= c == MV_SO_TOL;
	o->given_polish |= c == MV_SO_POLISH;
	o->given_krylov |= c == MV_SO_KRYLOV;
	o->given_refine |= c == MV_SO_REFINE;
	o->given_nested |= c == O_NESTED;
	if (mv_clisolve_option(&o->so, c, arg))
		return;
	switch (c) {
	case 'p':
		if (mv_opt_pressure(arg, &o->p))
			mv_cli_opterr("-p %s: expected a pressure in mmHg (or with suffix dyn)", arg);
		break;
	case O_PDYN:
		if (mv_opt_double(arg, &o->p))
			mv_cli_opterr("--pressure-dyn %s: expected a number (dyn/cm^2)", arg);
		break;
	case O_SEED:
		mv_cli_opt_long("seed", arg, 0, LONG_MAX, &o->seed);
		break;
	case O_CHECK: o->check = 1; break;
	case O_RECIPE: o->recipe = 1; break;
	case O_GUESS: o->guess = arg; break;
	case O_NESTED:
		if (mv_opt_long(arg, &o->nested) ||
		    (o->nested != 0 && (o->nested < 32 || !mv_opt_is_pow2(o->nested))))
			mv_cli_opterr("--nested %s: expected 0 or a power of two >= 32", arg);
		break;
	default: mv_cli_badopt(c);
	}
}

/* 0 run, 1 stop (help, version: stdout to close), 2 usage error. */
static int
parse(options *o, int argc, char **argv)
{
	static const struct option longopts[] = {
		{"pressure", required_argument, NULL, 'p'},
		{"pressure-dyn", required_argument, NULL, O_PDYN},
		{"check-jacobian", no_argument, NULL, O_CHECK},
		{"seed", required_argument, NULL, O_SEED},
		{"guess", required_argument, NULL, O_GUESS},
		{"nested", required_argument, NULL, O_NESTED},
		{"recipe", no_argument, NULL, O_RECIPE},
		{"help", no_argument, NULL, 'h'},
		{"version", no_argument, NULL, 'V'},
		MV_CLISOLVE_LONGOPTS,
		{NULL, 0, NULL, 0}};

	memset(o, 0, sizeof *o);
	o->p = 100 * MV_MMHG;
	o->seed = 1;
	mv_solve_defaults(&o->so, 20, 0);   /* the recipe, then the fast route */
	o->so.nw.tol = FAST_TOL;
	o->so.nw.polish = FAST_POLISH;
	o->so.nw.krylov = FAST_KRYLOV;
	o->so.refine = FAST_REFINE;
	o->nested = FAST_NESTED;
	return mv_clisolve_parse(argc, argv, "p:qhV", longopts, one_option, usage, o, &o->input);
}

/* --recipe: the recipe for every option of the fast route not given. */
static void
recipe(options *o)
{
	mv_solve r;

	if (!o->recipe)
		return;
	mv_solve_defaults(&r, 20, 0);
	if (!o->given_tol)
		o->so.nw.tol = r.nw.tol;
	if (!o->given_polish)
		o->so.nw.polish = r.nw.polish;
	if (!o->given_krylov)
		o->so.nw.krylov = r.nw.krylov;
	if (!o->given_refine)
		o->so.refine = r.refine;
	if (!o->given_nested)
		o->nested = 0;
}

/* The Taylor test table on stdout, at the stream's positions. */
static int
check_jacobian(const options *o, const mv_stream *s, mv_err *e)
{
	double eps[8], err[8], *psi = NULL, *x = NULL;
	mv_equil *q = NULL;
	mv_newton_fn f;
	mv_sparse *J = NULL;
	int i, rc = 1;

	if (mv_equil_new(&q, s, e))
		return 1;
	mv_equil_fn(q, &f);
	if (!(psi = mv_alloc((size_t)f.n, sizeof *psi)) || !(x = mv_alloc((size_t)f.n, sizeof *x)) ||
	    !(J = mv_sparse_new(f.n, o->so.ordering, o->so.strategy))) {
		mv_err_set(e, "out of memory");
		goto done;
	}
	mv_equil_start(q, x);
	for (i = 0; i < 8; i++)
		eps[i] = i == 0 ? 0.1 : eps[i - 1] / 10;
	mv_newton_random(psi, f.n, (unsigned long)o->seed);
	rc = mv_newton_taylor(&f, x, o->p, psi, 8, eps, err, J, e);
	for (i = 0; !rc && i < 8; i++)   /* checked before the first line is printed */
		if (!isfinite(err[i]))
			rc = mv_err_set(e, "--check: the Taylor error at eps %.0e is not finite", eps[i]);
	for (i = 0; !rc && i < 8; i++)
		printf("%.0e %.6e\n", eps[i], err[i]);
done:
	free(psi);
	free(x);
	mv_sparse_free(J);
	mv_equil_free(q);
	return rc;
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
	mv_err e;
	int rc;

	mv_cli_init(argc, argv);
	if ((rc = parse(&o, argc, argv)))
		return rc == 1 ? mv_cli_close_stdout() : mv_cli_usage_status();
	recipe(&o);
	if (o.guess && !o.given_nested)
		o.nested = 0;   /* a start from --guess is its own nested step */
	if (o.guess && o.nested)
		mv_cli_opterr("--guess and --nested exclude each other");
	if (o.guess)
		o.so.smooth = MV_NESTED_SWEEPS;
	if (mv_cli_opterrs())
		return mv_cli_usage_status();
	rc = mv_stream_read_path(&s, o.input, &e) || (o.guess && start_from(o.guess, s, &e)) ||
	     (o.nested && !o.check && mv_solve_nested(&o.so, s, o.p, o.nested, o.given_nested, &e)) ||
	     (o.check ? check_jacobian(&o, s, &e)
	              : mv_solve_stream(&o.so, s, o.p, &e) ||
	                    mv_stream_write(s, stdout, mv_cli_cmdline(), &e));
	mv_stream_free(s);
	if (rc)
		return mv_cli_fail("%s", e.msg);
	return mv_cli_close_stdout();
}
