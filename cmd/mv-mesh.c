/* mv-mesh: the leaflet fiber mesh, chordae trees and coefficients of the
 * design problem, from a ring stream (see mv-mesh(1)). */
#include <getopt.h>
#include <stdio.h>

#include "mv.h"

static const char purpose[] = "build the valve's fiber mesh and chordae trees from a ring";

static void
usage(void)
{
	printf("usage: %s [-N n] [--params file] [--param key=value ...] [ring.mv]\n"
	       "%s: %s.\n"
	       "  -N N                 require the ring to have N points\n"
	       "      --params FILE    coefficients on top of data/params/default.txt\n"
	       "  -P, --param K=V      override one coefficient (repeatable)\n"
	       "  -h, --help           this help;  -V, --version  version\n"
	       "Reads the ring stream from the file operand or stdin.  See mv-mesh(1).\n",
	       mv_cli_name(), mv_cli_name(), purpose);
}

int
main(int argc, char **argv)
{
	static const struct option longopts[] = {
		{"params", required_argument, NULL, 'f'}, {"param", required_argument, NULL, 'P'},
		{"help", no_argument, NULL, 'h'},         {"version", no_argument, NULL, 'V'},
		{NULL, 0, NULL, 0}};
	const char *sets[64], *file = NULL, *input;
	mv_stream *ring = NULL, *s = NULL;
	mv_params p;
	mv_err e;
	long want_N = 0, N;
	int c, nsets = 0, i, rc;

	mv_cli_init(argc, argv);
	while ((c = getopt_long(argc, argv, "N:P:hV", longopts, NULL)) != -1) {
		switch (c) {
		case 'N':
			if (mv_opt_long(optarg, &want_N) || want_N < 32 || !mv_opt_is_pow2(want_N))
				mv_cli_opterr("-N %s: expected a power of two >= 32", optarg);
			break;
		case 'f':
			file = optarg;
			break;
		case 'P':
			if (nsets == 64)
				mv_cli_opterr("too many --param options (64 at most)");
			else
				sets[nsets++] = optarg;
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
	input = optind < argc ? argv[optind] : NULL;

	if (mv_params_defaults(&p, &e) || (file && mv_params_read(&p, file, 0, &e)))
		return mv_cli_fail("%s", e.msg);
	for (i = 0; i < nsets; i++)
		if (mv_params_set(&p, sets[i], &e))
			mv_cli_opterr("%s", e.msg);
	if (mv_cli_opterrs())
		return mv_cli_usage_status();
	if (mv_stream_read_path(&ring, input, &e))
		return mv_cli_fail("%s", e.msg);
	if (want_N && !mv_meta_long(ring, "N", &N, &e) && N != want_N) {
		mv_stream_free(ring);
		return mv_cli_fail("the ring has N = %ld, -N asks for %ld", N, want_N);
	}
	rc = mv_mesh_build(ring, &p, &s, &e) || mv_stream_write(s, stdout, mv_cli_cmdline(), &e);
	mv_stream_free(ring);
	mv_stream_free(s);
	if (rc)
		return mv_cli_fail("%s", e.msg);
	return mv_cli_close_stdout();
}
