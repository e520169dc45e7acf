/* mv-thicken: layered copies of the structure tied by linear springs, and
 * its target points, for the fluid (see mv-thicken(1)). */
#include <getopt.h>
#include <stdio.h>
#include <string.h>

#include "mv.h"

static const char purpose[] = "stack tied layers of the structure and add its target points";

static void
usage(void)
{
	printf("usage: %s [--layers N] [--spacing CM] [--tie-rest CM] [--tie-stiffness K] [--run]\n"
	       "       [--partition [--rays run|paper] [--box CM]]\n"
	       "       [--papillary-shift DX,DY,DZ] [--papillary-times T0,...,T4] [--papillary-still]\n"
	       "       [file]\n"
	       "%s: %s.\n"
	       "      --layers N           copies (default 3)\n"
	       "      --spacing CM         layer c at z - c CM (default: metadata ds)\n"
	       "      --tie-rest CM        tie rest length (default: the spacing)\n"
	       "      --tie-stiffness K    tie stiffness before division by the layers,\n"
	       "                           dyn/cm (default 2e4 tau/(256 N))\n"
	       "      --run                the authors' run: spacing ds/2, tie rest ds,\n"
	       "                           one extra tie at the first partition vertex\n"
	       "      --partition          first add the chamber's partition springs in z = 0\n"
	       "      --rays D             ray direction of the run (default) or the paper\n"
	       "      --box CM             chamber half-width for the partition (default 3)\n"
	       "      --papillary-shift DX,DY,DZ\n"
	       "                           the roots' diastolic displacement, cm\n"
	       "                           (default 1.25,0,0.25)\n"
	       "      --papillary-times T0,T1,T2,T3,T4\n"
	       "                           diastole start and full, systole start and\n"
	       "                           full, cycle, s (default 0,0.1,0.46,0.5,0.8)\n"
	       "      --papillary-still    the roots do not move (no motion section)\n"
	       "  -q, --quiet              no partition summary on stderr\n"
	       "  -h, --help               this help;  -V, --version  version\n"
	       "Reads the file operand or stdin, writes stdout.  See mv-thicken(1).\n",
	       mv_cli_name(), mv_cli_name(), purpose);
}

/* The partition, spaced by the remesh ds (else the layer spacing). */
static int
partition(mv_stream *s, mv_partition_opts *po, double spacing, int quiet, mv_err *e)
{
	mv_partition_stats st;
	mv_err ignore;

	if (mv_meta_double(s, "ds", &po->ds, &ignore))
		po->ds = spacing;
	if (mv_partition_add(s, po, &st, e))
		return 1;
	mv_cli_note(quiet, "partition: %ld rings, points %ld ring, %ld ray, %ld net; springs %ld, %ld, %ld",
	            st.rings, st.ring_points, st.ray_points, st.net_points, st.ring_springs, st.ray_springs,
	            st.net_springs);
	return 0;
}

/* arg as exactly n comma-separated numbers into v; 0 or 1.  (strtok
 * would take "1,,2" for two numbers.) */
static int
number_list(const char *arg, double *v, int n)
{
	char buf[256], *p = buf, *comma;
	int i;

	if (strlen(arg) >= sizeof buf)
		return 1;
	strcpy(buf, arg);
	for (i = 0; i < n; i++, p = comma + 1) {
		comma = strchr(p, ',');
		if ((comma != NULL) != (i < n - 1))
			return 1;
		if (comma)
			*comma = 0;
		if (mv_opt_double(p, &v[i]))
			return 1;
	}
	return 0;
}

static void
papillary_shift(const char *arg, double shift[3])
{
	if (number_list(arg, shift, 3))
		mv_cli_opterr("--papillary-shift %s: expected three numbers DX,DY,DZ (cm)", arg);
}

static void
papillary_times(const char *arg, double times[5])
{
	int i, ok = !number_list(arg, times, 5) && times[0] >= 0;

	for (i = 1; ok && i < 5; i++)
		ok = times[i] > times[i - 1];
	if (!ok)
		mv_cli_opterr("--papillary-times %s: expected five increasing times T0,T1,T2,T3,T4 "
		              ">= 0 (s)", arg);
}

