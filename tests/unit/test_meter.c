/* test_meter: the flow meter on the valve ring (mv-fluid(7) section 6).
 * Trilinear interpolation reproduces linear fields on every staggering
 * (across the periodic seam too), vanishes on a no-slip wall and mirrors
 * evenly at a free-slip one; a uniform flow through a still polygon (a
 * tilted, non-planar, non-convex star and a circle) gives w . A to
 * round-off and flips sign with the polygon's order; the motion
 * correction cancels a rigid translation, gives -V . A for a ring moving
 * through fluid at rest and is exact for perimeter velocities linear in
 * position; a Poiseuille profile converges at second order; bad input is
 * refused.  Also prints the cost of one call on the paper's grid. */
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mv.h"
#include "t.h"

static uint64_t seed = 2718281;

static double
rnd(void)
{
	return mv_num_uniform(&seed);
}

typedef struct {
	mv_grid g;
	double *u[3];
} field;

/* A grid of n cells from lo with spacings h, velocity arrays zeroed. */
static void
field_init(field *f, int dim, const int *n, const double *h, const double *lo, const int *bc)
{
	mv_err e;

	if (mv_grid_init(&f->g, dim, n, h, lo, bc, &e))
		printf("grid: %s\n", e.msg);
	for (int c = 0; c < 3; c++)
		f->u[c] = c < dim ? mv_grid_alloc(&f->g.u[c]) : NULL;
}

static void
field_free(field *f)
{
	for (int c = 0; c < f->g.dim; c++)
		mv_fft_free(f->u[c]);
	mv_grid_free(&f->g);
}

/* The paper's box [-3, 3]^2 x [-9, 3]: no-slip walls in x and y, periodic
 * in z, nx x nx x 2 nx cells. */
static void
paper_box(field *f, int nx)
{
	int n[3] = {nx, nx, 2 * nx}, bc[3] = {MV_BC_NOSLIP, MV_BC_NOSLIP, MV_BC_PERIODIC};
	double h[3] = {6.0 / nx, 6.0 / nx, 6.0 / nx}, lo[3] = {-3, -3, -9};

	field_init(f, 3, n, h, lo, bc);
}

/* Coordinates of stored point q of component c; along periodic axes the
 * image nearest ref (so a linear field is seen unbroken from ref). */
static void
node_at(const mv_grid *g, int c, long q, const double *ref, double *x)
{
	const mv_stag *s = &g->u[c];
	int ijk[3] = {(int)(q % s->m[0]), (int)(q / s->st[1] % s->m[1]), (int)(q / s->st[2])};

	for (int d = 0; d < 3; d++) {
		x[d] = d < g->dim ? mv_grid_coord(g, s, d, ijk[d]) : 0;
		if (d < g->dim && g->bc[d] == MV_BC_PERIODIC) {
			double L = g->n[d] * g->h[d];
			x[d] += L * round((ref[d] - x[d]) / L);
		}
	}
}

static double
linear(const double *a, const double *x)
{
	return a[0] + a[1] * x[0] + a[2] * x[1] + a[3] * x[2];
}

/* Worst |interpolant - f| / scale over points X[np] of every component,
 * f linear (coefficients per component), refilled per point so the
 * periodic images are the ones nearest it. */
static double
linear_error(field *f, long np, const double *X)
{
	const mv_grid *g = &f->g;
	double a[3][4], worst = 0, x[3];
	int c, d;

	for (c = 0; c < g->dim; c++)
		for (d = 0; d < 4; d++)
			a[c][d] = 4 * rnd() - 2;
	for (long p = 0; p < np; p++)
		for (c = 0; c < g->dim; c++) {
			for (long q = 0; q < g->u[c].size; q++) {
				node_at(g, c, q, X + 3 * p, x);
				f->u[c][q] = linear(a[c], x);
			}
			double got = mv_meter_trilinear(g, c, f->u[c], X + 3 * p);
			double scale = fabs(a[c][0]) + fabs(a[c][1] * X[3 * p]) + fabs(a[c][2] * X[3 * p + 1]) +
			               fabs(a[c][3] * X[3 * p + 2]);
			worst = fmax(worst, fabs(got - linear(a[c], X + 3 * p)) / scale);
		}
	return worst;
}

/* Random points at least one cell inside the walls, anywhere (also
 * outside the box) along periodic axes; then points on and near the
 * periodic seams. */
