/* io: time to write and read an mv stream of n vertices (x y z region)
 * and, unless "vertices" is given, n links (a b region law tmax lscale),
 * through a file.
 * usage: io N FILE [vertices] -> prints "n write_s read_s MB" */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mv.h"

static double
now(void)
{
	struct timespec t;

	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static mv_stream *
make(long n, int links)
{
	mv_stream *s = mv_stream_new();
	mv_table *v = mv_stream_add_table(s, "vertices", n), *l;
	const char *cols[] = {"x", "y", "z"};
	long i;
	int c;

	for (c = 0; c < 3; c++)
		mv_table_add_num(v, cols[c]);
	mv_table_add_word(v, "region");
	for (c = 0; c < 3; c++) {
		double *x = mv_table_num(v, cols[c]);
		for (i = 0; i < n; i++)
			x[i] = sin(1e-3 * (double)i * (c + 1)) * 2.1885241 + 1e-7 * (double)i;
	}
	for (i = 0; i < n; i++)
		mv_col_set(mv_table_word(v, "region"), i, i % 2 ? "anterior" : "posterior");
	if (!links)
		return s;
	l = mv_stream_add_table(s, "links", n);
	mv_table_add_num(l, "a");
	mv_table_add_num(l, "b");
	mv_table_add_word(l, "region");
	mv_table_add_word(l, "law");
	mv_table_add_num(l, "tmax");
	mv_table_add_num(l, "lscale");
	for (i = 0; i < n; i++) {
		mv_table_num(l, "a")[i] = (double)i;
		mv_table_num(l, "b")[i] = (double)((i + 1) % n);
		mv_table_num(l, "tmax")[i] = 2424043.0545454547 / 1024 * (1 + 1e-6 * (double)i);
		mv_table_num(l, "lscale")[i] = 4.6 * 2.5 / 1024;
		mv_col_set(mv_table_word(l, "region"), i, "ant_circ");
		mv_col_set(mv_table_word(l, "law"), i, "decreasing");
	}
	return s;
}

int
main(int argc, char **argv)
{
	long n = argc > 1 ? atol(argv[1]) : 1000000;
	const char *path = argc > 2 ? argv[2] : "/tmp/mv-bench-io.mv";
	mv_stream *s = make(n, !(argc > 3 && !strcmp(argv[3], "vertices"))), *r;
	FILE *f = fopen(path, "w");
	mv_err e;
	double t0, t1, t2;
	long size;

	if (!f || mv_stream_write(s, f, "bench io", &e))   /* the file to read back */
		return 1;
	fclose(f);
	f = fopen("/dev/null", "w");   /* writing: formatting and syscalls, no disk */
	t0 = now();
	if (!f || mv_stream_write(s, f, "bench io", &e))
		return 1;
	fclose(f);
	t1 = now();
	if (mv_stream_read_path(&r, path, &e)) {   /* reading: from the page cache */
		fprintf(stderr, "io: %s\n", e.msg);
		return 1;
	}
	t2 = now();
	f = fopen(path, "r");
	fseek(f, 0, SEEK_END);
	size = ftell(f);
	fclose(f);
	printf("%ld %.3f %.3f %.1f\n", n, t1 - t0, t2 - t1, (double)size / 1e6);
	mv_stream_free(s);
	mv_stream_free(r);
	remove(path);
	return 0;
}
