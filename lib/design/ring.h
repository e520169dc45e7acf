/* ring.h: the lima-bean valve ring (paper: "Boundary conditions for the
 * ring"; mv-model(7) section 1). */
#ifndef MV_RING_H
#define MV_RING_H

#include "base/err.h"
#include "stream/stream.h"

typedef struct {
	long N;               /* points, even */
	double radius;        /* r, cm */
	double dip;           /* rho_dip: depth of the anterior dip */
	double anterior;      /* angle subtended by the anterior leaflet, rad */
} mv_ring_opts;

void mv_ring_defaults(mv_ring_opts *o);
/* Angle of ring point j (0-based): anterior j < N/2 spans
 * [-anterior/2, anterior/2] inclusive; posterior takes the N/2 interior
 * points of an even spacing of the rest. */
double mv_ring_theta(const mv_ring_opts *o, long j);
/* X = r (cos t - dip phi(t), sin t, 0), phi = cos^2 t where cos t > 0. */
void mv_ring_point(const mv_ring_opts *o, double theta, double X[3]);
/* Area enclosed by the continuous ring, r^2 (pi - 4 dip / 3). */
double mv_ring_area_exact(const mv_ring_opts *o);
/* Builds the ring stream: vertices (region ring, columns j theta),
 * metadata N radius dip anterior_angle. */
int mv_ring_build(const mv_ring_opts *o, mv_stream **out, mv_err *e);
/* Shoelace area of the polygon (x, y) of n points. */
double mv_polygon_area(const double *x, const double *y, long n);

#endif
