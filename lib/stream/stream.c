/* stream.c: building and writing the mv stream, mv-format(5); its
 * strict reader is read.c.
 *
 *   mv 1
 *   # comment
 *   key value ...
 *   vertices <n> x y z region [columns]      n rows follow
 *   links <m> a b region law [columns]       m rows follow
 *   end
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "base/num.h"
#include "base/opt.h"
#include "stream/stream.h"
#include "stream/streamimpl.h"

int
mv_region_is_net(const char *region)
{
	return !strncmp(region, MV_REGION_NET_PREFIX, sizeof MV_REGION_NET_PREFIX - 1);
}

int
mv_word_ok(const char *w)
{
	if (!w || !(*w >= 'a' && *w <= 'z'))
		return 0;
	for (w++; *w; w++)
		if (!((*w >= 'a' && *w <= 'z') || (*w >= '0' && *w <= '9') || *w == '_'))
			return 0;
	return 1;
}

/* ---- building ----------------------------------------------------------- */

mv_stream *
mv_stream_new(void)
{
	return mv_alloc(1, sizeof(mv_stream));
}

static void
free_col(mv_col *c)
{
	int i;

	free(c->name);
	free(c->num);
	free(c->code);
	for (i = 0; i < c->ndict; i++)
		free(c->dict[i]);
	free(c->dict);
	free(c->hash);
}

static void
free_table(mv_table *t)
{
	int i;

	if (!t)
		return;
	for (i = 0; i < t->ncol; i++)
		free_col(&t->col[i]);
	free(t->col);
	free(t->line);
	free(t->name);
	free(t);
}

void
mv_stream_free(mv_stream *s)
{
	int i;

	if (!s)
		return;
	for (i = 0; i < s->ncomment; i++)
		free(s->comment[i]);
	free(s->comment);
	for (i = 0; i < s->nmeta; i++) {
		free(s->meta[i].key);
		free(s->meta[i].val);
	}
	free(s->meta);
	for (i = 0; i < s->ntab; i++)
		free_table(s->tab[i]);
	free(s->tab);
	free(s);
}

void
mv_stream_comment(mv_stream *s, const char *text)
{
	char **c = mv_grow(s->comment, (size_t)s->ncomment + 1, sizeof *c);
	char *d = mv_strdup(text);

	if (!c || !d) {
		free(d);
		if (c)
			s->comment = c;
		return;
	}
	s->comment = c;
	s->comment[s->ncomment++] = d;
}

const char *
mv_meta_get(const mv_stream *s, const char *key)
{
	int i;

	for (i = 0; i < s->nmeta; i++)
		if (!strcmp(s->meta[i].key, key))
			return s->meta[i].val;
	return NULL;
}

int
mv_stream_meta_put(mv_stream *s, const char *key, const char *val)
{
	mv_meta *m;
	char *v;
	int i;

	if (!(v = mv_strdup(val)))
		return 1;
	for (i = 0; i < s->nmeta; i++)
		if (!strcmp(s->meta[i].key, key)) {
			free(s->meta[i].val);
			s->meta[i].val = v;
			return 0;
		}
	if (!(m = mv_grow(s->meta, (size_t)s->nmeta + 1, sizeof *m))) {
		free(v);
		return 1;
	}
	s->meta = m;
	if (!(m[s->nmeta].key = mv_strdup(key))) {
		free(v);
		return 1;
	}
	m[s->nmeta++].val = v;
	return 0;
}

int
mv_meta_set(mv_stream *s, const char *key, const char *fmt, ...)
{
	char buf[4096];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	return mv_stream_meta_put(s, key, buf);
}

int
mv_meta_set_double(mv_stream *s, const char *key, double v)
{
	return mv_meta_set(s, key, "%.17g", v);
}

int
mv_meta_double(const mv_stream *s, const char *key, double *v, mv_err *e)
{
	const char *val = mv_meta_get(s, key);

	if (!val)
		return mv_err_set(e, "metadata: missing '%s'", key);
	if (mv_opt_double(val, v))
		return mv_err_set(e, "metadata: %s: expected a finite number, got '%s'", key, val);
	return 0;
}

