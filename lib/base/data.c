/* data.c: finding data/ files from a build tree or an installation. */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "base/data.h"
#include "base/err.h"

#ifndef MV_DATADIR
#define MV_DATADIR "/usr/local/share/mvtools"
#endif

static int
try_path(const char *dir, const char *rel, char *buf, size_t size)
{
	int n = snprintf(buf, size, "%s/%s", dir, rel);

	return n > 0 && (size_t)n < size && access(buf, R_OK) == 0;
}

/* The build tree's data/ (the program lives in <top>/bin, or deeper for
 * sanitizer builds and tests: walk up four levels), or an installation's
 * <prefix>/share/mvtools beside <prefix>/bin, wherever it was moved. */
static int
beside_program(const char *rel, char *buf, size_t size)
{
	char exe[PATH_MAX], dir[PATH_MAX + 32];
	ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
	int up;

	if (n <= 0)
		return 0;
	exe[n] = 0;
	for (up = 0; up < 4; up++) {
		char *slash = strrchr(exe, '/');
		if (!slash)
			return 0;
		*slash = 0;
		snprintf(dir, sizeof dir, "%s/data", exe);
		if (try_path(dir, rel, buf, size))
			return 1;
		snprintf(dir, sizeof dir, "%s/share/mvtools", exe);
		if (up == 1 && try_path(dir, rel, buf, size))
			return 1;
	}
	return 0;
}

int
mv_data_path(const char *rel, char *buf, size_t size, mv_err *e)
{
	const char *env = getenv("MV_DATA");

	if (env && *env) {
		if (try_path(env, rel, buf, size))
			return 0;
		return mv_err_set(e, "%s/%s: not found (MV_DATA is set)", env, rel);
	}
	if (beside_program(rel, buf, size) || try_path(MV_DATADIR, rel, buf, size))
		return 0;
	return mv_err_set(e, "data file %s not found (looked beside the program and in %s; set MV_DATA)",
	                  rel, MV_DATADIR);
}
