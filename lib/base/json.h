/* json.h: JSON text built in memory, for answers to the page of mv-tune.
 * Numbers are written with 9 significant digits (display precision; the
 * streams keep %.17g); non-finite numbers become null. */
#ifndef MV_JSON_H
#define MV_JSON_H

#include <stddef.h>

typedef struct {
	char *s;      /* the text, NUL-terminated (NULL before the first write) */
	size_t n, cap;
	int oom;      /* an allocation failed: the text is incomplete */
} mv_json;

void mv_json_init(mv_json *j);
void mv_json_free(mv_json *j);
/* Appends printf-formatted text as it is. */
void mv_json_raw(mv_json *j, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* A string, quoted and escaped. */
void mv_json_str(mv_json *j, const char *s);
/* "key": */
void mv_json_key(mv_json *j, const char *key);
void mv_json_num(mv_json *j, double v);
/* [v0, v1, ...] of n numbers. */
void mv_json_nums(mv_json *j, const double *v, long n);

#endif
