/* info.c: a report on any stream, for debugging a pipeline between stages:
 * metadata, rows per section and region, bounding box, link length (and
 * tension, strain where present) per region. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "err.h"
#include "info.h"
#include "stream.h"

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

/* Per-region min/mean/max of a per-link quantity (column name, or the
 * current length when name is NULL). */
static int
link_stats(FILE *f, const mv_table *v, const mv_table *l, const char *name, const char *unit)
{
	const mv_col *reg = mv_table_word(l, "region");
	const double *a = mv_table_num(l, "a"), *b = mv_table_num(l, "b");
	const double *x = mv_table_num(v, "x"), *y = mv_table_num(v, "y"), *z = mv_table_num(v, "z");
	const double *col = name ? mv_table_num(l, name) : NULL;
	stat *st;
	long r;
	int k;

	if ((name && !col) || !reg || !a || !b || !x || !y || !z)
		return 0;
	if (!(st = calloc((size_t)reg->ndict, sizeof *st)))
		return 1;
	for (r = 0; r < l->n; r++) {
		long i = (long)a[r], j = (long)b[r];
		double val = col ? col[r] : sqrt((x[i] - x[j]) * (x[i] - x[j]) + (y[i] - y[j]) * (y[i] - y[j]) + (z[i] - z[j]) * (z[i] - z[j]));
		if (reg->code[r] >= 0)
			stat_add(&st[reg->code[r]], val);
	}
	fprintf(f, "link %s%s per region: %-6s %14s %14s %14s\n", name ? name : "length", unit, "",
	        "min", "mean", "max");
	for (k = 0; k < reg->ndict; k++)
		if (st[k].n)
			fprintf(f, "  %-16s %10ld %14.6g %14.6g %14.6g\n", reg->dict[k], st[k].n, st[k].min,
			        st[k].sum / (double)st[k].n, st[k].max);
	free(st);
	return 0;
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
	if (l && (link_stats(f, v, l, NULL, " [cm]") || link_stats(f, v, l, "tension", " [dyn]") ||
	          link_stats(f, v, l, "strain", "")))
		return mv_err_set(e, "out of memory");
	if (ferror(f))
		return mv_err_set(e, "write error");
	return 0;
}
