/* test_constitute.c: the collagen law of mv-model(7) section 6 on the loaded
 * valve: tau(E0) equals each link's design tension, |F| at the start of
 * the p = 0 solve against the reference (N = 32, 64, 128), the unloaded
 * solve converging, and the residual strains at N = 64. */
#include <stdlib.h>
#include <string.h>

#include "mv.h"
#include "t.h"
#include "fixture.h"

/* The loaded valve at N (the design solve). */
static mv_stream *
loaded(long N)
{
	mv_stream *s = fx_design(N);
	mv_equil *q = NULL;
	mv_newton_fn f;
	mv_newton_opts o;
	mv_newton_result r;
	mv_sparse *J = NULL;
	mv_err e;
	double *x = NULL;
	int bad;

	bad = !s || mv_equil_new(&q, s, &e);
	if (!bad) {
		mv_equil_fn(q, &f);
		x = malloc((size_t)f.n * sizeof *x);
		J = mv_sparse_new(f.n, MV_ORDER_AMD, MV_STRAT_AUTO);
		mv_equil_start(q, x);
		mv_newton_defaults(&o);
		o.stall = 2;
		bad = mv_newton_solve(&f, x, 100 * MV_MMHG, &o, J, &r, &e) || mv_equil_store(q, x, s, &e);
	}
	if (bad)
		printf("# loaded N = %ld: %s\n", N, e.msg);
	free(x);
	mv_sparse_free(J);
	mv_equil_free(q);
	return s;
}

/* Min and max strain over links whose kind is k. */
static void
strain_range(const mv_stream *s, const char *k, double *lo, double *hi)
{
	const mv_table *t = mv_stream_table(s, "links");
	const mv_col *kind = mv_table_word(t, "kind");
	const double *E = mv_table_num(t, "strain");
	long i;

	*lo = INFINITY, *hi = -INFINITY;
	for (i = 0; i < t->n; i++)
		if (!strcmp(mv_col_str(kind, i), k) ||
		    (!strcmp(k, "chordae") && (!strcmp(mv_col_str(kind, i), "leaf") ||
		                               !strcmp(mv_col_str(kind, i), "tree"))))
			*lo = fmin(*lo, E[i]), *hi = fmax(*hi, E[i]);
}

static void
case_N(long N, double res0)
{
	mv_stream *s = loaded(N);
	mv_constitute_opts o;
	mv_equil *q = NULL;
	mv_newton_fn f;
	mv_newton_opts no;
	mv_newton_result r;
	mv_sparse *J;
	mv_law w;
	mv_err e;
	double *x, *F, err = 0, lo, hi;
	const mv_table *t;
	long i;

	mv_constitute_defaults(&o);
	if (!s || mv_constitute_assign(s, &o, &e) || mv_equil_new(&q, s, &e)) {
		CHECK(0, "N = %ld: constitute (%s)", N, s ? e.msg : "no loaded valve");
		mv_stream_free(s);
		return;
	}
	t = mv_stream_table(s, "links");
	for (i = 0; i < t->n; i++) {   /* tau(E0) at the loaded length = T_design */
		w.law = MV_LAW_COLLAGEN, w.k = mv_table_num(t, "kappa")[i];
		w.len = mv_table_num(t, "rest")[i], w.lambda = o.lambda, w.estar = o.estar;
		err = fmax(err, fabs(mv_law_tension(&w, mv_table_num(t, "length")[i], NULL) /
		                         mv_table_num(t, "tension")[i] - 1));
	}
	CHECK(err < 1e-13, "N = %ld: tau(E0) = design tension on every link (rel %.1e)", N, err);
	mv_equil_fn(q, &f);
	x = malloc((size_t)f.n * sizeof *x);
	F = malloc((size_t)f.n * sizeof *F);
	mv_equil_start(q, x);
	f.residual(f.ctx, x, 0, F, &e);
	CHECK_NEAR(mv_newton_norm(F, f.n), res0, 0.5 * pow(10, floor(log10(res0)) - 6),
	           "|F| at the start of the p = 0 solve, 7 digits");
	J = mv_sparse_new(f.n, MV_ORDER_AMD, MV_STRAT_AUTO);
	mv_newton_defaults(&no);
	no.p_easy = 10 * MV_MMHG, no.maxcont = 6;
	CHECK(!mv_newton_solve(&f, x, 0, &no, J, &r, &e) && r.res < 1e-6 && r.continuations == 0,
	      "N = %ld: unloaded solve converges directly (|F| %.2e, %ld steps, %ld continuations)", N,
	      r.res, r.iterations, r.continuations);
	if (N == 64 && !mv_equil_store(q, x, s, &e) && !mv_constitute_strain(s, &e)) {
		strain_range(s, "radial", &lo, &hi);
		CHECK(lo > 0.07 && lo < 0.09 && hi > 0.15 && hi < 0.17,
		      "N = 64 radial strain %.3f .. %.3f (reference 0.08 .. 0.16)", lo, hi);
		strain_range(s, "circ", &lo, &hi);
		CHECK(lo > 0.07 && lo < 0.09 && hi > 0.33 && hi < 0.35,
		      "N = 64 circumferential strain %.3f .. %.3f (reference 0.08 .. 0.34)", lo, hi);
		strain_range(s, "chordae", &lo, &hi);
		CHECK(lo > 0.07 && lo < 0.09 && hi > 0.16 && hi < 0.18,
		      "N = 64 chordae strain %.3f .. %.3f (reference 0.08 .. 0.17)", lo, hi);
	}
	free(x);
	free(F);
	mv_sparse_free(J);
	mv_equil_free(q);
	mv_stream_free(s);
}

int
main(void)
{
	mv_constitute_opts o;
	mv_law w = {MV_LAW_COLLAGEN_RUN, 1, 1, 0, 0};

	mv_constitute_defaults(&o);
	CHECK(o.lambda == 49.9643 && o.estar == 0.145 && o.strain == 0.16, "defaults of mv-model(7) section 6");
	CHECK_REL(mv_law_tension(&w, 1.16, NULL), 1.1375e7, 1e-12, "run law at E0: 1.1375e7 kappa");
	case_N(32, 2.104426e5);
	case_N(64, 1.182461e5);
	case_N(128, 6.070716e4);
	return t_done();
}
