/* mv-vtk: any stream as a VTK PolyData file for ParaView and VisIt, or a
 * segment table for gnuplot (see mv-vtk(1)). */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "mv.h"

static const char purpose[] = "convert a stream to a VTK PolyData file";

static void
usage(void)
{
	printf("usage: %s [-f legacy|xml|segments] [file]\n"
	       "%s: %s.\n"
	       "  -f, --format F   legacy (ASCII .vtk, default), xml (.vtp) or\n"
	       "                   segments (a table for gnuplot)\n"
	       "  -h, --help       this help;  -V, --version  version\n"
	       "Reads the file operand or stdin, writes stdout.  See mv-vtk(1).\n",
	       mv_cli_name(), mv_cli_name(), purpose);
}

int
main(int argc, char **argv)
{
	static const struct option longopts[] = {{"format", required_argument, NULL, 'f'},
	                                         {"help", no_argument, NULL, 'h'},
	                                         {"version", no_argument, NULL, 'V'},
	                                         {NULL, 0, NULL, 0}};
	static const char *formats[] = {"legacy", "xml", "segments"};
	mv_stream *s;
	mv_err e;
	int c, fmt = MV_VTK_LEGACY, rc;

	mv_cli_init(argc, argv);
	while ((c = getopt_long(argc, argv, "f:hV", longopts, NULL)) != -1) {
		switch (c) {
		case 'f':
			for (fmt = 0; fmt < 3 && strcmp(optarg, formats[fmt]); fmt++)
				;
			if (fmt == 3)
				mv_cli_opterr("--format %s: expected legacy, xml or segments", optarg);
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
	rc = mv_vtk_write(s, stdout, fmt, &e);
	mv_stream_free(s);
	if (rc)
		return mv_cli_fail("%s", e.msg);
	return mv_cli_close_stdout();
}
