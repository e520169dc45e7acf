/* test_fit.c: the fit's link coefficients as powers of the parameters
 * (the exponents against mesh.c's rules), the adjoint gradient against
 * central differences through the library, the Hessian's eigenproblem. */
#include <math.h>
#include <string.h>

#include "fixture.h"
#include "design/fitimpl.h"
#include "t.h"

/* The exponent of varied coefficient i in link l's tmax (k 0) or lscale (1). */
static double
ex(const mv_fit *f, int i, long l, int k)
{
	return (k ? f->el : f->et)[(size_t)i * f->nl + l];
}

/* The first link of region reg. */
static long
first_link(const mv_stream *s, const char *reg)
{
	const mv_table *t = mv_stream_table(s, "links");
	const mv_col *r = mv_table_word(t, "region");
	long l;

	for (l = 0; l < t->n; l++)
		if (!strcmp(mv_col_str(r, l), reg))
			return l;
	return -1;
}

static void
exponents(const mv_stream *s, mv_fit *f)
{
	long ac = first_link(s, "ant_circ"), pr = first_link(s, "post_rad");
	long tr = first_link(s, "tree_ant");

	/* varied: alpha_ant ell root_ratio tau_length */
	CHECK(ex(f, 0, ac, 0) == 1 && ex(f, 0, ac, 1) == 0 && ex(f, 0, pr, 0) == 0,
	      "alpha_ant: tmax of ant_circ to the power 1, nothing else");
	CHECK(fabs(ex(f, 1, ac, 1) - 1) < 1e-12 && ex(f, 1, ac, 0) == 0,
	      "ell: lscale to the power 1 (%.15g), tmax 0", ex(f, 1, ac, 1));
	CHECK(fabs(ex(f, 3, ac, 0) + 1) < 1e-12 && fabs(ex(f, 3, pr, 0) + 1) < 1e-12,
	      "tau_length: every leaflet tmax to the power -1 (%.15g)", ex(f, 3, ac, 0));
	CHECK(fabs(ex(f, 2, tr, 0) - 1) < 1e-12 && ex(f, 2, ac, 0) == 0 &&
	      ex(f, 2, first_link(s, "leaf_ant"), 0) == 0,
	      "root_ratio: the root link's tmax to the power 1, leaf and leaflet links' 0");
	CHECK(ex(f, 2, tr + 1, 0) > 0 && ex(f, 2, tr + 1, 0) < 1,
	      "root_ratio: the next tree link's tmax to a fractional power (%.6g)", ex(f, 2, tr + 1, 0));
}

int
main(void)
{
	mv_stream *s = fx_design(32), *target;
	mv_params p0;
	mv_fit_vary v;
	mv_fit_goals g;
	mv_fit_opts o;
	mv_fit *f = NULL;
	mv_solve c;
	mv_err e;
	double one[4] = {1, 1, 1, 1}, ga[4], gf[4], phi, val[4], vec[16], worst = 0;
	int i;

	mv_solve_defaults(&c, 20, 0);
	c.quiet = 1;
	CHECK(s && !mv_solve_stream(&c, s, 100 * MV_MMHG, &e), "the default valve solved");
	target = fx_design(32);
	mv_solve_stream(&c, target, 100 * MV_MMHG, &e);
	mv_params_defaults(&p0, &e);
	mv_params_set(&p0, "alpha_ant=2", &e);
	memset(&v, 0, sizeof v);
	CHECK(!mv_fit_vary_parse(&v, &p0, "alpha_ant,ell,root_ratio,tau_length", &e) && v.m == 4,
	      "four coefficients to vary");
	memset(&g, 0, sizeof g);
	g.target = target, g.w_target = 1;
	g.w_region[0] = g.w_region[1] = g.w_region[2] = 1;
	mv_fit_defaults(&o);
	CHECK(!mv_fit_new(&f, s, &p0, &v, 100 * MV_MMHG, &g, &o, &e), "the problem: %s",
	      f ? "made" : e.msg);
	if (!f)
		return t_done();
	exponents(s, f);
	CHECK(!mv_fit_eval(f, one, &phi, ga, &e) && phi > 0, "the start misses the target (%.3g)", phi);
	CHECK(!mv_fit_grad_fd(f, one, 1e-6, gf, &e), "central differences");
	for (i = 0; i < 4; i++)
		worst = fmax(worst, fabs(ga[i] - gf[i]) / fabs(ga[i]));
	CHECK(worst < 1e-6, "adjoint and central differences agree (largest relative gap %.2e)", worst);
	CHECK(mv_fit_counts(f)->adjoint_factorizations == 0, "the adjoint made no factorization");
	CHECK(!mv_fit_eval(f, one, &phi, ga, &e) && !mv_fit_hessian_eigen(f, val, vec, &e),
	      "the Hessian's eigenpairs");
	CHECK(val[0] >= -1e-9 * val[3] && val[0] <= val[1] && val[1] <= val[2] && val[2] <= val[3],
	      "ascending, non-negative (%.3g .. %.3g)", val[0], val[3]);
	/* lengths, one leaflet's tension, the trees' ratio, every tension:
	 * independent to the geometry */
	CHECK(val[0] > 1e-10 * val[3], "four coefficients, four directions the geometry sees (%.3g)",
	      val[0] / val[3]);
	mv_fit_free(f);
	mv_stream_free(s);
	mv_stream_free(target);
	return t_done();
}
