/* scene.c: scene files.  Each key has one entry in keys[] (type, place,
 * value count, per axis or not, range), so parsing, overrides, checks and
 * printing share one table. */
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "base/data.h"
#include "base/err.h"
#include "fluid/fluid.h"
#include "fluid/grid.h"
#include "ib/kernel.h"
#include "base/opt.h"
#include "run/scene.h"

enum { T_INT, T_LONG, T_NUM, T_STR, T_BC, T_ONOFF, T_VISC, T_INIT, T_AXIS, T_PLANE, T_PRES,
       T_STRUCT, T_KERNEL, T_INTERP, T_STRAIGHT, T_START, T_PARTITION, T_NUMS };

/* Each key's facts: its type and place, how many values it takes (an
 * axis key one per axis of the box, so 2D takes two), and for a number
 * the range mv_scene_check holds its first value to. */
enum { ANY, POSITIVE, NONNEG };   /* > 0, >= 0 */
enum { ONE, PER_AXIS };

typedef struct {
	const char *key;
	int type, max;   /* max values; PER_AXIS: dim of them */
	int axis;        /* ONE, PER_AXIS */
	int range;       /* T_NUM: ANY, POSITIVE, NONNEG */
	long least;      /* T_INT, T_LONG: the smallest value */
	size_t off;
} scene_key;

#define K(name, type, max, field) {name, type, max, ONE, ANY, 0, offsetof(mv_scene, field)}
#define AXIS(name, type, field) {name, type, 3, PER_AXIS, ANY, 0, offsetof(mv_scene, field)}
#define NUM(name, max, range, field) {name, T_NUM, max, ONE, range, 0, offsetof(mv_scene, field)}
static const scene_key keys[] = {
	K("dim", T_INT, 1, dim),
	/* the grid's n is at least 4 a side (the ib5 kernel's reach) */
	{"n", T_INT, 3, PER_AXIS, ANY, 4, offsetof(mv_scene, n)},
	AXIS("lo", T_NUM, lo),
	AXIS("size", T_NUM, size),
	AXIS("bc", T_BC, bc),
	NUM("rho", 1, POSITIVE, rho),
	NUM("mu", 1, NONNEG, mu),
	NUM("dt", 1, POSITIVE, dt),
	NUM("t_end", 1, NONNEG, t_end),
	K("t_start", T_NUM, 1, t_start),
	K("convection", T_ONOFF, 1, convection),
	K("viscosity", T_VISC, 1, viscosity),
	K("pressure", T_PRES, 1, pressure),
	NUM("explicit_limit", 1, NONNEG, explicit_limit),
	NUM("cfl_max", 1, POSITIVE, cfl_max),
	K("init", T_INIT, 1, init),
	K("init_plane", T_PLANE, 1, plane),
	K("init_u", T_NUM, 1, init_u),
	K("init_waves", T_NUM, 1, init_waves),
	K("init_delta", T_NUM, 1, init_delta),
	K("init_eps", T_NUM, 1, init_eps),
	AXIS("force", T_NUM, force),
	K("drive", T_STR, 1, drive),
	K("drive_axis", T_AXIS, 1, drive_axis),
	K("straightener", T_ONOFF, 1, straightener),
	K("straightener_at", T_NUM, 1, straightener_at),
	K("straightener_eta", T_NUM, 1, straightener_eta),
	K("meter_axis", T_AXIS, 1, meter_axis),
	K("meter_at", T_NUM, 1, meter_at),
	K("diag_every", T_LONG, 1, diag_every),
	K("output_every", T_LONG, 1, output_every),
	K("output", T_STR, 1, output),
	K("output_axis", T_AXIS, 1, output_axis),
	K("output_at", T_NUM, 1, output_at),
	K("checkpoint_every", T_LONG, 1, checkpoint_every),
	K("checkpoint", T_STR, 1, checkpoint),
	K("structure", T_STRUCT, 1, structure),
	K("kernel", T_KERNEL, 1, kernel),
	K("interpolation", T_INTERP, 1, interpolation),
	K("layers", T_LONG, 1, layers),
	NUM("spacing", 1, POSITIVE, spacing),
	NUM("ds", 1, POSITIVE, ds),
	NUM("radius", 2, POSITIVE, radius),
	AXIS("centre", T_NUM, centre),
	NUM("stiffness", 1, NONNEG, stiffness),
	NUM("wall_margin", 1, NONNEG, wall_margin),
	K("dt_auto", T_ONOFF, 1, dt_auto),
	NUM("dt_factor", 1, POSITIVE, dt_factor),
	K("structure_every", T_LONG, 1, structure_every),
	K("meter_ring", T_ONOFF, 1, meter_ring),
	K("straightener_flux", T_STRAIGHT, 1, straightener_flux),
	K("start", T_START, 1, start),
	K("papillary_shift", T_NUMS, 3, papillary_shift),
	K("papillary_times", T_NUMS, 5, papillary_times),
	K("link_max", T_NUM, 1, link_max),
	K("need_partition", T_ONOFF, 1, need_partition),
	K("partition", T_PARTITION, 1, partition),
	K("need_drive", T_ONOFF, 1, need_drive),
};
#define NKEYS (sizeof keys / sizeof keys[0])
_Static_assert(NKEYS <= MV_SCENE_MAXKEYS, "mv_scene.given holds every key");

