/* test_ibforce: the immersed boundary's Lagrangian forces (force.h):
 * every link law's tension is the derivative of its energy; the force on
 * every vertex of a structure with links of every law, ties and targets
 * is minus the gradient of the total energy (central differences); the
 * Kelvin-Voigt target element and a moving target against hand values;
 * zero-length links. */
#include <stdlib.h>
#include <string.h>

#include "mv.h"
#include "t.h"

static const mv_law laws[] = {
	{MV_LAW_DECREASING, 3.0, 0.2, 0, 0},
	{MV_LAW_COLLAGEN, 2.0, 0.9, MV_COLLAGEN_LAMBDA, MV_COLLAGEN_ESTAR},
	{MV_LAW_COLLAGEN_RUN, 1e-3, 0.95, 0, 0},
	{MV_LAW_LINEAR, 5.0, 0.5, 0, 0},
	{MV_LAW_LINEAR, 7.0, 0, 0, 0},
};
#define NL (sizeof laws / sizeof laws[0])

static void
law_energies(void)
{
	static const double Ls[] = {0.3, 0.93, 1.0, 1.05, 1.12, 1.3};
	size_t i, j;

	for (i = 0; i < NL; i++)
		for (j = 0; j < sizeof Ls / sizeof Ls[0]; j++) {
			double L = Ls[j], d = 1e-6, t = mv_law_tension(&laws[i], L, NULL);
			double fd = (mv_law_energy(&laws[i], L + d) - mv_law_energy(&laws[i], L - d)) / (2 * d);
			char name[96];
			snprintf(name, sizeof name, "%s (rest %g): T = dU/dL at L = %g", mv_law_name(laws[i].law),
			         laws[i].len, L);
			CHECK(fabs(fd - t) <= 1e-6 * (fabs(t) + 1), "%s (T %.10g, fd %.10g)", name, t, fd);
		}
}

/* A stream of nv vertices with one link per law in laws[] plus a tie. */
static mv_stream *
structure(long nv, const double *X)
{
	mv_stream *s = mv_stream_new();
	mv_table *v = mv_stream_add_table(s, "vertices", nv), *l;
	mv_table *t;
	size_t r;
	long i;

	mv_table_add_num(v, "x"), mv_table_add_num(v, "y"), mv_table_add_num(v, "z");
	for (i = 0; i < nv; i++) {
		mv_table_num(v, "x")[i] = X[3 * i];
		mv_table_num(v, "y")[i] = X[3 * i + 1];
		mv_table_num(v, "z")[i] = X[3 * i + 2];
	}
	l = mv_stream_add_table(s, "links", (long)NL);
	mv_table_add_num(l, "a"), mv_table_add_num(l, "b");
	mv_table_add_word(l, "law");
	mv_table_add_num(l, "kappa"), mv_table_add_num(l, "rest");
	mv_table_add_num(l, "tmax"), mv_table_add_num(l, "lscale");
	for (r = 0; r < NL; r++) {
		mv_table_num(l, "a")[r] = (double)r;
		mv_table_num(l, "b")[r] = (double)((r + 1) % nv);
		mv_col_set(mv_table_word(l, "law"), (long)r, mv_law_name(laws[r].law));
		mv_table_num(l, laws[r].law ? "kappa" : "tmax")[r] = laws[r].k;
		mv_table_num(l, laws[r].law ? "rest" : "lscale")[r] = laws[r].len;
	}
	mv_meta_set_double(s, "lambda", MV_COLLAGEN_LAMBDA);
	mv_meta_set_double(s, "estar", MV_COLLAGEN_ESTAR);
	t = mv_stream_add_table(s, "targets", 2);
	mv_table_add_num(t, "vertex"), mv_table_add_num(t, "k"), mv_table_add_num(t, "eta");
	mv_table_num(t, "vertex")[0] = 1, mv_table_num(t, "k")[0] = 4, mv_table_num(t, "eta")[0] = 0.1;
	mv_table_num(t, "vertex")[1] = 4, mv_table_num(t, "k")[1] = 9, mv_table_num(t, "eta")[1] = 0;
	return s;
}

static double
energy(const mv_table *l, const mv_law *w, const mv_targets *t, const double *X)
{
	return mv_force_energy(l, w, X) + mv_force_targets_energy(t, X, 0.25);
}

