/* solve.c: the design's solve driver (solve.h): Newton with the
 * options' matrix, its progress and summary lines, the stream solved in
 * place, the nested iteration. */
#include <stdlib.h>
#include <string.h>

#include "base/cli.h"
#include "base/clock.h"
#include "base/err.h"
#include "base/opt.h"
#include "design/equil.h"
#include "design/nested.h"
#include "design/newton.h"
#include "design/solve.h"
#include "design/sparse.h"
#include "stream/stream.h"

void
mv_solve_defaults(mv_solve *c, long maxcont, double p_easy)
{
	memset(c, 0, sizeof *c);
	mv_newton_defaults(&c->nw);
	c->nw.maxcont = maxcont;
	c->nw.p_easy = p_easy;
	c->ordering = MV_ORDER_AUTO;   /* METIS: half AMD's flops at N = 512 (bench/results/equilibrium-full.txt) */
	c->strategy = MV_STRAT_AUTO;
	c->refine = 2;   /* UMFPACK's default */
}

static void
log_step(void *ctx, const mv_newton_step *st)
{
	const mv_solve *c = ctx;

	if (st->start)
		mv_cli_note(c->quiet, "p = %.9g dyn/cm^2 (%.6g mmHg): %4ld %.6e", st->p,
		            st->p / MV_MMHG, st->iter, st->res);
	else
		mv_cli_note(c->quiet, "%4ld %.6e %-12.9g %.4f", st->iter, st->res, st->s, st->sec);
}

static void
summary(const mv_solve *c, const mv_newton_result *r, const mv_sparse *J)
{
	mv_sparse_stats st;

	mv_sparse_get_stats(J, &st);
	mv_cli_note(c->quiet,
	            "converged: |F| %.6e dyn in %ld iterations (%ld continuation solves); "
	            "unknowns %ld nnz(J) %ld nnz(L+U) %.0f flops %.3g ordering %s strategy %s",
	            r->res, r->iterations, r->continuations, st.n, st.nnz, st.lu_nnz, st.flops,
	            mv_sparse_ordering_name(st.ordering_used),
	            mv_sparse_strategy_name(st.strategy_used));
	mv_cli_note(c->quiet,
	            "seconds: assembly %.4f symbolic %.4f (x%ld) numeric %.4f (x%ld) solve %.4f "
	            "(x%ld) line-search %.4f total %.4f gmres %ld loads %ld cholesky %ld",
	            r->t_assemble, st.t_symbolic, st.nsymbolic, st.t_numeric, st.nnumeric, st.t_solve,
	            st.nsolve, r->t_line, r->t_total, r->krylov_its, r->loads, st.ncholesky);
}

mv_sparse *
mv_solve_matrix(const mv_solve *c, long n)
{
	mv_sparse *J = mv_sparse_new(n, c->ordering, c->strategy);

	if (J) {
		mv_sparse_set_refine(J, (int)(c->refine > 100 ? 100 : c->refine));
		mv_sparse_set_factor(J, c->factor);
	}
	return J;
}

int
mv_solve_run(mv_solve *c, mv_equil *q, double p, double *x, mv_newton_result *r, mv_err *e)
{
	mv_newton_fn f;
	mv_sparse *J;
	int rc;

	mv_equil_fn(q, &f);
	if (c->smooth > 0) {
		double res[2], t0 = mv_clock_now();
		if (mv_equil_smooth(q, x, p, c->smooth, 0.5, res, e))
			return 1;
		mv_cli_note(c->quiet, "smoothed the guess: |F| %.6e -> %.6e (%.3f s)", res[0], res[1],
		            mv_clock_now() - t0);
	}
	if (!(J = mv_solve_matrix(c, f.n)))
		return mv_err_set(e, "out of memory");
	c->nw.report = log_step;
	c->nw.rctx = c;
	rc = mv_newton_solve(&f, x, p, &c->nw, J, r, e);
	if (!rc)
		summary(c, r, J);
	mv_sparse_free(J);
	return rc;
}

int
mv_solve_stream(mv_solve *c, mv_stream *s, double p, mv_err *e)
{
	mv_equil *q = NULL;
	mv_equil_sizes z;
	mv_newton_result r;
	double *x = NULL;
	int rc = 1;

	if (mv_equil_new(&q, s, e))
		return 1;
	mv_equil_get_sizes(q, &z);
	if (!(x = mv_alloc((size_t)z.unknowns, sizeof *x))) {
		mv_err_set(e, "out of memory");
		goto done;
	}
	mv_equil_start(q, x);
	if (mv_solve_run(c, q, p, x, &r, e) || mv_equil_store(q, x, s, e))
		goto done;
	mv_meta_set_double(s, "pressure", p);
	mv_meta_set(s, "residual", "%.6e", r.res);
	mv_meta_set(s, "iterations", "%ld", r.iterations);
	rc = 0;
done:
	free(x);
	mv_equil_free(q);
	return rc;
}

/* mv_nested's coarse solve: the stream solve of the program's options
 * with nested.h's coarse Newton options, quietly. */
static int
nested_solve(void *ctx, mv_stream *m, double p, const mv_newton_opts *nw, int smooth, mv_err *e)
{
	mv_solve *c = ctx;
	mv_newton_opts fine = c->nw;
	int quiet = c->quiet, rc;

	c->nw = *nw, c->smooth = smooth, c->quiet = 1;
	rc = mv_solve_stream(c, m, p, e);
	c->nw = fine, c->quiet = quiet;
	return rc;
}

static void
nested_report(void *ctx, long N, const mv_stream *m, double seconds, const char *why)
{
	const mv_solve *c = ctx;

	if (why) {
		if (N > 0)
			mv_cli_note(c->quiet, "no nested iteration (%s): solving at N = %ld alone", why, N);
		else
			mv_cli_note(c->quiet, "no nested iteration (%s): solving the stream alone", why);
		return;
	}
	mv_cli_note(c->quiet, "nested: N = %ld solved: |F| %s dyn in %s steps (%.3f s)", N,
	            mv_meta_get(m, "residual"), mv_meta_get(m, "iterations"), seconds);
}

int
mv_solve_nested(mv_solve *c, mv_stream *s, double p, long nmin, int strict, mv_err *e)
{
	mv_nested_ops ops = {nested_solve, nested_report, c};
	int levels;
	long N;

	/* a bad N is the stream's fault, not that of an option not given */
	if (!strict && mv_meta_get(s, "N") && mv_meta_long(s, "N", &N, e))
		return 1;
	if (mv_nested(s, p, nmin, strict, &c->nw, &ops, &levels, e))
		return strict ? mv_err_prefix(e, "--nested") : mv_err_prefix(e, "nested iteration (--nested 0: none)");
	if (levels)
		c->smooth = MV_NESTED_SWEEPS;
	return 0;
}
