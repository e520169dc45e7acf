/* remesh.h: splitting long links for the fluid (mv-model(7) section 7.1;
 * paper, appendix "Simulation setup"). */
#ifndef MV_REMESH_H
#define MV_REMESH_H

#include "base/err.h"
#include "stream/stream.h"

typedef struct {
	long split;       /* links split */
	long added;       /* new vertices */
	long maxpieces;   /* most pieces of one link */
} mv_remesh_stats;

/* Splits every link a->b of length L >= 2 ds into n = floor(L/ds) equal
 * sub-links in series, in place and in order, with n - 1 new vertices
 * X_a + (i/n)(X_b - X_a) appended to the vertices in link order.  Links
 * must carry the collagen law (collagen or collagen_run: a sub-link keeps
 * kappa, the strain and a tension column, rest and a length column
 * become R/n and L/n) or be shorter than 2 ds.  New vertices:
 * region chordae for links of kind leaf or tree, else the region of a;
 * numeric columns interpolated, except j k tree node (0).  Records the
 * metadata ds.  st may be NULL. */
/* More pieces than this for one link is a misplaced vertex or a ds far
 * too small, not a mesh for the fluid grid: refused, naming the link. */
#define MV_REMESH_MAXPIECES 10000

int mv_remesh_split(mv_stream *s, double ds, mv_remesh_stats *st, mv_err *e);

/* The run's default length: ds = 2 pi radius / N from the metadata. */
int mv_remesh_default_ds(const mv_stream *s, double *ds, mv_err *e);

#endif