int
mv_meta_double_or(const mv_stream *s, const char *key, double dflt, double *v, mv_err *e)
{
	*v = dflt;
	return mv_meta_get(s, key) ? mv_meta_double(s, key, v, e) : 0;
}

int
mv_meta_long(const mv_stream *s, const char *key, long *v, mv_err *e)
{
	const char *val = mv_meta_get(s, key);

	if (!val)
		return mv_err_set(e, "metadata: missing '%s'", key);
	if (mv_opt_long(val, v))
		return mv_err_set(e, "metadata: %s: expected a whole number, got '%s'", key, val);
	return 0;
}

mv_table *
mv_stream_table(const mv_stream *s, const char *name)
{
	int i;

	for (i = 0; i < s->ntab; i++)
		if (!strcmp(s->tab[i]->name, name))
			return s->tab[i];
	return NULL;
}

void
mv_stream_remove_table(mv_stream *s, const char *name)
{
	int i;

	for (i = 0; i < s->ntab; i++)
		if (!strcmp(s->tab[i]->name, name)) {
			free_table(s->tab[i]);
			memmove(&s->tab[i], &s->tab[i + 1], (size_t)(s->ntab - i - 1) * sizeof *s->tab);
			s->ntab--;
			return;
		}
}

mv_table *
mv_stream_add_table(mv_stream *s, const char *name, long n)
{
	mv_table **tabs, *t;

	mv_stream_remove_table(s, name);
	if (!(t = mv_alloc(1, sizeof *t)) || !(t->name = mv_strdup(name))) {
		free(t);
		return NULL;
	}
	t->n = n;
	if (!(tabs = mv_grow(s->tab, (size_t)s->ntab + 1, sizeof *tabs))) {
		free_table(t);
		return NULL;
	}
	s->tab = tabs;
	s->tab[s->ntab++] = t;
	return t;
}

int
mv_table_col(const mv_table *t, const char *name)
{
	int i;

	for (i = 0; i < t->ncol; i++)
		if (!strcmp(t->col[i].name, name))
			return i;
	return -1;
}

int
mv_stream_col_alloc(mv_col *c, long n)
{
	long i;

	if (c->is_word) {
		int *p = mv_grow(c->code, (size_t)n, sizeof *p);
		if (!p)
			return 1;
		c->code = p;
		for (i = 0; i < n; i++)
			p[i] = -1;
	} else {
		double *p = mv_alloc((size_t)n, sizeof *p);
		if (!p)
			return 1;
		c->num = p;
	}
	return 0;
}

static int
add_col(mv_table *t, const char *name, int is_word)
{
	mv_col *cols, *c;
	int i = mv_table_col(t, name);

	if (i >= 0)
		return t->col[i].is_word == is_word ? i : -1;
	if (!(cols = mv_grow(t->col, (size_t)t->ncol + 1, sizeof *cols)))
		return -1;
	t->col = cols;
	c = &t->col[t->ncol];
	memset(c, 0, sizeof *c);
	c->is_word = is_word;
	if (!(c->name = mv_strdup(name)) || mv_stream_col_alloc(c, t->cap > t->n ? t->cap : t->n)) {
		free_col(c);
		return -1;
	}
	return t->ncol++;
}

int
mv_table_add_num(mv_table *t, const char *name)
{
	return add_col(t, name, 0);
}

int
mv_table_add_word(mv_table *t, const char *name)
{
	return add_col(t, name, 1);
}

double *
mv_table_num(const mv_table *t, const char *name)
{
	int i = t ? mv_table_col(t, name) : -1;

	return i >= 0 && !t->col[i].is_word ? t->col[i].num : NULL;
}

mv_col *
mv_table_word(const mv_table *t, const char *name)
{
	int i = t ? mv_table_col(t, name) : -1;

	return i >= 0 && t->col[i].is_word ? &t->col[i] : NULL;
}

