/* nested.c: the nested iteration of nested.h. */
#include <math.h>

#include "base/clock.h"
#include "base/err.h"
#include "design/mesh.h"
#include "design/nested.h"
#include "design/newton.h"
#include "design/params.h"
#include "stream/stream.h"
#include "design/uv.h"

/* The design mesh at N from the ring metadata of s and the default
 * coefficients. */
static int
rebuilt_mesh(const mv_stream *s, long N, mv_stream **out, mv_err *e)
{
	mv_params pa;

	return mv_params_defaults(&pa, e) || mv_mesh_rebuild(s, N, &pa, out, e);
}

/* Refuses a stream whose coefficients the default parameters do not
 * rebuild (a mesh made with --params or --param): its coarse levels would
 * be another valve. */
static int
check_rebuild(const mv_stream *s, long N, mv_err *e)
{
	mv_stream *m = NULL;
	int ok;

	if (rebuilt_mesh(s, N, &m, e))
		return mv_err_prefix(e, "rebuilding the mesh");
	ok = mv_mesh_same_coeffs(s, m);
	mv_stream_free(m);
	if (!ok)
		return mv_err_set(e, "the default coefficients do not rebuild this mesh's "
		                     "(made with --params or --param?)");
	return 0;
}

int
mv_nested(mv_stream *s, double p, long nmin, int strict, const mv_newton_opts *nw,
          const mv_nested_ops *ops, int *levels, mv_err *e)
{
	long N, lv[16], k, n = 0;
	mv_stream *prev = NULL, *m = NULL;
	mv_newton_opts coarse = *nw;
	int rc = 1, smooth = 0;   /* the coarsest level starts from the mesh's own guess */
	double t0;

	*levels = 0;
	/* a stream without N (not a mesh's) has no coarser levels */
	if (!strict && !mv_meta_get(s, "N")) {
		if (ops->report)
			ops->report(ops->ctx, 0, NULL, 0, "no metadata N");
		return 0;
	}
	if (mv_meta_long(s, "N", &N, e))
		return 1;
	for (k = N; k % 2 == 0 && k / 2 >= nmin && n < 16; k /= 2)
		lv[n++] = k / 2;
	if (!n)
		return 0;
	if (check_rebuild(s, N, e)) {
		if (strict)
			return 1;
		if (ops->report)
			ops->report(ops->ctx, N, NULL, 0, e->msg);
		return 0;
	}
	coarse.tol = fmax(nw->tol, 1);
	coarse.polish = 0;
	coarse.stall = 0;
	for (k = n - 1; k >= 0; k--) {
		t0 = mv_clock_now();
		if (rebuilt_mesh(s, lv[k], &m, e) || (prev && mv_uv_guess(prev, m, e)))
			goto done;
		if (ops->solve(ops->ctx, m, p, &coarse, smooth, e)) {
			mv_err_prefix(e, "N = %ld", lv[k]);
			goto done;
		}
		if (ops->report)
			ops->report(ops->ctx, lv[k], m, mv_clock_now() - t0, NULL);
		mv_stream_free(prev);
		prev = m;
		m = NULL;
		smooth = MV_NESTED_SWEEPS;
		++*levels;
	}
	rc = mv_uv_guess(prev, s, e);
done:
	mv_stream_free(prev);
	mv_stream_free(m);
	return rc;
}