static long
interior_points(const mv_grid *g, double *X, long nrand)
{
	long np = 0;
	int d;

	for (long p = 0; p < nrand; p++, np++)
		for (d = 0; d < 3; d++) {
			double lo = g->lo[d], L = g->n[d] * g->h[d], h = g->h[d];
			X[3 * np + d] = d >= g->dim ? 0
			                : g->bc[d] == MV_BC_PERIODIC ? lo - L / 2 + 2 * L * rnd()
			                                             : lo + h + rnd() * (L - 2 * h);
		}
	for (d = 0; d < g->dim; d++) {
		double lo = g->lo[d], L = g->n[d] * g->h[d], h = g->h[d];
		double at[6] = {lo, lo + L, lo - 0.1 * h, lo + 0.3 * h, lo + L - 0.7 * h, lo + L + 0.4 * h};
		if (g->bc[d] != MV_BC_PERIODIC)
			continue;
		for (int k = 0; k < 6; k++, np++) {
			for (int e = 0; e < 3; e++)
				X[3 * np + e] = X[3 * k + e];   /* a random point, moved to the seam */
			X[3 * np + d] = at[k];
		}
	}
	return np;
}

static void
test_linear(void)
{
	double X[3 * 80];
	field f;
	long np;

	{   /* 3D: no-slip x, free-slip y, periodic z; unequal spacings */
		int n[3] = {8, 10, 12}, bc[3] = {MV_BC_NOSLIP, MV_BC_FREESLIP, MV_BC_PERIODIC};
		double h[3] = {0.75, 0.6, 1.0}, lo[3] = {-3, -3, -9};
		field_init(&f, 3, n, h, lo, bc);
		np = interior_points(&f.g, X, 50);
		double err = linear_error(&f, np, X);
		CHECK(err < 1e-14, "3D linear field reproduced on all 3 staggerings at %ld points "
		      "(6 on the z seam): worst rel. error %.2g", np, err);
		field_free(&f);
	}
	{   /* 3D, all periodic: the seam along every axis */
		int n[3] = {6, 5, 7}, bc[3] = {MV_BC_PERIODIC, MV_BC_PERIODIC, MV_BC_PERIODIC};
		double h[3] = {0.5, 0.7, 0.3}, lo[3] = {-1.5, 0.25, -2};
		field_init(&f, 3, n, h, lo, bc);
		np = interior_points(&f.g, X, 40);
		double err = linear_error(&f, np, X);
		CHECK(err < 1e-14, "3D periodic: linear field reproduced at %ld points (18 on seams): "
		      "worst rel. error %.2g", np, err);
		field_free(&f);
	}
	{   /* 2D: periodic x, no-slip y (bilinear) */
		int n[3] = {9, 7, 1}, bc[3] = {MV_BC_PERIODIC, MV_BC_NOSLIP, 0};
		double h[3] = {0.4, 0.55, 1}, lo[3] = {-1, -2, 0};
		field_init(&f, 2, n, h, lo, bc);
		np = interior_points(&f.g, X, 40);
		double err = linear_error(&f, np, X);
		CHECK(err < 1e-14, "2D linear field reproduced on both staggerings at %ld points: "
		      "worst rel. error %.2g", np, err);
		field_free(&f);
	}
}

/* Random values everywhere; on the no-slip walls every component is 0;
 * at a free-slip wall the tangential components equal their values half
 * a cell inside (even ghosts). */
