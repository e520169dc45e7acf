/* test_dfib: the divergence-free interpolation and spreading (dfib.h) on
 * 2D periodic grids with unequal h_x, h_y: adjointness <S F, u>_h =
 * <F, J u> to round-off for every kernel; S F discretely divergence-free;
 * a divergence-free u rebuilt from its streamfunction; the mean flow
 * interpolated exactly; the interpolated field's divergence (central
 * differences) and the area rate of a fine polygon in a random
 * divergence-free field at the discretisation level, far below the
 * standard interpolation's in the same field; refusals (3D, walls); a
 * short one-layer membrane2d run drifting less than with the standard
 * pair. */
#include <stdlib.h>
#include <string.h>

#include "mv.h"
#include "t.h"

static uint64_t seed = 4242;

static double
rnd(void)
{
	return mv_num_uniform(&seed) - 0.5;
}

typedef struct {
	mv_grid g;
	double *u[2], *f[2], *psi, cell;
} fields;

/* A 2D periodic grid of nx x ny cells on the unit box at lo (-0.5, -0.25). */
static void
fields_init(fields *fd, int nx, int ny)
{
	int n[3] = {nx, ny, 1}, bc[3] = {MV_BC_PERIODIC, MV_BC_PERIODIC, MV_BC_PERIODIC};
	double h[3] = {1.0 / nx, 1.0 / ny, 1}, lo[3] = {-0.5, -0.25, 0};
	mv_err e;

	if (mv_grid_init(&fd->g, 2, n, h, lo, bc, &e))
		printf("grid: %s\n", e.msg);
	fd->cell = h[0] * h[1];
	for (int c = 0; c < 2; c++) {
		fd->u[c] = mv_grid_alloc(&fd->g.u[c]);
		fd->f[c] = mv_grid_alloc(&fd->g.u[c]);
	}
	fd->psi = mv_grid_alloc(&fd->g.p);
}

static void
fields_free(fields *fd)
{
	for (int c = 0; c < 2; c++)
		mv_grid_dealloc(fd->u[c]), mv_grid_dealloc(fd->f[c]);
	mv_grid_dealloc(fd->psi);
	mv_grid_free(&fd->g);
}

static long
size(const fields *fd)
{
	return (long)fd->g.n[0] * fd->g.n[1];
}

/* u = mean + R psi for a random node field psi (smooth: `modes` random
 * Fourier modes per axis; 0: white noise), scaled to |u| ~ 1 cm/s. */
static void
divfree_field(fields *fd, int modes, const double mean[2])
{
	int nx = fd->g.n[0], ny = fd->g.n[1];
	double amp[8][8][2];

	for (int a = 0; a < 8; a++)
		for (int b = 0; b < 8; b++)
			amp[a][b][0] = rnd(), amp[a][b][1] = rnd();
	for (int j = 0; j < ny; j++)
		for (int i = 0; i < nx; i++) {
			double v = 0;
			if (!modes)
				v = rnd() * fd->g.h[0];
			for (int a = 0; a < modes; a++)
				for (int b = 0; b < modes; b++)
					v += amp[a][b][0] * cos(2 * M_PI * (a * i / (double)nx + b * j / (double)ny) +
					                        6 * amp[a][b][1]) / (2 * M_PI * (1 + a + b) * modes);
			fd->psi[(long)j * nx + i] = v;
		}
	for (int c = 0; c < 2; c++)
		for (long q = 0; q < size(fd); q++)
			fd->u[c][q] = mean[c];
	mv_dfib_curl_add(&fd->g, fd->psi, fd->u);
}

static double *
points(long np)
{
	double *X = calloc(3 * (size_t)np, sizeof *X);

	for (long p = 0; p < 3 * np; p++)
		X[p] = p % 3 == 2 ? 0 : 2.5 * rnd();   /* beyond the box: wrapped */
	return X;
}

