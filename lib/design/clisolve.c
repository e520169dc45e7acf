/* clisolve.c: the solving programs' shared options and their help
 * lines (clisolve.h); the solve itself is design/solve. */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "base/cli.h"
#include "base/opt.h"
#include "design/clisolve.h"
#include "design/newton.h"
#include "design/sparse.h"

static void
opt_word(const char *name, const char *arg, int code, int *v)
{
	if (code < 0)
		mv_cli_opterr("--%s %s: unknown value", name, arg);
	else
		*v = code;
}

int
mv_clisolve_option(mv_solve *c, int code, const char *arg)
{
	long v = 0;

	switch (code) {
	case MV_SO_TOL: mv_cli_opt_positive("tol", arg, "dyn", &c->nw.tol); break;
	case MV_SO_RTOL: mv_cli_opt_nonneg("rtol", arg, NULL, &c->nw.rtol); break;
	case MV_SO_POLISH: mv_cli_opt_long("polish", arg, 0, LONG_MAX, &c->nw.polish); break;
	case MV_SO_STALL: mv_cli_opt_nonneg("stall", arg, NULL, &c->nw.stall); break;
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
mv_clisolve_usage(const mv_solve *c)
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