int
mv_table_resize(mv_table *t, long n)
{
	int i;
	long r;

	for (i = 0; i < t->ncol; i++) {
		mv_col *c = &t->col[i];
		if (c->is_word) {
			int *p = mv_grow(c->code, (size_t)n, sizeof *p);
			if (!p)
				return 1;
			c->code = p;
			for (r = t->n; r < n; r++)
				p[r] = -1;
		} else {
			double *p = mv_grow(c->num, (size_t)n, sizeof *p);
			if (!p)
				return 1;
			c->num = p;
			for (r = t->n; r < n; r++)
				p[r] = 0;
		}
	}
	t->n = n;
	t->cap = n;
	free(t->line);   /* callers move rows after a resize */
	t->line = NULL;
	return 0;
}

const char *
mv_table_row(const mv_table *t, long row, char *buf, size_t size)
{
	if (t->line && row >= 0 && row < t->n)
		snprintf(buf, size, "%s row %ld (line %ld)", t->name, row + 1, t->line[row]);
	else
		snprintf(buf, size, "%s row %ld", t->name, row + 1);
	return buf;
}

/* ---- word dictionaries ---------------------------------------------------- */

static unsigned
hash_word(const char *w)
{
	unsigned h = 2166136261u;

	for (; *w; w++)
		h = (h ^ (unsigned char)*w) * 16777619u;
	return h;
}

static int
rehash(mv_col *c, int cap)
{
	int *h = malloc((size_t)cap * sizeof *h), i;

	if (!h)
		return 1;
	for (i = 0; i < cap; i++)
		h[i] = -1;
	for (i = 0; i < c->ndict; i++) {
		unsigned k = hash_word(c->dict[i]) & (unsigned)(cap - 1);
		while (h[k] >= 0)
			k = (k + 1) & (unsigned)(cap - 1);
		h[k] = i;
	}
	free(c->hash);
	c->hash = h;
	c->hashcap = cap;
	return 0;
}

int
mv_col_find(const mv_col *c, const char *w)
{
	unsigned k;

	if (!c->hashcap)
		return -1;
	k = hash_word(w) & (unsigned)(c->hashcap - 1);
	for (; c->hash[k] >= 0; k = (k + 1) & (unsigned)(c->hashcap - 1))
		if (!strcmp(c->dict[c->hash[k]], w))
			return c->hash[k];
	return -1;
}

int
mv_col_intern(mv_col *c, const char *w)
{
	int i = mv_col_find(c, w);
	unsigned k;
	char *d;

	if (i >= 0)
		return i;
	if (c->ndict == c->dictcap) {
		int cap = c->dictcap ? 2 * c->dictcap : 8;
		char **p = mv_grow(c->dict, (size_t)cap, sizeof *p);
		if (!p)
			return -1;
		c->dict = p;
		c->dictcap = cap;
	}
	if (!(d = mv_strdup(w)))
		return -1;
	c->dict[c->ndict++] = d;
	if (2 * c->ndict > c->hashcap)
		return rehash(c, c->hashcap ? 2 * c->hashcap : 16) ? -1 : c->ndict - 1;
	k = hash_word(w) & (unsigned)(c->hashcap - 1);
	while (c->hash[k] >= 0)
		k = (k + 1) & (unsigned)(c->hashcap - 1);
	c->hash[k] = c->ndict - 1;
	return c->ndict - 1;
}

const char *
mv_col_str(const mv_col *c, long row)
{
	int k = c->code[row];

	return k >= 0 ? c->dict[k] : "";
}

int
mv_col_set(mv_col *c, long row, const char *w)
{
	int k = mv_col_intern(c, w);

	if (k < 0)
		return 1;
	c->code[row] = k;
	return 0;
}

/* ---- writing -------------------------------------------------------------- */

/* A growable text buffer; rows are formatted into one per chunk, chunks
 * in parallel (printf's %.17g dominates writing), then written in order. */
typedef struct {
	char *p;
	size_t len, cap;
	int fail;
} text;

static void
tput(text *b, const char *s, size_t n)
{
	if (b->len + n > b->cap) {
		size_t cap = b->cap ? 2 * b->cap : 1 << 16;
		char *q;
		while (cap < b->len + n)
			cap *= 2;
		if (!(q = realloc(b->p, cap))) {
			b->fail = 1;
			return;
		}
		b->p = q;
		b->cap = cap;
	}
	memcpy(b->p + b->len, s, n);
	b->len += n;
}

