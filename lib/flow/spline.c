/* spline.c: GSL's cubic splines behind mv_spline.  GSL's default error
 * handler aborts the process; it is turned off once, here, and every GSL
 * status is checked. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_spline.h>
#include <stdlib.h>

#include "base/err.h"
#include "flow/spline.h"

struct mv_spline {
	gsl_spline *sp;
	gsl_interp_accel *acc;
};

static void
quiet_gsl(void)
{
	static int done;

	if (!done) {
		gsl_set_error_handler_off();
		done = 1;
	}
}

void
mv_spline_free(mv_spline *s)
{
	if (!s)
		return;
	if (s->sp)
		gsl_spline_free(s->sp);
	if (s->acc)
		gsl_interp_accel_free(s->acc);
	free(s);
}

int
mv_spline_new(mv_spline **out, const double *x, const double *y, long n, int kind, mv_err *e)
{
	const gsl_interp_type *type = kind == MV_SPLINE_PERIODIC ? gsl_interp_cspline_periodic
	                                                         : gsl_interp_cspline;
	mv_spline *s;
	long i;
	int st;

	quiet_gsl();
	*out = NULL;
	if (n < (long)gsl_interp_type_min_size(type))
		return mv_err_set(e, "spline: %ld knots, need at least %u", n,
		                  gsl_interp_type_min_size(type));
	for (i = 1; i < n; i++)
		if (!(x[i] > x[i - 1]))
			return mv_err_set(e, "spline: knot %ld (x = %g) does not follow %g", i, x[i], x[i - 1]);
	if (kind == MV_SPLINE_PERIODIC && y[n - 1] != y[0])
		return mv_err_set(e, "spline: periodic data must end with the first value");
	if (!(s = calloc(1, sizeof *s)) || !(s->sp = gsl_spline_alloc(type, (size_t)n)) ||
	    !(s->acc = gsl_interp_accel_alloc())) {
		mv_spline_free(s);
		return mv_err_set(e, "spline: out of memory for %ld knots", n);
	}
	if ((st = gsl_spline_init(s->sp, x, y, (size_t)n))) {
		mv_spline_free(s);
		return mv_err_set(e, "spline: %s", gsl_strerror(st));
	}
	*out = s;
	return 0;
}

int
mv_spline_eval(mv_spline *s, double x, double *y, mv_err *e)
{
	int st = gsl_spline_eval_e(s->sp, x, s->acc, y);

	if (st)
		return mv_err_set(e, "spline: at x = %.17g: %s", x, gsl_strerror(st));
	return 0;
}
