/* cli.c: program name, diagnostics and a checked stdout, shared by cmd/. */
#include <errno.h>
#include <getopt.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <unistd.h>

#include "base/cli.h"
#include "base/opt.h"
#include "base/text.h"
#include "base/version.h"

static const char *prog = "mv";
static char cmdline[4096];
static int nopterr;

void
mv_cli_init(int argc, char **argv)
{
	char *slash;
	size_t len = 0;
	int i;

	if (argc > 0 && argv[0]) {
		slash = strrchr(argv[0], '/');
		prog = slash ? slash + 1 : argv[0];
		argv[0] = slash ? slash + 1 : argv[0];   /* getopt's messages name prog, not a path */
	}
	cmdline[0] = 0;
	/* shown as \xHH: a newline in an argument (a path) would end the provenance
	 * comment and put the rest of the line into the stream as data */
	for (i = 0; i < argc && len + 2 < sizeof cmdline; i++) {
		if (i)
			cmdline[len++] = ' ';
		len += mv_text_shown(cmdline + len, sizeof cmdline - len, i ? argv[i] : prog, 0);
	}
}

/* The kernel names a process after the file it executes: started again
 * through /proc/self/exe it is "exe" in ps, pgrep and top, so it takes
 * back the name of its argv[0]. */
static void
keep_name(const char *argv0)
{
	char comm[32] = "";
	const char *slash = argv0 ? strrchr(argv0, '/') : NULL;
	FILE *f = fopen("/proc/self/comm", "r");

	if (!f)
		return;
	if (!fgets(comm, sizeof comm, f))
		comm[0] = 0;
	fclose(f);
	if (argv0 && !strcmp(comm, "exe\n"))
		prctl(PR_SET_NAME, slash ? slash + 1 : argv0, 0, 0, 0);
}

/* Spinning threads cost most where the cores are shared: a waiting
 * thread takes a core from the one it waits for (a 2-thread chamber run
 * on 2 shared cores took 2.5x the time of a passive one). */
void
mv_cli_wait_passive(char **argv)
{
	if (getenv("OMP_WAIT_POLICY") || getenv("GOMP_SPINCOUNT")) {
		keep_name(argv[0]);
		return;
	}
	if (!setenv("OMP_WAIT_POLICY", "passive", 1))
		execv("/proc/self/exe", argv);
}

const char *
mv_cli_name(void)
{
	return prog;
}

const char *
mv_cli_cmdline(void)
{
	return cmdline;
}

/* Control bytes of a quoted input (a key, a token, a path) are shown as
 * \xHH, never sent to the terminal; other bytes (UTF-8 paths) pass. */
static void
vsay(const char *fmt, va_list ap)
{
	char msg[2048], out[4 * sizeof msg];

	vsnprintf(msg, sizeof msg, fmt, ap);
	mv_text_shown(out, sizeof out, msg, 0);
	fprintf(stderr, "%s: %s\n", prog, out);
}

int
mv_cli_fail(const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsay(fmt, ap);
	va_end(ap);
	return 1;
}

void
mv_cli_opterr(const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vsay(fmt, ap);
	va_end(ap);
	nopterr++;
}

int
mv_cli_opterrs(void)
{
	return nopterr;
}

int
mv_cli_usage_status(void)
{
	if (!nopterr)
		return 0;
	fprintf(stderr, "Try '%s --help' for more information.\n", prog);
	return 2;
}

int
mv_cli_standard(int c, void (*usage)(void), int *status)
{
	*status = 0;
	if (c == 'h')
		usage();
	else if (c == 'V')
		mv_cli_version();
	else
		mv_cli_badopt(c);
	if (c == 'h' || c == 'V')
		*status = mv_cli_close_stdout();   /* `--help >/dev/full` fails as any output does */
	return c == 'h' || c == 'V';
}

void
mv_cli_badopt(int c)
{
	/* getopt has said which option and what is wrong: count it only */
	if (c == '?' || c == ':')
		nopterr++;
	else
		mv_cli_opterr("option '%c' (%d) is not handled", c > 32 && c < 127 ? c : '?', c);
}

const char *
mv_cli_operand(int argc, char **argv, int max)
{
	if (argc - optind > max) {
		if (max)
			mv_cli_opterr("at most one input file");
		else
			mv_cli_opterr("unexpected operand '%s'", argv[optind]);
	}
	return optind < argc ? argv[optind] : NULL;
}

int
mv_cli_version(void)
{
	printf("%s (mvtools) %s\n", prog, MV_VERSION);
	return 0;
}

void
mv_cli_note(int quiet, const char *fmt, ...)
{
	va_list ap;

	if (quiet)
		return;
	va_start(ap, fmt);
	vsay(fmt, ap);
	va_end(ap);
}

int
mv_cli_close_stdout(void)
{
	if (fflush(stdout) || ferror(stdout) || fclose(stdout))
		return mv_cli_fail("write error on standard output: %s", strerror(errno));
	return 0;
}

static void
opt_number(const char *opt, const char *arg, const char *unit, int zero_ok, double *v)
{
	if (mv_opt_double(arg, v) || !(zero_ok ? *v >= 0 : *v > 0))
		mv_cli_opterr("--%s %s: expected a number %s 0%s%s%s", opt, arg, zero_ok ? ">=" : ">",
		              unit ? " (" : "", unit ? unit : "", unit ? ")" : "");
}

void
mv_cli_opt_positive(const char *opt, const char *arg, const char *unit, double *v)
{
	opt_number(opt, arg, unit, 0, v);
}

void
mv_cli_opt_nonneg(const char *opt, const char *arg, const char *unit, double *v)
{
	opt_number(opt, arg, unit, 1, v);
}

int
mv_cli_opt_long(const char *opt, const char *arg, long lo, long hi, long *v)
{
	const char *dashes = opt[0] && !opt[1] ? "-" : "--";
	long l;

	if (!mv_opt_long(arg, &l) && l >= lo && l <= hi) {
		*v = l;
		return 0;
	}
	if (hi == LONG_MAX)
		mv_cli_opterr("%s%s %s: expected a whole number >= %ld", dashes, opt, arg, lo);
	else
		mv_cli_opterr("%s%s %s: expected a whole number in %ld..%ld", dashes, opt, arg, lo, hi);
	return 1;
}
