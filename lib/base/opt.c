/* opt.c: strict number parsing for options and parameter files.
 * The programs never call setlocale, so strtod reads the C locale. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/opt.h"

int
mv_opt_double(const char *s, double *v)
{
	char *end;
	double d;

	if (!s || !*s)
		return 1;
	errno = 0;
	d = strtod(s, &end);
	if (end == s || *end || errno == ERANGE || !isfinite(d))
		return 1;
	*v = d;
	return 0;
}

int
mv_opt_long(const char *s, long *v)
{
	char *end;
	long l;

	if (!s || !*s)
		return 1;
	errno = 0;
	l = strtol(s, &end, 10);
	if (end == s || *end || errno == ERANGE)
		return 1;
	*v = l;
	return 0;
}

int
mv_opt_pressure(const char *s, double *dyn)
{
	static const struct {
		const char *suffix;
		double factor;
	} units[] = {{"mmHg", MV_MMHG}, {"dyn/cm2", 1.0}, {"dyn", 1.0}, {"", MV_MMHG}};
	char buf[128];
	size_t n, k;
	double d;

	if (!s || (n = strlen(s)) >= sizeof buf)
		return 1;
	for (k = 0; k < sizeof units / sizeof units[0]; k++) {
		size_t m = strlen(units[k].suffix);
		if (m > n || strcmp(s + n - m, units[k].suffix))
			continue;
		memcpy(buf, s, n - m);
		buf[n - m] = 0;
		/* 1e306 mmHg is a finite number but an infinite pressure */
		if (mv_opt_double(buf, &d) || !isfinite(d * units[k].factor))
			return 1;
		*dyn = d * units[k].factor;
		return 0;
	}
	return 1;
}

int
mv_opt_keyval(const char *s, char *buf, size_t bufsize, const char **val)
{
	const char *eq = strchr(s, '=');
	size_t n;

	if (!eq || eq == s)
		return 1;
	n = (size_t)(eq - s);
	if (n >= bufsize)
		return 1;
	memcpy(buf, s, n);
	buf[n] = 0;
	*val = eq + 1;
	return 0;
}

int
mv_opt_is_pow2(long n)
{
	return n >= 1 && (n & (n - 1)) == 0;
}