static void
tstr(text *b, const char *s)
{
	tput(b, s, strlen(s));
}

/* %.17g, with a fast path for integers (indices, counts) that prints the
 * same digits. */
static void
tnum(text *b, double v)
{
	char tmp[40];
	int n;

	if (v == floor(v) && fabs(v) < 1e15 && !(v == 0 && signbit(v))) {
		long long k = (long long)v;
		unsigned long long u = k < 0 ? (unsigned long long)(-k) : (unsigned long long)k;
		char *q = tmp + sizeof tmp;
		do
			*--q = (char)('0' + u % 10);
		while (u /= 10);
		if (k < 0)
			*--q = '-';
		tput(b, q, (size_t)(tmp + sizeof tmp - q));
		return;
	}
	n = mv_num_format(v, tmp);
	tput(b, tmp, (size_t)n);
}

static int
tflush(text *b, FILE *f)
{
	int bad = b->fail || (b->len && fwrite(b->p, 1, b->len, f) != b->len);

	b->len = 0;
	return bad;
}

static int
check_cells(const mv_table *t, mv_err *e)
{
	char row[96];
	long r;
	int i;

	for (i = 0; i < t->ncol; i++) {
		const mv_col *c = &t->col[i];
		for (r = 0; r < t->n; r++)
			if (c->is_word ? c->code[r] < 0 : !isfinite(c->num[r]))
				return mv_err_set(e, "%s: column %s is %s", mv_table_row(t, r, row, sizeof row),
				                  c->name, c->is_word ? "unset" : "not finite");
	}
	return 0;
}

static void
format_rows(text *b, const mv_table *t, long r0, long r1)
{
	long r;
	int i;

	for (r = r0; r < r1; r++) {
		for (i = 0; i < t->ncol; i++) {
			const mv_col *c = &t->col[i];
			if (i)
				tput(b, " ", 1);
			if (c->is_word)
				tstr(b, c->dict[c->code[r]]);
			else
				tnum(b, c->num[r]);
		}
		tput(b, "\n", 1);
	}
}

#define WCHUNK 8192
#define WGROUP 16   /* chunks formatted at once */

static int
write_table(text *head, FILE *f, const mv_table *t, mv_err *e)
{
	text part[WGROUP];
	char tmp[32];
	long c0, nchunk = (t->n + WCHUNK - 1) / WCHUNK;
	int i, bad = 0;

	tstr(head, t->name);
	snprintf(tmp, sizeof tmp, " %ld", t->n);
	tstr(head, tmp);
	for (i = 0; i < t->ncol; i++) {
		tput(head, " ", 1);
		tstr(head, t->col[i].name);
	}
	tput(head, "\n", 1);
	bad = tflush(head, f);
	memset(part, 0, sizeof part);
	for (c0 = 0; c0 < nchunk && !bad; c0 += WGROUP) {
		long k, nk = nchunk - c0 < WGROUP ? nchunk - c0 : WGROUP;
#pragma omp parallel for schedule(dynamic) if (nk > 1)
		for (k = 0; k < nk; k++) {
			long r0 = (c0 + k) * WCHUNK, r1 = r0 + WCHUNK < t->n ? r0 + WCHUNK : t->n;
			format_rows(&part[k], t, r0, r1);
		}
		for (k = 0; k < nk; k++)
			bad |= tflush(&part[k], f);
	}
	for (i = 0; i < WGROUP; i++)
		free(part[i].p);
	return bad ? mv_err_set(e, "write error: %s", strerror(errno)) : 0;
}

