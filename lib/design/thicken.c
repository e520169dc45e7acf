/* thicken.c: mv-model(7) section 7.3-7.4.  The fluid sees a membrane better when it
 * is a few grid cells thick: layer c is the structure shifted by -c s in
 * z, every stiffness (link kappa, target k and eta) is divided by the
 * number of layers so that the layers together carry the original load,
 * and linear ties of rest length s (the authors' 2019 fix; the run used
 * 2 s) join corresponding valve vertices of neighbouring layers.  At rest
 * the ties are exactly at their rest length and carry no force.  The
 * papillary roots' targets move with the paper's periodic motion (7.5). */
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "stream/force.h"
#include "stream/stream.h"
#include "design/thicken.h"

void
mv_thicken_defaults(mv_thicken_opts *o)
{
	o->layers = 3;
	o->spacing = 0;
	o->tie_rest = 0;
	o->tie_k = 0;
	o->extra_tie = 0;
	o->still = 0;
	o->shift[0] = 1.25, o->shift[1] = 0, o->shift[2] = 0.25;
	o->times[0] = 0, o->times[1] = 0.1, o->times[2] = 0.46, o->times[3] = 0.5, o->times[4] = 0.8;
}

static int
is_partition(const mv_col *region, long i)
{
	return mv_region_is_net(mv_col_str(region, i));
}

/* Adds to `to` the columns of `from` (same names and types). */
static int
same_columns(mv_table *to, const mv_table *from)
{
	int c;

	for (c = 0; c < from->ncol; c++)
		if ((from->col[c].is_word ? mv_table_add_word(to, from->col[c].name)
		                          : mv_table_add_num(to, from->col[c].name)) < 0)
			return 1;
	return 0;
}

/* Row dst of `to` = row src of `from` (same columns), words re-interned. */
static int
copy_row(mv_table *to, long dst, const mv_table *from, long src)
{
	int c;

	for (c = 0; c < from->ncol; c++) {
		const mv_col *f = &from->col[c];
		mv_col *t = &to->col[c];
		if (!f->is_word)
			t->num[dst] = f->num[src];
		else if (f->code[src] >= 0 && mv_col_set(t, dst, f->dict[f->code[src]]))
			return 1;
	}
	return 0;
}

static void
scale_columns(mv_table *t, long row, const char *const *names, double f)
{
	for (; *names; names++) {
		double *v = mv_table_num(t, *names);
		if (v)
			v[row] *= f;
	}
}

static int
copy_vertices(mv_table *to, const mv_table *from, const mv_thicken_opts *o)
{
	long c, i, n = from->n;
	double *z, *layer;

	if (!to || same_columns(to, from) || mv_table_add_num(to, "layer") < 0 ||
	    mv_table_resize(to, n * o->layers))
		return 1;
	z = mv_table_num(to, "z");
	layer = mv_table_num(to, "layer");
	for (c = 0; c < o->layers; c++)
		for (i = 0; i < n; i++) {
			if (copy_row(to, c * n + i, from, i))
				return 1;
			z[c * n + i] -= (double)c * o->spacing;
			layer[c * n + i] = (double)c;
		}
	return 0;
}

/* Number of ties between two layers; *first_net the first partition
 * vertex (-1 if none). */
static long
count_ties(const mv_table *v, const mv_thicken_opts *o, long *first_net)
{
	const mv_col *region = mv_table_word(v, "region");
	long i, n = 0;

	*first_net = -1;
	for (i = 0; i < v->n; i++) {
		if (!is_partition(region, i))
			n++;
		else if (*first_net < 0)
			*first_net = i;
	}
	return n + (o->extra_tie && *first_net >= 0);
}

static int
set_tie(mv_table *l, long row, long a, long b, double k, double rest)
{
	int c;

	for (c = 0; c < l->ncol; c++) {
		mv_col *col = &l->col[c];
		if (!col->is_word)
			col->num[row] = 0;
		else if (mv_col_set(col, row, strcmp(col->name, "law") ? "tie" : "linear"))
			return 1;
	}
	mv_table_num(l, "a")[row] = (double)a;
	mv_table_num(l, "b")[row] = (double)b;
	mv_table_num(l, "kappa")[row] = k;
	mv_table_num(l, "rest")[row] = rest;
	return 0;
}

/* Ties from layer c - 1 to layer c, from row *row on. */
static int
add_ties(mv_table *to, long *row, const mv_table *v, long c, long first_net, const mv_thicken_opts *o,
         double k)
{
	const mv_col *region = mv_table_word(v, "region");
	long i, n = v->n;

	for (i = 0; i < n; i++)
		if ((!is_partition(region, i) || (o->extra_tie && i == first_net)) &&
		    set_tie(to, (*row)++, (c - 1) * n + i, c * n + i, k, o->tie_rest))
			return 1;
	return 0;
}

