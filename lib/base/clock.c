/* clock.c: a monotonic clock (POSIX clock_gettime). */
#include <time.h>

#include "base/clock.h"

double
mv_clock_now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