static const char *const bc_words[] = {"periodic", "noslip", "freeslip", NULL};
static const char *const onoff_words[] = {"off", "on", NULL};
static const char *const visc_words[] = {"auto", "implicit", "explicit", NULL};
static const char *const init_words[] = {"rest", "taylor-green", "shear-layer", NULL};
static const char *const axis_words[] = {"x", "y", "z", NULL};
static const char *const plane_words[] = {"xy", "yz", "zx", "none", NULL};
static const char *const pressure_words[] = {"projection", "exact", NULL};
static const char *const struct_words[] = {"none", "stream", "membrane", "ellipse", "cylinder", NULL};
static const char *const kernel_words[] = {"ib3", "ib4", "ib5", "ib6", NULL};
static const char *const interp_words[] = {"standard", "divfree", NULL};
static const char *const straight_words[] = {"mean", "ring", NULL};
static const char *const start_words[] = {"released", "balanced", "relaxed", NULL};
static const char *const partition_words[] = {"points", "wall", NULL};

const char *
mv_scene_start_name(int start)
{
	return start >= 0 && start <= MV_START_RELAXED ? start_words[start] : "?";
}

static const char *const *
words_of(int type)
{
	switch (type) {
	case T_BC: return bc_words;
	case T_ONOFF: return onoff_words;
	case T_VISC: return visc_words;
	case T_INIT: return init_words;
	case T_AXIS: return axis_words;
	case T_PLANE: return plane_words;
	case T_PRES: return pressure_words;
	case T_STRUCT: return struct_words;
	case T_KERNEL: return kernel_words;
	case T_INTERP: return interp_words;
	case T_STRAIGHT: return straight_words;
	case T_START: return start_words;
	case T_PARTITION: return partition_words;
	default: return NULL;
	}
}

static void
defaults(mv_scene *sc)
{
	int d;

	*sc = (mv_scene){.dim = 3, .rho = 1, .mu = 0.04, .dt = 1e-3, .t_end = 0.01, .convection = 1,
	                 .viscosity = MV_VISC_AUTO, .explicit_limit = 0.01, .cfl_max = 1,
	                 .plane = {0, 1}, .init_u = 1, .init_waves = 1, .init_delta = 1.0 / 30,
	                 .init_eps = 0.05, .drive_axis = 2, .meter_axis = -1, .diag_every = 1,
	                 .output_axis = -1, .kernel = MV_KERNEL_IB5, .layers = 1, .spacing = 0.5,
	                 .ds = 0.5, .radius = {0.25, 0}, .centre = {0.5, 0.5, 0.5}, .stiffness = 1e6,
	                 .dt_factor = 10};
	for (d = 0; d < 3; d++)
		sc->n[d] = 32, sc->size[d] = 1;
	for (d = 0; d < 3; d++)
		sc->papillary_shift[d] = NAN;
	for (d = 0; d < 5; d++)
		sc->papillary_times[d] = NAN;
	strcpy(sc->output, "ibsim");
	strcpy(sc->checkpoint, "ibsim.ckpt");
}

