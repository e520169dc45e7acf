/* clisolve.h: what the solving programs (mv-equilibrium, mv-constitute,
 * mv-fit) share on the command line: the Newton and sparse-solver
 * options of design/solve and their help lines.  It prints the help
 * (as base/cli does), it never exits. */
#ifndef MV_CLISOLVE_H
#define MV_CLISOLVE_H

#include "design/solve.h"

struct option;   /* <getopt.h> */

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

/* Handles one shared option (getopt code c, its argument); errors go to
 * mv_cli_opterr.  Returns 1 if c was a shared option. */
int mv_clisolve_option(mv_solve *c, int code, const char *arg);
/* Prints the shared options' help lines (defaults from c). */
void mv_clisolve_usage(const mv_solve *c);

/* The skeleton's option loop: getopt_long over argv, -h (usage(ctx),
 * then 1), -V (version, then 1), every other option to one(ctx, code,
 * arg); then at most one operand into *input.  0 run, 1 stop with the
 * status of mv_cli_close_stdout (the help or version is out), 2 usage
 * error (messages already out). */
int mv_clisolve_parse(int argc, char **argv, const char *shortopts, const struct option *longopts,
                      void (*one)(void *ctx, int code, const char *arg),
                      void (*usage)(const void *ctx), void *ctx, const char **input);

#endif
