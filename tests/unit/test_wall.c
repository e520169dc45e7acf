/* test_wall: static target points kept on the grid (ib/wall.h): the
 * stiffness and damping fields carry the points' totals exactly; a
 * uniform displacement gives the points' own spread force, to the order
 * of its size in cells; the tether steps stably at any stiffness and
 * moves with the fluid; save and load round trip, bad tables refused;
 * the stream keeps the vertices asked for, its links and targets
 * renumbered. */
#include <stdlib.h>
#include <string.h>

#include "mv.h"
#include "t.h"

static uint64_t seed = 2026;

enum { NX = 12, NZ = 16 };

/* A plate of np points with spacing h/2 in z = z0 inside [-0.4, 0.4]^2
 * of the unit box, random k and eta. */
static long
plate(double z0, double *X, double *k, double *eta)
{
	long n = 0;

	for (int i = 0; i < 14; i++)
		for (int j = 0; j < 14; j++, n++) {
			X[3 * n] = -0.4 + i * (0.8 / 13), X[3 * n + 1] = -0.4 + j * (0.8 / 13);
			X[3 * n + 2] = z0;
			k[n] = 1e3 * (1 + mv_num_uniform(&seed)), eta[n] = k[n] / 5000;
		}
	return n;
}

static void
grid(mv_grid *g, const int *bc)
{
	int n[3] = {NX, NX, NZ};
	double h[3] = {1.0 / NX, 1.0 / NX, 1.0 / NZ}, lo[3] = {-0.5, -0.5, -0.5};
	mv_err e;

	if (mv_grid_init(g, 3, n, h, lo, bc, &e))
		printf("grid: %s\n", e.msg);
}

static double
node_sum(const mv_wall *w, int c, const double *v, double vol)
{
	double s = 0;

	for (long i = w->start[c]; i < w->start[c + 1]; i++)
		s += v[i] * vol;
	return s;
}

/* Periodic: S conserves the total exactly.  Beside no-slip walls the odd
 * images take a part (the plate's edge is 1.2 cells from them), none of
 * the nodes' K turning negative. */
static void
totals(const int *bc, double tol, const char *what)
{
	double X[3 * 196], k[196], eta[196], ksum = 0, esum = 0, vol, kmin = INFINITY;
	mv_grid g;
	mv_wall w;
	mv_err e;
	long np = plate(0.01, X, k, eta), i;

	grid(&g, bc);
	vol = g.h[0] * g.h[1] * g.h[2];
	for (i = 0; i < np; i++)
		ksum += k[i], esum += eta[i];
	CHECK(!mv_wall_from_points(&w, &g, MV_KERNEL_IB5, np, X, k, eta, &e), "%s: a plate of %ld points", what, np);
	for (int c = 0; c < 3; c++) {
		double ks = node_sum(&w, c, w.k, vol), es = node_sum(&w, c, w.eta, vol);
		CHECK(fabs(ks - ksum) <= tol * ksum && fabs(es - esum) <= tol * esum && ks <= ksum * (1 + 1e-12),
		      "%s: component %d's K h^3 and H h^3 sum to the points' k and eta within %g (%.3g, %.3g)",
		      what, c, tol, ks / ksum - 1, es / esum - 1);
	}
	for (i = 0; i < w.n; i++)
		kmin = fmin(kmin, w.k[i]);
	CHECK(kmin > 0 && w.n > 0 && w.n < 3 * 144 * 6, "%s: %ld nodes, all with K > 0 (min %g), within the "
	      "kernel's band", what, w.n, kmin);
	mv_wall_free(&w);
	mv_grid_free(&g);
}

static void
test_totals(void)
{
	int periodic[3] = {MV_BC_PERIODIC, MV_BC_PERIODIC, MV_BC_PERIODIC};
	int walls[3] = {MV_BC_NOSLIP, MV_BC_NOSLIP, MV_BC_PERIODIC};

	totals(periodic, 1e-12, "periodic");
	totals(walls, 0.05, "no-slip walls in x and y");
}

/* The wall's force at a uniform displacement d0 (u = 0, dt = 0) against
 * the points' spread of -k d0 with the points at their anchors + d0. */
