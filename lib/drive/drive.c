/* drive.c: the drive P(t): a Fourier series (pressure.h) or a
 * two-column table with linear interpolation. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "drive/pressure.h"
#include "drive/drive.h"
#include "base/text.h"

/* Fields on the first data line of path (0 if none, -1 with e on error),
 * its number in *at.  Lines are read whole (mv_text): a fixed buffer
 * would read the tail of a long comment as a data point. */
static int
first_line_fields(const char *path, long *at, mv_err *e)
{
	char *line, *tok, *save;
	mv_text r;
	int n = 0, rc;

	if (mv_text_open(&r, path, e))
		return -1;
	if ((rc = mv_text_next(&r, &line, e)) > 0)
		for (tok = strtok_r(line, " \t\r\n", &save); tok; tok = strtok_r(NULL, " \t\r\n", &save))
			n++;
	*at = r.line;
	mv_text_close(&r);
	return rc < 0 ? -1 : n;
}

/* Appends one "t value" line to the table; 1 with e when it is not one. */
static int
table_line(mv_drive *s, const mv_text *r, char *line, long *cap, mv_err *e)
{
	double v[2];

	if (s->n == *cap) {
		double *t = mv_grow(s->t, (size_t)(*cap ? 2 * *cap : 64), sizeof *t), *y;
		if (t)
			s->t = t;
		if (!t || !(y = mv_grow(s->v, (size_t)(*cap ? 2 * *cap : 64), sizeof *y)))
			return mv_err_set(e, "%s:%ld: out of memory", r->name, r->line);
		s->v = y;
		*cap = *cap ? 2 * *cap : 64;
	}
	if (mv_text_numbers(r, line, v, 2, e) != 2 || (s->n && !(v[0] > s->t[s->n - 1])))
		return mv_err_set(e, "%s:%ld: expected two numbers 't value' with t increasing", r->name,
		                  r->line);
	s->t[s->n] = v[0];
	s->v[s->n++] = v[1];
	return 0;
}

int
mv_drive_read(mv_drive *s, const char *path, mv_err *e)
{
	char *line;
	long cap = 0, at = 0;
	mv_text r;
	int rc;

	*s = (mv_drive){0};
	if ((rc = first_line_fields(path, &at, e)) < 0)
		return 1;
	if (rc > 2)   /* mv-pressure's own table: t, p_atrial, p_ventricular, dp */
		return mv_err_set(e, "%s:%ld: %d numbers: expected the series of mv-pressure -c (its "
		                  "first line one number, the period) or a table 't dp' of two columns "
		                  "(mv-pressure without -c writes four: give its -c series)", path, at, rc);
	if (rc == 1) {
		s->fourier = 1;
		return mv_pressure_harmonics_read(&s->fs, path, e);
	}
	if (mv_text_open(&r, path, e))
		return 1;
	while ((rc = mv_text_next(&r, &line, e)) > 0 && !table_line(s, &r, line, &cap, e))
		;
	mv_text_close(&r);
	if (rc)
		mv_drive_free(s);
	else if (!s->n)
		return mv_err_set(e, "%s: no data lines", path);
	return rc != 0;
}

double
mv_drive_eval(const mv_drive *s, double t)
{
	long lo = 0, hi = s->n - 1;

	if (s->fourier)
		return mv_pressure_eval(&s->fs, t, NULL);
	if (t <= s->t[0])
		return s->v[0];
	if (t >= s->t[hi])
		return s->v[hi];
	while (hi - lo > 1) {
		long mid = (lo + hi) / 2;
		if (s->t[mid] <= t)
			lo = mid;
		else
			hi = mid;
	}
	return s->v[lo] + (s->v[hi] - s->v[lo]) * (t - s->t[lo]) / (s->t[hi] - s->t[lo]);
}

void
mv_drive_free(mv_drive *s)
{
	free(s->t);
	free(s->v);
	if (s->fourier)
		mv_pressure_harmonics_free(&s->fs);
	*s = (mv_drive){0};
}