static void
test_walls(void)
{
	int n[3] = {8, 8, 16}, bc[3] = {MV_BC_NOSLIP, MV_BC_FREESLIP, MV_BC_PERIODIC}, c, k;
	double h[3] = {0.75, 0.75, 0.75}, lo[3] = {-3, -3, -9}, worst = 0, mirror = 0, size = 0;
	field f;

	field_init(&f, 3, n, h, lo, bc);
	for (c = 0; c < 3; c++)
		for (long q = 0; q < f.g.u[c].size; q++)
			f.u[c][q] = rnd() - 0.5;
	for (k = 0; k < 40; k++) {
		double x[3] = {-3 + 6 * rnd(), -3 + 6 * rnd(), -9 + 12 * rnd()}, in[3];
		x[0] = k % 2 ? 3 : -3;   /* on a no-slip wall */
		for (c = 0; c < 3; c++) {
			double v = mv_meter_trilinear(&f.g, c, f.u[c], x);
			worst = fmax(worst, fabs(v));
		}
		x[1] = k % 2 ? 3 : -3;   /* on a free-slip wall too; then half a cell inside it */
		x[0] = -2.6 + 5.2 * rnd();
		memcpy(in, x, sizeof in);
		in[1] += k % 2 ? -0.375 : 0.375;
		for (c = 0; c < 3; c += 2) {
			double v = mv_meter_trilinear(&f.g, c, f.u[c], x);
			double w = mv_meter_trilinear(&f.g, c, f.u[c], in);
			mirror = fmax(mirror, fabs(v - w)), size = fmax(size, fabs(w));
		}
		worst = fmax(worst, fabs(mv_meter_trilinear(&f.g, 1, f.u[1], x)));
	}
	CHECK(worst == 0, "no-slip wall: all 3 components 0 at 40 points on x = +-3 "
	      "(and v on free-slip y = +-3): worst |u| %.2g", worst);
	{
		double beyond[3] = {-3.4, 0.3, 1.1}, v = mv_meter_trilinear(&f.g, 2, f.u[2], beyond);
		double nan[3] = {0.2, NAN, 0.1}, vn = mv_meter_trilinear(&f.g, 0, f.u[0], nan);
		CHECK(v == 0 && isnan(vn), "a point beyond a no-slip wall takes its value (%g); a NaN "
		      "coordinate gives NaN (%g)", v, vn);
	}
	CHECK(mirror <= 1e-15 && size > 0.05, "free-slip wall: u, w equal their values half a cell "
	      "inside (even ghosts): worst difference %.2g (values up to %.2g)", mirror, size);
	field_free(&f);
}

/* Rings: n points at radius r(t) = r0 + dr cos(lobes t) + sk cos(2 t + 0.7)
 * (sk: no rotational symmetry to cancel errors), height dz sin(3 t) above
 * the plane, the plane tilted by rotations ax about x and
 * ay about y, centred at c. */
typedef struct {
	double r0, dr, dz, ax, ay, c[3];
	int lobes;
	double sk;
} ring_shape;

static void
ring(const ring_shape *s, long n, double *P)
{
	for (long m = 0; m < n; m++) {
		double t = 2 * M_PI * m / n, r = s->r0 + s->dr * cos(s->lobes * t) + s->sk * cos(2 * t + 0.7);
		double x = r * cos(t), y = r * sin(t), z = s->dz * sin(3 * t);
		double y1 = cos(s->ax) * y - sin(s->ax) * z, z1 = sin(s->ax) * y + cos(s->ax) * z;
		double x2 = cos(s->ay) * x + sin(s->ay) * z1, z2 = -sin(s->ay) * x + cos(s->ay) * z1;
		P[3 * m] = s->c[0] + x2, P[3 * m + 1] = s->c[1] + y1, P[3 * m + 2] = s->c[2] + z2;
	}
}

static void
reverse(long n, const double *P, double *R)
{
	for (long m = 0; m < n; m++)
		memcpy(R + 3 * m, P + 3 * (n - 1 - m), 3 * sizeof *R);
}

/* The polygon's vector area 1/2 sum P_m x P_m+1 (about the origin). */
static void
vector_area(long n, const double *P, double *A)
{
	A[0] = A[1] = A[2] = 0;
	for (long m = 0; m < n; m++) {
		const double *a = P + 3 * m, *b = P + 3 * ((m + 1) % n);
		A[0] += 0.5 * (a[1] * b[2] - a[2] * b[1]);
		A[1] += 0.5 * (a[2] * b[0] - a[0] * b[2]);
		A[2] += 0.5 * (a[0] * b[1] - a[1] * b[0]);
	}
}

static double
dot3(const double *a, const double *b)
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static double
norm3(const double *a)
{
	return sqrt(dot3(a, a));
}

static void
set_uniform(field *f, const double *w)
{
	for (int c = 0; c < f->g.dim; c++)
		for (long q = 0; q < f->g.u[c].size; q++)
			f->u[c][q] = w[c];
}

static double
meter(const field *f, long n, const double *P, const double *UP, double *A)
{
	mv_err e;
	double q = NAN;

	if (mv_meter_flux(&f->g, f->u, n, P, UP, &q, A, &e))
		printf("meter: %s\n", e.msg);
	return q;
}

