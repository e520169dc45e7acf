/* info.h: the summary mv-info prints: counts, bounding box, link
 * statistics per region. */
#ifndef MV_INFO_H
#define MV_INFO_H

#include <stdio.h>

#include "err.h"
#include "stream.h"

/* Writes a human-readable report of s to f. */
int mv_info_report(const mv_stream *s, FILE *f, mv_err *e);

#endif
