/* test_fluid: the Navier-Stokes step against exact solutions:
 * Taylor-Green decays by the exact discrete Crank-Nicolson factor with
 * convection off, converges at second order in space and time with it on
 * (2D, and 3D in each coordinate plane); D u stays at round-off; the
 * square duct starts up as mv-fluid(7) section 4 tabulates, at second order;
 * walls leave O(dt^2) slip and the coupled solve none; a no-slip box with
 * convection self-converges; the straightener acts as specified. */
#include <stdlib.h>
#include <string.h>

#include "mv.h"
#include "fluid/predict.h"
#include "t.h"

static int
make(mv_fluid *fl, int dim, int n, const int *bc, double L, double mu, double dt, int convect,
     int visc)
{
	mv_fluid_opts o = {.dim = dim, .rho = 1, .mu = mu, .dt = dt, .convect = convect, .visc = visc,
	                   .explicit_limit = 0.01};
	mv_err e;
	int d;

	for (d = 0; d < 3; d++) {
		o.n[d] = n, o.h[d] = L / n, o.lo[d] = 0, o.bc[d] = bc[d];
	}
	if (mv_fluid_init(fl, &o, &e)) {
		CHECK(0, "fluid init: %s", e.msg);
		return 1;
	}
	return 0;
}

static const int periodic[3] = {MV_BC_PERIODIC, MV_BC_PERIODIC, MV_BC_PERIODIC};

/* Steps to t with TG initial data in plane (a, b); returns the max error
 * (or -1), and the largest |D u| seen after any step in *divmax. */
static double
tg_run(int dim, int a, int b, int n, double dt, double tend, int convect, int visc, double *divmax)
{
	double L = 2 * M_PI, k = 1, nu = 0.05, err;
	long s, steps = lround(tend / dt);
	mv_fluid fl;
	mv_fluid_diag dg;
	mv_err e;

	if (make(&fl, dim, n, periodic, L, nu, dt, convect, visc))
		return -1;
	mv_flow_taylor_green(&fl.g, a, b, 1, k, nu, 0, fl.u);
	*divmax = 0;
	for (s = 0; s < steps; s++) {
		if (mv_fluid_step(&fl, &e)) {
			CHECK(0, "step: %s", e.msg);
			mv_fluid_free(&fl);
			return -1;
		}
		mv_fluid_diag_get(&fl, &dg);
		*divmax = fmax(*divmax, dg.divmax);
	}
	err = mv_flow_taylor_green_error(&fl.g, a, b, 1, k, nu, mv_fluid_time(&fl), fl.u);
	mv_fluid_free(&fl);
	return err;
}

/* With convection off the discrete TG field is an eigenvector of L: each
 * CN step multiplies it by (1 + dt nu lam / 2) / (1 - dt nu lam / 2). */
static void
cn_decay(int dim, int a, int b, const char *name)
{
	int n = 16, steps = 10;
	double L = 2 * M_PI, h = L / n, nu = 0.05, dt = 0.2;
	double lam = -8 / (h * h) * pow(sin(h / 2), 2), r = (1 + dt * nu * lam / 2) / (1 - dt * nu * lam / 2);
	double worst = 0, *ref[3];
	mv_fluid fl;
	mv_err e;
	int c, s;

	if (make(&fl, dim, n, periodic, L, nu, dt, 0, MV_VISC_IMPLICIT))
		return;
	for (c = 0; c < dim; c++)
		ref[c] = mv_grid_alloc(&fl.g.u[c]);
	mv_flow_taylor_green(&fl.g, a, b, 1, 1, nu, 0, fl.u);
	mv_flow_taylor_green(&fl.g, a, b, 1, 1, nu, 0, ref);
	for (s = 0; s < steps && !mv_fluid_step(&fl, &e); s++)
		;
	for (c = 0; c < dim; c++) {
		long q;
		for (q = 0; q < fl.g.u[c].size; q++)
			worst = fmax(worst, fabs(fl.u[c][q] - ref[c][q] * pow(r, steps)));
		mv_fft_free(ref[c]);
	}
	CHECK(s == steps && worst < 1e-13, "%s: %d CN steps decay by the exact factor %.15f^%d (max dev %.2g)",
	      name, steps, r, steps, worst);
	mv_fluid_free(&fl);
}

