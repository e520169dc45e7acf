/* tunejson.c: the session, its judgement and its valve as JSON
 * (tunejson.h). */
#include <math.h>
#include <stdlib.h>

#include "base/err.h"
#include "base/opt.h"
#include "stream/stream.h"
#include "design/params.h"
#include "stream/info.h"
#include "base/json.h"
#include "tune/judge.h"
#include "tune/tune.h"
#include "tune/tunejson.h"

static void
params(mv_json *j, const mv_params *p)
{
	int i;

	mv_json_raw(j, "[");
	for (i = 0; i < p->n; i++) {
		mv_json_raw(j, "%s{", i ? "," : "");
		mv_json_key(j, "key");
		mv_json_str(j, p->p[i].key);
		mv_json_raw(j, ",\"v\":");
		mv_json_nums(j, p->p[i].v, p->p[i].n);
		mv_json_raw(j, "}");
	}
	mv_json_raw(j, "]");
}

static void
solve(mv_json *j, const mv_tune_info *in)
{
	mv_json_raw(j, "{\"iterations\":%ld,\"stages\":%ld,\"warm\":%s,\"residual\":", in->iterations,
	            in->stages, in->warm ? "true" : "false");
	mv_json_num(j, in->res);
	mv_json_raw(j, ",\"seconds\":");
	mv_json_num(j, in->seconds);
	mv_json_raw(j, ",\"changed\":");
	mv_json_str(j, in->changed);
	mv_json_raw(j, "}");
}

void
mv_tunejson_state(mv_json *j, const mv_tune *t, const mv_judge *jd)
{
	const mv_tune_design *d = mv_tune_current(t);

	mv_json_raw(j, "{\"rev\":%ld,\"N\":%ld,\"pressure\":", mv_tune_rev(t), d->N);
	mv_json_num(j, d->p / MV_MMHG);
	mv_json_raw(j, ",\"undo\":%d,\"redo\":%d,\"params\":", mv_tune_undos(t), mv_tune_redos(t));
	params(j, &d->par);
	mv_json_raw(j, ",\"solve\":");
	solve(j, mv_tune_last(t));
	mv_json_raw(j, ",\"judge\":");
	mv_tunejson_judge(j, jd);
	mv_json_raw(j, "}");
}

/* [{"region", "links", "min", "mean", "max"}, ...] */
static void
stats(mv_json *j, const char *key, const mv_info_stat *st, int n)
{
	int i;

	mv_json_raw(j, ",");
	mv_json_key(j, key);
	mv_json_raw(j, "[");
	for (i = 0; i < n; i++) {
		mv_json_raw(j, "%s{\"region\":", i ? "," : "");
		mv_json_str(j, st[i].region);
		mv_json_raw(j, ",\"links\":%ld,\"min\":", st[i].n);
		mv_json_num(j, st[i].min);
		mv_json_raw(j, ",\"mean\":");
		mv_json_num(j, st[i].mean);
		mv_json_raw(j, ",\"max\":");
		mv_json_num(j, st[i].max);
		mv_json_raw(j, "}");
	}
	mv_json_raw(j, "]");
}

void
mv_tunejson_judge(mv_json *j, const mv_judge *jd)
{
	double v[4] = {jd->perimeter, jd->area, jd->width_x, jd->width_y};
	int r;

	mv_json_raw(j, "{\"edge\":[%ld,%ld],\"touching\":[%ld,%ld],\"gap\":", jd->edge[0], jd->edge[1],
	            jd->touching[0], jd->touching[1]);
	mv_json_nums(j, jd->gap, 2);
	mv_json_raw(j, ",\"touch\":");
	mv_json_num(j, jd->touch);
	mv_json_raw(j, ",\"intersections\":%ld,\"collapsed\":%ld,\"shortest\":", jd->cross.pairs,
	            jd->collapsed);
	mv_json_num(j, isfinite(jd->shortest) ? jd->shortest : 0);
	stats(j, "tension", jd->tension, jd->ntension);
	stats(j, "length", jd->length, jd->nlength);
	stats(j, "strain", jd->strain, jd->nstrain);
	mv_json_raw(j, ",\"ring\":");
	mv_json_nums(j, v, 4);
	mv_json_raw(j, ",\"roots\":[");
	for (r = 0; r < jd->nroot; r++) {
		double p[4] = {jd->root[r][0], jd->root[r][1], jd->root[r][2], jd->depth[r]};
		mv_json_raw(j, "%s", r ? "," : "");
		mv_json_nums(j, p, 4);
	}
	mv_json_raw(j, "]}");
}

/* "name": the codes of word column c as numbers, and "names": its words. */
static void
words(mv_json *j, const char *name, const char *names, const mv_col *c, long n)
{
	long i;
	int k;

	mv_json_raw(j, ",\"%s\":[", name);
	for (i = 0; i < n; i++)
		mv_json_raw(j, "%s%d", i ? "," : "", c->code[i]);
	mv_json_raw(j, "],\"%s\":[", names);
	for (k = 0; k < c->ndict; k++) {
		mv_json_raw(j, "%s", k ? "," : "");
		mv_json_str(j, c->dict[k]);
	}
	mv_json_raw(j, "]");
}

/* ,"name":[...] of a number column (integers as they are). */
static void
column(mv_json *j, const char *name, const double *v, long n)
{
	mv_json_raw(j, ",");
	mv_json_key(j, name);
	mv_json_nums(j, v, n);
}

int
mv_tunejson_valve(mv_json *j, const mv_stream *s, mv_err *e)
{
	const mv_table *v = mv_stream_table(s, "vertices"), *l = mv_stream_table(s, "links");
	const char *need[] = {"x", "y", "z", "j", "k"};
	const mv_col *vr = v ? mv_table_word(v, "region") : NULL;
	const mv_col *lr = l ? mv_table_word(l, "region") : NULL;
	const double *c[5], *a, *b, *ten, *strain;
	long i;
	int k;

	if (!v || !l || !vr || !lr)
		return mv_err_set(e, "valve: expected vertices and links with regions");
	for (k = 0; k < 5; k++)
		if (!(c[k] = mv_table_num(v, need[k])))
			return mv_err_set(e, "valve: vertices: no column %s", need[k]);
	a = mv_table_num(l, "a");
	b = mv_table_num(l, "b");
	ten = mv_table_num(l, "tension");
	strain = mv_table_num(l, "strain");
	if (!a || !b || !ten)
		return mv_err_set(e, "valve: links: expected columns a b tension");
	mv_json_raw(j, "{\"x\":[");
	for (i = 0; i < v->n; i++)
		for (k = 0; k < 3; k++) {
			mv_json_raw(j, "%s", i || k ? "," : "");
			mv_json_num(j, c[k][i]);
		}
	mv_json_raw(j, "]");
	column(j, "j", c[3], v->n);
	column(j, "k", c[4], v->n);
	words(j, "vreg", "vregions", vr, v->n);
	column(j, "a", a, l->n);
	column(j, "b", b, l->n);
	words(j, "lreg", "lregions", lr, l->n);
	column(j, "tension", ten, l->n);
	if (strain)
		column(j, "strain", strain, l->n);
	mv_json_raw(j, "}");
	return 0;
}
