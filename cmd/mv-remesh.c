/* mv-remesh: split long links into pieces no longer than 2 ds, for the
 * fluid (see mv-remesh(1)). */
#include <getopt.h>
#include <stdio.h>

#include "mv.h"

static const char purpose[] = "split long links into equal pieces for the fluid grid";

static void
usage(void)
{
	printf("usage: %s [--ds CM | --dx CM] [-q] [file]\n"
	       "%s: %s.\n"
	       "      --ds CM      target piece length (default 2 pi radius/N)\n"
	       "      --dx CM      fluid mesh width: ds = dx/2\n"
	       "  -q, --quiet      no summary on stderr\n"
	       "  -h, --help       this help;  -V, --version  version\n"
	       "Reads the file operand or stdin, writes stdout.  See mv-remesh(1).\n",
	       mv_cli_name(), mv_cli_name(), purpose);
}

int
main(int argc, char **argv)
{
	static const struct option longopts[] = {
		{"ds", required_argument, NULL, 's'}, {"dx", required_argument, NULL, 'x'},
		{"quiet", no_argument, NULL, 'q'},    {"help", no_argument, NULL, 'h'},
		{"version", no_argument, NULL, 'V'},  {NULL, 0, NULL, 0}};
	mv_remesh_stats st;
	mv_stream *s;
	mv_err e;
	double ds = 0, dx = 0;
	int c, quiet = 0, rc;

	mv_cli_init(argc, argv);
	while ((c = getopt_long(argc, argv, "qhV", longopts, NULL)) != -1) {
		switch (c) {
		case 's':
			mv_cli_opt_positive("ds", optarg, "cm", &ds);
			break;
		case 'x':
			mv_cli_opt_positive("dx", optarg, "cm", &dx);
			break;
		case 'q':
			quiet = 1;
			break;
		case 'h':
			usage();
			return 0;
		case 'V':
			return mv_cli_version();
		default:
			mv_cli_opterr("bad option");
		}
	}
	if (ds > 0 && dx > 0)
		mv_cli_opterr("--ds and --dx exclude each other");
	if (argc - optind > 1)
		mv_cli_opterr("at most one input file");
	if (mv_cli_opterrs())
		return mv_cli_usage_status();
	if (dx > 0)
		ds = dx / 2;

	if (mv_stream_read_path(&s, optind < argc ? argv[optind] : NULL, &e))
		return mv_cli_fail("%s", e.msg);
	rc = (!(ds > 0) && mv_remesh_default_ds(s, &ds, &e)) || mv_remesh_split(s, ds, &st, &e) ||
	     mv_stream_write(s, stdout, mv_cli_cmdline(), &e);
	mv_stream_free(s);
	if (rc)
		return mv_cli_fail("%s", e.msg);
	mv_cli_note(quiet, "ds %.10g cm: %ld links split, %ld new vertices, at most %ld pieces", ds,
	            st.split, st.added, st.maxpieces);
	return mv_cli_close_stdout();
}
