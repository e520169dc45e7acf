/* test_interact: spreading and interpolation on the MAC grid (mv-fluid(7)
 * sections 1 and 4): adjointness <S F, u>_h = <F, J u> to round-off in 2D
 * and 3D, periodic and next to no-slip and free-slip walls, every kernel;
 * total force and torque preserved away from walls; constants
 * interpolated exactly; odd images on a wall; the parallel spread equal
 * to the straight loop bit for bit for any thread count; the strided path
 * of plain supports equal to the mapped one; points outside a wall
 * refused. */
#include <omp.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"
#include "t.h"

static uint64_t seed = 12345;

static double
rnd(void)
{
	return mv_num_uniform(&seed);
}

/* sum over the unknowns of s of a b (b NULL: of a) */
static double
dot(const mv_stag *s, const double *a, const double *b)
{
	double sum = 0;
	long r;
	int i, j, k;

	for (r = 0; r < mv_grid_rows(s); r++) {
		long q = mv_grid_row(s, r, &j, &k) + s->lo[0];
		for (i = 0; i < s->cnt[0]; i++)
			sum += a[q + i] * (b ? b[q + i] : 1);
	}
	return sum;
}

typedef struct {
	mv_grid g;
	double *f[3], *u[3], vol;
} fields;

static void
fields_init(fields *fd, int dim, const int *n, const int *bc)
{
	double h[3], lo[3] = {-0.5, -0.25, 0};
	mv_err e;
	int c, d;

	for (d = 0; d < 3; d++)
		h[d] = 1.0 / n[d];
	if (mv_grid_init(&fd->g, dim, n, h, lo, bc, &e))
		printf("grid: %s\n", e.msg);
	fd->vol = 1;
	for (d = 0; d < dim; d++)
		fd->vol *= h[d];
	for (c = 0; c < dim; c++) {
		fd->f[c] = mv_grid_alloc(&fd->g.u[c]);
		fd->u[c] = mv_grid_alloc(&fd->g.u[c]);
		for (long q = 0; q < fd->g.u[c].size; q++)
			fd->u[c][q] = rnd() - 0.5;
	}
}

static void
fields_free(fields *fd)
{
	for (int c = 0; c < fd->g.dim; c++) {
		mv_fft_free(fd->f[c]);
		mv_fft_free(fd->u[c]);
	}
	mv_grid_free(&fd->g);
}

/* np random points, within inset (cm) of the box faces. */
static double *
points(const mv_grid *g, long np, double inset)
{
	double *X = calloc(3 * (size_t)np, sizeof *X);
	long p;
	int d;

	for (p = 0; p < np; p++)
		for (d = 0; d < g->dim; d++)
			X[3 * p + d] = g->lo[d] + inset + rnd() * (g->n[d] * g->h[d] - 2 * inset);
	return X;
}

static void
adjoint_case(int dim, const int *n, const int *bc, int kind, double inset, const char *what)
{
	fields fd;
	mv_interact it;
	mv_err e;
	long np = 60, p;
	double *X, *F, *U, lhs = 0, rhs = 0, scale = 0;
	int c;
	char name[160];

	fields_init(&fd, dim, n, bc);
	X = points(&fd.g, np, inset);
	F = calloc(3 * (size_t)np, sizeof *F);
	U = calloc(3 * (size_t)np, sizeof *U);
	for (p = 0; p < 3 * np; p++)
		F[p] = rnd() - 0.5;
	if (mv_interact_init(&it, &fd.g, kind, &e) || mv_interact_prepare(&it, np, X, &e))
		printf("interact: %s\n", e.msg);
	mv_interact_spread(&it, F, fd.f);
	mv_interact_interp(&it, fd.u, U);
	for (c = 0; c < dim; c++)
		lhs += fd.vol * dot(&fd.g.u[c], fd.f[c], fd.u[c]);
	for (p = 0; p < np; p++)
		for (c = 0; c < dim; c++) {
			rhs += F[3 * p + c] * U[3 * p + c];
			scale += fabs(F[3 * p + c] * U[3 * p + c]);
		}
	snprintf(name, sizeof name, "%dD %s %s: <S F, u>_h = <F, J u> (%.3g vs %.3g)", dim, what,
	         mv_kernel_name(kind), lhs, rhs);
	CHECK(fabs(lhs - rhs) <= 1e-13 * scale && scale > 0, "%s", name);
	mv_interact_free(&it);
	free(X), free(F), free(U);
	fields_free(&fd);
}

