/* test_ib: the midpoint IB step (ib.h) on small 2D grids: free points in
 * a uniform periodic flow move exactly with it (and wrap); a pressurised
 * circle (membrane2d on 32^2) holds the pressure jump 2 k sin(pi/np) of
 * its polygon to 1 %, keeps the fluid's momentum at zero in Stokes flow
 * (internal forces; the advective form of convection does not conserve it)
 * and its area to 1 %; the points move with J[X^{n+1/2}] of the mean of
 * u^n and u^{n+1}; the stability estimate scales as h/sqrt(k). */
#include <stdlib.h>
#include <string.h>

#include "mv.h"
#include "t.h"

static void
free_points(void)
{
	mv_scene sc;
	mv_ibsim s;
	mv_err e;
	mv_stream *st = mv_stream_new();
	mv_table *v = mv_stream_add_table(st, "vertices", 3);
	static const double x0[3] = {0.1, 0.97, 0.5}, y0[3] = {0.2, 0.5, 0.99};
	double worst = 0, t;
	long i, q;
	int c, ok;

	mv_table_add_num(v, "x"), mv_table_add_num(v, "y"), mv_table_add_num(v, "z");
	memcpy(mv_table_num(v, "x"), x0, sizeof x0);
	memcpy(mv_table_num(v, "y"), y0, sizeof y0);
	ok = !mv_scene_load(&sc, "membrane2d", &e) && !mv_scene_set(&sc, "n=32,32", &e) &&
	     !mv_scene_set(&sc, "structure=stream", &e) && !mv_scene_set(&sc, "dt=0.01", &e);
	ok = ok && !mv_ibsim_init_structure(&s, &sc, st, &e);
	CHECK(ok, "free points: set up (%s)", ok ? "" : e.msg);
	if (!ok)
		return;
	for (c = 0; c < 2; c++)
		for (q = 0; q < s.fl.g.u[c].size; q++)
			s.fl.u[c][q] = c ? 0.5 : 1.0;
	mv_ib_start(s.ib, &s.fl, &e);
	for (i = 0; i < 40; i++)
		if (mv_ibsim_step(&s, &e))
			break;
	t = mv_fluid_time(&s.fl);
	for (i = 0; i < 3; i++) {
		worst = fmax(worst, fabs(s.ib->X[3 * i] - (x0[i] + t)));
		worst = fmax(worst, fabs(s.ib->X[3 * i + 1] - (y0[i] + 0.5 * t)));
	}
	CHECK(worst < 1e-13, "free points move with a uniform flow across the periodic seam "
	      "(t = %g s, max error %.3g cm)", t, worst);
	mv_ibsim_free(&s);
}

/* Sum of u_c h^2 over the grid (momentum per unit depth, rho = 1). */
static double
momentum(const mv_fluid *fl, int c)
{
	double sum = 0;
	long q;

	for (q = 0; q < fl->g.u[c].size; q++)
		sum += fl->u[c][q];
	return sum * fl->g.h[0] * fl->g.h[1];
}

static void
circle(void)
{
	mv_scene sc;
	mv_ibsim s;
	mv_err e;
	double v[MV_IBSIM_MAXCOL], a0, np, want, pmax = 0;
	int i, ok, idp = -1, iarea = -1;

	ok = !mv_scene_load(&sc, "membrane2d", &e) && !mv_scene_set(&sc, "n=32,32", &e) &&
	     !mv_scene_set(&sc, "dt=4e-5", &e) && !mv_scene_set(&sc, "layers=3", &e) &&
	     !mv_scene_set(&sc, "convection=off", &e) &&
	     !mv_ibsim_init(&s, &sc, &e);
	CHECK(ok, "membrane2d on 32^2: set up (%s)", ok ? "" : e.msg);
	if (!ok)
		return;
	for (i = 0; i < s.ncol; i++) {
		if (!strcmp(s.col[i], "jump"))
			idp = i;
		if (!strcmp(s.col[i], "area"))
			iarea = i;
	}
	CHECK(idp > 0 && iarea > 0, "membrane2d has jump and area columns");
	mv_ibsim_row(&s, v);
	a0 = v[iarea];
	for (i = 0; i < 250 && ok; i++) {
		ok = !mv_ibsim_step(&s, &e);
		pmax = fmax(pmax, fabs(momentum(&s.fl, 0)) + fabs(momentum(&s.fl, 1)));
	}
	CHECK(ok, "250 steps (%s)", ok ? "" : e.msg);
	mv_ibsim_row(&s, v);
	np = (double)s.ib->n / 3;
	want = 2 * sc.stiffness * sin(M_PI / np);
	CHECK_REL(v[idp], want, 0.01, "pressure jump 2 k sin(pi/np) (np = 101 per layer)");
	CHECK_REL(v[iarea], a0, 0.01, "enclosed area after 0.01 s");
	CHECK(pmax < 1e-9, "internal forces, Stokes flow: fluid momentum stays 0 (max %.3g)", pmax);
	mv_ibsim_free(&s);
}

