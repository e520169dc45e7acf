/* test_thicken: MODEL.md 7.3-7.4 on a remeshed collagen fixture: counts,
 * stiffness divided so that the layers sum to the original, ties free of
 * force at rest (and the run's compressed ties), target constants. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fixture.h"
#include "t.h"

#define TAU 2.4240430545454545e6

static mv_stream *
thick(const mv_stream *in, long layers, int run, double ds)
{
	mv_thicken_opts o;
	mv_stream *out = NULL;
	mv_err e;

	mv_thicken_defaults(&o);
	o.layers = layers;
	o.spacing = run ? ds / 2 : ds;
	o.tie_rest = run ? ds : 0;
	o.extra_tie = run;
	if (mv_thicken_build(in, &o, &out, &e))
		fprintf(stderr, "thicken: %s\n", e.msg);
	return out;
}

static long
count_region(const mv_table *t, const char *region)
{
	const mv_col *c = mv_table_word(t, "region");
	long r, n = 0;

	for (r = 0; r < t->n; r++)
		n += !strcmp(mv_col_str(c, r), region);
	return n;
}

static void
test_counts_and_forces(long N)
{
	mv_stream *s = fx_collagen(N), *t;
	mv_err e;
	double ds, *F0, *F1, worst = 0, tiemax = 0, k0 = 0, k1 = 0, *T;
	const mv_table *l, *tg;
	long nv, nl, r, i, c;

	mv_remesh_default_ds(s, &ds, &e);
	mv_remesh_split(s, ds, NULL, &e);
	nv = mv_stream_table(s, "vertices")->n;
	nl = mv_stream_table(s, "links")->n;
	mv_table_add_num(mv_stream_table(s, "links"), "tension");
	F0 = fx_forces(s, mv_table_num(mv_stream_table(s, "links"), "tension"));
	t = thick(s, 3, 0, ds);
	l = mv_stream_table(t, "links");
	tg = mv_stream_table(t, "targets");
	CHECK(mv_stream_table(t, "vertices")->n == 3 * nv, "N %ld: 3 x %ld vertices", N, nv);
	CHECK(l->n == 3 * nl + 2 * nv && count_region(l, "tie") == 2 * nv, "N %ld: 3 x %ld links + 2 x %ld ties", N, nl, nv);
	CHECK(tg && tg->n == 3 * (N + 8), "N %ld: targets 3 (N + 8) = %ld (got %ld)", N, 3 * (N + 8), tg ? tg->n : -1);
	for (r = 0; r < nl; r++)
		k0 += mv_table_num(mv_stream_table(s, "links"), "kappa")[r];
	for (r = 0; r < l->n; r++)
		k1 += strcmp(mv_col_str(mv_table_word(l, "region"), r), "tie") ? mv_table_num(l, "kappa")[r] : 0;
	CHECK_REL(k1, k0, 1e-13, "total collagen stiffness over the layers preserved");
	CHECK_REL(mv_table_num(l, "tension")[nl + 1], mv_table_num(mv_stream_table(s, "links"), "tension")[1] / 3, 1e-15,
	          "a tension column is divided by the layers");
	T = calloc((size_t)l->n, sizeof *T);
	F1 = fx_forces(t, T);
	for (r = 0; r < l->n; r++)
		if (!strcmp(mv_col_str(mv_table_word(l, "region"), r), "tie"))
			tiemax = fmax(tiemax, fabs(T[r]));
	CHECK(tiemax < 1e-6, "N %ld: every tie at rest carries no force (max %.3g dyn)", N, tiemax);
	for (c = 0; c < 3; c++)
		for (i = 0; i < 3 * nv; i++)
			worst = fmax(worst, fabs(F1[3 * c * nv + i] - F0[i] / 3));
	CHECK(worst < 1e-8, "N %ld: each layer carries a third of the original force (worst %.3g dyn)", N, worst);
	free(F0), free(F1), free(T);
	mv_stream_free(s), mv_stream_free(t);
}

/* The run's ties: spacing ds/2, rest ds, kappa 2e4 tau/(256 N)/3 as
 * written (MODEL.md 7.3: 1.9726912879e6 dyn/cm at N = 32), and the extra
 * tie only where a partition vertex exists. */
static void
test_run_ties(void)
{
	mv_stream *s = fx_collagen(32), *t;
	mv_err e;
	double ds, *T;
	const mv_table *l, *tg;
	long r, nv, first = -1;

	mv_remesh_default_ds(s, &ds, &e);
	mv_remesh_split(s, ds, NULL, &e);
	nv = mv_stream_table(s, "vertices")->n;
	t = thick(s, 3, 1, ds);
	l = mv_stream_table(t, "links");
	T = calloc((size_t)l->n, sizeof *T);
	free(fx_forces(t, T));
	for (r = 0; r < l->n && first < 0; r++)
		if (!strcmp(mv_col_str(mv_table_word(l, "region"), r), "tie"))
			first = r;
	CHECK(count_region(l, "tie") == 2 * nv, "run ties without a partition: 2 n_v = %ld", 2 * nv);
	CHECK_REL(mv_table_num(l, "kappa")[first], 1.9726912879e6, 1e-10, "tie kappa as written, N = 32");
	CHECK_REL(T[first], -1.9726912879e6 * ds / 2, 1e-9, "run tie compressed by ds/2");
	tg = mv_stream_table(t, "targets");
	CHECK_REL(mv_table_num(tg, "k")[0], 2 * TAU / 3, 1e-15, "ring target k = 2 tau / 3 per layer at N = 32");
	CHECK_REL(mv_table_num(tg, "eta")[0], 2 * TAU / 5000 / 3, 1e-15, "ring target eta = k/5000");
	for (r = 0; r < tg->n; r++)
		if (!strcmp(mv_col_str(mv_table_word(mv_stream_table(t, "vertices"), "region"),
		                       (long)mv_table_num(tg, "vertex")[r]), "papillary"))
			break;
	CHECK(r < tg->n, "roots are targets");
	CHECK_REL(mv_table_num(tg, "k")[r], 7.5751345e5 / 3, 1e-8, "root target k = 40 tau/128 / 3");
	CHECK_REL(mv_table_num(tg, "eta")[r], 1515.027 / 3, 1e-6, "root target eta = k/500");
	free(T);
	mv_stream_free(t);
	/* one vertex marked as partition: gets the extra tie and a target */
	mv_col_set(mv_table_word(mv_stream_table(s, "vertices"), "region"), nv - 1, "net_ring");
	t = thick(s, 3, 1, ds);
	CHECK(count_region(mv_stream_table(t, "links"), "tie") == 2 * nv, "run: n_v + 1 ties per layer pair");
	CHECK(mv_stream_table(t, "targets")->n == 3 * (32 + 8 + 1), "partition vertex is a target");
	mv_stream_free(t);
	t = thick(s, 3, 0, ds);
	CHECK(count_region(mv_stream_table(t, "links"), "tie") == 2 * (nv - 1), "default: partition not tied");
	mv_stream_free(t);
	mv_stream_free(s);
}

int
main(void)
{
	test_counts_and_forces(32);
	test_counts_and_forces(64);
	test_run_ties();
	return t_done();
}
