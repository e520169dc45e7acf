/* afile.c: files renamed into place when whole (afile.h). */
#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "base/afile.h"

int
mv_afile_open(mv_afile *a, const char *path, mv_err *e)
{
	a->path = path;
	a->f = NULL;
	if (snprintf(a->tmp, sizeof a->tmp, "%s.tmp", path) >= (int)sizeof a->tmp) {
		a->tmp[0] = 0;
		return mv_err_set(e, "%s: the name is too long", path);
	}
	if (!(a->f = fopen(a->tmp, "w"))) {
		int err = errno;
		a->tmp[0] = 0;
		return mv_err_set(e, "cannot write %s.tmp: %s", path, strerror(err));
	}
	return 0;
}

int
mv_afile_commit(mv_afile *a, int failed, mv_err *e)
{
	if (a->f) {
		int bad = ferror(a->f);
		if ((fclose(a->f) || bad) && !failed)
			failed = mv_err_set(e, "%s: write failed (disk full?)", a->tmp);
		a->f = NULL;
	}
	if (!failed && a->tmp[0] && rename(a->tmp, a->path))
		failed = mv_err_set(e, "%s: %s", a->path, strerror(errno));
	if (failed)
		mv_afile_drop(a);
	a->tmp[0] = 0;
	return failed;
}

void
mv_afile_drop(mv_afile *a)
{
	if (a->f)
		fclose(a->f);
	a->f = NULL;
	if (a->tmp[0])
		remove(a->tmp);
	a->tmp[0] = 0;
}