static void
structure_gradient(void)
{
	double X[15] = {0, 0, 0, 1.0, 0.1, 0, 1.9, 1.2, 0.3, 1.0, 2.0, -0.2, 0.1, 1.1, 0.4};
	mv_stream *s = structure(5, X);
	const mv_table *l = mv_stream_table(s, "links");
	mv_targets t;
	mv_law *w;
	mv_err e;
	double F[15], worst = 0, scale = 0;
	int i;

	CHECK(mv_force_laws(s, &w, &e) == 0, "laws of the test structure read");
	CHECK(mv_force_targets_read(s, &t, &e) == 0 && t.n == 2, "targets read (%ld)", t.n);
	for (i = 0; i < 2; i++) {   /* move the targets away from their vertices */
		t.X0[3 * i] += 0.3, t.X0[3 * i + 1] -= 0.2;
		t.V[3 * i + 2] = 0.4;
	}
	{   /* tensions and lengths whether the caller keeps both, one or none */
		double T2[NL], L2[NL], T1[NL], L1[NL], F2[15];
		long nl = (long)NL;
		mv_force_links_at(l, w, 5, X, F2, T2, L2, &e);
		mv_force_links_at(l, w, 5, X, F, T1, NULL, &e);
		mv_force_links_at(l, w, 5, X, F, NULL, L1, &e);
		CHECK(!memcmp(T1, T2, (size_t)nl * sizeof *T1) && !memcmp(L1, L2, (size_t)nl * sizeof *L1),
		      "links: T alone and L alone as with both");
	}
	mv_force_links_at(l, w, 5, X, F, NULL, NULL, &e);
	mv_force_targets_add(&t, X, NULL, 0.25, F);
	for (i = 0; i < 15; i++) {
		double Xp[15], Xm[15], d = 1e-6, fd;
		memcpy(Xp, X, sizeof X), memcpy(Xm, X, sizeof X);
		Xp[i] += d, Xm[i] -= d;
		fd = -(energy(l, w, &t, Xp) - energy(l, w, &t, Xm)) / (2 * d);
		worst = fmax(worst, fabs(fd - F[i]));
		scale = fmax(scale, fabs(F[i]));
	}
	CHECK(worst <= 1e-6 * scale && scale > 1, "F = -grad E over links of every law and targets "
	      "(max |F| %.4g, max error %.3g)", scale, worst);
	mv_force_targets_free(&t);
	free(w);
	mv_stream_free(s);
}

static void
targets_by_hand(void)
{
	long v = 0;
	double k = 3, eta = 0.5, X0[3] = {1, 0, 0}, V[3] = {0, 0, 0}, X[3] = {0, 0, 0};
	double U[3] = {-2, 5, 0}, F[3] = {0, 0, 0};
	mv_targets t = {.n = 1, .v = &v, .k = &k, .eta = &eta, .X0 = X0, .V = V};

	mv_force_targets_add(&t, X, U, 0, F);
	CHECK(F[0] == 4 && F[1] == 0 && F[2] == 0, "Kelvin-Voigt: F = (k + eta r.(Ut-U)/r^2) r = (4, 0, 0), "
	      "got (%g, %g, %g)", F[0], F[1], F[2]);
	V[0] = 1, F[0] = 0;
	mv_force_targets_add(&t, X, U, 2, F);
	CHECK_NEAR(F[0], 10.5, 1e-14, "moving target at t = 2: X_t = X0 + 2 V, F_x = 3.5 * 3");
	F[0] = 0;
	mv_force_targets_add(&t, X, NULL, 2, F);
	CHECK_NEAR(F[0], 9, 1e-14, "moving target without dashpot: F_x = k r");
}

static void
zero_length(void)
{
	double X[15] = {0};
	mv_stream *s;
	mv_law *w;
	mv_err e;
	double F[15];
	const mv_table *l;

	s = structure(5, X);
	l = mv_stream_table(s, "links");
	mv_force_laws(s, &w, &e);
	CHECK(mv_force_links_at(l, w, 5, X, F, NULL, NULL, &e) == 1 && strstr(e.msg, "coincide"),
	      "zero-length link of a law with a rest length refused: %s", e.msg);
	w[0] = w[1] = w[2] = w[3] = laws[4];
	CHECK(mv_force_links_at(l, w, 5, X, F, NULL, NULL, &e) == 0 && F[0] == 0,
	      "zero-length linear link of rest length 0 exerts no force");
	free(w);
	mv_stream_free(s);
}

int
main(void)
{
	law_energies();
	structure_gradient();
	targets_by_hand();
	zero_length();
	return t_done();
}