/* Error ratio over n, 2n with dt ~ h (convection on): >= 3.4 is order 1.8. */
static void
tg_order(int dim, int a, int b, int n, int visc, const char *name)
{
	double div1, div2, dt = 0.8 * (2 * M_PI / n), tend = 1.6;
	double e1 = tg_run(dim, a, b, n, dt, tend, 1, visc, &div1);
	double e2 = tg_run(dim, a, b, 2 * n, dt / 2, tend, 1, visc, &div2);

	CHECK(e1 > 0 && e2 > 0 && e1 / e2 > 3.4,
	      "%s: TG error %.3g (n=%d) -> %.3g (n=%d): ratio %.2f (at least second order)", name, e1, n, e2, 2 * n,
	      e1 / e2);
	CHECK(div1 < 1e-12 && div2 < 1e-12, "%s: max |div u| after every step %.2g, %.2g (round-off)", name,
	      div1, div2);
}

/* Time order alone: fine grid, dt and dt/2 against a dt/8 reference. */
static void
tg_time_order(void)
{
	double d, L = 2 * M_PI, nu = 0.05, tend = 1.6, errs[2];
	int n = 32, lev, c;
	mv_fluid ref, fl;
	mv_err e;
	long s;

	if (make(&ref, 2, n, periodic, L, nu, 0.05, 1, MV_VISC_IMPLICIT))
		return;
	mv_flow_taylor_green(&ref.g, 0, 1, 1, 1, nu, 0, ref.u);
	for (s = 0; s < lround(tend / 0.05); s++)
		mv_fluid_step(&ref, &e);
	for (lev = 0; lev < 2; lev++) {
		double dt = lev ? 0.2 : 0.4;
		if (make(&fl, 2, n, periodic, L, nu, dt, 1, MV_VISC_IMPLICIT))
			return;
		mv_flow_taylor_green(&fl.g, 0, 1, 1, 1, nu, 0, fl.u);
		for (s = 0; s < lround(tend / dt); s++)
			mv_fluid_step(&fl, &e);
		errs[lev] = 0;
		for (c = 0; c < 2; c++)
			for (s = 0; s < fl.g.u[c].size; s++) {
				d = fabs(fl.u[c][s] - ref.u[c][s]);
				errs[lev] = fmax(errs[lev], d);
			}
		mv_fluid_free(&fl);
	}
	mv_fluid_free(&ref);
	CHECK(errs[0] / errs[1] > 3.4 && errs[0] / errs[1] < 6,
	      "TG time error %.3g (dt 0.4) -> %.3g (dt 0.2): ratio %.2f (second order)", errs[0], errs[1],
	      errs[0] / errs[1]);
}

/* Square duct [-1, 1]^2 x periodic z, mu = rho = G = 1, from rest: the
 * mean axial velocity at nu t / a^2 = 0.05 and 0.25 (mv-fluid(7) section 4). */
static void
duct(int n, double *rel05, double *rel25)
{
	const int bc[3] = {MV_BC_NOSLIP, MV_BC_NOSLIP, MV_BC_PERIODIC};
	mv_fluid fl;
	mv_err e;
	long s;

	*rel05 = *rel25 = NAN;
	if (make(&fl, 3, n, bc, 2, 1, 0.0025, 1, MV_VISC_AUTO))
		return;
	/* z need not be resolved: rebuild with 4 cells along z */
	mv_fluid_free(&fl);
	{
		mv_fluid_opts o = {.dim = 3, .n = {n, n, 4}, .h = {2.0 / n, 2.0 / n, 2.0 / n},
		                   .lo = {-1, -1, 0}, .bc = {bc[0], bc[1], bc[2]}, .rho = 1, .mu = 1,
		                   .dt = 0.0025, .convect = 1, .visc = MV_VISC_AUTO, .explicit_limit = 0.01};
		if (mv_fluid_init(&fl, &o, &e)) {
			CHECK(0, "duct init: %s", e.msg);
			return;
		}
	}
	fl.force[2] = 1;
	for (s = 1; s <= 100; s++) {
		if (mv_fluid_step(&fl, &e))
			break;
		if (s == 20)
			*rel05 = mv_fluid_flux(&fl, 2, 0) / 4 / 0.034771 - 1;
	}
	*rel25 = mv_fluid_flux(&fl, 2, 0) / 4 / 0.101792 - 1;
	mv_fluid_free(&fl);
}

