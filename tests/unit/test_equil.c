/* test_equil.c: the equilibrium equations of mv-model(7) section 5: problem
 * sizes and nnz(J), the initial residual norms, the Taylor test of the
 * analytic Jacobian, the reference Newton history at N = 32 and 64, a
 * linear-spring chain whose solution is known exactly, and the nested
 * iteration's levels. */
#include <stdlib.h>
#include <string.h>

#include "mv.h"
#include "t.h"
#include "fixture.h"

static long
count_region(const mv_stream *s, const char *region)
{
	const mv_table *v = mv_stream_table(s, "vertices");
	const mv_col *c = mv_table_word(v, "region");
	long i, n = 0;

	for (i = 0; i < v->n; i++)
		n += !strcmp(mv_col_str(c, i), region);
	return n;
}

/* Sizes, nnz(J) and |F(x0)| against mv-model(7) section 5. */
static void
sizes_and_residual(long N, long leaflet, long ring, long tree, long unknowns, long nnz,
                   double res0)
{
	mv_stream *s = fx_design(N);
	mv_equil *q = NULL;
	mv_equil_sizes z;
	mv_newton_fn f;
	mv_sparse *J;
	mv_sparse_stats st;
	mv_err e;
	double *x, *F;

	if (!s || mv_equil_new(&q, s, &e)) {
		CHECK(0, "N = %ld: problem built (%s)", N, s ? e.msg : "no mesh");
		mv_stream_free(s);
		return;
	}
	mv_equil_get_sizes(q, &z);
	CHECK(z.leaflet == leaflet, "N = %ld: %ld internal leaflet points (want %ld)", N, z.leaflet,
	      leaflet);
	CHECK(count_region(s, "ring") == ring, "N = %ld: %ld ring points", N, ring);
	CHECK(z.points - z.leaflet == tree, "N = %ld: %ld free tree nodes (want %ld)", N,
	      z.points - z.leaflet, tree);
	CHECK(z.unknowns == unknowns, "N = %ld: %ld unknowns (want %ld)", N, z.unknowns, unknowns);
	mv_equil_fn(q, &f);
	x = malloc((size_t)f.n * sizeof *x);
	F = malloc((size_t)f.n * sizeof *F);
	J = mv_sparse_new(f.n, MV_ORDER_AMD, MV_STRAT_AUTO);
	mv_equil_start(q, x);
	if (f.jacobian(f.ctx, x, 100 * MV_MMHG, J, &e) || mv_sparse_finish(J, &e))
		CHECK(0, "N = %ld: Jacobian assembled (%s)", N, e.msg);
	mv_sparse_get_stats(J, &st);
	CHECK(st.nnz == nnz, "N = %ld: nnz(J) = %ld (want %ld)", N, st.nnz, nnz);
	f.residual(f.ctx, x, 100 * MV_MMHG, F, &e);
	/* mv-model(7) prints 7 digits: half a unit of the last is 0.05 dyn here */
	CHECK_NEAR(mv_newton_norm(F, f.n), res0, 0.05, "|F(x0)| at 100 mmHg to 7 digits");
	mv_sparse_free(J);
	free(x);
	free(F);
	mv_equil_free(q);
	mv_stream_free(s);
}

/* Longest run of consecutive decades in which the Taylor error falls by
 * 100 (within a factor 1.5): second order. */
static int
second_order_decades(const double *err, int n)
{
	int i, run = 0, best = 0;
	double r;

	for (i = 0; i + 1 < n; i++) {
		r = err[i] / err[i + 1];
		run = r > 100 / 1.5 && r < 100 * 1.5 ? run + 1 : 0;
		best = run > best ? run : best;
	}
	return best;
}

