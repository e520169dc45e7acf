/* clock.c: monotonic wall-clock seconds. */
#include <time.h>

#include "mv.h"

double
mv_clock_now(void)
{
	struct timespec t;

	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}
