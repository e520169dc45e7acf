/* pvd.c: ParaView collection files (pvd.h). */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/afile.h"
#include "base/err.h"
#include "stream/pvd.h"

static int
append(mv_pvd *x, double t, const char *file)
{
	const char *base = strrchr(file, '/');
	char *name = mv_strdup(base ? base + 1 : file);

	if (!name)
		return 1;
	if (x->n == x->cap) {
		long c = x->cap ? 2 * x->cap : 64;
		double *nt = mv_grow(x->t, (size_t)c, sizeof *nt);
		char **nf;
		if (nt)
			x->t = nt;
		nf = nt ? mv_grow(x->file, (size_t)c, sizeof *nf) : NULL;
		if (!nf) {
			free(name);
			return 1;
		}
		x->file = nf, x->cap = c;
	}
	x->t[x->n] = t, x->file[x->n++] = name;
	return 0;
}

/* Entries of an existing index written by mv_pvd_add. */
static int
reread(mv_pvd *x, double keep_before, mv_err *e)
{
	char *line = NULL, file[1000];
	size_t cap = 0;
	FILE *f = fopen(x->path, "r");
	double t;
	int rc = 0;

	if (!f)
		return 0;   /* none yet */
	/* whole lines (getline): a fixed buffer would split a long one */
	while (!rc && getline(&line, &cap, f) >= 0)
		if (sscanf(line, " <DataSet timestep=\"%lg\" file=\"%999[^\"]\"", &t, file) == 2 &&
		    t < keep_before && append(x, t, file))
			rc = mv_err_set(e, "%s: out of memory", x->path);
	free(line);
	fclose(f);
	return rc;
}

int
mv_pvd_open(mv_pvd *x, const char *path, double keep_before, mv_err *e)
{
	*x = (mv_pvd){0};
	if (snprintf(x->path, sizeof x->path, "%s", path) >= (int)sizeof x->path)
		return mv_err_set(e, "%s: path too long", path);
	return keep_before > 0 ? reread(x, keep_before, e) : 0;
}

int
mv_pvd_add(mv_pvd *x, double t, const char *file, mv_err *e)
{
	mv_afile a;
	FILE *f;
	long i;

	if (append(x, t, file))
		return mv_err_set(e, "%s: out of memory", x->path);
	if (mv_afile_open(&a, x->path, e))
		return 1;
	f = a.f;
	fprintf(f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
	           "  <Collection>\n");
	for (i = 0; i < x->n; i++)
		fprintf(f, "    <DataSet timestep=\"%.9g\" file=\"%s\"/>\n", x->t[i], x->file[i]);
	fprintf(f, "  </Collection>\n</VTKFile>\n");
	return mv_afile_commit(&a, 0, e);
}

void
mv_pvd_free(mv_pvd *x)
{
	long i;

	for (i = 0; i < x->n; i++)
		free(x->file[i]);
	free(x->t), free(x->file);
	*x = (mv_pvd){0};
}