/* Total force and torque (2D, points away from the periodic seam). */
static void
moments_case(int kind)
{
	int n[3] = {32, 32, 1}, bc[3] = {MV_BC_PERIODIC, MV_BC_PERIODIC, 0}, c;
	fields fd;
	mv_interact it;
	mv_err e;
	long np = 40, p, r;
	double *X, *F, tot[2] = {0, 0}, want[2] = {0, 0}, tq = 0, tq_want = 0;
	char name[128];

	fields_init(&fd, 2, n, bc);
	X = points(&fd.g, np, 0.2);
	F = calloc(3 * (size_t)np, sizeof *F);
	for (p = 0; p < np; p++)
		for (c = 0; c < 2; c++) {
			F[3 * p + c] = rnd() - 0.5;
			want[c] += F[3 * p + c];
		}
	for (p = 0; p < np; p++)
		tq_want += X[3 * p] * F[3 * p + 1] - X[3 * p + 1] * F[3 * p];
	mv_interact_init(&it, &fd.g, kind, &e);
	mv_interact_prepare(&it, np, X, &e);
	mv_interact_spread(&it, F, fd.f);
	for (c = 0; c < 2; c++) {
		const mv_stag *s = &fd.g.u[c];
		tot[c] = fd.vol * dot(s, fd.f[c], NULL);
		for (r = 0; r < s->size; r++) {
			int i = (int)(r % s->m[0]), j = (int)(r / s->m[0]);
			double x = mv_grid_coord(&fd.g, s, 0, i), y = mv_grid_coord(&fd.g, s, 1, j);
			tq += fd.vol * (c == 1 ? x : -y) * fd.f[c][r];
		}
	}
	snprintf(name, sizeof name, "%s total force x", mv_kernel_name(kind));
	CHECK_NEAR(tot[0], want[0], 1e-13, name);
	snprintf(name, sizeof name, "%s total force y", mv_kernel_name(kind));
	CHECK_NEAR(tot[1], want[1], 1e-13, name);
	snprintf(name, sizeof name, "%s total torque", mv_kernel_name(kind));
	CHECK_NEAR(tq, tq_want, 1e-13, name);
	mv_interact_free(&it);
	free(X), free(F);
	fields_free(&fd);
}

/* 3D walls: force preserved away from the walls, constant interpolated
 * exactly, binned spread equal to the straight loop. */
static void
walls_3d(void)
{
	int n[3] = {16, 16, 32}, bc[3] = {MV_BC_NOSLIP, MV_BC_FREESLIP, MV_BC_PERIODIC}, c;
	fields fd, ref;
	mv_interact it;
	mv_err e;
	long np = 200, p, q;
	double *X, *F, *U, tot[3] = {0, 0, 0}, want[3] = {0, 0, 0}, worst = 0, cerr = 0;

	fields_init(&fd, 3, n, bc);
	fields_init(&ref, 3, n, bc);
	X = points(&fd.g, np, 4.0 / 16);
	F = calloc(3 * (size_t)np, sizeof *F);
	U = calloc(3 * (size_t)np, sizeof *U);
	for (p = 0; p < 3 * np; p++) {
		F[p] = rnd() - 0.5;
		want[p % 3] += F[p];
	}
	mv_interact_init(&it, &fd.g, MV_KERNEL_IB5, &e);
	mv_interact_prepare(&it, np, X, &e);
	mv_interact_spread(&it, F, fd.f);
	mv_interact_spread_serial(&it, F, ref.f);
	for (c = 0; c < 3; c++) {
		tot[c] = fd.vol * dot(&fd.g.u[c], fd.f[c], NULL);
		for (q = 0; q < fd.g.u[c].size; q++) {
			worst = fmax(worst, fabs(fd.f[c][q] - ref.f[c][q]));
			fd.u[c][q] = c + 1.5;
		}
	}
	CHECK_NEAR(tot[0], want[0], 1e-12, "3D walls: total force x (points 4h from walls)");
	CHECK_NEAR(tot[1], want[1], 1e-12, "3D walls: total force y");
	CHECK_NEAR(tot[2], want[2], 1e-12, "3D walls: total force z");
	CHECK(worst <= 1e-9 * 16 * 16 * 32, "3D: binned parallel spread = straight loop (max diff %.3g)",
	      worst);
	mv_interact_interp(&it, fd.u, U);
	for (p = 0; p < np; p++)
		for (c = 0; c < 3; c++)
			cerr = fmax(cerr, fabs(U[3 * p + c] - (c + 1.5)));
	CHECK(cerr < 1e-13, "3D: constant field interpolated exactly (err %.3g)", cerr);
	mv_interact_free(&it);
	free(X), free(F), free(U);
	fields_free(&fd);
	fields_free(&ref);
}