int
mv_stream_write(const mv_stream *s, FILE *f, const char *provenance, mv_err *e)
{
	text b = {NULL, 0, 0, 0};
	int i, rc = 0;

	/* every table is checked before the first byte: a stage that fails
	 * leaves stdout empty, not a stream cut short for the next one */
	for (i = 0; i < s->ntab; i++)
		if (check_cells(s->tab[i], e))
			return 1;
	tstr(&b, "mv 1\n");
	for (i = 0; i < s->ncomment; i++) {
		tstr(&b, "# ");
		tstr(&b, s->comment[i]);
		tput(&b, "\n", 1);
	}
	if (provenance) {
		tstr(&b, "# ");
		tstr(&b, provenance);
		tput(&b, "\n", 1);
	}
	for (i = 0; i < s->nmeta; i++) {
		tstr(&b, s->meta[i].key);
		tput(&b, " ", 1);
		tstr(&b, s->meta[i].val);
		tput(&b, "\n", 1);
	}
	for (i = 0; i < s->ntab && !rc; i++)
		rc = write_table(&b, f, s->tab[i], e);
	if (!rc) {
		tstr(&b, "end\n");
		if (tflush(&b, f) || fflush(f))
			rc = mv_err_set(e, "write error: %s", strerror(errno));
	}
	free(b.p);
	return rc;
}

/* Rows r with keep[r] moved down in order; the others dropped. */
static void
table_compact(mv_table *t, const unsigned char *keep)
{
	long r, j = 0;
	int i;

	for (r = 0; r < t->n; r++) {
		if (!keep[r])
			continue;
		for (i = 0; i < t->ncol; i++) {
			mv_col *c = &t->col[i];
			if (c->is_word)
				c->code[j] = c->code[r];
			else
				c->num[j] = c->num[r];
		}
		if (t->line)
			t->line[j] = t->line[r];
		j++;
	}
	t->n = j;
}

/* Row flags of table t whose vertex columns (names, n of them) all name
 * kept vertices, the columns renumbered by map (new index, -1: dropped). */
static int
keep_rows(mv_table *t, const char *const *names, int n, const long *map, long nv,
          unsigned char **keep, mv_err *e)
{
	double *col[2];
	long r;
	int i;

	for (i = 0; i < n; i++)
		if (!(col[i] = mv_table_num(t, names[i])))
			return mv_err_set(e, "table %s: no column %s", t->name, names[i]);
	if (!(*keep = mv_alloc((size_t)t->n, 1)))
		return mv_err_set(e, "out of memory");
	for (r = 0; r < t->n; r++) {
		(*keep)[r] = 1;
		for (i = 0; i < n; i++) {
			double v = col[i][r];
			if (!(v >= 0 && v < (double)nv))
				return mv_err_set(e, "table %s row %ld: %s %g: expected a vertex 0..%ld", t->name,
				                  r + 1, names[i], v, nv - 1);
			if (map[(long)v] < 0)
				(*keep)[r] = 0;
			else
				col[i][r] = (double)map[(long)v];
		}
	}
	return 0;
}

static int
keep_referring(mv_stream *s, const char *table, const char *const *names, int n, const long *map,
               long nv, long *dropped, mv_err *e)
{
	mv_table *t = mv_stream_table(s, table);
	unsigned char *keep = NULL;
	long before;

	if (!t)
		return 0;
	before = t->n;
	if (keep_rows(t, names, n, map, nv, &keep, e)) {
		free(keep);
		return 1;
	}
	table_compact(t, keep);
	free(keep);
	*dropped = before - t->n;
	return 0;
}

int
mv_stream_keep_vertices(mv_stream *s, const unsigned char *keep, long *dropped_links, mv_err *e)
{
	static const char *const link_ends[] = {"a", "b"}, *const target_vertex[] = {"vertex"};
	mv_table *v = mv_stream_table(s, "vertices");
	long i, n = 0, *map, nv, dropped_targets = 0;
	int rc;

	*dropped_links = 0;
	if (!v)
		return mv_err_set(e, "no vertices");
	nv = v->n;
	if (!(map = mv_alloc((size_t)nv, sizeof *map)))
		return mv_err_set(e, "out of memory");
	for (i = 0; i < nv; i++)
		map[i] = keep[i] ? n++ : -1;
	rc = keep_referring(s, "links", link_ends, 2, map, nv, dropped_links, e) ||
	     keep_referring(s, "targets", target_vertex, 1, map, nv, &dropped_targets, e);
	free(map);
	if (!rc)
		table_compact(v, keep);
	return rc;
}
