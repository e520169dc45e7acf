/* clisolve.c: shared solver options, log and summary (clisolve.h). */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/cli.h"
#include "design/clisolve.h"
#include "base/clock.h"
#include "design/equil.h"
#include "base/err.h"
#include "design/nested.h"
#include "design/newton.h"
#include "base/opt.h"
#include "design/sparse.h"
#include "stream/stream.h"

void
mv_clisolve_defaults(mv_clisolve *c, long maxcont, double p_easy)
{
	memset(c, 0, sizeof *c);
	mv_newton_defaults(&c->nw);
	c->nw.maxcont = maxcont;
	c->nw.p_easy = p_easy;
	c->ordering = MV_ORDER_AUTO;   /* METIS: half AMD's flops at N = 512 (bench/results/equilibrium-full.txt) */
	c->strategy = MV_STRAT_AUTO;
	c->refine = 2;   /* UMFPACK's default */
}

static void
opt_nonneg(const char *name, const char *arg, int zero_ok, double *v)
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

int
mv_clisolve_option(mv_clisolve *c, int code, const char *arg)
{
	long v = 0;

	switch (code) {
	case MV_SO_TOL: opt_nonneg("tol", arg, 0, &c->nw.tol); break;
	case MV_SO_RTOL: opt_nonneg("rtol", arg, 1, &c->nw.rtol); break;
	case MV_SO_POLISH: mv_cli_opt_long("polish", arg, 0, LONG_MAX, &c->nw.polish); break;
	case MV_SO_STALL: opt_nonneg("stall", arg, 1, &c->nw.stall); break;
	case MV_SO_MAXIT: mv_cli_opt_long("max-iter", arg, 1, LONG_MAX, &c->nw.maxit); break;
	case MV_SO_CONT: mv_cli_opt_long("max-continuations", arg, 0, LONG_MAX, &c->nw.maxcont); break;
	case MV_SO_KRYLOV: mv_cli_opt_long("krylov", arg, 0, LONG_MAX, &c->nw.krylov); break;
	case MV_SO_REFINE: mv_cli_opt_long("refine", arg, 0, LONG_MAX, &c->refine); break;
	case MV_SO_HALVE:
		mv_cli_opt_long("max-halvings", arg, 0, LONG_MAX, &v);
		c->nw.maxhalve = v > 60 ? 60 : (int)v;
		break;
	case MV_SO_EASY:
		if (mv_opt_pressure(arg, &c->nw.p_easy))
			mv_cli_opterr("--easy-pressure %s: expected a pressure in mmHg", arg);
		break;
	case MV_SO_LINE:
		opt_word("line-search", arg,
		         !strcmp(arg, "first") ? MV_LINE_FIRST : !strcmp(arg, "best") ? MV_LINE_BEST : -1,
		         &c->nw.line);
		break;
	case MV_SO_ORDER: opt_word("ordering", arg, mv_sparse_ordering_code(arg), &c->ordering); break;
	case MV_SO_STRAT: opt_word("strategy", arg, mv_sparse_strategy_code(arg), &c->strategy); break;
	case MV_SO_FACTOR:
		opt_word("factor", arg,
		         !strcmp(arg, "auto") ? MV_FACTOR_AUTO : !strcmp(arg, "lu") ? MV_FACTOR_LU : -1,
		         &c->factor);
		break;
	case 'q': c->quiet = 1; break;
	default: return 0;
	}
	return 1;
}