static void
adjoint_case(int kind)
{
	fields fd;
	mv_dfib df;
	mv_err e;
	long np = 50, p, q;
	double *X = points(np), *F = calloc(3 * (size_t)np, sizeof *F), *U = calloc(3 * (size_t)np, sizeof *U);
	double lhs = 0, rhs = 0, scale = 0, div = 0, fbig = 0, *d;
	int ok;

	fields_init(&fd, 24, 20);
	for (int c = 0; c < 2; c++)
		for (q = 0; q < size(&fd); q++)
			fd.u[c][q] = rnd();   /* any field, not only divergence-free ones */
	for (p = 0; p < 3 * np; p++)
		F[p] = p % 3 == 2 ? 0 : rnd();
	ok = !mv_dfib_init(&df, &fd.g, kind, &e) && !mv_dfib_prepare(&df, np, X, &e) &&
	     !mv_dfib_potential(&df, fd.u, &e) && !mv_dfib_spread(&df, F, fd.f, &e);
	CHECK(ok, "%s: set up (%s)", mv_kernel_name(kind), ok ? "" : e.msg);
	mv_dfib_interp(&df, U);
	for (int c = 0; c < 2; c++)
		for (q = 0; q < size(&fd); q++) {
			lhs += fd.cell * fd.f[c][q] * fd.u[c][q];
			fbig = fmax(fbig, fabs(fd.f[c][q]));
		}
	for (p = 0; p < np; p++)
		for (int c = 0; c < 2; c++) {
			rhs += F[3 * p + c] * U[3 * p + c];
			scale += fabs(F[3 * p + c] * U[3 * p + c]);
		}
	CHECK(fabs(lhs - rhs) <= 1e-13 * scale && scale > 0,
	      "%s: <S F, u>_h = <F, J u> to round-off (%.17g vs %.17g)", mv_kernel_name(kind), lhs, rhs);
	d = mv_grid_alloc(&fd.g.p);
	mv_grid_div(&fd.g, fd.f, d);
	for (q = 0; q < size(&fd); q++)
		div = fmax(div, fabs(d[q]));
	CHECK(div < 1e-12 * fbig / fd.g.h[0] && fbig > 0,
	      "%s: S F discretely divergence-free (|D S F| %.3g, |S F| %.3g)", mv_kernel_name(kind), div, fbig);
	mv_grid_dealloc(d);
	mv_dfib_free(&df);
	free(X), free(F), free(U);
	fields_free(&fd);
}

/* A divergence-free u is its mean plus R of its streamfunction; a uniform
 * part of u reaches the points unchanged. */
static void
decomposition_case(void)
{
	static const double mean[2] = {0.7, -1.3}, zero[2] = {0, 0};
	fields fd;
	mv_dfib df;
	mv_err e;
	long np = 40, p, q;
	double *X = points(np), *U = calloc(3 * (size_t)np, sizeof *U), *V = calloc(3 * (size_t)np, sizeof *V);
	double *u2[2], rebuilt = 0, worst = 0, still = 0;

	fields_init(&fd, 24, 20);
	divfree_field(&fd, 0, mean);
	mv_dfib_init(&df, &fd.g, MV_KERNEL_IB5, &e);
	mv_dfib_prepare(&df, np, X, &e);
	mv_dfib_potential(&df, fd.u, &e);
	mv_dfib_interp(&df, U);
	for (int c = 0; c < 2; c++) {
		u2[c] = mv_grid_alloc(&fd.g.u[c]);
		for (q = 0; q < size(&fd); q++)
			u2[c][q] = df.mean[c];
	}
	mv_dfib_curl_add(&fd.g, df.psi, u2);
	for (int c = 0; c < 2; c++)
		for (q = 0; q < size(&fd); q++)
			rebuilt = fmax(rebuilt, fabs(u2[c][q] - fd.u[c][q]));
	CHECK(rebuilt < 1e-12, "a divergence-free u = ubar + R psi, psi = (-L)^-1 C u (max error %.3g cm/s)",
	      rebuilt);
	/* the same field without its mean: U shifts by the mean exactly */
	for (int c = 0; c < 2; c++)
		for (q = 0; q < size(&fd); q++)
			u2[c][q] = fd.u[c][q] - mean[c];
	mv_dfib_potential(&df, u2, &e);
	mv_dfib_interp(&df, V);
	for (p = 0; p < np; p++)
		for (int c = 0; c < 2; c++)
			worst = fmax(worst, fabs(U[3 * p + c] - V[3 * p + c] - mean[c]));
	CHECK(worst < 1e-13, "the mean flow is interpolated exactly (max error %.3g cm/s)", worst);
	/* a uniform field alone */
	divfree_field(&fd, 1, zero);
	for (int c = 0; c < 2; c++)
		for (q = 0; q < size(&fd); q++)
			fd.u[c][q] = mean[c];
	mv_dfib_potential(&df, fd.u, &e);
	mv_dfib_interp(&df, V);
	for (p = 0; p < np; p++)
		for (int c = 0; c < 2; c++)
			still = fmax(still, fabs(V[3 * p + c] - mean[c]));
	CHECK(still < 1e-14, "a uniform u is interpolated exactly (max error %.3g cm/s)", still);
	for (int c = 0; c < 2; c++)
		mv_grid_dealloc(u2[c]);
	mv_dfib_free(&df);
	free(X), free(U), free(V);
	fields_free(&fd);
}

