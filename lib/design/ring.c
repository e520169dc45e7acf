/* ring.c: the valve ring, mv-model(7) section 1.
 *
 *   X(theta) = r (cos theta - rho_dip phi(theta), sin theta, 0),
 *   phi = cos^2 theta for cos theta > 0, else 0,
 *
 * which dips the anterior part (x > 0) toward the centre: a lima bean.
 * The posterior is a semicircle-and-more centred on the origin. */
#include <math.h>
#include <stddef.h>

#include "base/err.h"
#include "design/ring.h"
#include "stream/stream.h"

void
mv_ring_defaults(mv_ring_opts *o)
{
	o->N = 128;
	o->radius = 2.1885241;
	o->dip = 0.75;
	o->anterior = 5 * M_PI / 6;
}

double
mv_ring_theta(const mv_ring_opts *o, long j)
{
	long h = o->N / 2;
	double half = o->anterior / 2;

	if (j < h)
		return -half + (double)j * o->anterior / (double)(h - 1);
	return half + (double)(j - h + 1) * (2 * M_PI - o->anterior) / (double)(h + 1);
}

void
mv_ring_point(const mv_ring_opts *o, double theta, double X[3])
{
	double c = cos(theta);
	double phi = c > 0 ? c * c : 0;

	X[0] = o->radius * (c - o->dip * phi);
	X[1] = o->radius * sin(theta);
	X[2] = 0;
}

double
mv_ring_area_exact(const mv_ring_opts *o)
{
	return o->radius * o->radius * (M_PI - 4 * o->dip / 3);
}

double
mv_polygon_area(const double *x, const double *y, long n)
{
	double a = 0;
	long i;

	for (i = 0; i < n; i++) {
		long k = (i + 1) % n;
		a += x[i] * y[k] - x[k] * y[i];
	}
	return fabs(a) / 2;
}

int
mv_ring_build(const mv_ring_opts *o, mv_stream **out, mv_err *e)
{
	mv_stream *s = mv_stream_new();
	mv_table *t;
	double *x, *y, *z, *jc, *th, X[3];
	mv_col *region;
	long j;

	*out = NULL;
	if (!s || !(t = mv_stream_add_table(s, "vertices", o->N)))
		goto oom;
	mv_table_add_num(t, "x");
	mv_table_add_num(t, "y");
	mv_table_add_num(t, "z");
	mv_table_add_word(t, "region");
	mv_table_add_num(t, "j");
	mv_table_add_num(t, "theta");
	x = mv_table_num(t, "x");
	y = mv_table_num(t, "y");
	z = mv_table_num(t, "z");
	jc = mv_table_num(t, "j");
	th = mv_table_num(t, "theta");
	region = mv_table_word(t, "region");
	if (!x || !y || !z || !jc || !th || !region)
		goto oom;
	for (j = 0; j < o->N; j++) {
		th[j] = mv_ring_theta(o, j);
		mv_ring_point(o, th[j], X);
		x[j] = X[0];
		y[j] = X[1];
		z[j] = X[2];
		jc[j] = (double)(j + 1);
		if (mv_col_set(region, j, MV_REGION_RING))
			goto oom;
	}
	mv_meta_set(s, "N", "%ld", o->N);
	mv_meta_set_double(s, "radius", o->radius);
	mv_meta_set_double(s, "dip", o->dip);
	mv_meta_set_double(s, "anterior_angle", o->anterior);
	*out = s;
	return 0;
oom:
	mv_stream_free(s);
	return mv_err_set(e, "out of memory");
}
