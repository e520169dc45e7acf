/* json.c: JSON text in a growing buffer (json.h). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "err.h"
#include "json.h"

void
mv_json_init(mv_json *j)
{
	memset(j, 0, sizeof *j);
}

void
mv_json_free(mv_json *j)
{
	free(j->s);
	mv_json_init(j);
}

/* Room for add more bytes and the NUL. */
static int
room(mv_json *j, size_t add)
{
	size_t cap = j->cap ? j->cap : 4096;
	char *s;

	if (j->oom)
		return 1;
	if (j->n + add + 1 <= j->cap)
		return 0;
	while (cap < j->n + add + 1)
		cap *= 2;
	if (!(s = mv_grow(j->s, cap, 1)))
		return j->oom = 1;
	j->s = s;
	j->cap = cap;
	return 0;
}

void
mv_json_raw(mv_json *j, const char *fmt, ...)
{
	va_list ap;
	int len;

	va_start(ap, fmt);
	len = vsnprintf(NULL, 0, fmt, ap);
	va_end(ap);
	if (len < 0 || room(j, (size_t)len))
		return;
	va_start(ap, fmt);
	vsnprintf(j->s + j->n, (size_t)len + 1, fmt, ap);
	va_end(ap);
	j->n += (size_t)len;
}

void
mv_json_str(mv_json *j, const char *s)
{
	const unsigned char *p;

	mv_json_raw(j, "\"");
	for (p = (const unsigned char *)s; *p; p++) {
		if (*p == '"' || *p == '\\')
			mv_json_raw(j, "\\%c", *p);
		else if (*p < 0x20)
			mv_json_raw(j, "\\u%04x", *p);
		else
			mv_json_raw(j, "%c", *p);
	}
	mv_json_raw(j, "\"");
}

void
mv_json_key(mv_json *j, const char *key)
{
	mv_json_str(j, key);
	mv_json_raw(j, ":");
}

void
mv_json_num(mv_json *j, double v)
{
	if (isfinite(v))
		mv_json_raw(j, "%.9g", v);
	else
		mv_json_raw(j, "null");
}

void
mv_json_nums(mv_json *j, const double *v, long n)
{
	long i;

	mv_json_raw(j, "[");
	for (i = 0; i < n; i++) {
		if (i)
			mv_json_raw(j, ",");
		mv_json_num(j, v[i]);
	}
	mv_json_raw(j, "]");
}
