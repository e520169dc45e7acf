/* cli.h: what every program shares: its name, diagnostics in one shape,
 * provenance for the stream, a checked close of stdout.  The functions
 * print but never exit; programs return their results from main. */
#ifndef MV_CLI_H
#define MV_CLI_H

#include <limits.h>   /* LONG_MAX: mv_cli_opt_long without an upper bound */

/* Remembers the program name (basename of argv[0]) and its command line. */
void mv_cli_init(int argc, char **argv);
/* Unless OMP_WAIT_POLICY or GOMP_SPINCOUNT is set: sets OMP_WAIT_POLICY
 * passive and starts the program again (libgomp reads it once, at load),
 * so idle threads sleep instead of spinning.  Call first thing in main,
 * before any input is read; returns (and threads spin) if that fails. */
void mv_cli_wait_passive(char **argv);
const char *mv_cli_name(void);
/* The command line as one string, for the stream's provenance comment. */
const char *mv_cli_cmdline(void);
/* "prog: msg" on stderr; returns 1 (the input/numerical failure status). */
int mv_cli_fail(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* Records one option error ("prog: msg"); all are reported, then
 * mv_cli_usage_status() returns 2 if any were recorded. */
void mv_cli_opterr(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
int mv_cli_opterrs(void);
int mv_cli_usage_status(void);
/* The end of every program's option switch (its default: case): -h
 * prints usage and -V the version, both ending the program with the
 * status of mv_cli_close_stdout (0, or 1 on a write error); anything else
 * is an option error.  Returns 1 when main should return *status now. */
int mv_cli_standard(int c, void (*usage)(void), int *status);
/* An option getopt refused ('?': it printed "prog: unrecognized option
 * '--x'" or the like, one line) counts as an option error. */
void mv_cli_badopt(int c);
/* The optional input operand after the options (NULL: stdin); more than
 * max operands (0 or 1) is an option error. */
const char *mv_cli_operand(int argc, char **argv, int max);
/* "prog (mvtools) VERSION" on stdout; returns 0. */
int mv_cli_version(void);
/* Informational line on stderr unless quiet: "prog: msg". */
void mv_cli_note(int quiet, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Flush and close stdout, checking for write errors (a full disk in a
 * pipeline is an error).  Returns 0 or 1 after a message. */
int mv_cli_close_stdout(void);
/* Parses the value arg of option --opt into *v, recording an option error
 * "--opt arg: expected a number > 0 (unit)" unless it is finite and > 0;
 * unit NULL: a pure number, no "(unit)". */
void mv_cli_opt_positive(const char *opt, const char *arg, const char *unit, double *v);
/* The same for a number >= 0. */
void mv_cli_opt_nonneg(const char *opt, const char *arg, const char *unit, double *v);
/* Parses the value arg of option opt (its name without dashes; one
 * letter is a short option) into *v, recording an option error
 * "--opt arg: expected a whole number in lo..hi" (">= lo" where hi is
 * LONG_MAX) unless it is a whole number in lo..hi.  Returns 0 if taken. */
int mv_cli_opt_long(const char *opt, const char *arg, long lo, long hi, long *v);

#endif