/* The interpolated velocity at np points X by the divergence-free pair
 * (dfib) or the standard one. */
static void
interpolate(fields *fd, int divfree, long np, const double *X, double *U)
{
	mv_err e;

	if (divfree) {
		mv_dfib df;
		mv_dfib_init(&df, &fd->g, MV_KERNEL_IB5, &e);
		mv_dfib_prepare(&df, np, X, &e);
		mv_dfib_potential(&df, fd->u, &e);
		mv_dfib_interp(&df, U);
		mv_dfib_free(&df);
	} else {
		mv_interact it;
		mv_interact_init(&it, &fd->g, MV_KERNEL_IB5, &e);
		mv_interact_prepare(&it, np, X, &e);
		mv_interact_interp(&it, fd->u, U);
		mv_interact_free(&it);
	}
}

/* div U at random points by central differences of step eps (cm),
 * relative to max |U| / h. */
static double
field_divergence(fields *fd, int divfree)
{
	const long m = 30;
	const double eps = 1e-4 * fd->g.h[0];
	double *X = calloc(12 * (size_t)m, sizeof *X), *U = calloc(12 * (size_t)m, sizeof *U);
	double worst = 0, umax = 0;

	for (long k = 0; k < m; k++) {
		double x = rnd(), y = rnd() / 2;
		for (int s = 0; s < 4; s++) {   /* x + eps, x - eps, y + eps, y - eps */
			X[3 * (4 * k + s)] = x + (s == 0 ? eps : s == 1 ? -eps : 0);
			X[3 * (4 * k + s) + 1] = y + (s == 2 ? eps : s == 3 ? -eps : 0);
		}
	}
	interpolate(fd, divfree, 4 * m, X, U);
	for (long k = 0; k < m; k++) {
		const double *v = U + 12 * k;
		worst = fmax(worst, fabs((v[0] - v[3]) / (2 * eps) + (v[7] - v[10]) / (2 * eps)));
		umax = fmax(umax, fabs(v[0]) + fabs(v[1]));
	}
	free(X), free(U);
	return worst / (umax / fd->g.h[0]);
}

/* d/dt of the shoelace area of a circle of np points moving with the
 * interpolated velocity: 1/2 sum U_i x (X_(i+1) - X_(i-1)), relative to
 * the flux scale max|U| times the perimeter. */
static double
area_rate(fields *fd, int divfree, long np)
{
	double *X = calloc(3 * (size_t)np, sizeof *X), *U = calloc(3 * (size_t)np, sizeof *U);
	double rate = 0, umax = 0, R = 0.3, perimeter = 2 * M_PI * R;

	for (long i = 0; i < np; i++) {
		X[3 * i] = 0.03 + R * cos(2 * M_PI * i / np);
		X[3 * i + 1] = 0.01 + R * sin(2 * M_PI * i / np);
	}
	interpolate(fd, divfree, np, X, U);
	for (long i = 0; i < np; i++) {
		const double *a = X + 3 * ((i + np - 1) % np), *b = X + 3 * ((i + 1) % np), *v = U + 3 * i;
		rate += 0.5 * (v[0] * (b[1] - a[1]) - v[1] * (b[0] - a[0]));
		umax = fmax(umax, hypot(v[0], v[1]));
	}
	free(X), free(U);
	return fabs(rate) / (umax * perimeter);
}

