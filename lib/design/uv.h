/* uv.h: leaflet positions as functions of the mesh parameters, for
 * comparing and transferring solutions between resolutions (paper:
 * appendix "Solutions to equations of equilibrium for various N").
 *
 * A leaflet vertex (j, k) of a mesh with N columns sits at the ring angle
 * theta_j of its column (mv_ring_theta) and at the distance
 * d = (kR - k)/N below the ring row in v.  Doubling N keeps the ring row
 * and halves the row spacing, so the coarse rows are fine rows; in theta
 * the coarse columns fall between fine ones, and positions are
 * interpolated linearly (bilinearly when the rows do not match).
 */
#ifndef MV_UV_H
#define MV_UV_H

#include "base/err.h"
#include "design/mesh.h"
#include "stream/stream.h"

/* grid[(k - 1) N + j - 1] = the vertex at mesh point (j, k), -1 where
 * none, from the j, k columns of nv vertices; NULL when out of memory. */
long *mv_uv_grid(const mv_layout *L, const double *j, const double *k, long nv);

/* For every leaflet vertex of dst (j, k >= 1), the position of src's
 * leaflet interpolated at its (theta, d) into X[3 i..3 i + 2], ok[i] = 1;
 * other vertices get ok[i] = 0.  strict: only where all the source points
 * used exist (else ok[i] = 0); otherwise each source column is
 * extrapolated linearly past its lowest row.  Both streams
 * need metadata N, anterior_angle and vertex columns j, k. */
int mv_uv_interp(const mv_stream *src, const mv_stream *dst, int strict, double *X, char *ok,
                 mv_err *e);

/* An initial guess for dst from a solution src at another N (nested
 * iteration): free leaflet vertices get src interpolated (clamped); tree
 * node i of tree t takes src's node i of tree t where src has it, else
 * the mesh's rule 1/2 parent + 1/4 (leftmost + rightmost leaf point).
 * Both need columns j k tree node; fixed vertices are left alone. */
int mv_uv_guess(const mv_stream *src, mv_stream *dst, mv_err *e);

#endif
