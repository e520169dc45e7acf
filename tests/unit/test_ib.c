/* test_ib: the midpoint IB step (ib.h) on small 2D grids: free points in
 * a uniform periodic flow move exactly with it (and wrap); a pressurised
 * circle (membrane2d on 32^2) holds the pressure jump 2 k sin(pi/np) of
 * its polygon to 1 %, keeps the fluid's momentum at zero in Stokes flow
 * (internal forces; the advective form of convection does not conserve it)
 * and its area to 1 %; the stability estimate scales as h/sqrt(k). */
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
		if (!strcmp(s.col[i], "dp"))
			idp = i;
		if (!strcmp(s.col[i], "area"))
			iarea = i;
	}
	CHECK(idp > 0 && iarea > 0, "membrane2d has dp and area columns");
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
	d1 = mv_ib_dt_estimate(&ib, 1, 1.0 / 64, 2);
	mv_ib_free(&ib);
	mv_scene_set(&sc, "stiffness=4e6", &e);
	mv_membrane_build(&sc, &st, &nc, &e);
	mv_ib_init(&ib, st, 2, &e);
	d2 = mv_ib_dt_estimate(&ib, 1, 1.0 / 64, 2);
	mv_ib_free(&ib);
	mv_scene_set(&sc, "n=128,128", &e);
	mv_membrane_build(&sc, &st, &nc, &e);
	mv_ib_init(&ib, st, 2, &e);
	d3 = mv_ib_dt_estimate(&ib, 1, 1.0 / 128, 2);
	mv_ib_free(&ib);
	CHECK_REL(d1 / d2, 2, 0.01, "dt estimate ~ 1/sqrt(k)");
	CHECK_REL(d2 / d3, 2, 0.02, "dt estimate ~ h");
}

int
main(void)
{
	mv_err e;

	mv_fft_setup(1, 0, &e);
	free_points();
	circle();
	estimate_scaling();
	mv_fft_cleanup();
	return t_done();
}
