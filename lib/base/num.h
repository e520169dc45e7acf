/* num.h: fast, exact conversions between doubles and decimal text.
 * mv_num_format prints exactly what printf("%.17g") prints; mv_num_parse
 * returns exactly what strtod returns.  Both take a fast path with a
 * 128-bit product and a proven error bound, and call the C library
 * whenever that bound cannot decide the rounding (a few percent of
 * numbers). */
#ifndef MV_NUM_H
#define MV_NUM_H

#include <stdint.h>

/* Writes the %.17g text of v (finite) to buf (>= 32 bytes); returns its
 * length. */
int mv_num_format(double v, char *buf);
/* Parses s as strtod would; *end is set past the number (== s if none). */
double mv_num_parse(const char *s, char **end);
/* The next of a 64-bit linear congruential sequence (Knuth's MMIX
 * constants) from *state, as a double in [0, 1): the tests' and benches'
 * reproducible inputs, the same on every machine. */
double mv_num_uniform(uint64_t *state);

#endif