static void
estimate_scaling(void)
{
	mv_scene sc;
	mv_stream *st;
	mv_ib ib;
	mv_err e;
	long nc;
	double d1, d2, d3;

	mv_scene_load(&sc, "membrane2d", &e);
	mv_membrane_build(&sc, &st, &nc, &e);
	mv_ib_init(&ib, st, 2, &e);
	d1 = mv_ib_dt_estimate(&ib, 1, 1.0 / 64, 2, NULL);
	mv_ib_free(&ib);
	mv_scene_set(&sc, "stiffness=4e6", &e);
	mv_membrane_build(&sc, &st, &nc, &e);
	mv_ib_init(&ib, st, 2, &e);
	d2 = mv_ib_dt_estimate(&ib, 1, 1.0 / 64, 2, NULL);
	mv_ib_free(&ib);
	mv_scene_set(&sc, "n=128,128", &e);
	mv_membrane_build(&sc, &st, &nc, &e);
	mv_ib_init(&ib, st, 2, &e);
	d3 = mv_ib_dt_estimate(&ib, 1, 1.0 / 128, 2, NULL);
	mv_ib_free(&ib);
	CHECK_REL(d1 / d2, 2, 0.01, "dt estimate ~ 1/sqrt(k)");
	CHECK_REL(d2 / d3, 2, 0.02, "dt estimate ~ h");
}

/* A line of three vertices, a soft and a stiff link (kinds "soft",
 * "stiff") and a target of stiffness k on vertex 1 (from 1): the limit
 * names the stiffest vertex and its largest share. */
static void
limit_case(double k, long want_vertex, const char *want_kind, double want_targets)
{
	char text[512];
	FILE *f;
	mv_stream *st = NULL;
	mv_ib ib;
	mv_err e;
	mv_ib_dt_limit l;
	double dt;

	snprintf(text, sizeof text,
	         "mv 1\nvertices 3 x y z region\n0 0 0 a\n1 0 0 a\n2 0 0 a\n"
	         "links 2 a b region law kappa rest kind\n0 1 a linear 10 1 soft\n1 2 a linear 1000 1 stiff\n"
	         "targets 1 vertex k eta\n0 %g 0\nend\n", k);
	f = fmemopen(text, strlen(text), "r");
	if (!f || mv_stream_read(&st, f, "limit", &e) || mv_ib_init(&ib, st, 3, &e)) {
		CHECK(0, "dt limit case: %s", e.msg);
		if (f)
			fclose(f);
		return;
	}
	fclose(f);
	dt = mv_ib_dt_estimate(&ib, 1, 0.5, 3, &l);
	CHECK(l.vertex == want_vertex, "target k %g: the limit is at vertex %ld (%ld)", k, l.vertex + 1,
	      want_vertex + 1);
	CHECK(!strcmp(l.kind, want_kind), "target k %g: the largest link share is %s (%s)", k, l.kind,
	      want_kind);
	CHECK(l.k_targets == want_targets, "target k %g: the targets' share %g (%g)", k, l.k_targets,
	      want_targets);
	/* h = 0.5 < every spacing: m = rho h^3, dt = sqrt(m / (4 K)) */
	CHECK_REL(dt, sqrt(0.125 / (4 * l.k_total)), 1e-14, "dt from the limit's K");
	mv_ib_free(&ib);
}

static void
estimate_limit(void)
{
	limit_case(50, 1, "stiff", 0);       /* vertex 2: 10 + 1000 */
	limit_case(5000, 0, "soft", 5000);   /* vertex 1: 10 + 5000 */
}

/* Largest |a_i - b_i| over n values. */
static double
maxdiff(const double *a, const double *b, long n)
{
	double m = 0;

	for (long i = 0; i < n; i++)
		m = fmax(m, fabs(a[i] - b[i]));
	return m;
}

