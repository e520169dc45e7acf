/* mv-info: inspect and validate any mv stream (see mv-info(1)). */
#include <getopt.h>
#include <stdio.h>

#include "mv.h"

static const char purpose[] = "summarise and validate an mv stream";

static void
usage(void)
{
	printf("usage: %s [-q] [--intersections] [file]\n"
	       "%s: %s.\n"
	       "  -q, --quiet      validate only: no report, exit status says\n"
	       "      --intersections  report crossings of the two leaflets instead\n"
	       "  -h, --help       this help;  -V, --version  version\n"
	       "Reads the file operand or stdin.  See mv-info(1).\n",
	       mv_cli_name(), mv_cli_name(), purpose);
}

static void
print_intersections(const mv_intersect *x)
{
	printf("intersections %ld (triangles: anterior %ld, posterior %ld)\n", x->pairs, x->tri_ant,
	       x->tri_post);
	if (x->pairs)
		printf("first: vertices %ld and %ld, near (%.6g, %.6g, %.6g) cm\n", x->first[0], x->first[1],
		       x->where[0], x->where[1], x->where[2]);
}

int
main(int argc, char **argv)
{
	static const struct option longopts[] = {{"quiet", no_argument, NULL, 'q'},
	                                         {"intersections", no_argument, NULL, 'I'},
	                                         {"help", no_argument, NULL, 'h'},
	                                         {"version", no_argument, NULL, 'V'},
	                                         {NULL, 0, NULL, 0}};
	mv_stream *s;
	mv_err e;
	const char *input;
	mv_intersect x;
	int c, quiet = 0, cross = 0, rc, status;

	mv_cli_init(argc, argv);
	while ((c = getopt_long(argc, argv, "qhV", longopts, NULL)) != -1) {
		switch (c) {
		case 'q':
			quiet = 1;
			break;
		case 'I':
			cross = 1;
			break;
		default:
			if (mv_cli_standard(c, usage, &status))
				return status;
		}
	}
	input = mv_cli_operand(argc, argv, 1);
	if (mv_cli_opterrs())
		return mv_cli_usage_status();
	if (mv_stream_read_path(&s, input, &e))
		return mv_cli_fail("%s", e.msg);
	if (mv_info_validate(s, &e))
		rc = 1;
	else if (cross)
		rc = mv_intersect_leaflets(s, &x, &e);
	else
		rc = !quiet && mv_info_report(s, stdout, &e);
	mv_stream_free(s);
	if (rc)
		return mv_cli_fail("%s", e.msg);
	if (cross && !quiet)
		print_intersections(&x);
	if (cross && quiet && x.pairs)   /* -q: the exit status says */
		return 1;
	return mv_cli_close_stdout();
}
