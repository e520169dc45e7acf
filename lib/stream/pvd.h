/* pvd.h: a ParaView collection file (.pvd) indexing a series of
 * snapshots by time, so ParaView (or VisIt, which reads .pvd too) opens
 * the whole series at once.  Rewritten atomically after each snapshot. */
#ifndef MV_PVD_H
#define MV_PVD_H

#include "base/err.h"

typedef struct {
	char path[600];
	long n, cap;
	double *t;       /* s */
	char **file;     /* names relative to the index's directory */
} mv_pvd;

/* An index at path: empty, or (keep_before > 0) the entries of an
 * existing file with t < keep_before (a restart goes on from them). */
int mv_pvd_open(mv_pvd *x, const char *path, double keep_before, mv_err *e);
/* Adds file (a path; its directory part is dropped) at time t and
 * rewrites the index. */
int mv_pvd_add(mv_pvd *x, double t, const char *file, mv_err *e);
void mv_pvd_free(mv_pvd *x);

#endif
