/* intersect.h: do the anterior and posterior leaflet surfaces cross?
 * (paper section 4: the unloaded leaflets must not intersect). */
#ifndef MV_INTERSECT_H
#define MV_INTERSECT_H

#include "base/err.h"
#include "stream/stream.h"

typedef struct {
	long pairs;              /* crossing (anterior, posterior) triangle pairs */
	long tri_ant, tri_post;  /* triangles tested on each leaflet */
	long first[2];           /* first crossing pair: a vertex of each triangle */
	double where[3];         /* a point of the first crossing (cm) */
} mv_intersect;

/* The leaflet surface is the mesh quads (j, k), (j+1, k), (j+1, k+1),
 * (j, k+1) whose corners all exist (columns j, k; ring row included; no
 * quads across the periodic wrap), each cut into two triangles along
 * (j, k)-(j+1, k+1).  A quad belongs to a leaflet when its corners that
 * are not ring points are all of that region; quads joining the leaflets
 * at the commissures belong to neither.  Counts the pairs of an anterior
 * and a posterior triangle that meet (an edge of one crosses the other;
 * touching counts), found through a uniform grid of buckets.  Only layer
 * 0 is used when there is a layer column. */
int mv_intersect_leaflets(const mv_stream *s, mv_intersect *r, mv_err *e);

/* 1 if triangles (p0 p1 p2) and (q0 q1 q2) meet (not coplanar). */
int mv_intersect_triangles(const double *p[3], const double *q[3]);

#endif