static void
duct_startup(void)
{
	double a[3], b[3];
	int lev;

	for (lev = 0; lev < 3; lev++)
		duct(16 << lev, &a[lev], &b[lev]);
	CHECK(fabs(a[1]) < 0.01 && fabs(b[1]) < 0.01,
	      "duct 32^2: mean w at nu t/a^2 = 0.05, 0.25 off the table by %+.3f%%, %+.3f%% (< 1%%)",
	      100 * a[1], 100 * b[1]);
	CHECK(a[0] / a[1] > 3.4 && a[1] / a[2] > 3.4 && b[0] / b[1] > 3.4 && b[1] / b[2] > 3.4,
	      "duct: error ratios 16->32->64: %.2f %.2f (t 0.05), %.2f %.2f (t 0.25) (second order)",
	      a[0] / a[1], a[1] / a[2], b[0] / b[1], b[1] / b[2]);
}

/* Closed 2D box driven by a rotational body force to t = 0.2: the
 * incremental pressure step leaves tangential slip (dt/rho) G phi at the
 * walls that must be small and fall as dt^2; the exact coupled solve
 * (exact = 1) leaves none.  Returns slip / max|u|; the velocity in u. */
static double
box_run(double dt, int exact, double **u, int *iters, double *divmax)
{
	mv_fluid_opts o = {.dim = 2, .n = {32, 32}, .h = {1.0 / 32, 1.0 / 32},
	                   .bc = {MV_BC_NOSLIP, MV_BC_NOSLIP}, .rho = 1, .mu = 0.01, .dt = dt,
	                   .convect = 1, .visc = MV_VISC_IMPLICIT, .exact = exact};
	double worst;
	mv_fluid fl;
	mv_fluid_diag dg;
	mv_err e;
	long s, q;
	int c;

	if (mv_fluid_init(&fl, &o, &e))
		return NAN;
	fl.f_used = 1;
	for (q = 0; q < fl.g.u[0].size; q++)
		fl.f[0][q] = cos(M_PI * mv_grid_coord(&fl.g, &fl.g.u[0], 1, (int)(q / fl.g.u[0].st[1])));
	*iters = 0, *divmax = 0;
	for (s = 0; s < lround(0.2 / dt); s++) {
		if (mv_fluid_step(&fl, &e)) {
			CHECK(0, "box: %s", e.msg);
			return NAN;
		}
		*iters = fl.cg_iters > *iters ? fl.cg_iters : *iters;
		mv_fluid_diag_get(&fl, &dg);
		*divmax = fmax(*divmax, dg.divmax);
	}
	mv_fluid_diag_get(&fl, &dg);
	worst = dg.slip / dg.umax;
	for (c = 0; c < 2; c++) {
		u[c] = mv_grid_alloc(&fl.g.u[c]);
		memcpy(u[c], fl.u[c], (size_t)fl.g.u[c].size * sizeof *u[c]);
	}
	mv_fluid_free(&fl);
	return worst;
}

/* No-slip box with convection (the odd two-deep ghosts of the upwind
 * stencil), driven by a rotational force: u at t = 1 on an n^2 grid, dt ~ h,
 * copied to u[0..1] (x faces (n+1) x n, y faces n x (n+1)). */
static int
noslip_run(int n, double **u)
{
	mv_fluid_opts o = {.dim = 2, .n = {n, n}, .h = {1.0 / n, 1.0 / n},
	                   .bc = {MV_BC_NOSLIP, MV_BC_NOSLIP}, .rho = 1, .mu = 0.02, .dt = 0.4 / n,
	                   .convect = 1, .visc = MV_VISC_IMPLICIT};
	mv_fluid fl;
	mv_err e;
	long s, q;
	int c;

	if (mv_fluid_init(&fl, &o, &e))
		return 1;
	for (q = 0; q < fl.g.u[0].size; q++) {
		int i = (int)(q % fl.g.u[0].m[0]), j = (int)(q / fl.g.u[0].st[1]);
		double x = mv_grid_coord(&fl.g, &fl.g.u[0], 0, i), y = mv_grid_coord(&fl.g, &fl.g.u[0], 1, j);
		fl.f[0][q] = cos(M_PI * y) * (1 + x);
	}
	fl.f_used = 1;
	for (s = 0; s < lround(1.0 / o.dt); s++)
		if (mv_fluid_step(&fl, &e)) {
			mv_fluid_free(&fl);
			return 1;
		}
	for (c = 0; c < 2; c++) {
		u[c] = malloc((size_t)fl.g.u[c].size * sizeof *u[c]);
		memcpy(u[c], fl.u[c], (size_t)fl.g.u[c].size * sizeof *u[c]);
	}
	mv_fluid_free(&fl);
	return 0;
}

