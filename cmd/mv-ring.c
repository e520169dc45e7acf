/* mv-ring: the lima-bean valve ring (see mv-ring(1)). */
#include <getopt.h>
#include <math.h>
#include <stdio.h>

#include "mv.h"

static const char purpose[] = "emit the valve ring as an mv stream";

static void
usage(void)
{
	printf("usage: %s [-N points] [--radius cm] [--dip d] [--anterior-angle deg]\n"
	       "%s: %s.\n"
	       "  -N, --points N          ring points, even, 4 .. 16777216 (default 128)\n"
	       "      --radius CM         ring radius r (default 2.1885241 cm)\n"
	       "      --dip D             anterior dip rho_dip (default 0.75)\n"
	       "      --anterior-angle DEG  angle the anterior leaflet spans (default 150)\n"
	       "  -h, --help              this help;  -V, --version  version\n"
	       "See mv-ring(1).\n",
	       mv_cli_name(), mv_cli_name(), purpose);
}

int
main(int argc, char **argv)
{
	static const struct option longopts[] = {
		{"points", required_argument, NULL, 'N'}, {"radius", required_argument, NULL, 'r'},
		{"dip", required_argument, NULL, 'd'},    {"anterior-angle", required_argument, NULL, 'a'},
		{"help", no_argument, NULL, 'h'},         {"version", no_argument, NULL, 'V'},
		{NULL, 0, NULL, 0}};
	mv_ring_opts o;
	mv_stream *s;
	mv_err e;
	double deg = 150;
	int c, status;

	mv_cli_init(argc, argv);
	mv_ring_defaults(&o);
	while ((c = getopt_long(argc, argv, "N:hV", longopts, NULL)) != -1) {
		switch (c) {
		case 'N':
			if (!mv_cli_opt_long("N", optarg, 4, 1L << 24, &o.N) && o.N % 2)
				mv_cli_opterr("-N %s: expected an even number of points", optarg);
			break;
		case 'r':
			if (mv_opt_double(optarg, &o.radius) || o.radius <= 0)
				mv_cli_opterr("--radius %s: expected a positive length in cm", optarg);
			break;
		case 'd':
			if (mv_opt_double(optarg, &o.dip) || o.dip < 0 || o.dip >= 1)
				mv_cli_opterr("--dip %s: expected a number in [0, 1)", optarg);
			break;
		case 'a':
			if (mv_opt_double(optarg, &deg) || deg <= 0 || deg >= 360)
				mv_cli_opterr("--anterior-angle %s: expected degrees in (0, 360)", optarg);
			break;
		default:
			if (mv_cli_standard(c, usage, &status))
				return status;
		}
	}
	mv_cli_operand(argc, argv, 0);
	if (mv_cli_opterrs())
		return mv_cli_usage_status();
	o.anterior = deg * M_PI / 180;
	if (mv_ring_build(&o, &s, &e))
		return mv_cli_fail("%s", e.msg);
	if (mv_stream_write(s, stdout, mv_cli_cmdline(), &e)) {
		mv_stream_free(s);
		return mv_cli_fail("%s", e.msg);
	}
	mv_stream_free(s);
	return mv_cli_close_stdout();
}