static const ring_shape star = {1.6, 0.5, 0.3, 0.4, 0.25, {0.1, -0.2, -2.5}, 5, 0.25};
static const ring_shape flat_star = {1.6, 0.5, 0, 0.4, 0.25, {0.1, -0.2, -2.5}, 5, 0.25};

/* Uniform w through a still polygon: Q = w . A; reversed: -Q. */
static void
uniform_case(field *f, long n, const double *P, const char *what, int ccw)
{
	double w[3] = {0.3, -0.7, 1.9}, A[3], got[3], R[3 * 512], q, qr;
	char name[200];

	if (f->g.dim == 2)
		w[2] = 0;
	set_uniform(f, w);
	vector_area(n, P, A);
	q = meter(f, n, P, NULL, got);
	double tol = 1e-13 * norm3(w) * norm3(A);
	double aerr = fmax(fabs(got[0] - A[0]), fmax(fabs(got[1] - A[1]), fabs(got[2] - A[2])));
	snprintf(name, sizeof name, "%s, uniform w: Q = w . A (rel. error %.2g)", what,
	         fabs(q - dot3(w, A)) / (norm3(w) * norm3(A)));
	CHECK_NEAR(q, dot3(w, A), tol, name);
	CHECK(aerr <= 1e-14 * norm3(A), "%s: patch areas sum to the polygon's vector area "
	      "(%.6g, %.6g, %.6g), worst error %.2g", what, A[0], A[1], A[2], aerr);
	if (ccw)
		CHECK(got[2] > 0 && got[0] == 0 && got[1] == 0,
		      "%s: counter-clockwise from +z gives a +z normal (area %.6g)", what, got[2]);
	reverse(n, P, R);
	qr = meter(f, n, R, NULL, NULL);
	snprintf(name, sizeof name, "%s reversed: Q flips sign (%.17g vs %.17g)", what, qr, q);
	CHECK(fabs(qr + q) <= tol && fabs(q) > 1, "%s", name);
}

static void
test_uniform(void)
{
	ring_shape circle = {1.5, 0, 0, 0, 0, {0.3, -0.2, 0}, 0, 0};
	double P[3 * 128];
	field f;

	paper_box(&f, 32);
	ring(&star, 100, P);
	uniform_case(&f, 100, P, "tilted non-planar 5-point star, 100 points", 0);
	ring(&circle, 128, P);
	uniform_case(&f, 128, P, "circle r = 1.5 in z = 0, 128 points", 1);
	field_free(&f);
	{   /* 2D: the flow invariant along z, no z component */
		int n[3] = {24, 20, 1}, bc[3] = {MV_BC_PERIODIC, MV_BC_NOSLIP, 0};
		double h[3] = {0.25, 0.3, 1}, lo[3] = {-3, -3, 0};
		field_init(&f, 2, n, h, lo, bc);
		ring(&star, 100, P);
		uniform_case(&f, 100, P, "2D, tilted star (x, y area only)", 0);
		field_free(&f);
	}
}

