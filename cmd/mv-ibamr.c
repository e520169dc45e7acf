/* mv-ibamr: the chamber's structure, drive and input database for IBAMR
 * (see mv-ibamr(1)). */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"

static const char purpose[] = "write the chamber's structure and scene as IBAMR input files";

typedef struct {
	const char *scene, *sets[64], *drive, *dir, *input;
	mv_ibamr_opts w;
	int nsets, quiet;
} options;

static void
usage(void)
{
	printf("usage: %s [--name NAME] [--scene NAME|FILE] [--set KEY=VALUE ...] [--drive FILE]\n"
	       "       [--dt SECONDS] [--force] [-q] DIR [file]\n"
	       "%s: %s.\n"
	       "      --name NAME          structure name, the files' stem (default valve)\n"
	       "  -s, --scene NAME|FILE    scene (default chamber)\n"
	       "  -S, --set KEY=VALUE      override one scene key (repeatable)\n"
	       "      --drive FILE         driving pressure: an mv-pressure -c series\n"
	       "                           (default: the scene's, else the normal scenario)\n"
	       "      --dt SECONDS         IBAMR's time step (default: the scene's; with\n"
	       "                           dt_auto the paper's 1.5e-6)\n"
	       "      --force              write into a directory that is not empty\n"
	       "  -q, --quiet              no summary on stderr\n"
	       "  -h, --help               this help;  -V, --version  version\n"
	       "Reads the stream of mv-thicken --partition from the file operand or stdin\n"
	       "and writes the files into DIR.  See mv-ibamr(1).\n",
	       mv_cli_name(), mv_cli_name(), purpose);
}

static void
parse(int argc, char **argv, options *o)
{
	static const struct option longopts[] = {
		{"name", required_argument, NULL, 'n'},  {"scene", required_argument, NULL, 's'},
		{"set", required_argument, NULL, 'S'},   {"drive", required_argument, NULL, 'd'},
		{"dt", required_argument, NULL, 't'},    {"force", no_argument, NULL, 'f'},
		{"quiet", no_argument, NULL, 'q'},       {"help", no_argument, NULL, 'h'},
		{"version", no_argument, NULL, 'V'},     {NULL, 0, NULL, 0}};
	int c, status;

	while ((c = getopt_long(argc, argv, "s:S:qhV", longopts, NULL)) != -1) {
		switch (c) {
		case 'n': o->w.name = optarg; break;
		case 's': o->scene = optarg; break;
		case 'S':
			if (o->nsets == 64)
				mv_cli_opterr("--set: at most 64");
			else
				o->sets[o->nsets++] = optarg;
			break;
		case 'd': o->drive = optarg; break;
		case 't': mv_cli_opt_positive("dt", optarg, "s", &o->w.dt); break;
		case 'f': o->w.force = 1; break;
		case 'q': o->quiet = 1; break;
		default:
			if (mv_cli_standard(c, usage, &status))
				exit(status);
		}
	}
	if (optind < argc)
		o->dir = argv[optind++];
	else
		mv_cli_opterr("expected the output directory DIR");
	if (optind < argc)
		o->input = argv[optind++];
	if (optind < argc)
		mv_cli_opterr("unexpected operand '%s' (DIR and one input file at most)", argv[optind]);
}

static int
load_scene(const options *o, mv_scene *sc, mv_err *e)
{
	return mv_scene_load_set(sc, o->scene, o->sets, o->nsets, e) || mv_scene_check(sc, e);
}

static void
summary(const options *o, const mv_ibamr_stats *st)
{
	mv_cli_note(o->quiet, "%s: %ld vertices (%ld layers of %ld, %d tracers), %ld springs, %ld targets, "
	            "%ld papillary roots, meter from vertex %ld; dt %g s; the drive's last harmonic pair "
	            "is at most %.3g mmHg", o->dir, st->vertices, st->layers, st->layer_vertices,
	            MV_IBAMR_TRACERS, st->springs, st->targets, st->roots, st->meter_first, st->dt,
	            st->last_pair);
}

int
main(int argc, char **argv)
{
	options o = {.scene = "chamber", .w = {.name = "valve"}};
	mv_pressure_harmonics drive = {0};
	mv_ibamr_stats st;
	mv_scene sc;
	mv_stream *in = NULL;
	mv_err e;
	int rc;

	mv_cli_init(argc, argv);
	parse(argc, argv, &o);
	if (mv_cli_opterrs())
		return mv_cli_usage_status();
	rc = load_scene(&o, &sc, &e) || mv_stream_read_path(&in, o.input, &e) ||
	     mv_ibamr_drive(o.drive ? o.drive : sc.drive, &drive, &e) ||
	     mv_ibamr_write(in, &sc, &drive, &o.w, o.dir, &st, &e);
	mv_stream_free(in);
	mv_pressure_harmonics_free(&drive);
	if (rc)
		return mv_cli_fail("%s", e.msg);
	summary(&o, &st);
	return 0;
}