/* max |u - R uf| over the faces of the n grid; R keeps the face plane
 * and averages the r = nf/n fine cells across it. */
static double
restricted_error(int n, double *const *u, int nf, double *const *uf)
{
	double worst = 0;
	int c, i, j, t, r = nf / n;

	for (c = 0; c < 2; c++) {
		int m0 = c ? n : n + 1, m1 = c ? n + 1 : n, fm0 = c ? nf : nf + 1;
		for (j = 0; j < m1; j++)
			for (i = 0; i < m0; i++) {
				double sum = 0;
				for (t = 0; t < r; t++) {
					int fi = c ? i * r + t : i * r, fj = c ? j * r : j * r + t;
					sum += uf[c][fi + (long)fj * fm0];
				}
				worst = fmax(worst, fabs(u[c][i + (long)j * m0] - sum / r));
			}
	}
	return worst;
}

static void
noslip_convergence(void)
{
	double *u16[2], *u32[2], *u64[2], e16, e32, umax = 0;
	int c;
	long q;

	if (noslip_run(16, u16) || noslip_run(32, u32) || noslip_run(64, u64)) {
		CHECK(0, "no-slip box: a step failed");
		return;
	}
	e16 = restricted_error(16, u16, 64, u64);
	e32 = restricted_error(32, u32, 64, u64);
	for (q = 0; q < 65 * 64; q++)
		umax = fmax(umax, fmax(fabs(u64[0][q]), fabs(u64[1][q])));
	/* order p: (16^-p - 64^-p) / (32^-p - 64^-p) = 5 (p = 2), 3.8 (p = 1.5) */
	CHECK(e16 / e32 > 3.8 && e32 < 0.03 * umax,
	      "no-slip box with convection: |u - u_64| %.3g (16) -> %.3g (32) of max|u| %.3g, ratio %.2f (p = 2: 5)",
	      e16, e32, umax, e16 / e32);
	for (c = 0; c < 2; c++) {
		free(u16[c]);
		free(u32[c]);
		free(u64[c]);
	}
}

static void
box_walls(void)
{
	double *up[2][2], *ux[2][2], dev[2] = {0, 0}, s[2], dv[2], dvx[2];
	int it[2], itx[2], lev, c;
	long q;

	for (lev = 0; lev < 2; lev++) {
		double dt = lev ? 0.01 : 0.02;
		s[lev] = box_run(dt, 0, up[lev], &it[lev], &dv[lev]);
		box_run(dt, 1, ux[lev], &itx[lev], &dvx[lev]);
		for (c = 0; c < 2; c++) {
			for (q = 0; q < (c ? 33 * 32 : 32 * 33); q++)
				dev[lev] = fmax(dev[lev], fabs(up[lev][c][q] - ux[lev][c][q]));
			mv_fft_free(up[lev][c]);
			mv_fft_free(ux[lev][c]);
		}
	}
	CHECK(s[0] < 1e-2 && s[0] / s[1] > 3,
	      "walled box: slip/max|u| at t = 0.2: %.3g (dt 0.02) -> %.3g (dt 0.01), ratio %.2f (O(dt^2))",
	      s[0], s[1], s[0] / s[1]);
	CHECK(dev[0] / dev[1] > 3, "walled box: projection - exact coupled solve %.3g -> %.3g, ratio %.2f (O(dt^2))",
	      dev[0], dev[1], dev[0] / dev[1]);
	CHECK(itx[0] >= 1 && itx[0] <= 8 && itx[1] <= 8, "walled box: coupled CG took at most %d, %d iterations",
	      itx[0], itx[1]);
	CHECK(fmax(dv[0], dvx[0]) < 1e-11, "walled box: max |div u| after every step %.2g (projection), %.2g (exact)",
	      dv[0], dvx[0]);
}

/* The same 3D run on 1, 2 and 3 threads: equal to round-off (the only
 * order-dependent sums are inside FFTW; the grid loops are pointwise, and
 * with explicit viscosity D u* is fused into the predictor sweep, where
 * the rows at thread boundaries wait for the others: 3 threads split the
 * planes unevenly). */
