/* vtk.h: a stream as a VTK PolyData file for ParaView and VisIt, and as a
 * plain segment table for gnuplot. */
#ifndef MV_VTK_H
#define MV_VTK_H

#include <stdio.h>

#include "base/err.h"
#include "stream/stream.h"

enum { MV_VTK_LEGACY, MV_VTK_XML, MV_VTK_SEGMENTS };

/* Writes s in format fmt: vertices as points, links as lines; point data
 * the vertex region (code) and numeric vertex columns; cell data the link
 * region and other word columns (codes), numeric link columns, and the
 * current length, tension (when every link's law can be evaluated) and
 * strain (L/rest - 1, when links have a rest column), which replace
 * stream columns of those names; field data
 * every metadata value (number or string) and the names of the word codes
 * (<table>_<column>_names).  Segments: one line per link, "xa ya za xb yb
 * zb tension region" (tension 0 when the laws cannot be evaluated). */
int mv_vtk_write(const mv_stream *s, FILE *f, int fmt, mv_err *e);

#endif
