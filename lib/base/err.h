/* err.h: one error message, built in one place, and allocation that
 * reports instead of crashing: the two things every module uses. */
#ifndef MV_ERR_H
#define MV_ERR_H

#include <stddef.h>

typedef struct {
	char msg[1024];
} mv_err;

/* Formats msg into e (printf style).  Returns 1 so callers can
 * `return mv_err_set(e, ...)`. */
int mv_err_set(mv_err *e, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
/* Prefixes e->msg with "prefix: ". Returns 1. */
int mv_err_prefix(mv_err *e, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

/* Allocation. */
/* n elements of size bytes, zeroed; realloc of p to n*size.  NULL means
 * out of memory (or n*size overflows) and nothing else: n = 0 gives a
 * valid pointer to free, so callers ask for the count they need, never
 * n + 1 to dodge an empty table. */
void *mv_alloc(size_t n, size_t size);
void *mv_grow(void *p, size_t n, size_t size);
char *mv_strdup(const char *s);

#endif
