/* num: mv_num_format against printf("%.17g") and mv_num_parse against
 * strtod on the same 10^6 doubles, in one run.  Prints ns per number. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "mv.h"

static double
now(void)
{
	struct timespec t;

	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int
main(void)
{
	enum { n = 1000000 };
	double *v = malloc(n * sizeof *v), sink = 0, t0, t[4];
	char *text = malloc((size_t)n * 32), *end;
	long i;

	for (i = 0; i < n; i++)
		v[i] = sin(0.001 * (double)i) * pow(10, (double)(i % 9) - 4);
	t0 = now();
	for (i = 0; i < n; i++)
		snprintf(text + i * 32, 32, "%.17g", v[i]);
	t[0] = now() - t0;
	t0 = now();
	for (i = 0; i < n; i++)
		mv_num_format(v[i], text + i * 32);
	t[1] = now() - t0;
	t0 = now();
	for (i = 0; i < n; i++)
		sink += strtod(text + i * 32, &end);
	t[2] = now() - t0;
	t0 = now();
	for (i = 0; i < n; i++)
		sink += mv_num_parse(text + i * 32, &end);
	t[3] = now() - t0;
	printf("%.0f %.0f %.0f %.0f %.1f %.1f %g\n", 1e9 * t[0] / n, 1e9 * t[1] / n, 1e9 * t[2] / n,
	       1e9 * t[3] / n, t[0] / t[1], t[2] / t[3], sink * 0);
	free(v);
	free(text);
	return 0;
}
