/* predict.h: the fluid step's predictor (predict.c), private to the
 * fluid module and its tests: the blocked sweep the step uses and its
 * plain per-row reference, which must agree bit for bit.  fuse_div: also
 * put D u* in phi (explicit viscosity without the coupled solve, where
 * u* is final after the predictor).  0, or 1 with e (out of memory). */
#ifndef MV_PREDICT_H
#define MV_PREDICT_H

#include "base/err.h"
#include "fluid/fluid.h"

int mv_fluid_predict(mv_fluid *fl, int fuse_div, mv_err *e);
int mv_fluid_predict_ref(mv_fluid *fl, int fuse_div, mv_err *e);
/* Frees the sweep's state (mv_fluid_free calls it). */
void mv_fluid_predict_free(mv_fluid *fl);
/* Rows per band of the sweep (0: as many as fit in L2); 1 if out of memory. */
int mv_fluid_predict_band(mv_fluid *fl, int rows);
/* mv_fluid_step with the predictor given. */
int mv_fluid_step_with(mv_fluid *fl, int (*predict)(mv_fluid *, int, mv_err *), mv_err *e);

#endif
