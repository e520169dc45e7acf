/* err.c: error messages and checked allocation. */
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"

int
mv_err_set(mv_err *e, const char *fmt, ...)
{
	va_list ap;

	if (!e)
		return 1;
	va_start(ap, fmt);
	vsnprintf(e->msg, sizeof e->msg, fmt, ap);
	va_end(ap);
	return 1;
}

int
mv_err_prefix(mv_err *e, const char *fmt, ...)
{
	char head[512], old[sizeof e->msg], both[sizeof head + sizeof old + 2];
	va_list ap;

	if (!e)
		return 1;
	va_start(ap, fmt);
	vsnprintf(head, sizeof head, fmt, ap);
	va_end(ap);
	memcpy(old, e->msg, sizeof old);
	snprintf(both, sizeof both, "%s: %s", head, old);
	memcpy(e->msg, both, sizeof e->msg - 1);
	e->msg[sizeof e->msg - 1] = 0;
	return 1;
}

void *
mv_alloc(size_t n, size_t size)
{
	if (n == 0 || size == 0)
		n = size = 1;
	if (n > SIZE_MAX / size)
		return NULL;
	return calloc(n, size);
}

void *
mv_grow(void *p, size_t n, size_t size)
{
	if (n == 0 || size == 0)
		n = size = 1;
	if (n > SIZE_MAX / size)
		return NULL;
	return realloc(p, n * size);
}

char *
mv_strdup(const char *s)
{
	size_t n = strlen(s) + 1;
	char *d = malloc(n);

	if (d)
		memcpy(d, s, n);
	return d;
}