static void
test_points(void)
{
	int bc[3] = {MV_BC_PERIODIC, MV_BC_PERIODIC, MV_BC_PERIODIC};
	double X[3 * 196], k[196], eta[196], F[3 * 196], Xd[3 * 196];
	double *fw[3], *fp[3], *u[3];
	mv_grid g;
	mv_wall w;
	mv_interact it;
	mv_err e;
	long np = plate(0.003, X, k, eta), i;
	int c;

	grid(&g, bc);
	CHECK(!mv_wall_from_points(&w, &g, MV_KERNEL_IB5, np, X, k, eta, &e), "a periodic plate");
	for (c = 0; c < 3; c++)
		fw[c] = mv_grid_alloc(&g.u[c]), fp[c] = mv_grid_alloc(&g.u[c]), u[c] = mv_grid_alloc(&g.u[c]);
	for (double d0 = 1e-4; d0 <= 1.01e-2; d0 *= 10) {
		double diff = 0, norm = 0;
		for (i = 0; i < w.n; i++)
			w.d[i] = d0;
		for (c = 0; c < 3; c++)
			memset(fw[c], 0, g.u[c].size * sizeof *fw[c]), memset(fp[c], 0, g.u[c].size * sizeof *fp[c]);
		mv_wall_force(&w, 0, 1, u, fw);
		for (i = 0; i < 3 * np; i++)
			Xd[i] = X[i] + d0, F[i] = -k[i / 3] * d0;
		mv_interact_init(&it, &g, MV_KERNEL_IB5, &e);
		mv_interact_prepare(&it, np, Xd, &e);
		mv_interact_spread_serial(&it, F, fp);
		mv_interact_free(&it);
		for (c = 0; c < 3; c++)
			for (long q = 0; q < g.u[c].size; q++)
				diff += (fw[c][q] - fp[c][q]) * (fw[c][q] - fp[c][q]), norm += fp[c][q] * fp[c][q];
		CHECK(sqrt(diff / norm) < 3 * d0 / g.h[2], "displaced %g cm (%.3g cells): the wall's force is the "
		      "points' within %.3g (3 d0/h)", d0, d0 / g.h[2], sqrt(diff / norm));
		if (d0 > 5e-3)
			CHECK(sqrt(diff / norm) > 0.05 * d0 / g.h[2], "... and differs at that order (%.3g): the "
			      "test sees the points' weights move", sqrt(diff / norm));
	}
	for (c = 0; c < 3; c++)
		mv_grid_dealloc(fw[c]), mv_grid_dealloc(fp[c]), mv_grid_dealloc(u[c]);
	mv_wall_free(&w);
	mv_grid_free(&g);
}

/* One node alone: u' = u + dt f / rho with the wall's force, D' = D + dt
 * (u + u')/2: bounded for any stiffness, and the explicit force where
 * dt (H + K dt/2) << 1. */
static void
test_tether(void)
{
	double kk[3] = {1e2, 1e6, 1e10}, dt = 1e-3;

	for (int j = 0; j < 3; j++) {
		double d = 1e-3, un = 0, umax = 0, k = kk[j], eta = k / 5000;
		long node = 0;
		mv_wall w = {.n = 1, .start = {0, 1, 1, 1}, .node = &node, .k = &k, .eta = &eta, .d = &d};
		for (int s = 0; s < 2000; s++) {
			double f = 0, *fp[3] = {&f, NULL, NULL}, *up[3] = {&un, NULL, NULL}, m, *mp[3] = {&m, NULL, NULL};
			mv_wall_force(&w, dt, 1, up, fp);
			m = un + 0.5 * dt * f;
			un += dt * f;
			mv_wall_move(&w, dt, mp);
			umax = fmax(umax, fabs(un));
		}
		CHECK(isfinite(d) && fabs(d) <= 1e-3 && umax < 1e-3 * sqrt(k) * 1.01 + 1e-12,
		      "k %g (dt (H + K dt/2) = %.3g): the lone tether stays bounded (|D| %.3g, max |u| %.3g)",
		      k, dt * (eta + 0.5 * dt * k), fabs(d), umax);
	}
	{
		double k = 1e3, eta = 0.2, d = 1e-3, u0 = 0.5, f = 0, dt0 = 1e-6;
		long node = 0;
		mv_wall w = {.n = 1, .start = {0, 1, 1, 1}, .node = &node, .k = &k, .eta = &eta, .d = &d};
		double *fp[3] = {&f, NULL, NULL}, *up[3] = {&u0, NULL, NULL};
		mv_wall_force(&w, dt0, 1, up, fp);
		CHECK_REL(f, -(k * (d + 0.5 * dt0 * u0) + eta * u0), 1e-6, "small dt: the explicit midpoint force");
	}
}

