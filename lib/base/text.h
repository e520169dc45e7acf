/* text.h: line-oriented plain-text tables (pressure points, Fourier
 * series, flow series): '#' starts a comment, blank lines are skipped,
 * fields are separated by blanks, and errors name "file:line". */
#ifndef MV_TEXT_H
#define MV_TEXT_H

#include <stdio.h>

#include "base/err.h"

typedef struct {
	FILE *f;
	const char *name;     /* for messages: the path or "<stdin>" */
	long line;            /* number of the line last returned */
	char *buf;
	size_t cap;
	int own;              /* f is ours to close */
} mv_text;

/* Opens path (NULL or "-": stdin).  0, or 1 with e. */
int mv_text_open(mv_text *r, const char *path, mv_err *e);
/* Next line holding something besides blanks and a comment; the comment
 * is cut off.  1 with *line set; 0 at end of input; -1 on a read error
 * (e filled). */
int mv_text_next(mv_text *r, char **line, mv_err *e);
/* Splits line into at most max finite numbers.  Returns their count, or
 * -1 (with e "file:line: ...") on a field that is not a finite number or
 * when there are more than max. */
int mv_text_numbers(const mv_text *r, char *line, double *v, int max, mv_err *e);
void mv_text_close(mv_text *r);
/* src into dst (size > 0) with its control bytes as \xHH, and with
 * (if ascii is set) every byte outside printable ASCII, cut short to
 * fit; returns the length written.  Messages quote their input: control
 * bytes must not reach a terminal, and a stream is ASCII, so a byte
 * beyond it there is binary (a path on a command line may be UTF-8). */
size_t mv_text_shown(char *dst, size_t size, const char *src, int ascii);

#endif
