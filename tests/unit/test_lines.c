/* test_lines: line readers read whole lines.  A fixed-size buffer once
 * read the tail of a long comment as a line of its own, so a note in a
 * --params file changed a coefficient and one in a --drive table added a
 * point. */
#include <string.h>
#include <unistd.h>

#include "mv.h"
#include "t.h"
#include "tfile.h"

/* "# note xxx...x TAIL\n" with n x's. */
static char *
long_comment(size_t n, const char *tail)
{
	char *s = malloc(n + strlen(tail) + 16);

	strcpy(s, "# note ");
	memset(s + 7, 'x', n);
	strcpy(s + 7 + n, tail);
	return s;
}

static void
params_long_comment(void)
{
	char path[] = "/tmp/mv_params_XXXXXX", *text = long_comment(1016, " alpha_ant 5\n");
	mv_params p;
	mv_err e = {""};
	double before;

	CHECK(!mv_params_defaults(&p, &e), "defaults load (%s)", e.msg);
	before = mv_params_get(&p, "alpha_ant");
	CHECK(!t_tmpfile(path, text), "temporary params file");
	CHECK(!mv_params_read(&p, path, 0, &e), "a long comment line is read (%s)", e.msg);
	CHECK(mv_params_get(&p, "alpha_ant") == before,
	      "a long comment does not change alpha_ant (%g, was %g)", mv_params_get(&p, "alpha_ant"),
	      before);
	unlink(path);
	free(text);
}

static void
series_long_comment(void)
{
	char path[] = "/tmp/mv_series_XXXXXX", *c = long_comment(504, " 0.5 -100000\n");
	char *text = malloc(strlen(c) + 64);
	mv_drive s;
	mv_err e = {""};

	sprintf(text, "0 10\n%s1 10\n", c);
	CHECK(!t_tmpfile(path, text), "temporary drive table");
	/* 504 x's end the old 512-byte buffer just before " 0.5 -100000" */
	CHECK(!mv_drive_read(&s, path, &e), "a drive table with a long comment is read (%s)", e.msg);
	CHECK(s.n == 2, "a long comment adds no point (%ld points, want 2)", s.n);
	CHECK(s.n && mv_drive_eval(&s, 0.5) == 10, "the drive at 0.5 s is 10 (got %g)",
	      s.n ? mv_drive_eval(&s, 0.5) : NAN);
	mv_drive_free(&s);
	unlink(path);
	free(text);
	free(c);
}

int
main(void)
{
	params_long_comment();
	series_long_comment();
	return t_done();
}
