/* json.c: JSON text in a growing buffer (json.h). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "base/json.h"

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

/* n bytes of s as they are. */
static void
append(mv_json *j, const char *s, size_t n)
{
	if (room(j, n))
		return;
	memcpy(j->s + j->n, s, n);
	j->n += n;
	j->s[j->n] = 0;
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

/* One formatting per number, not two: a valve is some 30 000 of them. */
void
mv_json_num(mv_json *j, double v)
{
	char buf[32];
	int n = isfinite(v) ? snprintf(buf, sizeof buf, "%.9g", v) : snprintf(buf, sizeof buf, "null");

	append(j, buf, (size_t)n);
}

void
mv_json_nums(mv_json *j, const double *v, long n)
{
	long i;

	append(j, "[", 1);
	for (i = 0; i < n; i++) {
		if (i)
			append(j, ",", 1);
		mv_json_num(j, v[i]);
	}
	append(j, "]", 1);
}
