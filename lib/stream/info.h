/* info.h: the summary mv-info prints: counts, bounding box, link
 * statistics per region. */
#ifndef MV_INFO_H
#define MV_INFO_H

#include <stdio.h>

#include "base/err.h"
#include "stream/stream.h"

/* Regions of a stream's links, at most (more are left out of stats). */
#define MV_INFO_MAXREG 64

typedef struct {
	const char *region;   /* the region word (s's dictionary) */
	long n;               /* links */
	double min, mean, max;
} mv_info_stat;

/* Per region of s's links, min, mean and max of the link column name
 * (NULL: the length at the vertices' positions) into st[0..*n-1], at most
 * max regions.  0; -1 when s lacks the column, the links' a, b, region or
 * the vertices' x, y, z; 1 when out of memory. */
int mv_info_link_stats(const mv_stream *s, const char *name, mv_info_stat *st, int max, int *n);
/* What every later stage enforces beyond the reader: each link's law and
 * its columns (mv_force_laws), the targets and their motion
 * (mv_force_targets_read).  0, or 1 naming the first bad row. */
int mv_info_validate(const mv_stream *s, mv_err *e);
/* Writes a human-readable report of s to f. */
int mv_info_report(const mv_stream *s, FILE *f, mv_err *e);

#endif
