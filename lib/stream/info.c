/* info.c: a report on any stream, for debugging a pipeline between stages:
 * metadata, rows per section and region, bounding box, link length (and
 * tension, strain where present) per region. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "stream/force.h"
#include "stream/info.h"
#include "stream/stream.h"

typedef struct {
	long n;
	double min, max, sum;
} stat;

static void
stat_add(stat *s, double v)
{
	if (!s->n || v < s->min)
		s->min = v;
	if (!s->n || v > s->max)
		s->max = v;
	s->sum += v;
	s->n++;
}

/* Counts of each word of column c. */
static void
word_counts(FILE *f, const char *indent, const mv_col *c, long n)
{
	long *cnt = calloc((size_t)c->ndict + 1, sizeof *cnt), r;
	int k;

	if (!cnt)
		return;
	for (r = 0; r < n; r++)
		cnt[c->code[r] >= 0 ? c->code[r] : c->ndict]++;
	for (k = 0; k < c->ndict; k++)
		fprintf(f, "%s%-16s %10ld\n", indent, c->dict[k], cnt[k]);
	free(cnt);
}

static void
bbox(FILE *f, const mv_table *v)
{
	const char *axes[3] = {"x", "y", "z"};
	int a;

	if (!v->n)
		return;
	for (a = 0; a < 3; a++) {
		const double *x = mv_table_num(v, axes[a]);
		double lo = DBL_MAX, hi = -DBL_MAX;
		long r;
		if (!x)
			continue;
		for (r = 0; r < v->n; r++) {
			lo = x[r] < lo ? x[r] : lo;
			hi = x[r] > hi ? x[r] : hi;
		}
		fprintf(f, "  %s in [%.6g, %.6g] cm\n", axes[a], lo, hi);
	}
}

int
mv_info_link_stats(const mv_stream *s, const char *name, mv_info_stat *st, int max, int *n)
{
	const mv_table *v = mv_stream_table(s, "vertices"), *l = mv_stream_table(s, "links");
	const mv_col *reg = l ? mv_table_word(l, "region") : NULL;
	const double *a = l ? mv_table_num(l, "a") : NULL, *b = l ? mv_table_num(l, "b") : NULL;
	const double *x = v ? mv_table_num(v, "x") : NULL, *y = v ? mv_table_num(v, "y") : NULL;
	const double *z = v ? mv_table_num(v, "z") : NULL;
	const double *col = name ? mv_table_num(l, name) : NULL;
	stat *acc;
	long r;
	int k;

	*n = 0;
	if ((name && !col) || !reg || !a || !b || !x || !y || !z)
		return -1;
	if (!(acc = calloc((size_t)reg->ndict + 1, sizeof *acc)))
		return 1;
	for (r = 0; r < l->n; r++) {
		long i = (long)a[r], j = (long)b[r];
		double val = col ? col[r] : sqrt((x[i] - x[j]) * (x[i] - x[j]) + (y[i] - y[j]) * (y[i] - y[j]) + (z[i] - z[j]) * (z[i] - z[j]));
		if (reg->code[r] >= 0)
			stat_add(&acc[reg->code[r]], val);
	}
	for (k = 0; k < reg->ndict && *n < max; k++)
		if (acc[k].n) {
			mv_info_stat *o = &st[(*n)++];
			o->region = reg->dict[k];
			o->n = acc[k].n;
			o->min = acc[k].min;
			o->mean = acc[k].sum / (double)acc[k].n;
			o->max = acc[k].max;
		}
	free(acc);
	return 0;
}

/* The per-region table of a link quantity (mv_info_link_stats). */
static int
link_stats(FILE *f, const mv_stream *s, const char *name, const char *unit)
{
	mv_info_stat st[MV_INFO_MAXREG];
	int n, k, rc = mv_info_link_stats(s, name, st, MV_INFO_MAXREG, &n);

	if (rc)
		return rc > 0;
	fprintf(f, "link %s%s per region: %-6s %14s %14s %14s\n", name ? name : "length", unit, "",
	        "min", "mean", "max");
	for (k = 0; k < n; k++)
		fprintf(f, "  %-16s %10ld %14.6g %14.6g %14.6g\n", st[k].region, st[k].n, st[k].min,
		        st[k].mean, st[k].max);
	return 0;
}

int
mv_info_validate(const mv_stream *s, mv_err *e)
{
	mv_targets tg;
	mv_law *w = NULL;
	int rc = 0;

	if (mv_stream_table(s, "links"))
		rc = mv_force_laws(s, &w, e);
	free(w);
	if (!rc && (mv_stream_table(s, "targets") || mv_stream_table(s, "motion"))) {
		rc = mv_force_targets_read(s, &tg, e);
		mv_force_targets_free(&tg);
	}
	return rc;
}

int
mv_info_report(const mv_stream *s, FILE *f, mv_err *e)
{
	const mv_table *v = mv_stream_table(s, "vertices"), *l = mv_stream_table(s, "links");
	int i, c;

	fprintf(f, "metadata:\n");
	for (i = 0; i < s->nmeta; i++)
		fprintf(f, "  %-16s %s\n", s->meta[i].key, s->meta[i].val);
	fprintf(f, "history:\n");
	for (i = 0; i < s->ncomment; i++)
		fprintf(f, "  # %s\n", s->comment[i]);
	for (i = 0; i < s->ntab; i++) {
		const mv_table *t = s->tab[i];
		const mv_col *reg = mv_table_word(t, "region"), *kind = mv_table_word(t, "kind");
		fprintf(f, "%s %ld:", t->name, t->n);
		for (c = 0; c < t->ncol; c++)
			fprintf(f, " %s", t->col[c].name);
		fputc('\n', f);
		if (reg) {
			fprintf(f, "  by region:\n");
			word_counts(f, "    ", reg, t->n);
		}
		if (kind) {
			fprintf(f, "  by kind:\n");
			word_counts(f, "    ", kind, t->n);
		}
	}
	fprintf(f, "bounding box:\n");
	bbox(f, v);
	if (l && (link_stats(f, s, NULL, " [cm]") || link_stats(f, s, "tension", " [dyn]") ||
	          link_stats(f, s, "strain", "")))
		return mv_err_set(e, "out of memory");
	if (ferror(f))
		return mv_err_set(e, "write error");
	return 0;
}