static int
word_value(const char *const *w, const char *s, int *v)
{
	int i;

	for (i = 0; w[i]; i++)
		if (!strcmp(w[i], s)) {
			*v = i;
			return 0;
		}
	return 1;
}

/* Stores the i-th value tok of key k. */
static int
put(mv_scene *sc, const scene_key *k, int i, const char *tok, const char *where, mv_err *e)
{
	char *base = (char *)sc + k->off;
	const char *const *w = words_of(k->type);
	long lv, lo;

	if (k->type == T_AXIS && !strcmp(tok, "none")) {
		*(int *)base = -1;
		return 0;
	}
	if (w) {
		int v;
		if (word_value(w, tok, &v)) {
			char list[128] = "";
			int j;
			for (j = 0; w[j]; j++)
				snprintf(list + strlen(list), sizeof list - strlen(list), "%s%s", j ? "|" : "", w[j]);
			return mv_err_set(e, "%s: %s: '%s' is not one of %s", where, k->key, tok, list);
		}
		if (k->type == T_PLANE) {
			static const int ab[4][2] = {{0, 1}, {1, 2}, {2, 0}, {-1, -1}};
			memcpy(base, ab[v], sizeof ab[v]);
		} else {
			((int *)base)[i] = v;
		}
		return 0;
	}
	switch (k->type) {
	case T_NUMS:
		if (!strcmp(tok, "stream")) {
			int j;
			for (j = 0; j < k->max; j++)
				((double *)base)[j] = NAN;
			return 0;
		}
		/* fall through */
	case T_NUM:
		if (mv_opt_double(tok, &((double *)base)[i]))
			return mv_err_set(e, "%s: %s: expected a finite number, got '%s'", where, k->key, tok);
		return 0;
	case T_INT:
	case T_LONG:
		lo = k->least;
		if (mv_opt_long(tok, &lv) || lv < lo || lv > 1L << 30)
			return mv_err_set(e, "%s: %s: expected a whole number >= %ld, got '%s'", where, k->key, lo,
			                  tok);
		if (k->type == T_INT)
			((int *)base)[i] = (int)lv;
		else
			((long *)base)[i] = lv;
		return 0;
	default:
		if (strlen(tok) >= sizeof sc->drive)
			return mv_err_set(e, "%s: %s: value too long", where, k->key);
		strcpy(base, strcmp(tok, "none") ? tok : "");
		return 0;
	}
}

/* Old names a scene or a script may still use, and the keys they are. */
static const struct {
	const char *old, *key;
} renamed[] = {
	{"dt_safety", "dt_factor"},   /* it multiplies the estimate: mostly by 10 */
};

/* The index in keys[] of key or of the key it is an old name of (NKEYS:
 * none). */
static size_t
key_index(const char *key)
{
	size_t i;

	for (i = 0; i < sizeof renamed / sizeof renamed[0]; i++)
		if (!strcmp(renamed[i].old, key))
			key = renamed[i].key;
	for (i = 0; i < NKEYS && strcmp(keys[i].key, key); i++)
		;
	return i;
}

