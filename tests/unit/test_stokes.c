/* test_stokes: the fast solves invert the stencil Laplacian exactly, for
 * every staggering and boundary kind, in 2D and 3D; D G = L_p. */
#include <stdlib.h>

#include "mv.h"
#include "t.h"

static double
rnd(uint64_t *s)
{
	return mv_num_uniform(s) - 0.5;
}

/* max |(a - b L) y - x| / max |x| over the unknowns after solving. */
static double
residual(const mv_grid *g, const mv_stag *s, double a, double b, uint64_t seed)
{
	double *x = mv_grid_alloc(s), *y = mv_grid_alloc(s), *ly = mv_grid_alloc(s);
	double worst = 0, xmax = 0, mean = 0;
	long r, cnt = 0;
	mv_err e;

	for (r = 0; r < mv_grid_rows(s); r++) {
		int i, j, k;
		long base = mv_grid_row(s, r, &j, &k);
		for (i = s->lo[0]; i < s->lo[0] + s->cnt[0]; i++)
			mean += x[base + i] = rnd(&seed), cnt++;
	}
	/* Poisson on a staggering with a null mode (constants): it is dropped */
	mean = a == 0 && s->lam[0][0] == 0 && s->lam[1][0] == 0 && s->lam[2][0] == 0 ? mean / cnt : 0;
	for (r = 0; r < s->size; r++)
		y[r] = x[r];
	if (mv_stokes_solve(g, s, y, a, b, &e))
		return 1e9;
	mv_grid_lap(g, s, y, ly);
	for (r = 0; r < mv_grid_rows(s); r++) {
		int i, j, k;
		long base = mv_grid_row(s, r, &j, &k);
		for (i = s->lo[0]; i < s->lo[0] + s->cnt[0]; i++) {
			long q = base + i;
			worst = fmax(worst, fabs(a * y[q] - b * ly[q] - (x[q] - mean)));
			xmax = fmax(xmax, fabs(x[q]));
		}
	}
	mv_grid_dealloc(x), mv_grid_dealloc(y), mv_grid_dealloc(ly);
	return worst / xmax;
}

static void
sized_grid(int dim, const int *bc, const int *n, const char *name)
{
	int c;
	double h[3] = {0.1, 0.13, 0.07}, lo[3] = {0, 0, 0};
	mv_grid g;
	mv_err e;

	if (mv_grid_init(&g, dim, n, h, lo, bc, &e)) {
		CHECK(0, "%s: grid: %s", name, e.msg);
		return;
	}
	for (c = 0; c <= dim; c++) {
		const mv_stag *s = c < dim ? &g.u[c] : &g.p;
		CHECK(residual(&g, s, 50, 0.3, 7u + (unsigned)c) < 1e-12, "%s: Helmholtz %s inverts the stencil",
		      name, c < dim ? "velocity" : "pressure");
		CHECK(residual(&g, s, 0, -1, 11u + (unsigned)c) < 1e-11, "%s: Poisson %s inverts the stencil",
		      name, c < dim ? "velocity" : "pressure");
	}
	mv_grid_free(&g);
}

static void
one_grid(int dim, const int *bc, const char *name)
{
	sized_grid(dim, bc, (const int[3]){8, 6, 10}, name);
}

int
main(void)
{
	int pp[3] = {MV_BC_PERIODIC, MV_BC_PERIODIC, MV_BC_PERIODIC};
	int duct[3] = {MV_BC_NOSLIP, MV_BC_NOSLIP, MV_BC_PERIODIC};
	int mix[3] = {MV_BC_FREESLIP, MV_BC_PERIODIC, MV_BC_NOSLIP};
	int box[3] = {MV_BC_NOSLIP, MV_BC_FREESLIP, MV_BC_NOSLIP};

	one_grid(2, pp, "2D periodic");
	one_grid(2, duct, "2D walls");
	one_grid(3, pp, "3D periodic");
	one_grid(3, duct, "3D duct");
	one_grid(3, mix, "3D free-slip/periodic/no-slip");
	one_grid(3, box, "3D box");
	/* an odd periodic last axis: its complex form keeps (n + 1)/2 coefficients */
	sized_grid(3, duct, (const int[3]){8, 6, 9}, "3D duct, 9 periodic cells");
	sized_grid(2, pp, (const int[3]){6, 7, 1}, "2D periodic, 7 cells in y");
	mv_fft_cleanup();
	return t_done();
}
