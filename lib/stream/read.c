/* read.c: the mv stream's strict reader, mv-format(5) and its
 * DIAGNOSTICS: every line checked, reading exactly one stream and
 * stopping after its "end" line, so streams can be concatenated.
 * Building and writing are stream.c's. */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "base/num.h"
#include "base/opt.h"
#include "base/text.h"
#include "stream/stream.h"
#include "stream/streamimpl.h"

/* The sections this reader knows; a new section is one entry here and a
 * paragraph in mv-format(5). */
static const struct section {
	const char *name;
	const char *required[6];
	const char *index[3];   /* columns holding 0-based vertex indices */
	const char *count[6];   /* grid, tree and layer numbers: 0..vertices */
	const char *coord[4];   /* positions, cm: |v| <= MV_STREAM_MAXCOORD */
} sections[] = {
	{"vertices", {"x", "y", "z", "region"}, {NULL}, {"j", "k", "tree", "node", "layer"},
	 {"x", "y", "z"}},
	{"links", {"a", "b", "region", "law"}, {"a", "b"}, {"tree", "gen"}, {NULL}},
	{"targets", {"vertex"}, {"vertex"}, {NULL}, {NULL}},
	{"motion", {"t", "dx", "dy", "dz"}, {NULL}, {NULL}, {NULL}},
	{"wall", {"c", "node", "k", "eta", "d"}, {NULL}, {NULL}, {NULL}},   /* ib/wall.h */
};

/* Columns that hold words in any section; other columns are typed by
 * their first row. */
static const char *word_columns[] = {"region", "law", "kind"};

static int
is_required(const struct section *sec, const char *col)
{
	int i;

	for (i = 0; sec->required[i]; i++)
		if (!strcmp(sec->required[i], col))
			return 1;
	return 0;
}

static const struct section *
find_section(const char *name)
{
	size_t i;

	for (i = 0; i < sizeof sections / sizeof sections[0]; i++)
		if (!strcmp(sections[i].name, name))
			return &sections[i];
	return NULL;
}

static int
is_word_column(const char *name)
{
	size_t i;

	for (i = 0; i < sizeof word_columns / sizeof word_columns[0]; i++)
		if (!strcmp(word_columns[i], name))
			return 1;
	return 0;
}

typedef struct {
	FILE *f;
	const char *name;
	long line;
	char *buf;
	size_t cap;
	mv_err *e;
	const char *section;   /* for messages */
} reader;

/* Next line into r->buf without its newline; 0 at end of input. */
static int
next_line(reader *r)
{
	ssize_t n = getline(&r->buf, &r->cap, r->f);

	if (n < 0)
		return 0;
	r->line++;
	while (n > 0 && (r->buf[n - 1] == '\n' || r->buf[n - 1] == '\r'))
		r->buf[--n] = 0;
	return 1;
}