static void
taylor(const mv_newton_fn *f, const double *x, long N, const char *where)
{
	double eps[8], err[8], *psi = malloc((size_t)f->n * sizeof *psi);
	mv_sparse *J = mv_sparse_new(f->n, MV_ORDER_AMD, MV_STRAT_AUTO);
	mv_err e;
	int i, d;

	for (i = 0; i < 8; i++)
		eps[i] = i ? eps[i - 1] / 10 : 0.1;
	mv_newton_random(psi, f->n, 1);
	if (mv_newton_taylor(f, x, 100 * MV_MMHG, psi, 8, eps, err, J, &e))
		CHECK(0, "Taylor test ran (%s)", e.msg);
	d = second_order_decades(err, 8);
	CHECK(d >= 5, "N = %ld, %s: Taylor error falls as eps^2 over %d decades (err %.2e .. %.2e)", N,
	      where, d, err[0], err[7]);
	free(psi);
	mv_sparse_free(J);
}

typedef struct {
	long n;
	double res[40], s[40];
} history;

static void
record(void *ctx, const mv_newton_step *st)
{
	history *h = ctx;

	if (!st->start && h->n < 40) {
		h->res[h->n] = st->res;
		h->s[h->n] = st->s;
		h->n++;
	}
}

/* The reference run's step lengths, then s = 1 up to step `steps`, and
 * |F| after that step below `final`; Taylor tests at start and solution. */
static void
newton_history(long N, const double *s_head, int nhead, int steps, double final)
{
	mv_stream *s = fx_design(N);
	mv_equil *q = NULL;
	mv_newton_fn f;
	mv_newton_opts o;
	mv_newton_result r;
	mv_sparse *J;
	history h;
	mv_err e;
	double *x;
	int i, ok = 1;

	if (!s || mv_equil_new(&q, s, &e)) {
		CHECK(0, "N = %ld: problem built", N);
		mv_stream_free(s);
		return;
	}
	mv_equil_fn(q, &f);
	x = malloc((size_t)f.n * sizeof *x);
	mv_equil_start(q, x);
	taylor(&f, x, N, "initial guess");
	J = mv_sparse_new(f.n, MV_ORDER_AMD, MV_STRAT_AUTO);
	mv_newton_defaults(&o);
	memset(&h, 0, sizeof h);
	o.report = record, o.rctx = &h;
	if (mv_newton_solve(&f, x, 100 * MV_MMHG, &o, J, &r, &e))
		CHECK(0, "N = %ld: solve converged (%s)", N, e.msg);
	for (i = 0; i < steps && i < h.n; i++)
		ok &= h.s[i] == (i < nhead ? s_head[i] : 1.0);
	CHECK(ok && h.n >= steps, "N = %ld: step lengths of the reference run over %d steps", N, steps);
	CHECK(h.n >= steps && h.res[steps - 1] < final && h.res[steps - 2] > final,
	      "N = %ld: step %d is the first with |F| < %.1e (%.3e; step %d: %.3e)", N, steps, final,
	      h.res[steps - 1], steps - 1, h.res[steps - 2]);
	CHECK(r.res <= 1e-6 && r.res == h.res[h.n - 1], "N = %ld: final |F| %.3e <= 1e-6 dyn", N,
	      r.res);
	CHECK(r.continuations == 0, "N = %ld: no continuation needed", N);
	taylor(&f, x, N, "solution");
	mv_sparse_free(J);
	free(x);
	mv_equil_free(q);
	mv_stream_free(s);
}

/* A chain of n linear springs (kappa, rest 0) between fixed ends 0 and L
 * on the x axis: equilibrium spaces the points evenly, any law plugs in. */