void
mv_clisolve_usage(const mv_clisolve *c)
{
	char stall[32] = "0: off", krylov[32] = "0: off";

	if (c->nw.stall > 0)
		snprintf(stall, sizeof stall, "%g; 0: off", c->nw.stall);
	if (c->nw.krylov > 0)
		snprintf(krylov, sizeof krylov, "%ld; 0: off", c->nw.krylov);
	printf("      --tol F                 converged when |F| < F dyn (%g)\n"
	       "      --rtol R                or when |F| < R |F0| (0: off)\n"
	       "      --polish N              steps after convergence, at most (%ld)\n"
	       "      --stall F               once converged, stop when a step gains < F\n"
	       "                              (%s)\n"
	       "      --max-iter N            Newton steps per pressure, at most (%ld)\n"
	       "      --max-halvings N        line search down to s = 2^-N (%d)\n"
	       "      --line-search first|best  first decrease (default) or best halving\n"
	       "      --max-continuations N   continuation solves, at most (%ld)\n"
	       "      --easy-pressure P       continuation start, mmHg (%g)\n"
	       "      --factor auto|lu        auto: Cholesky (CHOLMOD) of a symmetric definite\n"
	       "                              Jacobian (p = 0), else LU (UMFPACK); lu: always LU\n"
	       "      --ordering auto|amd|metis|cholmod|best|none  fill-reducing ordering\n"
	       "                              (auto: amd below 10000 unknowns, else metis)\n"
	       "      --strategy auto|symmetric|unsymmetric    UMFPACK strategy (auto)\n"
	       "      --refine N              iterative refinement steps (%ld)\n"
	       "      --krylov M              inexact Newton: GMRES (M iterations at most)\n"
	       "                              on the last factors (%s)\n"
	       "  -q, --quiet                 no progress on stderr\n",
	       c->nw.tol, c->nw.polish, stall, c->nw.maxit, c->nw.maxhalve, c->nw.maxcont,
	       c->nw.p_easy / MV_MMHG, c->refine, krylov);
}

static void
log_step(void *ctx, const mv_newton_step *st)
{
	const mv_clisolve *c = ctx;

	if (st->start)
		mv_cli_note(c->quiet, "p = %.9g dyn/cm^2 (%.6g mmHg): %4ld %.6e", st->p,
		            st->p / MV_MMHG, st->iter, st->res);
	else
		mv_cli_note(c->quiet, "%4ld %.6e %-12.9g %.4f", st->iter, st->res, st->s, st->sec);
}

static void
summary(const mv_clisolve *c, const mv_newton_result *r, const mv_sparse *J)
{
	mv_sparse_stats st;

	mv_sparse_get_stats(J, &st);
	mv_cli_note(c->quiet,
	            "converged: |F| %.6e dyn in %ld iterations (%ld continuation solves); "
	            "unknowns %ld nnz(J) %ld nnz(L+U) %.0f flops %.3g ordering %s strategy %s",
	            r->res, r->iterations, r->continuations, st.n, st.nnz, st.lu_nnz, st.flops,
	            mv_sparse_ordering_name(st.ordering_used),
	            mv_sparse_strategy_name(st.strategy_used));
	mv_cli_note(c->quiet,
	            "seconds: assembly %.4f symbolic %.4f (x%ld) numeric %.4f (x%ld) solve %.4f "
	            "(x%ld) line-search %.4f total %.4f gmres %ld loads %ld cholesky %ld",
	            r->t_assemble, st.t_symbolic, st.nsymbolic, st.t_numeric, st.nnumeric, st.t_solve,
	            st.nsolve, r->t_line, r->t_total, r->krylov_its, r->loads, st.ncholesky);
}

mv_sparse *
mv_clisolve_matrix(const mv_clisolve *c, long n)
{
	mv_sparse *J = mv_sparse_new(n, c->ordering, c->strategy);

	if (J) {
		mv_sparse_set_refine(J, (int)(c->refine > 100 ? 100 : c->refine));
		mv_sparse_set_factor(J, c->factor);
	}
	return J;
}

int
mv_clisolve_run(mv_clisolve *c, mv_equil *q, double p, double *x, mv_newton_result *r,
                mv_err *e)
{
	mv_newton_fn f;
	mv_sparse *J;
	int rc;

	mv_equil_fn(q, &f);
	if (c->smooth > 0) {
		double res[2], t0 = mv_clock_now();
		if (mv_equil_smooth(q, x, p, c->smooth, 0.5, res, e))
			return 1;
		mv_cli_note(c->quiet, "smoothed the guess: |F| %.6e -> %.6e (%.3f s)", res[0], res[1],
		            mv_clock_now() - t0);
	}
	if (!(J = mv_clisolve_matrix(c, f.n)))
		return mv_err_set(e, "out of memory");
	c->nw.report = log_step;
	c->nw.rctx = c;
	rc = mv_newton_solve(&f, x, p, &c->nw, J, r, e);
	if (!rc)
		summary(c, r, J);
	mv_sparse_free(J);
	return rc;
}

