/* streamimpl.h: what the stream's builder (stream.c) lends its reader
 * (read.c); private to those two, not part of the public API (mv.h). */
#ifndef MV_STREAMIMPL_H
#define MV_STREAMIMPL_H

#include "stream/stream.h"

/* Sets key to a copy of val, replacing its value if it has one.  0, or 1
 * out of memory. */
int mv_stream_meta_put(mv_stream *s, const char *key, const char *val);
/* Room for n cells in c (words unset, -1).  0, or 1 out of memory. */
int mv_stream_col_alloc(mv_col *c, long n);

#endif