static void
linear_chain(void)
{
	const long n = 6;
	mv_stream *s = mv_stream_new();
	mv_table *v = mv_stream_add_table(s, "vertices", n + 1), *l = mv_stream_add_table(s, "links", n);
	mv_equil *q = NULL;
	mv_newton_fn f;
	mv_newton_opts o;
	mv_newton_result r;
	mv_sparse *J;
	mv_err e;
	double x[18], F[18], dmax = 0;
	long i;

	mv_table_add_num(v, "x"), mv_table_add_num(v, "y"), mv_table_add_num(v, "z");
	mv_table_add_word(v, "region");
	mv_table_add_num(l, "a"), mv_table_add_num(l, "b");
	mv_table_add_word(l, "region"), mv_table_add_word(l, "law");
	mv_table_add_num(l, "kappa"), mv_table_add_num(l, "rest");
	for (i = 0; i <= n; i++) {
		mv_table_num(v, "x")[i] = i == n ? 3.0 : 0.1 * (double)(i * i);
		mv_table_num(v, "y")[i] = i % 2 ? 0.3 : -0.2;
		mv_col_set(mv_table_word(v, "region"), i, i == 0 || i == n ? "ring" : "anterior");
	}
	for (i = 0; i < n; i++) {
		mv_table_num(l, "a")[i] = (double)i, mv_table_num(l, "b")[i] = (double)i + 1;
		mv_col_set(mv_table_word(l, "region"), i, "test");
		mv_col_set(mv_table_word(l, "law"), i, "linear");
		mv_table_num(l, "kappa")[i] = 10, mv_table_num(l, "rest")[i] = 0;
	}
	mv_table_num(v, "y")[0] = mv_table_num(v, "y")[n] = 0;
	if (mv_equil_new(&q, s, &e)) {
		CHECK(0, "chain built (%s)", e.msg);
		mv_stream_free(s);
		return;
	}
	mv_equil_fn(q, &f);
	mv_equil_start(q, x);
	J = mv_sparse_new(f.n, MV_ORDER_AMD, MV_STRAT_AUTO);
	mv_newton_defaults(&o);
	o.polish = 0;   /* the polish would chase the exact zeros of y and z below 1e-100 */
	CHECK(!mv_newton_solve(&f, x, 0, &o, J, &r, &e), "linear chain solves");
	for (i = 0; i < n - 1; i++) {
		dmax = fmax(dmax, fabs(x[3 * i] - 0.5 * (double)(i + 1)));
		dmax = fmax(dmax, fabs(x[3 * i + 1]) + fabs(x[3 * i + 2]));
	}
	CHECK(dmax < 1e-14, "linear chain: evenly spaced on the axis (max error %.2e cm)", dmax);
	CHECK(r.iterations == 1 && r.res < 1e-13, "linear problem: %ld Newton step(s) to |F| %.2e",
	      r.iterations, r.res);
	CHECK(f.residual(f.ctx, x, 1.0, F, &e) == 1 && strstr(e.msg, "pressure"),
	      "pressure on a stream without mesh columns is refused (%s)", e.msg);
	mv_sparse_free(J);
	mv_equil_free(q);
	mv_stream_free(s);
}

/* The levels mv_nested solved: their N and the options they got. */
typedef struct {
	long N[4];
	int smooth[4], n, why;
	double tol;
	long polish;
} levels_seen;

static int
level_solve(void *ctx, mv_stream *m, double p, const mv_newton_opts *nw, int smooth, mv_err *e)
{
	levels_seen *ls = ctx;
	mv_equil *q = NULL;
	mv_newton_fn f;
	mv_newton_result r;
	mv_sparse *J;
	double *x, res[2];
	int rc;

	if (ls->n < 4) {
		mv_meta_long(m, "N", &ls->N[ls->n], e);
		ls->smooth[ls->n++] = smooth;
	}
	ls->tol = nw->tol, ls->polish = nw->polish;
	if (mv_equil_new(&q, m, e))
		return 1;
	mv_equil_fn(q, &f);
	x = malloc((size_t)f.n * sizeof *x);
	J = mv_sparse_new(f.n, MV_ORDER_AMD, MV_STRAT_AUTO);
	mv_equil_start(q, x);
	rc = (smooth && mv_equil_smooth(q, x, p, smooth, 0.5, res, e)) ||
	     mv_newton_solve(&f, x, p, nw, J, &r, e) || mv_equil_store(q, x, m, e);
	if (!rc)
		mv_meta_set(m, "residual", "%.6e", r.res), mv_meta_set(m, "iterations", "%ld", r.iterations);
	mv_sparse_free(J);
	free(x);
	mv_equil_free(q);
	return rc;
}

static void
level_report(void *ctx, long N, const mv_stream *m, double seconds, const char *why)
{
	(void)N, (void)m, (void)seconds;
	((levels_seen *)ctx)->why += why != NULL;
}