/* The motion correction. */
static void
test_motion(void)
{
	double P[3 * 100], UP[3 * 100], A[3], V[3], U0[3] = {0.4, -1.1, 0.8}, q, want;
	double G[3][3] = {{0.3, -1.2, 0.5}, {0.9, 0.2, -0.7}, {-0.4, 1.3, 0.6}};
	long n = 100, m;
	field f;
	int d;

	paper_box(&f, 32);
	ring(&star, n, P);
	vector_area(n, P, A);
	double sa = norm3(A);
	double w[3] = {-0.8, 1.7, 2.3};
	for (m = 0; m < n; m++)
		memcpy(UP + 3 * m, w, sizeof w);
	set_uniform(&f, w);
	q = meter(&f, n, P, UP, NULL);
	CHECK(fabs(q) <= 1e-13 * norm3(w) * sa && dot3(w, A) > 1,
	      "star translating with the uniform fluid: Q = %.3g (w . A = %.6g)", q, dot3(w, A));

	set_uniform(&f, (double[3]){0, 0, 0});
	for (d = 0; d < 3; d++)
		V[d] = 2.5 * A[d] / sa;
	for (m = 0; m < n; m++)
		memcpy(UP + 3 * m, V, sizeof V);
	q = meter(&f, n, P, UP, NULL);
	CHECK_NEAR(q, -dot3(V, A), 1e-13 * 2.5 * sa, "star moving along its normal at 2.5 cm/s "
	           "through fluid at rest: Q = -V . A");

	ring(&flat_star, n, P);
	vector_area(n, P, A);
	sa = norm3(A);
	double t[3] = {1, 0.5, 0};   /* into the ring's plane: minus its normal part */
	double tn = dot3(t, A) / (sa * sa);
	for (d = 0; d < 3; d++)
		V[d] = 3 * (t[d] - tn * A[d]);
	for (m = 0; m < n; m++)
		memcpy(UP + 3 * m, V, sizeof V);
	q = meter(&f, n, P, UP, NULL);
	CHECK(fabs(q) <= 1e-13 * norm3(V) * sa, "planar star moving in its own plane at %.3g cm/s "
	      "through fluid at rest: Q = %.3g", norm3(V), q);

	/* U_m = G P_m + U0: the swept flux is the exact integral of that field
	 * over the planar polygon (triangles from P_0, centroid rule). */
	want = 0;
	for (m = 0; m < n; m++)
		for (d = 0; d < 3; d++)
			UP[3 * m + d] = U0[d] + dot3(G[d], P + 3 * m);
	for (m = 1; m + 1 < n; m++) {
		const double *a = P, *b = P + 3 * m, *c = P + 3 * m + 3;
		double tri[3], ctr[3], ab[3], ac[3];
		for (d = 0; d < 3; d++)
			ab[d] = b[d] - a[d], ac[d] = c[d] - a[d], ctr[d] = (a[d] + b[d] + c[d]) / 3;
		tri[0] = 0.5 * (ab[1] * ac[2] - ab[2] * ac[1]);
		tri[1] = 0.5 * (ab[2] * ac[0] - ab[0] * ac[2]);
		tri[2] = 0.5 * (ab[0] * ac[1] - ab[1] * ac[0]);
		for (d = 0; d < 3; d++)
			want -= (U0[d] + dot3(G[d], ctr)) * tri[d];
	}
	q = meter(&f, n, P, UP, NULL);
	CHECK_NEAR(q, want, 1e-13 * 5 * sa, "planar star, perimeter velocity linear in position, "
	           "fluid at rest: Q = -integral of U . dA");
	field_free(&f);
}

/* Poiseuille w = w0 (1 - r^2 / R^2) about (xp, yp) through a 128-gon of
 * radius a centred at c in the plane z = c_z: relative error of the meter
 * against the exact integral over the polygon (triangles from c, edge
 * midpoint rule: exact for quadratics), on n x n x 4 cells of [-2, 2]^2. */
static const double w0 = 30, R = 2, xp = 0.05, yp = 0.02;

static double
poiseuille(const double *x)
{
	double dx = x[0] - xp, dy = x[1] - yp;

	return w0 * (1 - (dx * dx + dy * dy) / (R * R));
}

static double
poiseuille_exact(long n, const double *P, const double *c)
{
	double sum = 0;

	for (long m = 0; m < n; m++) {
		const double *a = P + 3 * m, *b = P + 3 * ((m + 1) % n);
		double mab[3], mbc[3], mca[3];
		for (int d = 0; d < 3; d++)
			mab[d] = (a[d] + b[d]) / 2, mbc[d] = (b[d] + c[d]) / 2, mca[d] = (c[d] + a[d]) / 2;
		double tri = 0.5 * ((a[0] - c[0]) * (b[1] - c[1]) - (a[1] - c[1]) * (b[0] - c[0]));
		sum += tri * (poiseuille(mab) + poiseuille(mbc) + poiseuille(mca)) / 3;
	}
	return sum;
}

static double
poiseuille_error(int nx, int *nweb)
{
	ring_shape s = {1.49, 0, 0, 0, 0, {0.137, -0.081, 0.03}, 0, 0};
	int n[3] = {nx, nx, 4}, bc[3] = {MV_BC_NOSLIP, MV_BC_NOSLIP, MV_BC_PERIODIC};
	double hh = 4.0 / nx, h[3] = {hh, hh, hh}, lo[3] = {-2, -2, -2 * hh}, P[3 * 128], x[3];
	field f;

	field_init(&f, 3, n, h, lo, bc);
	for (long q = 0; q < f.g.u[2].size; q++) {
		node_at(&f.g, 2, q, lo, x);
		f.u[2][q] = poiseuille(x);
	}
	for (long q = 0; q < f.g.u[0].size; q++)   /* in-plane flow passes no flux */
		f.u[0][q] = rnd() - 0.5;
	ring(&s, 128, P);
	double q = meter(&f, 128, P, NULL, NULL), want = poiseuille_exact(128, P, s.c);
	*nweb = 2 * (int)ceil(1.49 / hh);
	field_free(&f);
	return fabs(q - want) / want;
}

