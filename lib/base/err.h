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
void *mv_alloc(size_t n, size_t size);            /* zeroed; NULL on fail */
void *mv_grow(void *p, size_t n, size_t size);    /* realloc n*size */
char *mv_strdup(const char *s);

#endif