static void
test_save(void)
{
	int bc[3] = {MV_BC_NOSLIP, MV_BC_NOSLIP, MV_BC_PERIODIC};
	double X[3 * 196], k[196], eta[196];
	mv_grid g;
	mv_wall w, r;
	mv_err e;
	mv_stream *s = mv_stream_new();
	long np = plate(-0.02, X, k, eta), i, same = 0;

	grid(&g, bc);
	mv_wall_from_points(&w, &g, MV_KERNEL_IB5, np, X, k, eta, &e);
	for (i = 0; i < w.n; i++)
		w.d[i] = 1e-3 * mv_num_uniform(&seed);
	CHECK(!mv_wall_save(&w, s, &e), "saved");
	CHECK(!mv_wall_from_table(&r, &g, mv_stream_table(s, MV_WALL_TABLE), &e), "loaded");
	for (i = 0; i < w.n && i < r.n; i++)
		same += w.node[i] == r.node[i] && w.k[i] == r.k[i] && w.eta[i] == r.eta[i] && w.d[i] == r.d[i];
	CHECK(r.n == w.n && same == w.n && !memcmp(r.start, w.start, sizeof r.start), "round trip: %ld of %ld nodes the same", same, w.n);
	mv_wall_free(&r);
	mv_table *t = mv_stream_table(s, MV_WALL_TABLE);
	double *node = mv_table_num(t, "node");
	node[3] = node[2];
	CHECK(mv_wall_from_table(&r, &g, t, &e) && strstr(e.msg, "row 4: node"), "a repeated node is refused: %s", e.msg);
	mv_wall_free(&r);
	node[3] = 1e9;
	CHECK(mv_wall_from_table(&r, &g, t, &e) && strstr(e.msg, "below"), "a node beyond the grid is refused: %s", e.msg);
	mv_wall_free(&r);
	mv_wall_free(&w);
	mv_stream_free(s);
	mv_grid_free(&g);
}

static void
test_keep(void)
{
	mv_stream *s = mv_stream_new();
	mv_table *v = mv_stream_add_table(s, "vertices", 4), *l = mv_stream_add_table(s, "links", 3);
	mv_table *t = mv_stream_add_table(s, "targets", 2);
	unsigned char keep[4] = {1, 0, 1, 1};
	long dropped;
	mv_err e;

	mv_table_add_num(v, "x"), mv_table_add_num(l, "a"), mv_table_add_num(l, "b");
	mv_table_add_num(t, "vertex");
	for (int i = 0; i < 4; i++)
		mv_table_num(v, "x")[i] = 10 + i;
	double *a = mv_table_num(l, "a"), *b = mv_table_num(l, "b"), *tv = mv_table_num(t, "vertex");
	a[0] = 0, b[0] = 1, a[1] = 2, b[1] = 3, a[2] = 3, b[2] = 0;
	tv[0] = 1, tv[1] = 3;
	CHECK(!mv_stream_keep_vertices(s, keep, &dropped, &e), "keep 3 of 4 vertices");
	a = mv_table_num(l, "a"), b = mv_table_num(l, "b"), tv = mv_table_num(t, "vertex");
	CHECK(v->n == 3 && mv_table_num(v, "x")[1] == 12 && mv_table_num(v, "x")[2] == 13, "vertices 0 2 3 stay, in order");
	CHECK(dropped == 1 && l->n == 2 && a[0] == 1 && b[0] == 2 && a[1] == 2 && b[1] == 0,
	      "the link to vertex 1 dropped, the others renumbered");
	CHECK(t->n == 1 && tv[0] == 2, "the target of vertex 1 dropped, vertex 3's now 2");
	mv_stream_free(s);
}

int
main(void)
{
	test_totals();
	test_points();
	test_tether();
	test_save();
	test_keep();
	return t_done();
}
