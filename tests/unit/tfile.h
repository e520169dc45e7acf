/* tfile.h: temporary input files for the reader tests. */
#ifndef MV_TFILE_H
#define MV_TFILE_H

#include <stdio.h>
#include <stdlib.h>

/* Writes text to a new file made from the template path
 * ("/tmp/name_XXXXXX"); 0, or -1 when it cannot. */
static int
t_tmpfile(char *path, const char *text)
{
	int fd = mkstemp(path);
	FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;

	if (!f)
		return -1;
	fputs(text, f);
	return fclose(f) ? -1 : 0;
}

#endif