/* Spacing and tie rest from the metadata ds where not given. */
static int
resolve(const mv_stream *s, mv_thicken_opts *o, int run, mv_err *e)
{
	double ds = 0;

	if ((o->spacing > 0 && (!run || o->tie_rest > 0)))
		return 0;
	if (mv_meta_double(s, "ds", &ds, e))
		return mv_err_prefix(e, "no --spacing and no ds from mv-remesh");
	if (!(ds > 0))
		return mv_err_set(e, "metadata ds %g: expected > 0", ds);
	if (!(o->spacing > 0))
		o->spacing = run ? ds / 2 : ds;
	if (run && !(o->tie_rest > 0))
		o->tie_rest = ds;
	return 0;
}

int
main(int argc, char **argv)
{
	static const struct option longopts[] = {
		{"layers", required_argument, NULL, 'l'},  {"spacing", required_argument, NULL, 's'},
		{"tie-rest", required_argument, NULL, 'r'}, {"tie-stiffness", required_argument, NULL, 'k'},
		{"run", no_argument, NULL, 'R'},           {"partition", no_argument, NULL, 'p'},
		{"rays", required_argument, NULL, 'y'},    {"box", required_argument, NULL, 'b'},
		{"quiet", no_argument, NULL, 'q'},         {"help", no_argument, NULL, 'h'},
		{"version", no_argument, NULL, 'V'},
		{"papillary-shift", required_argument, NULL, 'S'},
		{"papillary-times", required_argument, NULL, 'T'},
		{"papillary-still", no_argument, NULL, 'P'}, {NULL, 0, NULL, 0}};
	mv_partition_opts po = {0, 3, 0};
	mv_thicken_opts o;
	mv_stream *in, *out = NULL;
	mv_err e;
	const char *input;
	int c, run = 0, part = 0, quiet = 0, rc, status;

	mv_cli_init(argc, argv);
	mv_thicken_defaults(&o);
	while ((c = getopt_long(argc, argv, "qhV", longopts, NULL)) != -1) {
		switch (c) {
		case 'l':
			mv_cli_opt_long("layers", optarg, 1, 1000, &o.layers);
			break;
		case 's':
			mv_cli_opt_positive("spacing", optarg, "cm", &o.spacing);
			break;
		case 'r':
			mv_cli_opt_positive("tie-rest", optarg, "cm", &o.tie_rest);
			break;
		case 'k':
			mv_cli_opt_positive("tie-stiffness", optarg, "dyn/cm", &o.tie_k);
			break;
		case 'R':
			run = o.extra_tie = 1;
			break;
		case 'p':
			part = 1;
			break;
		case 'y':
			if (strcmp(optarg, "run") && strcmp(optarg, "paper"))
				mv_cli_opterr("--rays %s: expected run or paper", optarg);
			po.paper_rays = !strcmp(optarg, "paper");
			break;
		case 'b':
			mv_cli_opt_positive("box", optarg, "cm", &po.box);
			break;
		case 'S':
			papillary_shift(optarg, o.shift);
			break;
		case 'T':
			papillary_times(optarg, o.times);
			break;
		case 'P':
			o.still = 1;
			break;
		case 'q':
			quiet = 1;
			break;
		default:
			if (mv_cli_standard(c, usage, &status))
				return status;
		}
	}
	input = mv_cli_operand(argc, argv, 1);
	if (mv_cli_opterrs())
		return mv_cli_usage_status();

	if (mv_stream_read_path(&in, input, &e))
		return mv_cli_fail("%s", e.msg);
	rc = resolve(in, &o, run, &e) || (part && partition(in, &po, o.spacing, quiet, &e)) ||
	     mv_thicken_build(in, &o, &out, &e) ||
	     mv_stream_write(out, stdout, mv_cli_cmdline(), &e);
	mv_stream_free(in);
	mv_stream_free(out);
	if (rc)
		return mv_cli_fail("%s", e.msg);
	return mv_cli_close_stdout();
}
