/* vtk.c: VTK PolyData writers (the legacy ASCII format, version 3.0, and
 * the XML .vtp format in ascii mode) and a segment table for gnuplot.
 * Both VTK formats carry the same arrays, gathered once. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "stream/force.h"
#include "stream/law.h"
#include "base/opt.h"
#include "stream/stream.h"
#include "base/version.h"
#include "stream/vtk.h"

typedef struct {
	const char *name;
	const double *num;   /* numbers, or */
	const int *code;     /* word codes (-1 unset) */
} vtk_array;

typedef struct {
	const mv_stream *s;
	const mv_table *v, *l;
	vtk_array *pt, *cell;   /* one per column, plus 3 computed */
	int npt, ncell;
	double *len, *tension, *strain;   /* computed cell arrays (owned) */
} vtk_data;

static void
add_table_arrays(vtk_array *a, int *n, const mv_table *t, const char *const *skip)
{
	int c, k;

	for (c = 0; c < t->ncol; c++) {
		for (k = 0; skip[k] && strcmp(skip[k], t->col[c].name); k++)
			;
		if (skip[k])
			continue;
		a[*n].name = t->col[c].name;
		a[*n].num = t->col[c].is_word ? NULL : t->col[c].num;
		a[*n].code = t->col[c].is_word ? t->col[c].code : NULL;
		(*n)++;
	}
}

static void
add_computed(vtk_data *d, const char *name, const double *v)
{
	if (v) {
		d->cell[d->ncell].name = name;
		d->cell[d->ncell].num = v;
		d->cell[d->ncell++].code = NULL;
	}
}

/* Length, tension and strain per link, where they can be had. */
static int
compute_cells(vtk_data *d, mv_err *e)
{
	const double *rest = mv_table_num(d->l, "rest");
	mv_law *w = NULL;
	mv_err ignore;
	double *F;
	long r;

	d->len = mv_alloc((size_t)d->l->n, sizeof *d->len);
	F = mv_alloc(3 * (size_t)d->v->n, sizeof *F);
	if (!d->len || !F) {
		free(F);
		return mv_err_set(e, "out of memory");
	}
	for (r = 0; r < d->l->n; r++)
		d->len[r] = mv_force_length(d->v, d->l, r);
	if (!mv_force_laws(d->s, &w, &ignore) &&
	    (d->tension = mv_alloc((size_t)d->l->n, sizeof *d->tension)) &&
	    mv_force_links(d->s, w, F, d->tension, NULL, &ignore)) {
		free(d->tension);
		d->tension = NULL;
	}
	free(w);
	free(F);
	if (rest && (d->strain = mv_alloc((size_t)d->l->n, sizeof *d->strain)))
		for (r = 0; r < d->l->n; r++)
			d->strain[r] = rest[r] > 0 ? d->len[r] / rest[r] - 1 : 0;
	return 0;
}

static int
gather(vtk_data *d, const mv_stream *s, mv_err *e)
{
	static const char *const vskip[] = {"x", "y", "z", NULL};
	const char *lskip[6] = {"a", "b", "length", NULL, NULL, NULL};

	memset(d, 0, sizeof *d);
	d->s = s;
	d->v = mv_stream_table(s, "vertices");
	d->l = mv_stream_table(s, "links");
	if (!d->v || !mv_table_num(d->v, "x"))
		return mv_err_set(e, "expected a vertices section");
	d->pt = mv_alloc((size_t)d->v->ncol + 1, sizeof *d->pt);
	d->cell = mv_alloc((size_t)(d->l ? d->l->ncol : 0) + 4, sizeof *d->cell);
	if (!d->pt || !d->cell)
		return mv_err_set(e, "out of memory");
	add_table_arrays(d->pt, &d->npt, d->v, vskip);
	if (!d->l)
		return 0;
	if (compute_cells(d, e))
		return 1;
	/* the current values replace stream columns of the same names */
	lskip[3] = d->tension ? "tension" : NULL;
	lskip[d->tension ? 4 : 3] = d->strain ? "strain" : NULL;
	add_table_arrays(d->cell, &d->ncell, d->l, lskip);
	add_computed(d, "length", d->len);
	add_computed(d, "tension", d->tension);
	add_computed(d, "strain", d->strain);
	return 0;
}

static void
release(vtk_data *d)
{
	free(d->pt);
	free(d->cell);
	free(d->len);
	free(d->tension);
	free(d->strain);
}

/* ---- metadata and word dictionaries as field data ---------------------- */

