/* mv-info: inspect and validate any mv stream (see mv-info(1)). */
#include <getopt.h>
#include <stdio.h>

#include "mv.h"

static const char purpose[] = "summarise and validate an mv stream";

static void
usage(void)
{
	printf("usage: %s [-q] [file]\n"
	       "%s: %s.\n"
	       "  -q, --quiet      validate only: no report, exit status says\n"
	       "  -h, --help       this help;  -V, --version  version\n"
	       "Reads the file operand or stdin.  See mv-info(1).\n",
	       mv_cli_name(), mv_cli_name(), purpose);
}

int
main(int argc, char **argv)
{
	static const struct option longopts[] = {{"quiet", no_argument, NULL, 'q'},
	                                         {"help", no_argument, NULL, 'h'},
	                                         {"version", no_argument, NULL, 'V'},
	                                         {NULL, 0, NULL, 0}};
	mv_stream *s;
	mv_err e;
	int c, quiet = 0, rc;

	mv_cli_init(argc, argv);
	while ((c = getopt_long(argc, argv, "qhV", longopts, NULL)) != -1) {
		switch (c) {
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
	if (argc - optind > 1)
		mv_cli_opterr("at most one input file");
	if (mv_cli_opterrs())
		return mv_cli_usage_status();
	if (mv_stream_read_path(&s, optind < argc ? argv[optind] : NULL, &e))
		return mv_cli_fail("%s", e.msg);
	rc = !quiet && mv_info_report(s, stdout, &e);
	mv_stream_free(s);
	if (rc)
		return mv_cli_fail("%s", e.msg);
	return mv_cli_close_stdout();
}