static void
threads_agree(int visc, const int *bc, const char *name)
{
	mv_fluid fl[3];
	mv_err e;
	double worst = 0, umax = 0;
	int t, c, s;

	for (t = 0; t < 3; t++) {
		if (mv_fft_setup(t + 1, 0, &e) || make(&fl[t], 3, 16, bc, 2 * M_PI, 0.05, 0.1, 1, visc))
			return;
		mv_flow_taylor_green(&fl[t].g, 1, 2, 1, 1, 0.05, 0, fl[t].u);
		fl[t].force[1] = 0.3;
		for (s = 0; s < 10; s++)
			if (mv_fluid_step(&fl[t], &e)) {
				CHECK(0, "threads: step: %s", e.msg);
				return;
			}
	}
	for (t = 1; t < 3; t++)
		for (c = 0; c < 3; c++) {
			long q;
			for (q = 0; q < fl[0].g.u[c].size; q++) {
				worst = fmax(worst, fabs(fl[0].u[c][q] - fl[t].u[c][q]));
				umax = fmax(umax, fabs(fl[0].u[c][q]));
			}
			for (q = 0; q < fl[0].g.p.size; q++)
				worst = fmax(worst, fabs(fl[0].p[q] - fl[t].p[q]) * 1e-3);
		}
	CHECK(umax > 0.1, "%s: the run moved (max|u| %.3g)", name, umax);
	CHECK(worst <= 1e-14 * umax,
	      "%s: 1 vs 2, 3 threads, 10 steps 16^3: max |du|, |dp| / 1000 %.2g <= 1e-14 max|u| (%.3g)",
	      name, worst, umax);
	for (t = 0; t < 3; t++)
		mv_fluid_free(&fl[t]);
	mv_fft_setup(1, 0, &e);
}

/* With f all zero, skipping it (f_used = 0) must give the very bits of
 * reading it (f_used = 1): u, p and the explicit terms after 6 steps. */
/* Whether two fluids hold the same bits: u, p and the explicit terms. */
static int
same_bits(const mv_fluid *a, const mv_fluid *b)
{
	int c, same = 1;

	for (c = 0; c < a->g.dim; c++) {
		size_t n = (size_t)a->g.u[c].size * sizeof(double);
		same &= !memcmp(a->u[c], b->u[c], n) && !memcmp(a->eold[c], b->eold[c], n);
	}
	return same && !memcmp(a->p, b->p, (size_t)a->g.p.size * sizeof(double));
}

/* steps steps of fl with predictor predict: 0, or 1 with a FAIL line. */
static int
steps_with(mv_fluid *fl, int steps, int (*predict)(mv_fluid *, int, mv_err *), const char *what)
{
	mv_err e;

	for (int s = 0; s < steps; s++)
		if (mv_fluid_step_with(fl, predict, &e)) {
			CHECK(0, "%s: step: %s", what, e.msg);
			return 1;
		}
	return 0;
}

static void
force_skip_exact(int visc, const char *name)
{
	static const int box[3] = {MV_BC_NOSLIP, MV_BC_NOSLIP, MV_BC_PERIODIC};
	mv_fluid fl[2];
	mv_err e;
	int t, s, same;

	for (t = 0; t < 2; t++) {
		if (make(&fl[t], 3, 12, box, 2 * M_PI, 0.05, 0.1, 1, visc))
			return;
		mv_flow_taylor_green(&fl[t].g, 1, 2, 1, 1, 0.05, 0, fl[t].u);
		fl[t].force[2] = 0.3;   /* 0 on x, y: the sign of zero matters there */
		fl[t].f_used = t;
		for (s = 0; s < 6; s++)
			if (mv_fluid_step(&fl[t], &e)) {
				CHECK(0, "force skip: step: %s", e.msg);
				return;
			}
	}
	same = same_bits(&fl[0], &fl[1]);
	CHECK(same, "%s: f all zero, skipped or read: the same bits after 6 steps", name);
	for (t = 0; t < 2; t++)
		mv_fluid_free(&fl[t]);
}

/* The predictor's sweep in bands of 4 rows (ring reloads, halo rows from
 * the next band, divergences waiting at band edges) must give the very
 * bits of one band, on 1 and on 3 threads (thread boundaries inside
 * bands): u, p and the explicit terms after 6 steps. */