/* key and its values (whitespace- or comma-separated in vals). */
static int
assign(mv_scene *sc, const char *key, char *vals, const char *where, int line, mv_err *e)
{
	char *tok, *save;
	size_t i = key_index(key);
	int n = 0;

	if (i == NKEYS)
		return mv_err_set(e, "%s: unknown scene key '%s' (see mv-scene(5))", where, key);
	for (tok = strtok_r(vals, " \t\r\n,", &save); tok; tok = strtok_r(NULL, " \t\r\n,", &save)) {
		if (n == keys[i].max)
			return mv_err_set(e, "%s: %s takes at most %d value%s", where, key, keys[i].max,
			                  keys[i].max > 1 ? "s" : "");
		if (put(sc, &keys[i], n++, tok, where, e))
			return 1;
	}
	if (!n)
		return mv_err_set(e, "%s: %s has no value", where, key);
	sc->given[i] = (unsigned char)n;
	sc->line[i] = line;
	if (keys[i].type == T_NUMS && n != keys[i].max &&
	    !isnan(((double *)((char *)sc + keys[i].off))[0]))
		return mv_err_set(e, "%s: %s takes the word stream or exactly %d numbers", where, key,
		                  keys[i].max);
	return 0;
}

static int
read_file(mv_scene *sc, const char *path, mv_err *e)
{
	char *line = NULL, where[600];
	size_t cap = 0;
	struct stat st;
	FILE *f = fopen(path, "r");
	long lineno = 0;
	int rc = 0;

	if (!f)
		return mv_err_set(e, "%s: %s", path, strerror(errno));
	if (fstat(fileno(f), &st) || !S_ISREG(st.st_mode)) {
		fclose(f);
		return mv_err_set(e, "%s: %s: expected a regular file (a scene)", path,
		                  S_ISDIR(st.st_mode) ? "a directory" : S_ISCHR(st.st_mode) ? "a device"
		                  : S_ISFIFO(st.st_mode) ? "a pipe" : "not a regular file");
	}
	/* whole lines, however long: a comment's tail is never a key */
	while (!rc && getline(&line, &cap, f) >= 0) {
		char *hash = strchr(line, '#'), *key, *rest;
		lineno++;
		snprintf(where, sizeof where, "%s:%ld", path, lineno);
		if (hash)
			*hash = 0;
		key = line + strspn(line, " \t\r\n");
		if (!*key)
			continue;
		rest = key + strcspn(key, " \t\r\n");
		if (*rest)
			*rest++ = 0;
		rc = assign(sc, key, rest, where, (int)lineno, e);
	}
	if (!rc && ferror(f))
		rc = mv_err_set(e, "%s: %s", path, strerror(errno));
	free(line);
	fclose(f);
	return rc;
}

int
mv_scene_load(mv_scene *sc, const char *name, mv_err *e)
{
	char rel[300];

	defaults(sc);
	if (strchr(name, '/') || strstr(name, ".scene")) {
		if (strlen(name) >= sizeof sc->source)
			return mv_err_set(e, "scene path too long");
		strcpy(sc->source, name);
	} else {
		if (strlen(name) > 200)
			return mv_err_set(e, "scene name '%.40s...' too long", name);
		snprintf(rel, sizeof rel, "scenes/%s.scene", name);
		if (mv_data_path(rel, sc->source, sizeof sc->source, e))
			return mv_err_prefix(e, "scene '%s'", name);
	}
	return read_file(sc, sc->source, e);
}

int
mv_scene_load_set(mv_scene *sc, const char *name, const char *const *sets, int nsets, mv_err *e)
{
	int i;

	if (mv_scene_load(sc, name, e))
		return 1;
	for (i = 0; i < nsets; i++)
		if (mv_scene_set(sc, sets[i], e))
			return 1;
	return 0;
}

int
mv_scene_set(mv_scene *sc, const char *keyval, mv_err *e)
{
	char key[64], vals[1024];
	const char *val;

	if (mv_opt_keyval(keyval, key, sizeof key, &val) || strlen(val) >= sizeof vals)
		return mv_err_set(e, "--set %s: expected key=value", keyval);
	strcpy(vals, val);
	if (!strcmp(key, "dt"))
		sc->dt_auto = 0;   /* a dt given is the dt used */
	return assign(sc, key, vals, "--set", -1, e);
}

