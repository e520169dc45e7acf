/* text.c: reading blank-separated plain-text tables line by line; input
 * quoted in messages, its control bytes shown. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "base/opt.h"
#include "base/text.h"

int
mv_text_open(mv_text *r, const char *path, mv_err *e)
{
	memset(r, 0, sizeof *r);
	if (!path || !strcmp(path, "-")) {
		r->f = stdin;
		r->name = "<stdin>";
		return 0;
	}
	r->name = path;
	r->own = 1;
	if (!(r->f = fopen(path, "r")))
		return mv_err_set(e, "%s: %s", path, strerror(errno));
	return 0;
}

int
mv_text_next(mv_text *r, char **line, mv_err *e)
{
	ssize_t n;

	while ((n = getline(&r->buf, &r->cap, r->f)) >= 0) {
		char *hash = strchr(r->buf, '#');

		r->line++;
		if (hash)
			*hash = 0;
		if (r->buf[strspn(r->buf, " \t\r\n")]) {
			*line = r->buf;
			return 1;
		}
	}
	if (ferror(r->f)) {
		mv_err_set(e, "%s:%ld: read error: %s", r->name, r->line + 1, strerror(errno));
		return -1;
	}
	return 0;
}

int
mv_text_numbers(const mv_text *r, char *line, double *v, int max, mv_err *e)
{
	char *tok, *save;
	int n = 0;

	for (tok = strtok_r(line, " \t\r\n", &save); tok; tok = strtok_r(NULL, " \t\r\n", &save)) {
		if (n == max) {
			mv_err_set(e, "%s:%ld: expected at most %d numbers", r->name, r->line, max);
			return -1;
		}
		if (mv_opt_double(tok, &v[n++])) {
			mv_err_set(e, "%s:%ld: expected a finite number, got '%s'", r->name, r->line, tok);
			return -1;
		}
	}
	return n;
}

void
mv_text_close(mv_text *r)
{
	if (r->own && r->f)
		fclose(r->f);
	free(r->buf);
	memset(r, 0, sizeof *r);
}

size_t
mv_text_shown(char *dst, size_t size, const char *src, int ascii)
{
	size_t n = 0;

	for (; *src && n + 4 < size; src++) {
		unsigned char ch = (unsigned char)*src;
		if (ch < 0x20 || ch == 0x7f || (ascii && ch > 0x7f))
			n += (size_t)snprintf(dst + n, size - n, "\\x%02X", ch);
		else
			dst[n++] = (char)ch;
	}
	dst[n] = 0;
	return n;
}