static void
bands_exact(int dim, int visc, int convect, const int *bc, const char *name)
{
	mv_fluid fl[2];
	mv_err e;
	int nt, t, s, same = 1;

	for (nt = 1; nt <= 3; nt += 2) {
		for (t = 0; t < 2; t++) {
			if (mv_fft_setup(nt, 0, &e) ||
			    make(&fl[t], dim, 14, bc, 2 * M_PI, 0.05, 0.1, convect, visc))
				return;
			mv_flow_taylor_green(&fl[t].g, 0, 1, 1, 1, 0.05, 0, fl[t].u);
			fl[t].force[1] = 0.3;
			if (mv_fluid_predict_band(&fl[t], t ? 4 : 14))
				return;
			for (s = 0; s < 6; s++)
				if (mv_fluid_step(&fl[t], &e)) {
					CHECK(0, "bands: step: %s", e.msg);
					return;
				}
		}
		same &= same_bits(&fl[0], &fl[1]);
		for (t = 0; t < 2; t++)
			mv_fluid_free(&fl[t]);
	}
	CHECK(same, "%s: bands of 4 rows or one band, 1 and 3 threads: the same bits after 6 steps", name);
	mv_fft_setup(1, 0, &e);
}

/* The blocked sweep (bands of 4 rows, 3 threads) and the plain per-row
 * reference predictor must give the same bits: u, p and the explicit
 * terms after 6 steps. */
static void
reference_exact(int dim, int visc, int convect, const int *bc, const char *name)
{
	mv_fluid fl[2];
	mv_err e;
	int t, same;

	if (mv_fft_setup(3, 0, &e))
		return;
	for (t = 0; t < 2; t++) {
		if (make(&fl[t], dim, 14, bc, 2 * M_PI, 0.05, 0.1, convect, visc) ||
		    mv_fluid_predict_band(&fl[t], 4))
			return;
		mv_flow_taylor_green(&fl[t].g, 0, 1, 1, 1, 0.05, 0, fl[t].u);
		fl[t].force[1] = 0.3;
		if (steps_with(&fl[t], 6, t ? mv_fluid_predict_ref : mv_fluid_predict, "reference"))
			return;
	}
	same = same_bits(&fl[0], &fl[1]);
	for (t = 0; t < 2; t++)
		mv_fluid_free(&fl[t]);
	CHECK(same, "%s: the blocked sweep and the per-row reference predictor: the same bits after 6 steps", name);
	mv_fft_setup(1, 0, &e);
}

/* Taylor-Green in the box [pi/2, 3pi/2]^2 of its plane is an exact
 * free-slip flow: wall parities, Neumann pressure and convection next to
 * walls against the exact solution, at second order. */
static double
freeslip_tg(int dim, int n, double dt)
{
	mv_fluid_opts o = {.dim = dim, .rho = 1, .mu = 0.05, .dt = dt, .convect = 1,
	                   .visc = MV_VISC_IMPLICIT};
	double err = NAN;
	mv_fluid fl;
	mv_err e;
	long s;
	int d;

	for (d = 0; d < 3; d++) {
		o.n[d] = n, o.h[d] = M_PI / n, o.lo[d] = M_PI / 2;
		o.bc[d] = d == 1 && dim == 3 ? MV_BC_PERIODIC : MV_BC_FREESLIP;
	}
	if (mv_fluid_init(&fl, &o, &e))
		return NAN;
	/* plane (x, z) in 3D with y periodic, (x, y) in 2D */
	mv_flow_taylor_green(&fl.g, 0, dim == 3 ? 2 : 1, 1, 1, 0.05, 0, fl.u);
	for (s = 0; s < lround(1.6 / dt) && !mv_fluid_step(&fl, &e); s++)
		;
	if (s == lround(1.6 / dt))
		err = mv_flow_taylor_green_error(&fl.g, 0, dim == 3 ? 2 : 1, 1, 1, 0.05, 1.6, fl.u);
	mv_fluid_free(&fl);
	return err;
}

static void
freeslip_order(int dim, const char *name)
{
	double e1 = freeslip_tg(dim, 16, 0.1), e2 = freeslip_tg(dim, 32, 0.05);

	CHECK(e1 / e2 > 3.4 && e2 < 2e-3, "%s: free-slip box TG error %.3g (16) -> %.3g (32), ratio %.2f",
	      name, e1, e2, e1 / e2);
}

/* The straightener on a uniform flow (1, 0, 3) in a periodic box, slab
 * centred on a z face plane: w = wbar feels nothing; u faces sit h/2 off
 * the centre in two planes of weight 1/2, so one step with eta = rho/(4 dt)
 * lowers mean u by exactly 1/(4 nz); the mean survives projection. */
