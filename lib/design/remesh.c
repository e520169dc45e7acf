/* remesh.c: mv-model(7) section 7.1.  A link a->b of length L is cut into
 * n = floor(L/ds) pieces when n >= 2; the pieces are equal, so with the
 * collagen law tau(E), E = L/R - 1, every piece of rest R/n has the strain
 * and so the tension of the whole link: the forces at the original
 * vertices are unchanged and the new vertices are in equilibrium.  Each
 * piece is shorter than 2 ds (L/n < ds (n + 1)/n), so a second pass with
 * the same ds changes nothing. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "stream/force.h"
#include "design/remesh.h"
#include "stream/stream.h"

int
mv_remesh_default_ds(const mv_stream *s, double *ds, mv_err *e)
{
	double r;
	long N;

	if (mv_meta_double(s, "radius", &r, e) || mv_meta_long(s, "N", &N, e))
		return mv_err_prefix(e, "default ds = 2 pi radius/N");
	if (!(r > 0) || N < 1)
		return mv_err_set(e, "default ds: radius %g, N %ld: expected positive", r, N);
	*ds = 2 * M_PI * r / (double)N;
	return 0;
}

static int
is_collagen(const char *law)
{
	return !strcmp(law, "collagen") || !strcmp(law, "collagen_run");
}

/* Pieces of each link (1 = kept); checks laws and columns. */
static int
count_pieces(const mv_stream *s, double ds, long *np, mv_remesh_stats *st, mv_err *e)
{
	const mv_table *v = mv_stream_table(s, "vertices"), *l = mv_stream_table(s, "links");
	const mv_col *law = mv_table_word(l, "law");
	char row[96];
	long r;

	memset(st, 0, sizeof *st);
	for (r = 0; r < l->n; r++) {
		double L = mv_force_length(v, l, r), n = floor(L / ds);
		/* n is checked as a double: a cast of 1e300 to long is undefined */
		if (!(n <= MV_REMESH_MAXPIECES))
			return mv_err_set(e, "%s: length %.6g cm is %.6g pieces of ds = %.6g cm: more than %d "
			                  "(a vertex misplaced, or ds too small?)",
			                  mv_table_row(l, r, row, sizeof row), L, n, ds, MV_REMESH_MAXPIECES);
		np[r] = n >= 2 ? (long)n : 1;
		if (np[r] == 1)
			continue;
		if (!is_collagen(mv_col_str(law, r)))
			return mv_err_set(e, "%s: law %s, length %.6g cm >= 2 ds: only collagen links can be "
			                  "split (run mv-constitute first)", mv_table_row(l, r, row, sizeof row),
			                  mv_col_str(law, r), L);
		if (!mv_table_num(l, "rest"))
			return mv_err_set(e, "links: collagen links need a rest column");
		st->split++;
		st->added += np[r] - 1;
		if (np[r] > st->maxpieces)
			st->maxpieces = np[r];
	}
	return 0;
}

static void
copy_row(mv_table *t, long dst, long src)
{
	int c;

	for (c = 0; c < t->ncol; c++) {
		if (t->col[c].is_word)
			t->col[c].code[dst] = t->col[c].code[src];
		else
			t->col[c].num[dst] = t->col[c].num[src];
	}
}

static int
is_index_column(const char *name)
{
	return !strcmp(name, "j") || !strcmp(name, "k") || !strcmp(name, "tree") || !strcmp(name, "node");
}

/* Vertex row dst = the point a fraction f from a to b. */
static void
new_vertex(mv_table *v, long dst, long a, long b, double f, int region)
{
	int c;

	copy_row(v, dst, a);
	for (c = 0; c < v->ncol; c++) {
		mv_col *col = &v->col[c];
		if (col->is_word)
			continue;
		col->num[dst] = is_index_column(col->name) ? 0 : col->num[a] + f * (col->num[b] - col->num[a]);
	}
	mv_table_word(v, "region")->code[dst] = region;
}

/* Region code of the new vertices of link r. */
static int
new_region(mv_table *v, const mv_table *l, long r, int chordae)
{
	const mv_col *kind = mv_table_word(l, "kind");
	const char *k = kind ? mv_col_str(kind, r) : "";

	if (!strcmp(k, "leaf") || !strcmp(k, "tree"))
		return chordae;
	return mv_table_word(v, "region")->code[(long)mv_table_num(l, "a")[r]];
}

/* Fills the sub-links of link `src` (now at row `dst` and after) and their
 * new vertices from vertex row nv on. */
static void
split_link(mv_table *v, mv_table *l, long src, long dst, long n, long nv, int region)
{
	double *a = mv_table_num(l, "a"), *b = mv_table_num(l, "b"), *rest = mv_table_num(l, "rest");
	double *len = mv_table_num(l, "length");
	long va = (long)a[src], vb = (long)b[src], i;
	double R = rest[src], L = len ? len[src] : 0;

	for (i = 0; i < n; i++) {
		copy_row(l, dst + i, src);
		a[dst + i] = i == 0 ? (double)va : (double)(nv + i - 1);
		b[dst + i] = i == n - 1 ? (double)vb : (double)(nv + i);
		rest[dst + i] = R / (double)n;
		if (len)
			len[dst + i] = L / (double)n;
	}
	for (i = 1; i < n; i++)
		new_vertex(v, nv + i - 1, va, vb, (double)i / (double)n, region);
}

/* Rows of the new links table: moves every link to its new place, from
 * the last to the first so no row is overwritten before it is read. */
static void
place_links(mv_table *v, mv_table *l, const long *np, long nl0, int chordae)
{
	long r, dst = l->n, nv = v->n;

	for (r = nl0 - 1; r >= 0; r--) {
		dst -= np[r];
		if (np[r] == 1) {
			copy_row(l, dst, r);
			continue;
		}
		nv -= np[r] - 1;
		split_link(v, l, r, dst, np[r], nv, new_region(v, l, r, chordae));
	}
}

int
mv_remesh_split(mv_stream *s, double ds, mv_remesh_stats *stp, mv_err *e)
{
	mv_table *v = mv_stream_table(s, "vertices"), *l = mv_stream_table(s, "links");
	mv_remesh_stats st;
	long nv0, nl0, *np;
	int chordae, rc;

	if (!v || !l)
		return mv_err_set(e, "expected vertices and links sections");
	if (!(ds > 0))
		return mv_err_set(e, "ds %g: expected > 0", ds);
	if (!mv_table_word(v, "region") || !mv_table_word(l, "law"))
		return mv_err_set(e, "expected columns region (vertices) and law (links)");
	if (!(np = mv_alloc((size_t)l->n, sizeof *np)))
		return mv_err_set(e, "out of memory");
	nv0 = v->n;
	nl0 = l->n;
	rc = count_pieces(s, ds, np, &st, e);
	chordae = rc ? -1 : mv_col_intern(mv_table_word(v, "region"), MV_REGION_CHORDAE);
	if (!rc && (chordae < 0 || mv_table_resize(v, nv0 + st.added) ||
	            mv_table_resize(l, nl0 + st.added)))
		rc = mv_err_set(e, "out of memory");
	if (!rc)
		place_links(v, l, np, nl0, chordae);
	free(np);
	if (rc)
		return 1;
	if (stp)
		*stp = st;
	return mv_meta_set_double(s, "ds", ds) ? mv_err_set(e, "out of memory") : 0;
}