static int
rd_err(reader *r, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

static int
rd_err(reader *r, const char *fmt, ...)
{
	char raw[768], msg[768];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(raw, sizeof raw, fmt, ap);
	va_end(ap);
	mv_text_shown(msg, sizeof msg, raw, 1);   /* the input quoted: raw binary must not reach a terminal */
	if (r->section)
		return mv_err_set(r->e, "%s:%ld: %s: %s", r->name, r->line, r->section, msg);
	return mv_err_set(r->e, "%s:%ld: %s", r->name, r->line, msg);
}

/* Splits s in place at blanks; returns the token count (at most max). */
static int
split(char *s, char **tok, int max)
{
	int n = 0;

	for (;;) {
		while (*s == ' ' || *s == '\t')
			s++;
		if (!*s)
			return n;
		if (n == max)
			return max + 1;
		tok[n++] = s;
		while (*s && *s != ' ' && *s != '\t')
			s++;
		if (*s)
			*s++ = 0;
	}
}

static int
blank(const char *s)
{
	while (*s == ' ' || *s == '\t')
		s++;
	return !*s;
}

/* Comment text: after '#' and one optional blank. */
static const char *
comment_text(const char *s)
{
	while (*s == ' ' || *s == '\t')
		s++;
	if (*s != '#')
		return NULL;
	s++;
	return *s == ' ' ? s + 1 : s;
}

static int
parse_number(const char *tok, double *v)
{
	char *end;

	*v = mv_num_parse(tok, &end);
	return end == tok || *end || !isfinite(*v);
}

static int
read_magic(reader *r)
{
	char *tok[3];
	int n;
	long major;
	char *dot;

	do {
		if (!next_line(r))
			return -1;
	} while (blank(r->buf));
	n = split(r->buf, tok, 2);
	if (n != 2 || strcmp(tok[0], "mv"))
		return rd_err(r, "not an mv stream (expected 'mv %d' on the first line)", MV_FORMAT_MAJOR);
	if ((dot = strchr(tok[1], '.')))
		*dot = 0;
	if (mv_opt_long(tok[1], &major) || major < 1)
		return rd_err(r, "bad format version '%s'", tok[1]);
	if (major > MV_FORMAT_MAJOR)
		return rd_err(r, "format version %ld is newer than this reader's (%d)", major,
		              MV_FORMAT_MAJOR);
	return 0;
}

/* Header "name n col col ..." of a known section: the table and its columns
 * (typed later by the first row, unless known). */
static int
read_header(reader *r, mv_stream *s, char **tok, int ntok, const struct section *sec)
{
	mv_table *t;
	long n;
	int i, j;

	r->section = sec->name;
	if (mv_stream_table(s, sec->name))
		return rd_err(r, "duplicate section");
	if (!strcmp(sec->name, "vertices") && s->ntab)
		return rd_err(r, "must be the first section");
	if (strcmp(sec->name, "vertices") && !mv_stream_table(s, "vertices"))
		return rd_err(r, "comes before the vertices section");
	if (ntok < 2 || mv_opt_long(tok[1], &n) || n < 0)
		return rd_err(r, "expected a row count, got '%s'", ntok < 2 ? "" : tok[1]);
	for (i = 0; sec->required[i]; i++) {
		for (j = 2; j < ntok && strcmp(tok[j], sec->required[i]); j++)
			;
		if (j == ntok)
			return rd_err(r, "missing column '%s'", sec->required[i]);
	}
	for (i = 2; i < ntok; i++) {
		if (!mv_word_ok(tok[i]))
			return rd_err(r, "bad column name '%s'", tok[i]);
		for (j = 2; j < i; j++)
			if (!strcmp(tok[i], tok[j]))
				return rd_err(r, "duplicate column '%s'", tok[i]);
	}
	if (!(t = mv_stream_add_table(s, sec->name, 0)))
		return rd_err(r, "out of memory");
	t->n = n;
	t->col = mv_alloc((size_t)(ntok - 2), sizeof *t->col);
	if (!t->col)
		return rd_err(r, "out of memory");
	for (i = 2; i < ntok; i++) {
		mv_col *c = &t->col[t->ncol++];
		c->name = mv_strdup(tok[i]);
		c->is_word = is_word_column(tok[i]) ? 1 : is_required(sec, tok[i]) ? 0 : -1;
		/* -1: an unknown column, typed by its first row */
		if (!c->name)
			return rd_err(r, "out of memory");
	}
	return 0;
}

static int
type_columns(reader *r, mv_table *t, char **tok)
{
	double v;
	int i;

	for (i = 0; i < t->ncol; i++) {
		mv_col *c = &t->col[i];
		if (c->is_word < 0)
			c->is_word = parse_number(tok[i], &v) && mv_word_ok(tok[i]) &&
			             strcmp(tok[i], "nan") && strcmp(tok[i], "inf") &&
			             strcmp(tok[i], "infinity");
		if (mv_stream_col_alloc(c, t->n))
			return rd_err(r, "out of memory");
	}
	return 0;
}

static int
read_cell(reader *r, mv_col *c, long row, const char *tok)
{
	if (c->is_word) {
		int k;
		if (!mv_word_ok(tok))
			return rd_err(r, "column %s: expected a lowercase word, got '%s'", c->name, tok);
		if ((k = mv_col_intern(c, tok)) < 0)
			return rd_err(r, "out of memory");
		c->code[row] = k;
		return 0;
	}
	if (parse_number(tok, &c->num[row]))
		return rd_err(r, "column %s: expected a finite number, got '%s'", c->name, tok);
	return 0;
}

static int
check_index(reader *r, const struct section *sec, mv_table *t, long row, long nvert)
{
	int i;

	for (i = 0; sec->index[i]; i++) {
		const double *col = mv_table_num(t, sec->index[i]);
		double v;
		if (!col)
			return rd_err(r, "column %s: expected vertex indices", sec->index[i]);
		v = col[row];
		if (v != floor(v) || v < 0 || v >= (double)nvert) {
			if (v != floor(v))
				return rd_err(r, "column %s: expected a vertex index, got %.17g",
				              sec->index[i], v);
			return rd_err(r, "vertex %.17g out of range (0..%ld)", v, nvert - 1);
		}
	}
	return 0;
}

/* A mesh numbers its grid rows and columns, trees, tree nodes and layers
 * by fewer than it has vertices: a larger number is a damaged stream, and
 * one that sizes an array (j, k in lib/design/intersect.c) would overflow it. */
static int
check_count(reader *r, const struct section *sec, mv_table *t, long row, long nvert)
{
	int i;

	for (i = 0; sec->count[i]; i++) {
		const double *col = mv_table_num(t, sec->count[i]);
		if (col && (col[row] != floor(col[row]) || col[row] < 0 || col[row] > (double)nvert))
			return rd_err(r, "column %s: expected a whole number in 0..%ld (the vertex count), got %.17g",
			              sec->count[i], nvert, col[row]);
	}
	return 0;
}

/* A position of 1e308 cm is finite, but a difference of two overflows:
 * lengths, boxes and bucket grids would be inf or nan downstream. */
static int
check_coord(reader *r, const struct section *sec, mv_table *t, long row)
{
	int i;

	for (i = 0; sec->coord[i]; i++) {
		const double *col = mv_table_num(t, sec->coord[i]);
		if (col && !(fabs(col[row]) <= MV_STREAM_MAXCOORD))
			return rd_err(r, "column %s: expected a position in [-%g, %g] cm, got %.17g",
			              sec->coord[i], MV_STREAM_MAXCOORD, MV_STREAM_MAXCOORD, col[row]);
	}
	return 0;
}

/* Rows are gathered CHUNK lines at a time and their numbers parsed in
 * parallel (strtod dominates reading); words, indices and messages are
 * handled in order, so the first bad line is reported as if read serially. */
#define CHUNK 16384

typedef struct {
	char *arena;          /* the chunk's lines, NUL-separated */
	size_t len, cap;
	size_t *off;          /* line i starts at arena + off[i] */
	long *lineno;
	int *nfield;          /* fields found (ncol + 1: more than ncol) */
	int *badcol;          /* first column that is not a number, -1 none */
	char **tok;           /* CHUNK x ncol token pointers */
} chunk;

static int
chunk_init(chunk *c, int ncol)
{
	memset(c, 0, sizeof *c);
	c->off = malloc(CHUNK * sizeof *c->off);
	c->lineno = malloc(CHUNK * sizeof *c->lineno);
	c->nfield = malloc(CHUNK * sizeof *c->nfield);
	c->badcol = malloc(CHUNK * sizeof *c->badcol);
	c->tok = malloc((size_t)CHUNK * (size_t)(ncol + 1) * sizeof *c->tok);
	return !c->off || !c->lineno || !c->nfield || !c->badcol || !c->tok;
}

static void
chunk_free(chunk *c)
{
	free(c->arena);
	free(c->off);
	free(c->lineno);
	free(c->nfield);
	free(c->badcol);
	free(c->tok);
}

static int
chunk_add(chunk *c, long i, const char *line, long lineno)
{
	size_t n = strlen(line) + 1;

	if (c->len + n > c->cap) {
		size_t cap = c->cap ? c->cap : 1 << 20;
		char *p;
		while (cap < c->len + n)
			cap *= 2;
		if (!(p = realloc(c->arena, cap)))
			return 1;
		c->arena = p;
		c->cap = cap;
	}
	memcpy(c->arena + c->len, line, n);
	c->off[i] = c->len;
	c->lineno[i] = lineno;
	c->len += n;
	return 0;
}

/* Is the first word of s "end" or a section name (a row count too low)? */
static const char *
stray_header(const char *s, char *word, size_t size)
{
	size_t n = 0;

	while (*s == ' ' || *s == '\t')
		s++;
	while (s[n] && s[n] != ' ' && s[n] != '\t' && n + 1 < size) {
		word[n] = s[n];
		n++;
	}
	word[n] = 0;
	return !strcmp(word, "end") || find_section(word) ? word : NULL;
}

/* Up to CHUNK rows into c; returns the count, or -1 after an error. */
static long
gather(reader *r, mv_table *t, chunk *c, long row)
{
	long i = 0;
	char word[64];

	c->len = 0;
	while (i < CHUNK && row + i < t->n) {
		if (!next_line(r)) {
			rd_err(r, "end of input after %ld of %ld rows (stream cut short?)", row + i, t->n);
			return -1;
		}
		if (blank(r->buf) || comment_text(r->buf))
			continue;
		if (stray_header(r->buf, word, sizeof word)) {
			rd_err(r, "'%s' after %ld of %ld rows (wrong count, or stream cut short?)", word,
			       row + i, t->n);
			return -1;
		}
		if (chunk_add(c, i, r->buf, r->line)) {
			rd_err(r, "out of memory");
			return -1;
		}
		i++;
	}
	return i;
}

/* Splits line i and parses its number cells into the table. */
static void
parse_line(chunk *c, mv_table *t, long i, long row)
{
	char **tok = c->tok + (size_t)i * (size_t)(t->ncol + 1);
	int k;

	c->nfield[i] = split(c->arena + c->off[i], tok, t->ncol);
	c->badcol[i] = -1;
	if (c->nfield[i] != t->ncol)
		return;
	for (k = 0; k < t->ncol; k++)
		if (!t->col[k].is_word && parse_number(tok[k], &t->col[k].num[row + i])) {
			c->badcol[i] = k;
			return;
		}
}

/* In order: field counts, numbers, words, indices of the chunk's lines. */
static int
finish_lines(reader *r, const struct section *sec, mv_table *t, chunk *c, long cnt, long row,
             long nvert)
{
	long i;
	int k;

	for (i = 0; i < cnt; i++) {
		char **tok = c->tok + (size_t)i * (size_t)(t->ncol + 1);
		int n = c->nfield[i];
		r->line = t->line[row + i] = c->lineno[i];
		if (n != t->ncol)
			return rd_err(r, "expected %d fields, got %s%d (row %ld of %ld)", t->ncol,
			              n > t->ncol ? "more than " : "", n > t->ncol ? t->ncol : n, row + i + 1,
			              t->n);
		for (k = 0; k < t->ncol; k++) {
			if (k == c->badcol[i])
				return rd_err(r, "column %s: expected a finite number, got '%s'", t->col[k].name,
				              tok[k]);
			if (t->col[k].is_word && read_cell(r, &t->col[k], row + i, tok[k]))
				return 1;
		}
		if (sec->index[0] && check_index(r, sec, t, row + i, nvert))
			return 1;
		if (check_count(r, sec, t, row + i, nvert) || check_coord(r, sec, t, row + i))
			return 1;
	}
	return 0;
}

static int
read_rows(reader *r, mv_stream *s, mv_table *t, const struct section *sec)
{
	mv_table *vt = mv_stream_table(s, "vertices");
	long row = 0, cnt, last = 0, i;
	chunk c;
	int k, rc = 0;

	if (chunk_init(&c, t->ncol) || !(t->line = mv_alloc((size_t)t->n, sizeof *t->line))) {
		chunk_free(&c);
		return rd_err(r, "out of memory");
	}
	if (t->n == 0)   /* no row to type unknown columns by: numbers */
		for (k = 0; k < t->ncol && !rc; k++) {
			if (t->col[k].is_word < 0)
				t->col[k].is_word = 0;
			if (mv_stream_col_alloc(&t->col[k], 0))
				rc = rd_err(r, "out of memory");
		}
	while (!rc && row < t->n) {
		if ((cnt = gather(r, t, &c, row)) < 0) {
			rc = 1;
			break;
		}
		last = r->line;
		if (row == 0) {   /* type unknown columns by the first row */
			char *copy = mv_strdup(c.arena), **tok = c.tok;
			int n = copy ? split(copy, tok, t->ncol) : 0;
			r->line = c.lineno[0];
			rc = !copy ? rd_err(r, "out of memory")
			           : n == t->ncol ? type_columns(r, t, tok) : 0;
			free(copy);
			if (rc)
				break;
			for (k = 0; k < t->ncol && n != t->ncol; k++) {   /* a bad first row: */
				if (t->col[k].is_word < 0)                     /* reported below */
					t->col[k].is_word = 0;
				if (mv_stream_col_alloc(&t->col[k], t->n))
					rc = rd_err(r, "out of memory");
			}
		}
#pragma omp parallel for schedule(static) if (cnt > 1024)
		for (i = 0; i < cnt; i++)
			parse_line(&c, t, i, row);
		rc = rc || finish_lines(r, sec, t, &c, cnt, row, vt->n);
		r->line = last;
		row += cnt;
	}
	chunk_free(&c);
	return rc;
}

/* ---- links and targets that would count twice ------------------------------ */

/* A link from a vertex to itself has no direction; a pair linked twice,
 * or a vertex with two targets, doubles a force without a word.  The rows
 * are bucketed by their lower vertex (a counting sort, rows in order
 * within a bucket) and each bucket's other ends marked: O(rows +
 * vertices), a few per cent of reading.  The message names the earliest
 * row that repeats one before it, as a serial reader would. */
static int
repeat_err(reader *r, const mv_table *t, long later, long first)
{
	r->line = t->line[later];
	if (!strcmp(t->name, "targets"))
		return rd_err(r, "vertex %ld already has a target (row %ld, line %ld): expected one target "
		              "per vertex", (long)mv_table_num(t, "vertex")[later], first + 1, t->line[first]);
	return rd_err(r, "vertices %ld and %ld are already linked (row %ld, line %ld): expected one "
	              "link per pair", (long)mv_table_num(t, "a")[later], (long)mv_table_num(t, "b")[later],
	              first + 1, t->line[first]);
}

/* The earliest row whose (lo, hi) an earlier row has, into *later and
 * *first (-1: none); start (nv + 1), byrow (n), seen and stamp (nv) are
 * the caller's scratch. */
static void
find_repeat(const double *a, const double *b, long n, long nv, long *start, long *byrow, long *seen,
            long *stamp, long *later, long *first)
{
	long i, k;

	for (i = 0; i <= nv; i++)
		start[i] = 0;
	for (i = 0; i < n; i++)
		start[(long)fmin(a[i], b[i]) + 1]++;
	for (i = 0; i < nv; i++)
		start[i + 1] += start[i];
	for (i = 0; i < n; i++)
		byrow[start[(long)fmin(a[i], b[i])]++] = i;
	for (i = nv; i > 0; i--)   /* start[lo] was moved to the bucket's end */
		start[i] = start[i - 1];
	start[0] = 0;
	for (i = 0; i < nv; i++)
		stamp[i] = -1;
	*later = *first = -1;
	for (k = 0; k < nv; k++)
		for (i = start[k]; i < start[k + 1]; i++) {
			long row = byrow[i], hi = (long)fmax(a[row], b[row]);
			if (stamp[hi] != k) {
				stamp[hi] = k, seen[hi] = row;
			} else if (*later < 0 || row < *later) {
				*later = row, *first = seen[hi];
			}
		}
}

static int
check_repeats(reader *r, const mv_stream *s, const mv_table *t)
{
	const int links = !strcmp(t->name, "links");
	const double *a = mv_table_num(t, links ? "a" : "vertex"), *b = links ? mv_table_num(t, "b") : a;
	long nv = mv_stream_table(s, "vertices")->n, i, later = -1, first = -1;
	long *start, *byrow, *seen, *stamp;
	int ok;

	if (!t->n || (!links && strcmp(t->name, "targets")))
		return 0;
	for (i = 0; links && i < t->n; i++)
		if (a[i] == b[i]) {
			r->line = t->line[i];
			return rd_err(r, "link from vertex %ld to itself: expected two vertices", (long)a[i]);
		}
	start = mv_alloc((size_t)nv + 1, sizeof *start), byrow = mv_alloc((size_t)t->n, sizeof *byrow);
	seen = mv_alloc((size_t)nv, sizeof *seen), stamp = mv_alloc((size_t)nv, sizeof *stamp);
	if ((ok = start && byrow && seen && stamp))
		find_repeat(a, b, t->n, nv, start, byrow, seen, stamp, &later, &first);
	free(start), free(byrow), free(seen), free(stamp);
	if (!ok)
		return rd_err(r, "out of memory");
	return later < 0 ? 0 : repeat_err(r, t, later, first);
}

static int
read_meta(reader *r, mv_stream *s, char *line)
{
	char *key = line, *val;

	const char *c;

	while (*key == ' ' || *key == '\t')
		key++;
	for (val = key; *val && *val != ' ' && *val != '\t'; val++)
		;
	if (*val)
		*val++ = 0;
	while (*val == ' ' || *val == '\t')
		val++;
	for (c = key; *c; c++)
		if (!isalnum((unsigned char)*c) && *c != '_' && *c != '-' && *c != '.')
			break;
	if (*c || !isalpha((unsigned char)*key))
		return rd_err(r, "bad metadata key '%s' (expected a letter, then letters, digits, "
		              "'_', '-' or '.')", key);
	if (!*val)
		return rd_err(r, "metadata '%s' has no value", key);
	/* the last would win: two values of one key are a damaged stream */
	if (mv_meta_get(s, key))
		return rd_err(r, "metadata '%s' given twice (first '%.60s', then '%.60s')", key,
		              mv_meta_get(s, key), val);
	for (char *end = val + strlen(val); end > val && (end[-1] == ' ' || end[-1] == '\t');)
		*--end = 0;
	if (mv_stream_meta_put(s, key, val))
		return rd_err(r, "out of memory");
	return 0;
}

static int
read_body(reader *r, mv_stream *s)
{
	char *tok[256];
	const char *c;
	int n;

	for (;;) {
		r->section = NULL;
		if (!next_line(r))
			return rd_err(r, "missing 'end' line (stream cut short?)");
		if (blank(r->buf))
			continue;
		if ((c = comment_text(r->buf))) {
			mv_stream_comment(s, c);
			continue;
		}
		char *copy = mv_strdup(r->buf);
		if (!copy)
			return rd_err(r, "out of memory");
		n = split(r->buf, tok, 255);
		const struct section *sec = n > 0 ? find_section(tok[0]) : NULL;
		if (n == 1 && !strcmp(tok[0], "end")) {
			free(copy);
			if (!mv_stream_table(s, "vertices"))
				return rd_err(r, "no vertices section");
			return 0;
		}
		if (sec) {
			free(copy);
			mv_table *t;
			if (n > 255)
				return rd_err(r, "too many columns");
			if (read_header(r, s, tok, n, sec))
				return 1;
			t = mv_stream_table(s, sec->name);
			if (read_rows(r, s, t, sec) || check_repeats(r, s, t))
				return 1;
			continue;
		}
		if (s->ntab) {
			/* after a table's rows: most likely one row more than its count */
			const mv_table *last = s->tab[s->ntab - 1];
			free(copy);
			if (find_section(tok[0]) || mv_word_ok(tok[0]))
				return rd_err(r, "unknown section '%.40s'", tok[0]);
			return rd_err(r, "%s: %ld rows as counted, then '%.40s': expected a section or 'end' "
			              "(row count too small?)", last->name, last->n, tok[0]);
		}
		n = read_meta(r, s, copy);
		free(copy);
		if (n)
			return 1;
	}
}

int
mv_stream_read(mv_stream **out, FILE *f, const char *name, mv_err *e)
{
	reader r = {f, name, 0, NULL, 0, e, NULL};
	mv_stream *s;
	int rc;

	*out = NULL;
	if ((rc = read_magic(&r))) {
		if (rc < 0 && ferror(f))
			rc = mv_err_set(e, "%s: read error: %s", name, strerror(errno));
		else if (rc < 0 && r.line > 0)
			rc = mv_err_set(e, "%s:%ld: no stream (expected 'mv %d')", name, r.line,
			                MV_FORMAT_MAJOR);
		free(r.buf);
		return rc;
	}
	if (!(s = mv_stream_new())) {
		free(r.buf);
		return mv_err_set(e, "%s: out of memory", name);
	}
	rc = read_body(&r, s);
	if (!rc && ferror(f))
		rc = mv_err_set(e, "%s: read error: %s", name, strerror(errno));
	free(r.buf);
	if (rc) {
		mv_stream_free(s);
		return 1;
	}
	*out = s;
	return 0;
}

int
mv_stream_read_path(mv_stream **out, const char *path, mv_err *e)
{
	FILE *f;
	int rc;

	if (!path || !strcmp(path, "-")) {
		rc = mv_stream_read(out, stdin, "<stdin>", e);
		if (rc < 0)
			rc = mv_err_set(e, "<stdin>: empty input (expected an mv stream)");
		return rc;
	}
	if (!(f = fopen(path, "r")))
		return mv_err_set(e, "%s: %s", path, strerror(errno));
	rc = mv_stream_read(out, f, path, e);
	if (rc < 0)
		rc = mv_err_set(e, "%s: empty input (expected an mv stream)", path);
	fclose(f);
	return rc;
}