static int
is_number(const char *v)
{
	double x;

	return !mv_opt_double(v, &x);
}

/* fields() calls put(f, name, strings, n, number) for every field array: one per
 * metadata key (a number when it parses as one) and one per word column
 * (its dictionary). */
typedef void field_fn(FILE *f, const char *name, char *const *str, int n, const char *number);

static int
field_count(const vtk_data *d)
{
	int n = 0, i, c;

	for (i = 0; i < d->s->nmeta; i++)
		n += d->s->meta[i].val[0] != 0;
	for (i = 0; i < d->s->ntab; i++)
		for (c = 0; c < d->s->tab[i]->ncol; c++)
			n += d->s->tab[i]->col[c].is_word && d->s->tab[i]->col[c].ndict > 0;
	return n;
}

static void
fields(const vtk_data *d, FILE *f, field_fn *put)
{
	int i, c;

	for (i = 0; i < d->s->nmeta; i++) {
		const mv_meta *m = &d->s->meta[i];
		if (m->val[0])
			put(f, m->key, &m->val, 1, is_number(m->val) ? m->val : NULL);
	}
	for (i = 0; i < d->s->ntab; i++)
		for (c = 0; c < d->s->tab[i]->ncol; c++) {
			const mv_col *col = &d->s->tab[i]->col[c];
			char name[256];
			if (!col->is_word || col->ndict == 0)
				continue;
			snprintf(name, sizeof name, "%s_%s_names", d->s->tab[i]->name, col->name);
			put(f, name, col->dict, col->ndict, NULL);
		}
}

/* ---- legacy ------------------------------------------------------------ */

/* Legacy strings are one per line; spaces and '%' are written %XX. */
static void
legacy_string(FILE *f, const char *s)
{
	for (; *s; s++) {
		unsigned char ch = (unsigned char)*s;
		if (ch <= ' ' || ch == '%' || ch > 126)
			fprintf(f, "%%%02X", ch);
		else
			fputc(ch, f);
	}
	fputc('\n', f);
}

static void
legacy_field(FILE *f, const char *name, char *const *str, int n, const char *number)
{
	int i;

	if (number) {
		fprintf(f, "%s 1 1 double\n%s\n", name, number);
		return;
	}
	fprintf(f, "%s 1 %d string\n", name, n);
	for (i = 0; i < n; i++)
		legacy_string(f, str[i]);
}

static void
legacy_arrays(FILE *f, const char *what, const vtk_array *a, int na, long n)
{
	long r;
	int k;

	if (!na)
		return;
	fprintf(f, "FIELD %s %d\n", what, na);
	for (k = 0; k < na; k++) {
		fprintf(f, "%s 1 %ld %s\n", a[k].name, n, a[k].num ? "double" : "int");
		for (r = 0; r < n; r++) {
			if (a[k].num)
				fprintf(f, "%.17g\n", a[k].num[r]);
			else
				fprintf(f, "%d\n", a[k].code[r]);
		}
	}
}

static void
write_legacy(const vtk_data *d, FILE *f)
{
	const double *x = mv_table_num(d->v, "x"), *y = mv_table_num(d->v, "y"), *z = mv_table_num(d->v, "z");
	long nl = d->l ? d->l->n : 0, r;
	int nf = field_count(d);

	fprintf(f, "# vtk DataFile Version 3.0\nmv stream (mvtools %s)\nASCII\nDATASET POLYDATA\n", MV_VERSION);
	if (nf) {
		fprintf(f, "FIELD FieldData %d\n", nf);
		fields(d, f, legacy_field);
	}
	fprintf(f, "POINTS %ld double\n", d->v->n);
	for (r = 0; r < d->v->n; r++)
		fprintf(f, "%.17g %.17g %.17g\n", x[r], y[r], z[r]);
	fprintf(f, "LINES %ld %ld\n", nl, 3 * nl);
	for (r = 0; r < nl; r++)
		fprintf(f, "2 %ld %ld\n", (long)mv_table_num(d->l, "a")[r], (long)mv_table_num(d->l, "b")[r]);
	if (d->npt) {
		fprintf(f, "POINT_DATA %ld\n", d->v->n);
		legacy_arrays(f, "PointData", d->pt, d->npt, d->v->n);
	}
	if (nl && d->ncell) {
		fprintf(f, "CELL_DATA %ld\n", nl);
		legacy_arrays(f, "CellData", d->cell, d->ncell, nl);
	}
}

/* ---- XML --------------------------------------------------------------- */

