/* clisolve.h: what the solving programs (mv-equilibrium, mv-constitute)
 * share on the command line: the Newton and UMFPACK options, their help
 * lines, the progress log and the summary on stderr.  One of the two
 * library modules that print (with base/cli): it writes the programs'
 * help and progress lines, it never exits. */
#ifndef MV_CLISOLVE_H
#define MV_CLISOLVE_H

#include "design/equil.h"
#include "base/err.h"
#include "design/newton.h"
#include "stream/stream.h"

struct option;   /* <getopt.h> */

typedef struct {
	mv_newton_opts nw;
	int ordering, strategy;   /* MV_ORDER_*, MV_STRAT_* */
	int factor;               /* MV_FACTOR_* (auto) */
	long refine;              /* UMFPACK iterative refinement steps (2) */
	int quiet;
	int smooth;               /* block-Jacobi sweeps on the guess before Newton (0) */
} mv_clisolve;

/* getopt_long codes of the shared long options. */
enum { MV_SO_TOL = 300, MV_SO_RTOL, MV_SO_POLISH, MV_SO_STALL, MV_SO_MAXIT, MV_SO_HALVE,
       MV_SO_LINE, MV_SO_CONT, MV_SO_EASY, MV_SO_ORDER, MV_SO_STRAT, MV_SO_KRYLOV,
       MV_SO_REFINE, MV_SO_FACTOR };

/* Entries for a program's struct option table. */
#define MV_CLISOLVE_LONGOPTS                                                         \
	{"tol", required_argument, NULL, MV_SO_TOL},                                     \
	{"rtol", required_argument, NULL, MV_SO_RTOL},                                   \
	{"polish", required_argument, NULL, MV_SO_POLISH},                               \
	{"stall", required_argument, NULL, MV_SO_STALL},                                 \
	{"max-iter", required_argument, NULL, MV_SO_MAXIT},                              \
	{"max-halvings", required_argument, NULL, MV_SO_HALVE},                          \
	{"line-search", required_argument, NULL, MV_SO_LINE},                            \
	{"max-continuations", required_argument, NULL, MV_SO_CONT},                      \
	{"easy-pressure", required_argument, NULL, MV_SO_EASY},                          \
	{"ordering", required_argument, NULL, MV_SO_ORDER},                              \
	{"strategy", required_argument, NULL, MV_SO_STRAT},                              \
	{"krylov", required_argument, NULL, MV_SO_KRYLOV},                               \
	{"refine", required_argument, NULL, MV_SO_REFINE},                               \
	{"factor", required_argument, NULL, MV_SO_FACTOR},                               \
	{"quiet", no_argument, NULL, 'q'}

/* Defaults: the recipe of newton.h, with these continuation settings. */
void mv_clisolve_defaults(mv_clisolve *c, long maxcont, double p_easy);
/* Handles one shared option (getopt code c, its argument); errors go to
 * mv_cli_opterr.  Returns 1 if c was a shared option. */
int mv_clisolve_option(mv_clisolve *c, int code, const char *arg);
/* Prints the shared options' help lines (defaults from c). */
void mv_clisolve_usage(const mv_clisolve *c);
/* A matrix of order n for the Newton steps, with c's ordering, strategy,
 * refinement and factorization; NULL when out of memory. */
mv_sparse *mv_clisolve_matrix(const mv_clisolve *c, long n);
/* Solves F(x; p) = 0 for the problem q with progress on stderr, then the
 * summary lines; x in: start, out: solution. */
int mv_clisolve_run(mv_clisolve *c, mv_equil *q, double p, double *x, mv_newton_result *r,
                    mv_err *e);

/* The skeleton's option loop: getopt_long over argv, -h (usage(ctx),
 * then 1), -V (version, then 1), every other option to one(ctx, code,
 * arg); then at most one operand into *input.  0 run, 1 stop with the
 * status of mv_cli_close_stdout (the help or version is out), 2 usage
 * error (messages already out). */
int mv_clisolve_parse(int argc, char **argv, const char *shortopts, const struct option *longopts,
                      void (*one)(void *ctx, int code, const char *arg),
                      void (*usage)(const void *ctx), void *ctx, const char **input);
/* Builds the problem from s, solves at p (progress on stderr) and stores
 * the solution into s: positions, link columns length and tension,
 * metadata pressure, residual, iterations. */
int mv_clisolve_stream(mv_clisolve *c, mv_stream *s, double p, mv_err *e);
/* The nested iteration of nested.h (mv_nested) with the program's
 * options for the coarse solves and a line per level on stderr; c->smooth
 * set for the solve of s itself. */
int mv_clisolve_nested(mv_clisolve *c, mv_stream *s, double p, long nmin, int strict,
                       mv_err *e);

#endif