static void
divergence_case(void)
{
	static const double mean[2] = {0.2, 0.1};
	fields fd;
	double dfree, dstd, r1, r4, s1, s4;

	fields_init(&fd, 32, 32);
	divfree_field(&fd, 0, mean);   /* white-noise streamfunction: the roughest field */
	dfree = field_divergence(&fd, 1), dstd = field_divergence(&fd, 0);
	CHECK(dfree < 1e-6 && dstd > 1e-2, "interpolated field's divergence, central differences: "
	      "divfree %.2g, standard %.2g (of max|U|/h)", dfree, dstd);
	r1 = area_rate(&fd, 1, 400), r4 = area_rate(&fd, 1, 1600);
	s1 = area_rate(&fd, 0, 400), s4 = area_rate(&fd, 0, 1600);
	CHECK(r1 < 1e-3 * s1 && r4 < 1e-3 * s4, "polygon area rate in a divergence-free field: "
	      "divfree %.2g, %.2g against standard %.2g, %.2g (400, 1600 points)", r1, r4, s1, s4);
	CHECK(r4 < r1 / 8 && s4 > s1 / 2, "the divfree rate is the polygon's error (x %.3g for 4x "
	      "the points), the standard one a true divergence (x %.3g)", r4 / r1, s4 / s1);
	fields_free(&fd);
}

static void
refusal_case(void)
{
	int n[3] = {8, 8, 8}, wall[3] = {MV_BC_PERIODIC, MV_BC_NOSLIP, MV_BC_PERIODIC};
	int per[3] = {MV_BC_PERIODIC, MV_BC_PERIODIC, MV_BC_PERIODIC};
	double h[3] = {0.125, 0.125, 0.125}, lo[3] = {0, 0, 0};
	mv_grid g;
	mv_dfib df;
	mv_err e;

	mv_grid_init(&g, 3, n, h, lo, per, &e);
	CHECK(mv_dfib_init(&df, &g, MV_KERNEL_IB5, &e) == 1 && strstr(e.msg, "2D only"),
	      "3D refused (%s)", e.msg);
	mv_dfib_free(&df);
	mv_grid_free(&g);
	mv_grid_init(&g, 2, n, h, lo, wall, &e);
	CHECK(mv_dfib_init(&df, &g, MV_KERNEL_IB5, &e) == 1 && strstr(e.msg, "axis y has walls"),
	      "walls refused (%s)", e.msg);
	mv_dfib_free(&df);
	n[0] = 5;
	mv_grid_free(&g);
	mv_grid_init(&g, 2, n, h, lo, per, &e);
	CHECK(mv_dfib_init(&df, &g, MV_KERNEL_IB6, &e) == 1 && strstr(e.msg, "needs 6"),
	      "a grid narrower than the kernel refused (%s)", e.msg);
	mv_dfib_free(&df);
	mv_grid_free(&g);
}

/* |a(t) - a(0)| / a(0) of membrane2d, one layer, 32^2, after nsteps. */
static double
membrane_drift(const char *interpolation, int nsteps)
{
	char set[64];
	mv_scene sc;
	mv_ibsim s;
	mv_err e;
	double a0;
	int ok;

	snprintf(set, sizeof set, "interpolation=%s", interpolation);
	ok = !mv_scene_load(&sc, "membrane2d", &e) && !mv_scene_set(&sc, "n=32,32", &e) &&
	     !mv_scene_set(&sc, "stiffness=5e5", &e) && !mv_scene_set(&sc, "dt=4e-5", &e) &&
	     !mv_scene_set(&sc, set, &e) && !mv_ibsim_init(&s, &sc, &e);
	CHECK(ok, "membrane2d %s: set up (%s)", interpolation, ok ? "" : e.msg);
	if (!ok)
		return NAN;
	a0 = mv_ib_area(s.ib, 0, 1, 1);
	for (int i = 0; i < nsteps && ok; i++)
		ok = !mv_ibsim_step(&s, &e);
	CHECK(ok, "membrane2d %s: %d steps (%s)", interpolation, nsteps, ok ? "" : e.msg);
	a0 = fabs(mv_ib_area(s.ib, 0, 1, 1) - a0) / a0;
	mv_ibsim_free(&s);
	return a0;
}

static void
membrane_case(void)
{
	double std = membrane_drift("standard", 150), df = membrane_drift("divfree", 150);

	CHECK(df < std / 20, "membrane2d 32^2, one layer, 6 ms: area drift divfree %.3g, standard %.3g",
	      df, std);
}

int
main(void)
{
	for (int k = 0; k < MV_NKERNELS; k++)
		adjoint_case(k);
	decomposition_case();
	divergence_case();
	refusal_case();
	membrane_case();
	return t_done();
}
