/* afile.h: a file made under a temporary name beside the one asked for
 * (NAME.tmp) and renamed into place only when it is whole, so a kill or a
 * full disk never leaves a half file under NAME.  Opening first also
 * checks, before any work, that the directory exists and takes files. */
#ifndef MV_AFILE_H
#define MV_AFILE_H

#include <stdio.h>

#include "base/err.h"

typedef struct {
	const char *path;   /* the name asked for */
	char tmp[4096];     /* the temporary file; "" when none is left */
	FILE *f;            /* open on tmp, or NULL once closed */
} mv_afile;

/* Creates path.tmp for writing (a->f). */
int mv_afile_open(mv_afile *a, const char *path, mv_err *e);
/* Closes a->f (if open) and, unless failed or a write failed, renames the
 * temporary file to a->path; otherwise removes it.  Non-zero on failure
 * (e set unless failed was already non-zero). */
int mv_afile_commit(mv_afile *a, int failed, mv_err *e);
/* Closes and removes what was not committed (no-op after a commit). */
void mv_afile_drop(mv_afile *a);

#endif
