/* opt.h: strict parsing of numbers and option values. */
#ifndef MV_OPT_H
#define MV_OPT_H

#include <stddef.h>

/* The run's mmHg-to-dyn/cm^2 factor, exactly (mv-model(7) section 3). */
#define MV_MMHG 1333.22368

/* Whole string, finite.  Return 0 on success, 1 on failure (v untouched). */
int mv_opt_double(const char *s, double *v);
int mv_opt_long(const char *s, long *v);
/* A pressure: a number in mmHg, optionally suffixed "mmHg", or suffixed
 * "dyn" (dyn/cm^2).  Stores dyn/cm^2, finite like the number. */
int mv_opt_pressure(const char *s, double *dyn);
/* Splits "key=value": copies key into buf, points *val after '='. */
int mv_opt_keyval(const char *s, char *buf, size_t bufsize, const char **val);
/* 1 if n is a power of two (n >= 1). */
int mv_opt_is_pow2(long n);

#endif