static void
xml_field(FILE *f, const char *name, char *const *str, int n, const char *number)
{
	const char *p;
	int i;

	if (number) {
		fprintf(f, "      <DataArray type=\"Float64\" Name=\"%s\" NumberOfTuples=\"1\" format=\"ascii\">%s</DataArray>\n",
		        name, number);
		return;
	}
	/* VTK's ascii string arrays: character codes, each string ended by 0 */
	fprintf(f, "      <Array type=\"String\" Name=\"%s\" NumberOfTuples=\"%d\" format=\"ascii\">\n       ", name, n);
	for (i = 0; i < n; i++) {
		for (p = str[i]; *p; p++)
			fprintf(f, " %d", (unsigned char)*p);
		fputs(" 0", f);
	}
	fputs("\n      </Array>\n", f);
}

static void
xml_arrays(FILE *f, const char *what, const vtk_array *a, int na, long n)
{
	long r;
	int k;

	fprintf(f, "      <%s>\n", what);
	for (k = 0; k < na; k++) {
		fprintf(f, "        <DataArray type=\"%s\" Name=\"%s\" format=\"ascii\">\n",
		        a[k].num ? "Float64" : "Int32", a[k].name);
		for (r = 0; r < n; r++) {
			if (a[k].num)
				fprintf(f, "%.17g\n", a[k].num[r]);
			else
				fprintf(f, "%d\n", a[k].code[r]);
		}
		fputs("        </DataArray>\n", f);
	}
	fprintf(f, "      </%s>\n", what);
}

static void
write_xml(const vtk_data *d, FILE *f)
{
	const double *x = mv_table_num(d->v, "x"), *y = mv_table_num(d->v, "y"), *z = mv_table_num(d->v, "z");
	long nl = d->l ? d->l->n : 0, r;

	fputs("<?xml version=\"1.0\"?>\n"
	      "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
	      "  <PolyData>\n    <FieldData>\n", f);
	fields(d, f, xml_field);
	fprintf(f, "    </FieldData>\n    <Piece NumberOfPoints=\"%ld\" NumberOfVerts=\"0\" NumberOfLines=\"%ld\" "
	        "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n", d->v->n, nl);
	xml_arrays(f, "PointData", d->pt, d->npt, d->v->n);
	xml_arrays(f, "CellData", d->cell, nl ? d->ncell : 0, nl);
	fputs("      <Points>\n        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
	      "format=\"ascii\">\n", f);
	for (r = 0; r < d->v->n; r++)
		fprintf(f, "%.17g %.17g %.17g\n", x[r], y[r], z[r]);
	fputs("        </DataArray>\n      </Points>\n      <Lines>\n"
	      "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n", f);
	for (r = 0; r < nl; r++)
		fprintf(f, "%ld %ld\n", (long)mv_table_num(d->l, "a")[r], (long)mv_table_num(d->l, "b")[r]);
	fputs("        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n", f);
	for (r = 0; r < nl; r++)
		fprintf(f, "%ld\n", 2 * (r + 1));
	fputs("        </DataArray>\n      </Lines>\n    </Piece>\n  </PolyData>\n</VTKFile>\n", f);
}

/* ---- segments ---------------------------------------------------------- */

static void
write_segments(const vtk_data *d, FILE *f)
{
	const double *x = mv_table_num(d->v, "x"), *y = mv_table_num(d->v, "y"), *z = mv_table_num(d->v, "z");
	const mv_col *reg = d->l ? mv_table_word(d->l, "region") : NULL;
	long nl = d->l ? d->l->n : 0, r;

	fputs("# xa ya za xb yb zb tension region\n", f);
	for (r = 0; r < nl; r++) {
		long a = (long)mv_table_num(d->l, "a")[r], b = (long)mv_table_num(d->l, "b")[r];
		fprintf(f, "%.9g %.9g %.9g %.9g %.9g %.9g %.9g %s\n", x[a], y[a], z[a], x[b], y[b], z[b],
		        d->tension ? d->tension[r] : 0.0, reg ? mv_col_str(reg, r) : "link");
	}
}

int
mv_vtk_write(const mv_stream *s, FILE *f, int fmt, mv_err *e)
{
	vtk_data d;

	if (gather(&d, s, e)) {
		release(&d);
		return 1;
	}
	if (fmt == MV_VTK_XML)
		write_xml(&d, f);
	else if (fmt == MV_VTK_SEGMENTS)
		write_segments(&d, f);
	else
		write_legacy(&d, f);
	release(&d);
	return ferror(f) ? mv_err_set(e, "write error") : 0;
}