/* A key with one value per axis takes exactly dim values. */
static int
check_counts(const mv_scene *sc, mv_err *e)
{
	size_t i;

	for (i = 0; i < NKEYS; i++)
		if (keys[i].axis == PER_AXIS && sc->given[i] && sc->given[i] != sc->dim)
			return mv_err_set(e, "%s: %s: %d value%s for a %dD box: expected %d, one per axis",
				                  sc->source, keys[i].key, sc->given[i], sc->given[i] > 1 ? "s" : "",
				                  sc->dim, sc->dim);
	return 0;
}

/* Where key was set, for a message: "--set", "FILE:LINE" or "FILE (default)". */
static const char *
key_where(const mv_scene *sc, const char *key, char *buf, size_t size)
{
	size_t i = key_index(key);

	if (i < NKEYS && sc->line[i] < 0)
		snprintf(buf, size, "--set");
	else if (i < NKEYS && sc->line[i] > 0)
		snprintf(buf, size, "%s:%d", sc->source, sc->line[i]);
	else
		snprintf(buf, size, "%s (default)", sc->source);
	return buf;
}

/* Number keys in their ranges (keys[]: the first value). */
static int
check_ranges(const mv_scene *sc, mv_err *e)
{
	char buf[600];
	size_t i;

	for (i = 0; i < NKEYS; i++) {
		const scene_key *k = &keys[i];
		double v = k->range ? *(const double *)((const char *)sc + k->off) : 0;
		if (k->range == POSITIVE ? !(v > 0) : k->range == NONNEG ? !(v >= 0) : 0)
			return mv_err_set(e, "%s: %s %g: expected %s 0", key_where(sc, k->key, buf, sizeof buf),
			                  k->key, v, k->range == POSITIVE ? ">" : ">=");
	}
	if (!(sc->radius[1] >= 0))
		return mv_err_set(e, "%s: radius: the second semi-axis must be >= 0",
		                  key_where(sc, "radius", buf, sizeof buf));
	return 0;
}

int
mv_scene_check(const mv_scene *sc, mv_err *e)
{
	const char *src = sc->source;
	char buf[600];
	int d;

	if (sc->dim != 2 && sc->dim != 3)
		return mv_err_set(e, "%s: dim %d: expected 2 or 3", src, sc->dim);
	if (check_counts(sc, e))
		return 1;
	for (d = 0; d < sc->dim; d++)
		if (sc->n[d] < 4 || !(sc->size[d] > 0))
			return mv_err_set(e, "%s: axis %c: need n >= 4 and size > 0 (n %d, size %g)", src,
			                  "xyz"[d], sc->n[d], sc->size[d]);
	if (check_ranges(sc, e))
		return 1;
	if (sc->init != MV_INIT_REST) {
		int a = sc->plane[0], b = sc->plane[1];
		if (a < 0 || a >= sc->dim || b >= sc->dim)
			return mv_err_set(e, "%s: init_plane must lie in the %dD box", src, sc->dim);
		if (sc->bc[a] != MV_BC_PERIODIC || sc->bc[b] != MV_BC_PERIODIC || sc->size[a] != sc->size[b])
			return mv_err_set(e, "%s: init %s needs a periodic square in its plane", src,
			                  init_words[sc->init]);
	}
	if (sc->layers < 1 || sc->layers > 64)
		return mv_err_set(e, "%s: layers %ld: expected 1 .. 64", key_where(sc, "layers", buf,
		                  sizeof buf), sc->layers);
	if (sc->structure == MV_STRUCT_CYLINDER ? sc->dim != 3
	                                        : sc->structure >= MV_STRUCT_MEMBRANE && sc->dim != 2)
		return mv_err_set(e, "%s: structure %s needs dim %d", src, struct_words[sc->structure],
		                  sc->structure == MV_STRUCT_CYLINDER ? 3 : 2);
	if (!(sc->t_start >= 0) || !(sc->t_end >= sc->t_start))
		return mv_err_set(e, "%s: need 0 <= t_start <= t_end (t_start %g s, t_end %g s)", src,
		                  sc->t_start, sc->t_end);
	if (!(sc->link_max >= 0))
		return mv_err_set(e, "%s: link_max must be >= 0 (grid cells; 0: no limit)", src);
	if (!isnan(sc->papillary_times[0])) {
		int j;
		for (j = 1; j < 5; j++)
			if (!(sc->papillary_times[j] > sc->papillary_times[j - 1]))
				return mv_err_set(e, "%s: papillary_times must increase (diastole start, "
				                  "diastole full, systole start, systole full, cycle)", src);
	}
	if (isnan(sc->papillary_shift[0]) != isnan(sc->papillary_times[0]))
		return mv_err_set(e, "%s: give papillary_shift and papillary_times together (or both "
		                  "stream)", src);
	if (!(sc->straightener_eta >= 0))
		return mv_err_set(e, "%s: straightener_eta must be >= 0", src);
	if (((*sc->drive || sc->straightener) && (sc->drive_axis < 0 || sc->drive_axis >= sc->dim)) ||
	    sc->meter_axis >= sc->dim || sc->output_axis >= sc->dim)
		return mv_err_set(e, "%s: drive_axis, meter_axis and output_axis must be axes of the "
		                  "%dD box", src, sc->dim);
	return 0;
}