/* mv-fluid(7) section 2 step 5 recomputed outside ib.c: after a step of
 * membrane2d (past start-up, so u^n != u^{n+1}), X^{n+1} = X^n + dt
 * J[X^{n+1/2}] (u^n + u^{n+1})/2 with X^{n+1/2} = X^n + dt/2 U^n, and
 * U^{n+1} = J[X^{n+1}] u^{n+1}; weights at X^n instead must differ. */
static void
midpoint_level(void)
{
	mv_scene sc;
	mv_ibsim s;
	mv_interact it;
	mv_err e;
	double *X0, *U0, *Xh, *A, *B, *Xw, *u0[3] = {0}, dt, err, errU, wrong = 0;
	long i, n3;
	int c, ok;

	ok = !mv_scene_load(&sc, "membrane2d", &e) && !mv_scene_set(&sc, "n=32,32", &e) &&
	     !mv_scene_set(&sc, "dt=4e-5", &e) && !mv_scene_set(&sc, "stiffness=5e5", &e) &&
	     !mv_ibsim_init(&s, &sc, &e) && !mv_interact_init(&it, &s.fl.g, sc.kernel, &e);
	CHECK(ok, "midpoint level: set up (%s)", ok ? "" : e.msg);
	if (!ok)
		return;
	for (i = 0; i < 50 && !mv_ibsim_step(&s, &e); i++)
		;
	n3 = 3 * s.ib->n, dt = s.fl.dt;
	X0 = calloc(n3, sizeof *X0), U0 = calloc(n3, sizeof *U0), Xh = calloc(n3, sizeof *Xh);
	A = calloc(n3, sizeof *A), B = calloc(n3, sizeof *B), Xw = calloc(n3, sizeof *Xw);
	for (c = 0; c < 2; c++)
		if ((u0[c] = calloc(s.fl.g.u[c].size, sizeof *u0[c])))
			memcpy(u0[c], s.fl.u[c], s.fl.g.u[c].size * sizeof *u0[c]);
	ok = X0 && U0 && Xh && A && B && Xw && u0[0] && u0[1];
	CHECK(ok, "midpoint level: memory");
	if (!ok)
		goto out;
	memcpy(X0, s.ib->X, n3 * sizeof *X0), memcpy(U0, s.ib->U, n3 * sizeof *U0);
	ok = !mv_ibsim_step(&s, &e);
	for (i = 0; i < n3; i++)
		Xh[i] = X0[i] + 0.5 * dt * U0[i];
	ok = ok && !mv_interact_prepare(&it, s.ib->n, Xh, &e);
	mv_interact_interp(&it, u0, A), mv_interact_interp(&it, s.fl.u, B);
	for (i = 0; i < n3; i++)
		Xh[i] = X0[i] + dt * 0.5 * (A[i] + B[i]);
	err = maxdiff(Xh, s.ib->X, n3);
	ok = ok && !mv_interact_prepare(&it, s.ib->n, s.ib->X, &e);
	mv_interact_interp(&it, s.fl.u, A);
	errU = maxdiff(A, s.ib->U, n3);
	ok = ok && !mv_interact_prepare(&it, s.ib->n, X0, &e);
	mv_interact_interp(&it, u0, A), mv_interact_interp(&it, s.fl.u, B);
	for (i = 0; i < n3; i++)
		Xw[i] = X0[i] + dt * 0.5 * (A[i] + B[i]);
	wrong = maxdiff(Xw, s.ib->X, n3);
	CHECK(ok, "midpoint level: step and interpolations ran");
	CHECK(err < 1e-16, "X^{n+1} = X^n + dt J[X^{n+1/2}] (u^n + u^{n+1})/2 (max error %.3g cm)", err);
	CHECK(errU < 1e-13, "U^{n+1} = J[X^{n+1}] u^{n+1} (max error %.3g cm/s)", errU);
	CHECK(wrong > 1e3 * fmax(err, 1e-19), "weights at X^n would move the points by %.3g cm more", wrong);
out:
	for (c = 0; c < 2; c++)
		free(u0[c]);
	free(X0), free(U0), free(Xh), free(A), free(B), free(Xw);
	mv_interact_free(&it);
	mv_ibsim_free(&s);
}

int
main(void)
{
	mv_err e;

	mv_fft_setup(1, 0, &e);
	free_points();
	circle();
	midpoint_level();
	estimate_scaling();
	estimate_limit();
	mv_fft_cleanup();
	return t_done();
}
