/* data.h: where the shipped data files (parameter sets, pressure points,
 * scenes) are found. */
#ifndef MV_DATA_H
#define MV_DATA_H

#include <stddef.h>

#include "base/err.h"

/* Resolves rel (e.g. "params/default.txt") under, in order: $MV_DATA;
 * the data/ folder beside the program's bin/ (a build tree); the installed
 * MV_DATADIR.  Writes the first existing path to buf; 0 or 1 with e. */
int mv_data_path(const char *rel, char *buf, size_t size, mv_err *e);

#endif