static void
test_poiseuille(void)
{
	int nx[3] = {16, 32, 64}, nweb[3];
	double err[3];

	for (int k = 0; k < 3; k++)
		err[k] = poiseuille_error(nx[k], &nweb[k]);
	double o1 = log2(err[0] / err[1]), o2 = log2(err[1] / err[2]);
	CHECK(o1 > 1.8 && o2 > 1.8, "Poiseuille through a circle: rel. errors %.3g, %.3g, %.3g on "
	      "%d, %d, %d cells (n_web %d, %d, %d): orders %.3f, %.3f", err[0], err[1], err[2], nx[0],
	      nx[1], nx[2], nweb[0], nweb[1], nweb[2], o1, o2);
}

static void
test_bad(void)
{
	double P[3 * 20], UP[3 * 20] = {0}, q = 0;
	ring_shape s = {1, 0, 0, 0, 0, {0, 0, 0}, 0, 0};
	mv_err e;
	field f;
	int rc;

	paper_box(&f, 16);
	ring(&s, 20, P);
	e.msg[0] = 0;
	rc = mv_meter_flux(&f.g, f.u, 2, P, NULL, &q, NULL, &e);
	CHECK(rc == 1 && strstr(e.msg, "2 perimeter points"), "2 points refused: %s", e.msg);
	P[3 * 7 + 1] = NAN;
	e.msg[0] = 0;
	rc = mv_meter_flux(&f.g, f.u, 20, P, NULL, &q, NULL, &e);
	CHECK(rc == 1 && strstr(e.msg, "point 7: coordinate y is not finite"),
	      "NaN coordinate refused: %s", e.msg);
	ring(&s, 20, P);
	UP[3 * 4 + 2] = INFINITY;
	e.msg[0] = 0;
	rc = mv_meter_flux(&f.g, f.u, 20, P, UP, &q, NULL, &e);
	CHECK(rc == 1 && strstr(e.msg, "point 4: velocity z is not finite"),
	      "infinite perimeter velocity refused: %s", e.msg);
	P[3 * 3] = 3.5;
	e.msg[0] = 0;
	rc = mv_meter_flux(&f.g, f.u, 20, P, NULL, &q, NULL, &e);
	CHECK(rc == 1 && strstr(e.msg, "outside the walls at x"), "point beyond a wall refused: %s",
	      e.msg);
	field_free(&f);
}

/* Rough cost of one call: 128 points, radius 2.5 cm, 32 x 32 x 64 cells
 * over the paper's box (no assertion: machines differ). */
static void
cost(void)
{
	ring_shape s = {2.5, 0.2, 0.2, 0.1, 0.05, {0, 0, -1}, 3, 0};
	double P[3 * 128], UP[3 * 128], sink;
	struct timespec t0, t1;
	int reps = 500;
	field f;

	paper_box(&f, 32);
	for (int c = 0; c < 3; c++)
		for (long k = 0; k < f.g.u[c].size; k++)
			f.u[c][k] = rnd() - 0.5;
	ring(&s, 128, P);
	for (int k = 0; k < 3 * 128; k++)
		UP[k] = rnd() - 0.5;
	sink = meter(&f, 128, P, UP, NULL);   /* warms the cache, not timed */
	clock_gettime(CLOCK_MONOTONIC, &t0);
	for (int r = 0; r < reps; r++)
		sink += meter(&f, 128, P, UP, NULL);
	clock_gettime(CLOCK_MONOTONIC, &t1);
	double us = ((t1.tv_sec - t0.tv_sec) * 1e9 + (t1.tv_nsec - t0.tv_nsec)) / 1e3 / reps;
	printf("# cost: %.1f us per call (128 points, r up to 2.7 cm, 32x32x64 cells; Q %.3g)\n", us,
	       sink / (reps + 1));
	field_free(&f);
}

int
main(void)
{
	test_linear();
	test_walls();
	test_uniform();
	test_motion();
	test_poiseuille();
	test_bad();
	cost();
	return t_done();
}