static void
straightener(void)
{
	mv_fluid fl;
	mv_err e;
	double mu = 0, mw = 0;
	long q;
	int nz = 8;

	if (make(&fl, 3, nz, periodic, 1, 0.01, 0.01, 1, MV_VISC_IMPLICIT))
		return;
	for (q = 0; q < fl.g.u[0].size; q++)
		fl.u[0][q] = 1, fl.u[2][q] = 3;
	mv_fluid_straightener(&fl, 2, 0.5, fl.rho / (4 * fl.dt), NAN);
	if (mv_fluid_step(&fl, &e))
		return;
	for (q = 0; q < fl.g.u[0].size; q++)
		mu += fl.u[0][q] / fl.g.u[0].size, mw += fl.u[2][q] / fl.g.u[2].size;
	CHECK(fabs(mu - (1 - 0.25 / nz)) < 1e-14 && fabs(mw - 3) < 1e-14,
	      "straightener: mean u %.17g (want 1 - 1/(4 nz) = %.17g), mean w %.17g (want 3)", mu,
	      1 - 0.25 / nz, mw);
	mv_fluid_free(&fl);
}

int
main(void)
{
	double div;
	mv_err e;

	if (mv_fft_setup(1, 0, &e))   /* single-threaded: the machine is shared */
		CHECK(0, "fft setup: %s", e.msg);
	cn_decay(2, 0, 1, "2D TG");
	cn_decay(3, 0, 1, "3D TG xy");
	cn_decay(3, 1, 2, "3D TG yz");
	cn_decay(3, 2, 0, "3D TG zx");
	tg_order(2, 0, 1, 16, MV_VISC_IMPLICIT, "2D TG implicit");
	tg_order(2, 0, 1, 16, MV_VISC_EXPLICIT, "2D TG explicit viscosity");
	tg_order(3, 1, 2, 16, MV_VISC_IMPLICIT, "3D TG yz");
	tg_time_order();
	CHECK(tg_run(2, 0, 1, 16, 0.1, 0.5, 1, MV_VISC_IMPLICIT, &div) > 0 && div < 1e-12,
	      "2D TG: div stays at round-off (%.2g)", div);
	freeslip_order(2, "2D");
	freeslip_order(3, "3D x-z walls, y periodic");
	duct_startup();
	{
		static const int wall_x[3] = {MV_BC_NOSLIP, MV_BC_PERIODIC, MV_BC_PERIODIC};
		static const int box[3] = {MV_BC_NOSLIP, MV_BC_NOSLIP, MV_BC_PERIODIC};
		threads_agree(MV_VISC_IMPLICIT, wall_x, "implicit, wall in x");
		threads_agree(MV_VISC_EXPLICIT, wall_x, "explicit, wall in x");
		threads_agree(MV_VISC_EXPLICIT, box, "explicit, walls in x, y");
		threads_agree(MV_VISC_EXPLICIT, periodic, "explicit, periodic");
		force_skip_exact(MV_VISC_EXPLICIT, "explicit");
		force_skip_exact(MV_VISC_IMPLICIT, "implicit");
		bands_exact(3, MV_VISC_EXPLICIT, 1, box, "3D explicit, walls x, y");
		bands_exact(3, MV_VISC_IMPLICIT, 1, periodic, "3D implicit, periodic");
		bands_exact(3, MV_VISC_EXPLICIT, 0, wall_x, "3D Stokes explicit, wall x");
		bands_exact(2, MV_VISC_EXPLICIT, 1, box, "2D explicit, walls");
		bands_exact(2, MV_VISC_IMPLICIT, 1, periodic, "2D implicit, periodic");
		reference_exact(3, MV_VISC_EXPLICIT, 1, box, "3D explicit, walls x, y");
		reference_exact(3, MV_VISC_IMPLICIT, 1, periodic, "3D implicit, periodic");
		reference_exact(3, MV_VISC_EXPLICIT, 0, wall_x, "3D Stokes explicit, wall x");
		reference_exact(3, MV_VISC_IMPLICIT, 0, box, "3D Stokes implicit, walls x, y");
		reference_exact(2, MV_VISC_EXPLICIT, 1, box, "2D explicit, walls");
		reference_exact(2, MV_VISC_IMPLICIT, 1, periodic, "2D implicit, periodic");
	}
	straightener();
	box_walls();
	noslip_convergence();
	mv_fft_cleanup();
	return t_done();
}
