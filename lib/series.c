/* series.c: the drive P(t): a Fourier series (pressure.h) or a
 * two-column table with linear interpolation. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"

/* Tokens on the first data line of f (0 if none); rewinds f. */
static int
first_line_tokens(FILE *f)
{
	char line[512], *tok, *save;
	int n = 0;

	while (!n && fgets(line, sizeof line, f)) {
		char *hash = strchr(line, '#');
		if (hash)
			*hash = 0;
		for (tok = strtok_r(line, " \t\r\n", &save); tok; tok = strtok_r(NULL, " \t\r\n", &save))
			n++;
	}
	rewind(f);
	return n;
}

int
mv_series_read(mv_series *s, const char *path, mv_err *e)
{
	char line[512];
	FILE *f = fopen(path, "r");
	long lineno = 0, cap = 0;

	*s = (mv_series){0};
	if (!f)
		return mv_err_set(e, "%s: %s", path, strerror(errno));
	if (first_line_tokens(f) == 1) {
		fclose(f);
		s->fourier = 1;
		return mv_pressure_series_read(&s->fs, path, e);
	}
	while (fgets(line, sizeof line, f)) {
		char *hash = strchr(line, '#'), *a, *b, *extra, *save;
		lineno++;
		if (hash)
			*hash = 0;
		if (!(a = strtok_r(line, " \t\r\n", &save)))
			continue;
		b = strtok_r(NULL, " \t\r\n", &save);
		extra = b ? strtok_r(NULL, " \t\r\n", &save) : NULL;
		if (s->n == cap) {
			cap = cap ? 2 * cap : 64;
			s->t = mv_grow(s->t, (size_t)cap, sizeof *s->t);
			s->v = mv_grow(s->v, (size_t)cap, sizeof *s->v);
		}
		if (!s->t || !s->v || !b || extra || mv_opt_double(a, &s->t[s->n]) ||
		    mv_opt_double(b, &s->v[s->n]) || (s->n && !(s->t[s->n] > s->t[s->n - 1]))) {
			fclose(f);
			mv_series_free(s);
			return mv_err_set(e, "%s:%ld: expected two numbers 't value' with t increasing", path,
			                  lineno);
		}
		s->n++;
	}
	fclose(f);
	if (!s->n)
		return mv_err_set(e, "%s: no data lines", path);
	return 0;
}

double
mv_series_eval(const mv_series *s, double t)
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
mv_series_free(mv_series *s)
{
	free(s->t);
	free(s->v);
	if (s->fourier)
		mv_pressure_series_free(&s->fs);
	*s = (mv_series){0};
}
