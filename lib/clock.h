/* clock.h: wall-clock time for the solvers' timing reports. */
#ifndef MV_CLOCK_H
#define MV_CLOCK_H

/* Seconds since an arbitrary fixed point (monotonic). */
double mv_clock_now(void);

#endif
