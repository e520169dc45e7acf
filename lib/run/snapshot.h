/* snapshot.h: field snapshots as legacy VTK image data (STRUCTURED_POINTS),
 * on cell centres: velocity (face averages), pressure, vorticity. */
#ifndef MV_SNAPSHOT_H
#define MV_SNAPSHOT_H

#include "base/err.h"
#include "fluid/fluid.h"

/* Writes the full field (axis < 0) or the cell layer normal to axis
 * nearest coordinate at.  Pressure is p^{n-1/2}. */
int mv_snapshot_write(const mv_fluid *fl, const char *path, int axis, double at, mv_err *e);

#endif
