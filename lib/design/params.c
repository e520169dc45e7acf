/* params.c: parameter files, "key value [value ...]" lines. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/data.h"
#include "base/err.h"
#include "base/opt.h"
#include "design/params.h"
#include "base/text.h"

const mv_param *
mv_params_find(const mv_params *p, const char *key)
{
	int i;

	for (i = 0; i < p->n; i++)
		if (!strcmp(p->p[i].key, key))
			return &p->p[i];
	return NULL;
}

double
mv_params_get(const mv_params *p, const char *key)
{
	const mv_param *q = mv_params_find(p, key);

	return q ? q->v[0] : NAN;
}

/* Every coefficient is a tension, length or ratio: positive, and far from
 * overflow; a papillary root (rootN) is a point within 100 cm; a count
 * (edge_rows) is a whole number, 0 meaning the paper's rule.  0 or 1 with
 * e naming the parameter and the range. */
#define MV_PARAM_HI 1e6
#define MV_ROOT_HI 100

static int
in_range(const char *key, const double *v, int n, const char *where, mv_err *e)
{
	int root = !strncmp(key, "root", 4) && key[4] >= '0' && key[4] <= '9', i;
	int count = !strcmp(key, "edge_rows");
	/* the others are multiples of tau or ell, or ratios */
	const char *unit = !strcmp(key, "tau_pressure")                       ? " (mmHg)"
	                   : !strcmp(key, "tau_length") || !strcmp(key, "ell") ? " (cm)"
	                                                                       : "";

	for (i = 0; i < n; i++) {
		if (count && !(v[i] >= 0 && v[i] <= MV_PARAM_HI && v[i] == floor(v[i])))
			return mv_err_set(e, "%s: %s %g: expected a whole number >= 0", where, key, v[i]);
		if (count)
			continue;
		if (root && !(fabs(v[i]) <= MV_ROOT_HI))
			return mv_err_set(e, "%s: %s %g: expected a coordinate in [-%d, %d] cm", where, key,
			                  v[i], MV_ROOT_HI, MV_ROOT_HI);
		if (!root && !(v[i] > 0 && v[i] <= MV_PARAM_HI))
			return mv_err_set(e, "%s: %s %g: expected a number in (0, %g]%s", where, key, v[i],
			                  MV_PARAM_HI, unit);
	}
	return 0;
}

/* Stores key with values vals[0..n-1]; where names the source for errors. */
static int
put(mv_params *p, const char *key, double *vals, int n, int define, const char *where, mv_err *e)
{
	mv_param *q = (mv_param *)mv_params_find(p, key);

	if (!q && !define)
		return mv_err_set(e, "%s: unknown parameter '%s'", where, key);
	if (q && !define && q->n != n)
		return mv_err_set(e, "%s: %s takes %d value%s, got %d", where, key, q->n,
		                  q->n == 1 ? "" : "s", n);
	if (in_range(key, vals, n, where, e))
		return 1;
	if (!q) {
		if (p->n == MV_PARAM_MAX || strlen(key) >= sizeof q->key)
			return mv_err_set(e, "%s: too many parameters or key too long", where);
		q = &p->p[p->n++];
		strcpy(q->key, key);
	}
	memcpy(q->v, vals, (size_t)n * sizeof *vals);
	q->n = n;
	return 0;
}

/* One "key value ..." line (its comment already cut off); where names it. */
static int
params_line(mv_params *p, char *line, int define, const char *where, mv_err *e)
{
	double vals[MV_PARAM_MAXVAL];
	char *key, *tok, *save;
	int n = 0;

	if (!(key = strtok_r(line, " \t\r\n", &save)))
		return 0;
	while ((tok = strtok_r(NULL, " \t\r\n", &save))) {
		if (n == MV_PARAM_MAXVAL || mv_opt_double(tok, &vals[n]))
			return mv_err_set(e, "%s: %s: expected at most %d finite numbers, got '%s'", where,
			                  key, MV_PARAM_MAXVAL, tok);
		n++;
	}
	if (!n)
		return mv_err_set(e, "%s: %s has no value", where, key);
	return put(p, key, vals, n, define, where, e);
}

/* Lines are read whole (mv_text, getline): a fixed buffer would read the
 * tail of a long comment as a line of its own and change a coefficient. */
int
mv_params_read(mv_params *p, const char *path, int define, mv_err *e)
{
	char where[600], *line;
	mv_text r;
	int rc;

	if (mv_text_open(&r, path, e))
		return 1;
	while ((rc = mv_text_next(&r, &line, e)) > 0) {
		snprintf(where, sizeof where, "%s:%ld", r.name, r.line);
		if (params_line(p, line, define, where, e))
			break;
	}
	mv_text_close(&r);
	return rc != 0;
}

int
mv_params_defaults(mv_params *p, mv_err *e)
{
	p->n = 0;
	if (mv_data_path("params/default.txt", p->source, sizeof p->source, e))
		return 1;
	return mv_params_read(p, p->source, 1, e);
}

int
mv_params_set(mv_params *p, const char *keyval, mv_err *e)
{
	return mv_params_set_from(p, keyval, "--param", e);
}

int
mv_params_set_from(mv_params *p, const char *keyval, const char *where, mv_err *e)
{
	char key[64], buf[512], *tok, *comma;
	double vals[MV_PARAM_MAXVAL];
	const char *val;
	int n = 0;

	if (mv_opt_keyval(keyval, key, sizeof key, &val))
		return mv_err_set(e, "%s %s: expected key=value", where, keyval);
	if (!*val)
		return mv_err_set(e, "%s %s: no value", where, keyval);
	if (snprintf(buf, sizeof buf, "%s", val) >= (int)sizeof buf)   /* cut, it would be another number */
		return mv_err_set(e, "%s %.40s...: value too long", where, keyval);
	/* every comma splits (strtok would take "1,,2,3" for three numbers) */
	for (tok = buf; tok; tok = comma ? comma + 1 : NULL) {
		if ((comma = strchr(tok, ',')))
			*comma = 0;
		if (n == MV_PARAM_MAXVAL || mv_opt_double(tok, &vals[n]))
			return mv_err_set(e, "%s %s: expected numbers separated by single commas, got '%s'",
			                  where, keyval, tok);
		n++;
	}
	return put(p, key, vals, n, 0, where, e);
}

/* The shortest of %.15g .. %.17g that reads back to v: 1.1, not
 * 1.1000000000000001, in a file people edit. */
static void
exact(char *buf, size_t size, double v)
{
	int digits;

	for (digits = 15; digits < 17; digits++) {
		snprintf(buf, size, "%.*g", digits, v);
		if (strtod(buf, NULL) == v)
			return;
	}
	snprintf(buf, size, "%.17g", v);
}

int
mv_params_write(const mv_params *p, FILE *f, mv_err *e)
{
	char num[32];
	int i, k;

	for (i = 0; i < p->n; i++) {
		fprintf(f, "%-14s", p->p[i].key);
		for (k = 0; k < p->p[i].n; k++) {
			exact(num, sizeof num, p->p[i].v[k]);
			fprintf(f, " %s", num);
		}
		fputc('\n', f);
	}
	return ferror(f) ? mv_err_set(e, "write error") : 0;
}
