/* test_thicken: mv-model(7) section 7.3-7.4 on a remeshed collagen fixture: counts,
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
 * written (mv-model(7) section 7.3: 1.9726912879e6 dyn/cm at N = 32), and the extra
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

/* Moving targets of t: their count, and whether all lie on papillary
 * vertices, nper in each layer. */
static long
count_moving(const mv_stream *t, long nper, int *placed)
{
	const mv_table *tg = mv_stream_table(t, "targets"), *v = mv_stream_table(t, "vertices");
	const double *mv = mv_table_num(tg, "moving"), *tv = mv_table_num(tg, "vertex");
	const double *layer = mv_table_num(v, "layer");
	long r, n = 0, per[3] = {0, 0, 0};

	*placed = mv != NULL;
	for (r = 0; mv && r < tg->n; r++)
		if (mv[r] == 1) {
			long i = (long)tv[r];
			*placed &= !strcmp(mv_col_str(mv_table_word(v, "region"), i), "papillary");
			per[(long)layer[i]]++, n++;
		}
	*placed &= per[0] == nper && per[1] == nper && per[2] == nper;
	return n;
}

/* A copy of s with its own targets section (ring and papillary vertices)
 * whose moving column marks one ring target, and a motion for it. */
static mv_stream *
with_moving_column(const mv_stream *s)
{
	static const double shift[3] = {1, 0, 0}, times[5] = {0, 0.1, 0.2, 0.3, 0.4};
	const mv_col *region = mv_table_word(mv_stream_table(s, "vertices"), "region");
	char *buf = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&buf, &len);
	mv_stream *in = NULL;
	mv_targets tg = {0};
	mv_table *to;
	mv_err e;
	long i, n = 0;

	mv_stream_write(s, f, NULL, &e);
	fclose(f);
	f = fmemopen(buf, len, "r");
	mv_stream_read(&in, f, "<copy>", &e);
	fclose(f);
	free(buf);
	to = mv_stream_add_table(in, "targets", 0);
	mv_table_add_num(to, "vertex"), mv_table_add_num(to, "k"), mv_table_add_num(to, "eta");
	mv_table_resize(to, mv_stream_table(s, "vertices")->n);
	for (i = 0; i < mv_stream_table(s, "vertices")->n; i++)
		if (!strcmp(mv_col_str(region, i), "ring") || !strcmp(mv_col_str(region, i), "papillary")) {
			mv_table_num(to, "vertex")[n] = (double)i;
			mv_table_num(to, "k")[n] = mv_table_num(to, "eta")[n] = 1;
			n++;
		}
	mv_table_resize(to, n);
	tg.n = n;
	tg.moving = calloc((size_t)n, 1);
	for (i = 0; i < n && !tg.moving[0]; i++)
		tg.moving[i] = !strcmp(mv_col_str(region, (long)mv_table_num(to, "vertex")[i]), "ring");
	mv_force_motion_paper(shift, times, &tg.motion, &e);
	mv_force_targets_write_motion(&tg, in, &e);
	free(tg.moving);
	mv_force_motion_free(&tg.motion);
	return in;
}

/* mv-model(7) section 7.5: the roots' targets move with the paper's knots unless still. */
static void
test_motion(void)
{
	static const double paper[5][4] = {
		{0, 0, 0, 0}, {0.1, 1.25, 0, 0.25}, {0.46, 1.25, 0, 0.25}, {0.5, 0, 0, 0}, {0.8, 0, 0, 0}};
	mv_stream *s = fx_collagen(32), *t, *in;
	mv_thicken_opts o;
	mv_err e;
	mv_targets tg;
	const mv_table *m;
	double ds;
	long j;
	int placed, same = 1;

	mv_remesh_default_ds(s, &ds, &e);
	mv_remesh_split(s, ds, NULL, &e);
	t = thick(s, 3, 0, ds);
	m = mv_stream_table(t, "motion");
	CHECK(m && m->n == 5, "N 32: a motion section of 5 rows");
	for (j = 0; m && j < m->n && j < 5; j++)
		same &= mv_table_num(m, "t")[j] == paper[j][0] && mv_table_num(m, "dx")[j] == paper[j][1] &&
		        mv_table_num(m, "dy")[j] == paper[j][2] && mv_table_num(m, "dz")[j] == paper[j][3];
	CHECK(m && same, "motion rows: the paper's 0 0 0 0 / 0.1 1.25 0 0.25 / 0.46 ... / 0.5 0 0 0 / 0.8 0 0 0");
	CHECK(count_moving(t, 8, &placed) == 24 && placed, "24 moving targets, all papillary, 8 per layer");
	CHECK(mv_force_targets_read(t, &tg, &e) == 0 && tg.moving && tg.motion.n == 5,
	      "the thickened targets read back with their motion");
	mv_force_targets_free(&tg);
	mv_stream_free(t);
	mv_thicken_defaults(&o);
	o.spacing = ds;
	o.still = 1;
	CHECK(mv_thicken_build(s, &o, &t, &e) == 0 && !mv_stream_table(t, "motion") &&
	      mv_table_col(mv_stream_table(t, "targets"), "moving") < 0, "still: no motion section, no moving column");
	mv_stream_free(t);
	/* an input's own moving column (a ring target) and motion */
	in = with_moving_column(s);
	CHECK(mv_force_targets_read(in, &tg, &e) == 0 && tg.moving && tg.motion.n == 5 && tg.n == 32 + 8,
	      "input with its own targets, a ring target moving");
	mv_force_targets_free(&tg);
	CHECK(mv_thicken_build(in, &o, &t, &e) == 0 && !mv_stream_table(t, "motion") &&
	      mv_table_col(mv_stream_table(t, "targets"), "moving") < 0, "still: the input's moving column dropped (%s)",
	      t ? "" : e.msg);
	mv_stream_free(t);
	o.still = 0;
	CHECK(mv_thicken_build(in, &o, &t, &e) == 0 && count_moving(t, 8, &placed) == 24 && placed &&
	      mv_table_num(mv_stream_table(t, "motion"), "t")[4] == 0.8,
	      "the input's moving column and motion replaced: the 24 roots, the paper's cycle");
	mv_stream_free(t);
	mv_stream_free(in);
	o.times[0] = 0.05, o.shift[0] = -1;
	CHECK(mv_thicken_build(s, &o, &t, &e) == 0 && (m = mv_stream_table(t, "motion")) && m->n == 6 &&
	      mv_table_num(m, "t")[1] == 0.05 && mv_table_num(m, "dx")[2] == -1,
	      "times 0.05,0.1,...: 6 rows, the shift's -1 at T1");
	mv_stream_free(t);
	o.times[2] = 0.05;
	CHECK(mv_thicken_build(s, &o, &t, &e) == 1 && !t && strstr(e.msg, "increasing"),
	      "times not increasing refused: %s", e.msg);
	mv_stream_free(s);
}

int
main(void)
{
	test_counts_and_forces(32);
	test_counts_and_forces(64);
	test_run_ties();
	test_motion();
	return t_done();
}
