/* clock.h: wall-clock seconds for progress reports and benchmarks. */
#ifndef MV_CLOCK_H
#define MV_CLOCK_H

/* Monotonic seconds since an arbitrary origin. */
double mv_clock_now(void);

#endif
