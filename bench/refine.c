/* refine: distance between two solved valves of different resolution
 * (paper: table "Norms of differences in solutions for various N").
 *
 *   refine coarse.mv fine.mv
 *
 * prints "L1 L2 Linf compared skipped": the finer solution interpolated
 * linearly at the coarse (u, v) points (uv.h, strict: points whose
 * interpolation would need a missing fine point are skipped), and with
 * d_i = |X_coarse - X_fine,interp| over the free leaflet points,
 * L1 = sum d_i du dv, L2 = (sum d_i^2 du dv)^(1/2), Linf = max d_i, du = dv
 * = 1/N of the coarse mesh (cm). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"

static int
distances(const mv_stream *c, const mv_stream *f, mv_err *e)
{
	const mv_table *v = mv_stream_table(c, "vertices");
	const double *x = mv_table_num(v, "x"), *y = mv_table_num(v, "y"), *z = mv_table_num(v, "z");
	const mv_col *reg = mv_table_word(v, "region");
	double *X = mv_alloc(3 * (size_t)v->n, sizeof *X), l1 = 0, l2 = 0, li = 0, d, w;
	char *ok = mv_alloc((size_t)v->n, 1);
	long i, n = 0, skip = 0, N;

	if (!X || !ok || mv_meta_long(c, "N", &N, e) || mv_uv_interp(f, c, 1, X, ok, e)) {
		free(X);
		free(ok);
		return 1;
	}
	w = 1.0 / ((double)N * (double)N);
	for (i = 0; i < v->n; i++) {
		const char *r = mv_col_str(reg, i);
		if (strcmp(r, "anterior") && strcmp(r, "posterior"))
			continue;
		if (!ok[i]) {
			skip++;
			continue;
		}
		d = hypot(hypot(x[i] - X[3 * i], y[i] - X[3 * i + 1]), z[i] - X[3 * i + 2]);
		l1 += d * w, l2 += d * d * w, li = fmax(li, d), n++;
	}
	printf("%.3e %.3e %.3e %ld %ld\n", l1, sqrt(l2), li, n, skip);
	free(X);
	free(ok);
	return 0;
}

int
main(int argc, char **argv)
{
	mv_stream *c = NULL, *f = NULL;
	mv_err e;
	int rc;

	mv_cli_init(argc, argv);
	if (argc != 3) {
		fprintf(stderr, "usage: refine coarse.mv fine.mv\n");
		return 2;
	}
	rc = mv_stream_read_path(&c, argv[1], &e) || mv_stream_read_path(&f, argv[2], &e) ||
	     distances(c, f, &e);
	mv_stream_free(c);
	mv_stream_free(f);
	return rc ? mv_cli_fail("%s", e.msg) : 0;
}