/* The links of layer c that are (partition = 1) or are not partition
 * springs, from row *row on. */
static int
add_links(mv_table *to, long *row, const mv_stream *in, long c, int partition, long layers)
{
	static const char *const stiff[] = {"kappa", "tmax", "tension", NULL};
	const mv_table *l = mv_stream_table(in, "links"), *v = mv_stream_table(in, "vertices");
	const mv_col *region = mv_table_word(v, "region");
	const double *a = mv_table_num(l, "a");
	double *ta = mv_table_num(to, "a"), *tb = mv_table_num(to, "b");
	long r, off = c * v->n;

	for (r = 0; r < l->n; r++) {
		if (is_partition(region, (long)a[r]) != partition)
			continue;
		if (copy_row(to, *row, l, r))
			return 1;
		ta[*row] += (double)off;
		tb[*row] += (double)off;
		scale_columns(to, (*row)++, stiff, 1.0 / (double)layers);
	}
	return 0;
}

static int
copy_links(mv_stream *out, const mv_stream *in, const mv_thicken_opts *o, double tie_k)
{
	const mv_table *l = mv_stream_table(in, "links"), *v = mv_stream_table(in, "vertices");
	mv_table *to;
	long first_net, nt = count_ties(v, o, &first_net), row = 0, c;

	if (!(to = mv_stream_add_table(out, "links", 0)) || same_columns(to, l) ||
	    mv_table_add_num(to, "kappa") < 0 || mv_table_add_num(to, "rest") < 0 ||
	    mv_table_resize(to, l->n * o->layers + nt * (o->layers - 1)))
		return 1;
	for (c = 0; c < o->layers; c++)
		if (add_links(to, &row, in, c, 0, o->layers) ||
		    (c > 0 && add_ties(to, &row, v, c, first_net, o, tie_k / (double)o->layers)) ||
		    add_links(to, &row, in, c, 1, o->layers))
			return 1;
	return 0;
}

/* mv-model(7) section 7.4 totals of a target at a vertex of this region; 0 if none. */
static int
target_constants(const char *region, double tau, double N, double *k, double *eta)
{
	if (!strcmp(region, MV_REGION_PAPILLARY)) {
		*k = 40.0 / 128 * tau;
		*eta = 40.0 / 128 / 500 * tau;
		return 1;
	}
	if (!strcmp(region, MV_REGION_RING) || mv_region_is_net(region)) {
		*k = 8 * 256 / (N * N) * tau;
		*eta = 8 * 256 / (N * N) / 5000 * tau;
		return 1;
	}
	return 0;
}

/* A targets table for the single-layer input (mv-model(7) section 7.4). */
static int
make_targets(const mv_stream *in, mv_stream *tmp, mv_err *e)
{
	const mv_table *v = mv_stream_table(in, "vertices");
	const mv_col *region = mv_table_word(v, "region");
	mv_table *t;
	double tau, N, k, eta, *tv, *tk, *te;
	long i, n = 0;

	if (mv_meta_double(in, "tau", &tau, e) || mv_meta_double(in, "N", &N, e))
		return mv_err_prefix(e, "making targets");
	if (!(t = mv_stream_add_table(tmp, "targets", 0)) || mv_table_add_num(t, "vertex") < 0 ||
	    mv_table_add_num(t, "k") < 0 || mv_table_add_num(t, "eta") < 0 || mv_table_resize(t, v->n))
		return mv_err_set(e, "out of memory");
	tv = mv_table_num(t, "vertex");
	tk = mv_table_num(t, "k");
	te = mv_table_num(t, "eta");
	for (i = 0; i < v->n; i++)
		if (target_constants(mv_col_str(region, i), tau, N, &k, &eta)) {
			tv[n] = (double)i;
			tk[n] = k;
			te[n++] = eta;
		}
	return mv_table_resize(t, n) ? mv_err_set(e, "out of memory") : 0;
}

static int
copy_targets(mv_stream *out, const mv_table *t, long nv, long layers)
{
	static const char *const stiff[] = {"k", "eta", NULL};
	mv_table *to;
	long c, r;

	if (!(to = mv_stream_add_table(out, "targets", 0)) || same_columns(to, t) ||
	    mv_table_resize(to, t->n * layers))
		return 1;
	for (c = 0; c < layers; c++)
		for (r = 0; r < t->n; r++) {
			long row = c * t->n + r;
			if (copy_row(to, row, t, r))
				return 1;
			mv_table_num(to, "vertex")[row] += (double)(c * nv);
			scale_columns(to, row, stiff, 1.0 / (double)layers);
		}
	return 0;
}

