/* test_stream: the mv stream's exact round trip, pass-through of unknown
 * metadata/columns/comments, and every malformed-stream rejection. */
#include <stdlib.h>
#include <string.h>

#include "mv.h"
#include "t.h"

/* Reads text; returns the status and leaves the message in e. */
static int
read_text(const char *text, mv_stream **s, mv_err *e)
{
	FILE *f = fmemopen((void *)text, strlen(text), "r");
	int rc;

	e->msg[0] = 0;
	rc = mv_stream_read(s, f, "<test>", e);
	fclose(f);
	return rc;
}

static char *
write_text(const mv_stream *s, const char *prov)
{
	char *buf = NULL;
	size_t n = 0;
	FILE *f = open_memstream(&buf, &n);
	mv_err e;

	if (mv_stream_write(s, f, prov, &e)) {
		fclose(f);
		free(buf);
		return NULL;
	}
	fclose(f);
	return buf;
}

static void
round_trip(void)
{
	mv_stream *s = mv_stream_new(), *r = NULL;
	mv_table *v = mv_stream_add_table(s, "vertices", 1000), *l;
	double *x, *y, *z, *w;
	mv_col *reg;
	mv_err e;
	char *text, *text2;
	long i, bad = 0;

	mv_table_add_num(v, "x");
	mv_table_add_num(v, "y");
	mv_table_add_num(v, "z");
	mv_table_add_word(v, "region");
	mv_table_add_num(v, "weird");
	x = mv_table_num(v, "x");
	y = mv_table_num(v, "y");
	z = mv_table_num(v, "z");
	w = mv_table_num(v, "weird");
	reg = mv_table_word(v, "region");
	srand(7);
	for (i = 0; i < v->n; i++) {
		/* awkward doubles: random mantissas over many decades (in an
		 * unknown column: positions are bounded), negative zero */
		w[i] = (rand() / (double)RAND_MAX - 0.5) * pow(10, rand() % 40 - 20);
		y[i] = i == 3 ? -0.0 : 1.0 / (double)(i + 3);
		z[i] = (double)i * 1e3 + 0.1;
		x[i] = (double)(i - 500);
		mv_col_set(reg, i, i % 3 ? "anterior" : "ring");
	}
	l = mv_stream_add_table(s, "links", 2);
	mv_table_add_num(l, "a");
	mv_table_add_num(l, "b");
	mv_table_add_word(l, "region");
	mv_table_add_word(l, "law");
	mv_table_num(l, "b")[0] = 999;
	mv_table_num(l, "a")[1] = 5;
	for (i = 0; i < 2; i++) {
		mv_col_set(mv_table_word(l, "region"), i, "ant_circ");
		mv_col_set(mv_table_word(l, "law"), i, "decreasing");
	}
	mv_meta_set(s, "N", "32");
	mv_meta_set(s, "someday_key", "three words here");
	mv_stream_comment(s, "an old command line");
	text = write_text(s, "test_stream round trip");
	CHECK(text != NULL, "write succeeds");
	CHECK(read_text(text, &r, &e) == 0, "read back what was written (%s)", e.msg);
	if (!r)
		return;
	v = mv_stream_table(r, "vertices");
	for (i = 0; i < 1000; i++)
		bad += memcmp(&mv_table_num(v, "weird")[i], &w[i], sizeof(double)) ||
		       memcmp(&mv_table_num(v, "y")[i], &y[i], sizeof(double)) ||
		       mv_table_num(v, "z")[i] != z[i] || mv_table_num(v, "x")[i] != x[i] ||
		       strcmp(mv_col_str(mv_table_word(v, "region"), i), i % 3 ? "anterior" : "ring");
	CHECK(bad == 0, "every number and word round-trips bit for bit (%ld differ)", bad);
	CHECK(mv_meta_get(r, "someday_key") && !strcmp(mv_meta_get(r, "someday_key"), "three words here"),
	      "unknown metadata passes through");
	CHECK(r->ncomment == 2 && !strcmp(r->comment[1], "test_stream round trip"),
	      "comments pass through and provenance is appended");
	/* r holds the provenance as its last comment: writing it without one
	 * must reproduce the first text exactly */
	text2 = write_text(r, NULL);
	CHECK(text2 && !strcmp(text2, text), "write(read(write(s))) == write(s)");
	free(text);
	free(text2);
	mv_stream_free(s);
	mv_stream_free(r);
}

static void
bad(const char *name, const char *text, const char *want)
{
	mv_stream *s = NULL;
	mv_err e;
	int rc = read_text(text, &s, &e);

	CHECK(rc == 1 && !s && strstr(e.msg, want), "%s: rejected with '%s' (got rc %d, '%s')", name,
	      want, rc, e.msg);
	mv_stream_free(s);
}

#define V2 "vertices 2 x y z region\n0 0 0 ring\n1 0 0 ring\n"