double
mv_scene_grid_h(const mv_scene *sc)
{
	double h = INFINITY;

	for (int d = 0; d < sc->dim; d++)
		h = fmin(h, sc->size[d] / sc->n[d]);
	return h;
}

void
mv_scene_fluid_opts(const mv_scene *sc, mv_fluid_opts *o)
{
	int d;

	*o = (mv_fluid_opts){.dim = sc->dim, .rho = sc->rho, .mu = sc->mu, .dt = sc->dt,
	                     .convect = sc->convection, .visc = sc->viscosity,
	                     .explicit_limit = sc->explicit_limit, .exact = sc->pressure};
	for (d = 0; d < sc->dim; d++) {
		o->n[d] = sc->n[d];
		o->h[d] = sc->size[d] / sc->n[d];
		o->lo[d] = sc->lo[d];
		o->bc[d] = sc->bc[d];
	}
}

void
mv_scene_print(const mv_scene *sc, FILE *f, const char *lead)
{
	size_t i;

	for (i = 0; i < NKEYS; i++) {
		const scene_key *k = &keys[i];
		const char *base = (const char *)sc + k->off, *const *w = words_of(k->type);
		int j, n = k->axis == PER_AXIS ? sc->dim : k->max;
		fprintf(f, "%s%s", lead, k->key);
		for (j = 0; j < n; j++) {
			if (k->type == T_PLANE) {
				static const char *const pl[] = {"xy", "yz", "zx"};
				fprintf(f, " %s", sc->plane[0] < 0 ? "none" : pl[sc->plane[0]]);
			} else if (w) {
				int v = ((const int *)base)[j];
				fprintf(f, " %s", v < 0 ? "none" : w[v]);
			} else if (k->type == T_NUMS && isnan(((const double *)base)[0])) {
				fprintf(f, " stream");
				break;
			} else if (k->type == T_NUM || k->type == T_NUMS) {
				/* the shortest of %.15g, %.17g that reads back exactly */
				double v = ((const double *)base)[j];
				char buf[40];
				snprintf(buf, sizeof buf, "%.15g", v);
				if (strtod(buf, NULL) != v)
					snprintf(buf, sizeof buf, "%.17g", v);
				fprintf(f, " %s", buf);
			} else if (k->type == T_INT) {
				fprintf(f, " %d", ((const int *)base)[j]);
			} else if (k->type == T_LONG) {
				fprintf(f, " %ld", ((const long *)base)[j]);
			} else {
				fprintf(f, " %s", *base ? base : "none");
			}
		}
		fputc('\n', f);
	}
}