/* The spread of F into fresh fields (zeroed first). */
static void
spread_fresh(mv_interact *it, fields *fd, const double *F, int serial)
{
	for (int c = 0; c < fd->g.dim; c++)
		memset(fd->f[c], 0, (size_t)fd->g.u[c].size * sizeof *fd->f[c]);
	(serial ? mv_interact_spread_serial : mv_interact_spread)(it, F, fd->f);
}

static int
same_fields(const fields *a, const fields *b)
{
	int same = 1;

	for (int c = 0; c < a->g.dim; c++)
		same &= !memcmp(a->f[c], b->f[c], (size_t)a->g.u[c].size * sizeof *a->f[c]);
	return same;
}

/* J (a + b)/2 = (J a + J b)/2 to round-off (mv_ib_step's midpoint
 * velocity: one interpolation of the mean field); a, b: the u of fd, ref. */
static void
mean_case(const mv_interact *it, fields *fd, fields *ref, double *U, double *V)
{
	double *M = calloc(3 * (size_t)it->np, sizeof *M), worst = 0, big = 0;
	int c, dim = fd->g.dim;
	long q;

	mv_interact_interp(it, fd->u, U);
	mv_interact_interp(it, ref->u, V);
	for (c = 0; c < dim; c++)
		for (q = 0; q < fd->g.u[c].size; q++)
			fd->f[c][q] = 0.5 * (fd->u[c][q] + ref->u[c][q]);
	mv_interact_interp(it, fd->f, M);
	for (q = 0; q < 3 * it->np; q++) {
		worst = fmax(worst, fabs(M[q] - 0.5 * (U[q] + V[q])));
		big = fmax(big, fabs(M[q]));
	}
	CHECK(worst <= 1e-15 * big, "%dD: J of the mean field = the mean of J (max diff %.3g of %.3g)", dim,
	      worst, big);
	free(M);
}

/* The parallel spread gives the straight loop's bits with 1 .. 5 threads:
 * points in a thin sheet and about the seam (or walls) of the last axis,
 * anywhere in y (the threads' split), next to the walls.  Then the mapped path for every
 * point (base -1) gives the strided path's bits, spread and interpolated. */
static void
threads_case(int dim, const int *n, const int *bc)
{
	fields fd, ref;
	mv_interact it;
	mv_err e;
	long np = 3000, p;
	double *X, *F, *U, *V;
	int t, last = dim - 1, same = 1, max = omp_get_max_threads();

	fields_init(&fd, dim, n, bc);
	fields_init(&ref, dim, n, bc);
	X = points(&fd.g, np, 0.1 / n[0]);
	F = calloc(3 * (size_t)np, sizeof *F);
	U = calloc(3 * (size_t)np, sizeof *U);
	V = calloc(3 * (size_t)np, sizeof *V);
	for (p = 0; p < np; p++) {
		double L = n[last] * fd.g.h[last];
		if (p % 3 == 0)        /* a sheet */
			X[3 * p + last] = fd.g.lo[last] + 0.4 * L + 0.02 * L * rnd();
		else if (p % 3 == 1)   /* about the seam (or the last-axis walls) */
			X[3 * p + last] = fd.g.lo[last] + (rnd() < 0.5 ? 0.001 : 0.97) * L + 0.02 * L * rnd();
		for (int c = 0; c < 3; c++)
			F[3 * p + c] = rnd() - 0.5;
	}
	if (mv_interact_init(&it, &fd.g, MV_KERNEL_IB5, &e) || mv_interact_prepare(&it, np, X, &e))
		printf("interact: %s\n", e.msg);
	spread_fresh(&it, &ref, F, 1);
	for (t = 1; t <= 5; t++) {
		omp_set_num_threads(t);
		spread_fresh(&it, &fd, F, 0);
		same &= same_fields(&fd, &ref);
	}
	omp_set_num_threads(max);
	CHECK(same, "%dD: the parallel spread with 1..5 threads = the straight loop, bit for bit", dim);
	mv_interact_interp(&it, ref.u, U);
	for (p = 0; p < 3 * np; p++)
		it.base[p] = -1;
	spread_fresh(&it, &fd, F, 0);
	mv_interact_interp(&it, ref.u, V);
	CHECK(same_fields(&fd, &ref), "%dD: mapped spread = strided spread, bit for bit", dim);
	CHECK(!memcmp(U, V, 3 * (size_t)np * sizeof *U), "%dD: mapped interpolation = strided, bit for bit",
	      dim);
	mean_case(&it, &fd, &ref, U, V);
	mv_interact_free(&it);
	free(X), free(F), free(U), free(V);
	fields_free(&fd);
	fields_free(&ref);
}

