/* spline.h: cubic spline interpolation (the one GSL wrapper). */
#ifndef MV_SPLINE_H
#define MV_SPLINE_H

#include "base/err.h"

typedef struct mv_spline mv_spline;

enum { MV_SPLINE_NATURAL, MV_SPLINE_PERIODIC };

/* The cubic spline through (x_i, y_i), i < n, x strictly increasing, with
 * natural ends (y'' = 0) or periodic (then y[n-1] must equal y[0]: the
 * first knot repeated at the end).  The data are copied.  0, or 1 with e. */
int mv_spline_new(mv_spline **out, const double *x, const double *y, long n, int kind, mv_err *e);
/* s(x) for x in [x_0, x_{n-1}]; consecutive calls with nearby x are
 * fastest.  0, or 1 with e (x outside the knots). */
int mv_spline_eval(mv_spline *s, double x, double *y, mv_err *e);
void mv_spline_free(mv_spline *s);

#endif