/* |F| of s at its own positions, 100 mmHg. */
static double
start_residual(const mv_stream *s)
{
	mv_equil *q = NULL;
	mv_newton_fn f;
	mv_err e;
	double *x, *F, r = -1;

	if (mv_equil_new(&q, s, &e))
		return -1;
	mv_equil_fn(q, &f);
	x = malloc((size_t)f.n * sizeof *x), F = malloc((size_t)f.n * sizeof *F);
	mv_equil_start(q, x);
	if (!f.residual(f.ctx, x, 100 * MV_MMHG, F, &e))
		r = mv_newton_norm(F, f.n);
	free(x), free(F);
	mv_equil_free(q);
	return r;
}

/* Nested iteration at N = 128 down to 32: levels 32 then 64, the coarsest
 * from its own guess, the next smoothed, coarse options (|F| < 1 dyn, no
 * polish); the N = 128 guess better than the mesh's own.  A mesh the
 * default coefficients do not rebuild: no levels, or refused if strict. */
static void
nested_levels(void)
{
	mv_stream *s = fx_design(128);
	levels_seen ls = {0};
	mv_nested_ops ops = {level_solve, level_report, &ls};
	mv_newton_opts nw;
	mv_err e;
	double r0, r1;
	int levels = -1;

	if (!s) {
		CHECK(0, "nested: no mesh");
		return;
	}
	mv_newton_defaults(&nw);
	r0 = start_residual(s);
	if (mv_nested(s, 100 * MV_MMHG, 32, 1, &nw, &ops, &levels, &e))
		CHECK(0, "nested: %s", e.msg);
	r1 = start_residual(s);
	CHECK(levels == 2 && ls.n == 2 && ls.N[0] == 32 && ls.N[1] == 64 && ls.smooth[0] == 0 &&
	          ls.smooth[1] == MV_NESTED_SWEEPS,
	      "nested N = 128: levels 32 (own guess), 64 (%d sweeps)", MV_NESTED_SWEEPS);
	CHECK(ls.tol == 1 && ls.polish == 0, "nested: the coarse solves stop at 1 dyn, no polish");
	CHECK(r1 > 0 && r1 < r0 / 2, "nested: the N = 128 guess (unsmoothed) |F| %.3e, under half the mesh's own %.3e", r1,
	      r0);
	mv_stream_free(s);
	s = fx_design(64);
	mv_table_num(mv_stream_table(s, "links"), "tmax")[0] *= 2;   /* as --param would */
	ls = (levels_seen){0};
	CHECK(mv_nested(s, 100 * MV_MMHG, 32, 0, &nw, &ops, &levels, &e) == 0 && levels == 0 &&
	          ls.n == 0 && ls.why == 1,
	      "nested: a mesh the defaults do not rebuild gets no levels, and is told why");
	CHECK(mv_nested(s, 100 * MV_MMHG, 32, 1, &nw, &ops, &levels, &e) == 1 &&
	          strstr(e.msg, "do not rebuild"),
	      "nested, strict: such a mesh is refused (%s)", e.msg);
	mv_stream_free(s);
}

int
main(void)
{
	static const double s32[] = {1.0 / 16, 1.0 / 4}, s64[] = {1.0 / 32, 1.0 / 8, 0.5};

	sizes_and_residual(32, 176, 32, 24, 600, 8172, 8.831958e5);
	sizes_and_residual(64, 608, 64, 56, 1992, 28188, 6.168570e5);
	sizes_and_residual(128, 2372, 128, 120, 7476, 108756, 4.392315e5);
	sizes_and_residual(256, 9368, 256, 248, 28848, 425952, 3.200829e5);
	sizes_and_residual(512, 37232, 512, 504, 113208, 1684584, 2.403364e5);
	/* the reference reached 1.9e-9 in 11 steps (N = 32) and 2.8e-9 in 12
	 * (N = 64): the round-off floor, whose digits depend on the order of
	 * operations; the step that first gets under 1e-8 is the reference's */
	newton_history(32, s32, 2, 11, 1e-8);
	newton_history(64, s64, 3, 12, 1e-8);
	linear_chain();
	nested_levels();
	return t_done();
}