int
mv_clisolve_parse(int argc, char **argv, const char *shortopts, const struct option *longopts,
                  void (*one)(void *ctx, int code, const char *arg),
                  void (*usage)(const void *ctx), void *ctx, const char **input)
{
	int c;

	while ((c = getopt_long(argc, argv, shortopts, longopts, NULL)) != -1) {
		if (c == 'h') {
			usage(ctx);
			return 1;
		}
		if (c == 'V') {
			mv_cli_version();
			return 1;
		}
		one(ctx, c, optarg);
	}
	if (argc - optind > 1)
		mv_cli_opterr("at most one input file");
	*input = optind < argc ? argv[optind] : NULL;
	return mv_cli_opterrs() ? 2 : 0;
}

int
mv_clisolve_stream(mv_clisolve *c, mv_stream *s, double p, mv_err *e)
{
	mv_equil *q = NULL;
	mv_equil_sizes z;
	mv_newton_result r;
	double *x = NULL;
	int rc = 1;

	if (mv_equil_new(&q, s, e))
		return 1;
	mv_equil_get_sizes(q, &z);
	if (!(x = mv_alloc((size_t)z.unknowns, sizeof *x))) {
		mv_err_set(e, "out of memory");
		goto done;
	}
	mv_equil_start(q, x);
	if (mv_clisolve_run(c, q, p, x, &r, e) || mv_equil_store(q, x, s, e))
		goto done;
	mv_meta_set_double(s, "pressure", p);
	mv_meta_set(s, "residual", "%.6e", r.res);
	mv_meta_set(s, "iterations", "%ld", r.iterations);
	rc = 0;
done:
	free(x);
	mv_equil_free(q);
	return rc;
}

/* mv_nested's coarse solve: the stream solve of the program's options
 * with nested.h's coarse Newton options, quietly. */
static int
nested_solve(void *ctx, mv_stream *m, double p, const mv_newton_opts *nw, int smooth, mv_err *e)
{
	mv_clisolve *c = ctx;
	mv_newton_opts fine = c->nw;
	int quiet = c->quiet, rc;

	c->nw = *nw, c->smooth = smooth, c->quiet = 1;
	rc = mv_clisolve_stream(c, m, p, e);
	c->nw = fine, c->quiet = quiet;
	return rc;
}

static void
nested_report(void *ctx, long N, const mv_stream *m, double seconds, const char *why)
{
	const mv_clisolve *c = ctx;

	if (why) {
		if (N > 0)
			mv_cli_note(c->quiet, "no nested iteration (%s): solving at N = %ld alone", why, N);
		else
			mv_cli_note(c->quiet, "no nested iteration (%s): solving the stream alone", why);
		return;
	}
	mv_cli_note(c->quiet, "nested: N = %ld solved: |F| %s dyn in %s steps (%.3f s)", N,
	            mv_meta_get(m, "residual"), mv_meta_get(m, "iterations"), seconds);
}

int
mv_clisolve_nested(mv_clisolve *c, mv_stream *s, double p, long nmin, int strict, mv_err *e)
{
	mv_nested_ops ops = {nested_solve, nested_report, c};
	int levels;
	long N;

	/* a bad N is the stream's fault, not that of an option not given */
	if (!strict && mv_meta_get(s, "N") && mv_meta_long(s, "N", &N, e))
		return 1;
	if (mv_nested(s, p, nmin, strict, &c->nw, &ops, &levels, e))
		return strict ? mv_err_prefix(e, "--nested") : mv_err_prefix(e, "nested iteration (--nested 0: none)");
	if (levels)
		c->smooth = MV_NESTED_SWEEPS;
	return 0;
}