static void
rejections(void)
{
	bad("magic", "mx 1\n" V2 "end\n", "<test>:1: not an mv stream");
	bad("newer major", "mv 2\n" V2 "end\n", "<test>:1: format version 2 is newer");
	bad("missing end", "mv 1\n" V2, "missing 'end' line");
	bad("cut mid-section", "mv 1\nvertices 3 x y z region\n0 0 0 ring\n", "<test>:3: vertices: end of input after 1 of 3 rows");
	bad("too few rows", "mv 1\nvertices 3 x y z region\n0 0 0 ring\nend\n", "<test>:4: vertices: 'end' after 1 of 3 rows");
	bad("too many rows", "mv 1\nvertices 1 x y z region\n0 0 0 ring\n1 0 0 ring\nend\n", "<test>:4: vertices: 1 rows as counted, then '1': expected a section or 'end'");
	bad("nan", "mv 1\nvertices 1 x y z region\nnan 0 0 ring\nend\n", "<test>:3: vertices: column x: expected a finite number, got 'nan'");
	bad("inf", "mv 1\nvertices 1 x y z region\n0 -inf 0 ring\nend\n", "column y: expected a finite number, got '-inf'");
	bad("garbage number", "mv 1\nvertices 1 x y z region\n0 0 1.5e3x ring\nend\n", "column z: expected a finite number, got '1.5e3x'");
	bad("bad word", "mv 1\nvertices 1 x y z region\n0 0 0 Ring\nend\n", "column region: expected a lowercase word, got 'Ring'");
	bad("index out of range", "mv 1\n" V2 "links 1 a b region law\n0 2 x decreasing\nend\n", "<test>:6: links: vertex 2 out of range (0..1)");
	bad("negative index", "mv 1\n" V2 "links 1 a b region law\n-1 0 x decreasing\nend\n", "links: vertex -1 out of range (0..1)");
	bad("fractional index", "mv 1\n" V2 "links 1 a b region law\n0.5 1 x decreasing\nend\n", "links: column a: expected a vertex index, got 0.5");
	bad("duplicate section", "mv 1\n" V2 "links 0 a b region law\nlinks 0 a b region law\nend\n", "<test>:6: links: duplicate section");
	bad("unknown section", "mv 1\n" V2 "blobs 0 a\nend\n", "<test>:5: unknown section 'blobs'");
	bad("links first", "mv 1\nlinks 0 a b region law\n" V2 "end\n", "links: comes before the vertices section");
	bad("missing column", "mv 1\nvertices 1 x y region\n0 0 ring\nend\n", "vertices: missing column 'z'");
	bad("duplicate column", "mv 1\nvertices 1 x y z region x\n0 0 0 ring 1\nend\n", "vertices: duplicate column 'x'");
	bad("short row", "mv 1\nvertices 1 x y z region\n0 0 ring\nend\n", "<test>:3: vertices: expected 4 fields, got 3 (row 1 of 1)");
	bad("long row", "mv 1\nvertices 1 x y z region\n0 0 0 ring 7\nend\n", "expected 4 fields, got more than 4");
	bad("unknown column nan", "mv 1\nvertices 1 x y z region w\n0 0 0 ring nan\nend\n", "column w: expected a finite number, got 'nan'");
	bad("bad count", "mv 1\nvertices -1 x y z region\nend\n", "vertices: expected a row count, got '-1'");
	bad("no vertices", "mv 1\nN 3\nend\n", "no vertices section");
	bad("metadata without value", "mv 1\nN\n" V2 "end\n", "<test>:2: metadata 'N' has no value");
}

static void
accepted(void)
{
	mv_stream *s = NULL;
	mv_err e;
	const char *text = "mv 1.3\n# hello\nN 2\n\n" V2 "# between\nlinks 1 a b region law extra\n0 1 x decreasing 2.5\nend\nmv 1\n" V2 "end\n";
	FILE *f = fmemopen((void *)text, strlen(text), "r");

	CHECK(mv_stream_read(&s, f, "<t>", &e) == 0, "a newer minor version, comments and blanks are fine");
	CHECK(s && mv_table_num(mv_stream_table(s, "links"), "extra")[0] == 2.5, "unknown column kept");
	mv_stream_free(s);
	CHECK(mv_stream_read(&s, f, "<t>", &e) == 0 && s, "a second, concatenated stream is read next");
	mv_stream_free(s);
	CHECK(mv_stream_read(&s, f, "<t>", &e) == -1, "then end of input is reported as no stream");
	fclose(f);
}

/* A bad cell in the last table fails the write before its first byte, so
 * a failing stage leaves nothing for the next one to half-read. */
static void
write_all_or_nothing(void)
{
	mv_stream *s = mv_stream_new();
	mv_table *v = mv_stream_add_table(s, "vertices", 2), *l = mv_stream_add_table(s, "links", 1);
	char *buf = NULL;
	size_t n = 0;
	FILE *f = open_memstream(&buf, &n);
	mv_err e = {""};
	int k, rc;

	mv_stream_comment(s, "history");
	mv_meta_set(s, "key", "value");
	/* columns first: adding one may move the others */
	for (k = 0; k < 3; k++)
		mv_table_add_num(v, (const char *[]){"x", "y", "z"}[k]);
	mv_table_add_word(v, "region");
	mv_table_add_num(l, "a");
	mv_table_add_num(l, "b");
	mv_table_add_word(l, "region");
	mv_table_add_word(l, "law");
	mv_table_add_num(l, "lscale");
	mv_col_set(mv_table_word(v, "region"), 0, "ring");
	mv_col_set(mv_table_word(v, "region"), 1, "ring");
	mv_table_num(l, "b")[0] = 1;
	mv_col_set(mv_table_word(l, "region"), 0, "ring");
	mv_col_set(mv_table_word(l, "law"), 0, "linear");
	mv_table_num(l, "lscale")[0] = NAN;
	rc = mv_stream_write(s, f, "prov", &e);
	fclose(f);
	CHECK(rc == 1, "a non-finite link cell fails the write");
	CHECK(n == 0, "... before any byte is written (%zu written)", n);
	CHECK(strstr(e.msg, "links row 1: column lscale is not finite") != NULL,
	      "... naming the row from 1 (%s)", e.msg);
	free(buf);
	mv_stream_free(s);
}

int
main(void)
{
	round_trip();
	rejections();
	accepted();
	write_all_or_nothing();
	return t_done();
}
