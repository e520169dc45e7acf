/* test_json.c: JSON text: escapes, numbers, non-finite numbers as null. */
#include <math.h>
#include <string.h>

#include "base/json.h"
#include "t.h"

int
main(void)
{
	double v[3] = {1.5, -2e-300, NAN};
	mv_json j;

	mv_json_init(&j);
	mv_json_raw(&j, "{");
	mv_json_key(&j, "a\"b\\c\n");
	mv_json_nums(&j, v, 3);
	mv_json_raw(&j, ",\"n\":%d}", 7);
	CHECK(j.s && !strcmp(j.s, "{\"a\\\"b\\\\c\\u000a\":[1.5,-2e-300,null],\"n\":7}"),
	      "escaped key, numbers, NaN as null: %s", j.s ? j.s : "(null)");
	CHECK(j.n == strlen(j.s) && !j.oom, "length %zu kept", j.n);
	mv_json_free(&j);
	CHECK(j.s == NULL && j.n == 0, "freed");
	mv_json_init(&j);
	for (int i = 0; i < 100000; i++)
		mv_json_num(&j, 0.1 * i);
	CHECK(!j.oom && strlen(j.s) == j.n && !strncmp(j.s, "00.10.2", 7),
	      "100000 numbers grow the buffer (%zu bytes)", j.n);
	mv_json_free(&j);
	return t_done();
}