/* A point on a no-slip wall: odd images cancel the normal component and
 * the tangential one; a point outside is refused. */
static void
on_wall(void)
{
	int n[3] = {16, 16, 1}, bc[3] = {MV_BC_NOSLIP, MV_BC_PERIODIC, 0}, c;
	fields fd;
	mv_interact it;
	mv_err e;
	double X[3] = {-0.5, 0.1, 0}, F[3] = {1, 1, 0}, U[3], big = 0;
	long q;

	fields_init(&fd, 2, n, bc);
	mv_interact_init(&it, &fd.g, MV_KERNEL_IB4, &e);
	CHECK(mv_interact_prepare(&it, 1, X, &e) == 0, "point on the wall x = -0.5 accepted");
	mv_interact_spread(&it, F, fd.f);
	for (c = 0; c < 2; c++)
		for (q = 0; q < fd.g.u[c].size; q++)
			big = fmax(big, fabs(fd.f[c][q]));
	CHECK(big < 1e-12, "no-slip wall: spread from a point on it vanishes (max %.3g)", big);
	mv_interact_interp(&it, fd.u, U);
	CHECK(fabs(U[0]) < 1e-14 && fabs(U[1]) < 1e-14, "no-slip wall: U = 0 on it (%.3g, %.3g)", U[0],
	      U[1]);
	X[0] = -0.5 - 1e-9;
	CHECK(mv_interact_prepare(&it, 1, X, &e) == 1 && strstr(e.msg, "outside"),
	      "point beyond the wall refused: %s", e.msg);
	X[0] = -0.49;
	it.margin = 0.05;
	CHECK(mv_interact_prepare(&it, 1, X, &e) == 1 && strstr(e.msg, "too near"),
	      "point within the margin refused: %s", e.msg);
	mv_interact_free(&it);
	fields_free(&fd);
}

int
main(void)
{
	int per[3] = {MV_BC_PERIODIC, MV_BC_PERIODIC, MV_BC_PERIODIC};
	int w2[3] = {MV_BC_NOSLIP, MV_BC_FREESLIP, 0}, w3[3] = {MV_BC_NOSLIP, MV_BC_NOSLIP, MV_BC_PERIODIC};
	int n2[3] = {32, 24, 1}, n3[3] = {12, 12, 16}, k;

	for (k = 0; k < MV_NKERNELS; k++) {
		adjoint_case(2, n2, per, k, 0, "periodic");
		adjoint_case(2, n2, w2, k, 0, "walls (points anywhere)");
		adjoint_case(3, n3, w3, k, 0, "walls (points anywhere)");
		moments_case(k);
	}
	adjoint_case(3, n3, per, MV_KERNEL_IB5, 0, "periodic");
	walls_3d();
	threads_case(3, (int[3]){16, 16, 32}, w3);
	threads_case(3, (int[3]){16, 12, 16}, per);   /* the y seam */
	threads_case(2, (int[3]){24, 32, 1}, w2);
	on_wall();
	return t_done();
}