/* The paper's papillary motion: the targets at the roots (of every
 * layer) move.  force.c writes it, as it reads it.  Still: no motion, and
 * no moving column copied from the input either. */
static int
add_motion(mv_stream *s, const mv_thicken_opts *o, mv_err *e)
{
	const mv_table *t = mv_stream_table(s, "targets"), *v = mv_stream_table(s, "vertices");
	const mv_col *region = mv_table_word(v, "region");
	const double *tv = mv_table_num(t, "vertex");
	mv_targets tg = {.n = t->n};
	long r;
	int rc;

	if (o->still)
		return mv_force_targets_write_motion(&tg, s, e);
	if (mv_force_motion_paper(o->shift, o->times, &tg.motion, e))
		return 1;
	if (!(tg.moving = mv_alloc((size_t)t->n, sizeof *tg.moving))) {
		mv_force_motion_free(&tg.motion);
		return mv_err_set(e, "out of memory");
	}
	for (r = 0; r < t->n; r++)
		tg.moving[r] = !strcmp(mv_col_str(region, (long)tv[r]), MV_REGION_PAPILLARY);
	rc = mv_force_targets_write_motion(&tg, s, e);
	free(tg.moving);
	mv_force_motion_free(&tg.motion);
	return rc;
}

static int
copy_meta(mv_stream *out, const mv_stream *in, const mv_thicken_opts *o, double tie_k)
{
	int i, rc = 0;

	for (i = 0; i < in->ncomment; i++)
		mv_stream_comment(out, in->comment[i]);
	for (i = 0; i < in->nmeta; i++)
		rc |= mv_meta_set(out, in->meta[i].key, "%s", in->meta[i].val);
	rc |= mv_meta_set(out, "layers", "%ld", o->layers);
	rc |= mv_meta_set_double(out, "spacing", o->spacing);
	rc |= mv_meta_set_double(out, "tie_rest", o->tie_rest);
	rc |= mv_meta_set_double(out, "tie_kappa", tie_k);
	return rc;
}

static int
check_input(const mv_stream *in, mv_thicken_opts *o, double *tie_k, mv_err *e)
{
	const mv_table *v = mv_stream_table(in, "vertices"), *l = mv_stream_table(in, "links");
	double tau, N;

	if (!v || !l || !mv_table_word(v, "region"))
		return mv_err_set(e, "expected vertices (with region) and links sections");
	if (mv_stream_table(in, "vertices")->n && mv_table_num(v, "layer"))
		return mv_err_set(e, "vertices: column layer: the stream is already thickened");
	if (o->layers < 1 || !(o->spacing > 0))
		return mv_err_set(e, "layers %ld, spacing %g: expected >= 1 and > 0", o->layers, o->spacing);
	if (o->tie_rest <= 0)
		o->tie_rest = o->spacing;
	*tie_k = o->tie_k;
	if (*tie_k <= 0) {
		if (mv_meta_double(in, "tau", &tau, e) || mv_meta_double(in, "N", &N, e))
			return mv_err_prefix(e, "default tie stiffness 2e4 tau/(256 N)");
		*tie_k = 2e4 / (256 * N) * tau;
	}
	return 0;
}

int
mv_thicken_build(const mv_stream *in, const mv_thicken_opts *opts, mv_stream **out, mv_err *e)
{
	mv_thicken_opts o = *opts;
	const mv_table *t = mv_stream_table(in, "targets");
	mv_stream *s = NULL, *tmp = NULL;
	double tie_k = 0;
	int rc;

	*out = NULL;
	if (check_input(in, &o, &tie_k, e))
		return 1;
	if (!t && (!(tmp = mv_stream_new()) || make_targets(in, tmp, e))) {
		mv_stream_free(tmp);
		return tmp ? 1 : mv_err_set(e, "out of memory");
	}
	if (!t)
		t = mv_stream_table(tmp, "targets");
	rc = !(s = mv_stream_new()) || copy_meta(s, in, &o, tie_k) ||
	     copy_vertices(mv_stream_add_table(s, "vertices", 0), mv_stream_table(in, "vertices"), &o) ||
	     copy_links(s, in, &o, tie_k) ||
	     copy_targets(s, t, mv_stream_table(in, "vertices")->n, o.layers);
	mv_stream_free(tmp);
	if (rc) {
		mv_stream_free(s);
		return mv_err_set(e, "out of memory");
	}
	if (add_motion(s, &o, e)) {
		mv_stream_free(s);
		return 1;
	}
	*out = s;
	return 0;
}
