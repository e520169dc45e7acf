/* wall.c: target points kept on the grid (wall.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "fluid/grid.h"
#include "ib/interact.h"
#include "ib/wall.h"
#include "stream/stream.h"

static int
wall_alloc(mv_wall *w, long n, mv_err *e)
{
	size_t m = (size_t)n + 1;

	w->n = n;
	w->node = mv_alloc(m, sizeof *w->node);
	w->k = mv_alloc(m, sizeof *w->k), w->eta = mv_alloc(m, sizeof *w->eta);
	w->d = mv_alloc(m, sizeof *w->d);
	if (!w->node || !w->k || !w->eta || !w->d)
		return mv_err_set(e, "partition wall: out of memory for %ld nodes", n);
	return 0;
}

/* The stiffness and damping fields S k, S eta (per component). */
static int
spread_fields(const mv_grid *g, int kernel, long np, const double *X, const double *k,
              const double *eta, double *K[3], double *H[3], mv_err *e)
{
	mv_interact it;
	double *F = mv_alloc(3 * (size_t)np, sizeof *F);
	long p;
	int c, rc;

	if (!F)
		return mv_err_set(e, "partition wall: out of memory");
	rc = mv_interact_init(&it, g, kernel, e) || mv_interact_prepare(&it, np, X, e);
	if (!rc) {
		for (p = 0; p < 3 * np; p++)
			F[p] = k[p / 3];
		mv_interact_spread_serial(&it, F, K);
		for (p = 0; p < 3 * np; p++)
			F[p] = eta[p / 3];
		mv_interact_spread_serial(&it, F, H);
	}
	for (c = g->dim; c < 3; c++)
		K[c] = H[c] = NULL;
	mv_interact_free(&it);
	free(F);
	return rc ? mv_err_prefix(e, "partition wall") : 0;
}

static long
count_nodes(const mv_grid *g, double *const *K)
{
	long n = 0, q;

	for (int c = 0; c < g->dim; c++)
		for (q = 0; q < g->u[c].size; q++)
			n += K[c][q] > 0;
	return n;
}

/* The nodes where K > 0 (with odd images at a wall K stays >= 0: the
 * direct weight outweighs its image). */
static int
collect(mv_wall *w, const mv_grid *g, double *const *K, double *const *H, mv_err *e)
{
	long n = 0, q;
	int c;

	if (wall_alloc(w, count_nodes(g, K), e))
		return 1;
	for (c = 0; c < 3; c++) {
		w->start[c] = n;
		for (q = 0; c < g->dim && q < g->u[c].size; q++)
			if (K[c][q] > 0)
				w->node[n] = q, w->k[n] = K[c][q], w->eta[n] = H[c][q], w->d[n++] = 0;
	}
	w->start[3] = n;
	return 0;
}

int
mv_wall_from_points(mv_wall *w, const mv_grid *g, int kernel, long np, const double *X,
                    const double *k, const double *eta, mv_err *e)
{
	double *K[3] = {0}, *H[3] = {0};
	int c, rc = 0;

	*w = (mv_wall){0};
	for (c = 0; c < g->dim; c++)
		if (!(K[c] = mv_grid_alloc(&g->u[c])) || !(H[c] = mv_grid_alloc(&g->u[c])))
			rc = mv_err_set(e, "partition wall: out of memory");
	rc = rc || spread_fields(g, kernel, np, X, k, eta, K, H, e) || collect(w, g, K, H, e);
	for (c = 0; c < 3; c++)
		mv_grid_dealloc(K[c]), mv_grid_dealloc(H[c]);
	return rc;
}

/* Row r of the saved table into node i, checked. */
static int
load_row(mv_wall *w, const mv_grid *g, const double *const col[5], long r, int *c, mv_err *e)
{
	double cc = col[0][r], q = col[1][r];

	if (!(cc == floor(cc) && cc >= *c && cc < g->dim))
		return mv_err_set(e, "row %ld: c %g: expected a component %d..%d in order", r + 1, cc, *c,
		                  g->dim - 1);
	while (*c < (int)cc)
		w->start[++*c] = r;
	if (!(q == floor(q) && q >= 0 && q < (double)g->u[*c].size) ||
	    (r > w->start[*c] && q <= (double)w->node[r - 1]))
		return mv_err_set(e, "row %ld: node %g: expected a rising index below %ld on this grid",
		                  r + 1, q, g->u[*c].size);
	if (!(col[2][r] > 0 && isfinite(col[2][r]) && col[3][r] >= 0 && isfinite(col[3][r]) &&
	      isfinite(col[4][r])))
		return mv_err_set(e, "row %ld: expected k > 0, eta >= 0 and d finite", r + 1);
	w->node[r] = (long)q, w->k[r] = col[2][r], w->eta[r] = col[3][r], w->d[r] = col[4][r];
	return 0;
}

int
mv_wall_from_table(mv_wall *w, const mv_grid *g, const mv_table *t, mv_err *e)
{
	static const char *const names[5] = {"c", "node", "k", "eta", "d"};
	const double *col[5];
	long r;
	int i, c = 0;

	*w = (mv_wall){0};
	for (i = 0; i < 5; i++)
		if (!(col[i] = mv_table_num(t, names[i])))
			return mv_err_set(e, "table %s: no number column %s", MV_WALL_TABLE, names[i]);
	if (wall_alloc(w, t->n, e))
		return 1;
	for (r = 0; r < t->n; r++)
		if (load_row(w, g, col, r, &c, e))
			return mv_err_prefix(e, "table %s", MV_WALL_TABLE);
	while (c < 3)
		w->start[++c] = t->n;
	return 0;
}

int
mv_wall_save(const mv_wall *w, mv_stream *s, mv_err *e)
{
	static const char *const names[5] = {"c", "node", "k", "eta", "d"};
	mv_table *t;
	double *col[5];
	long i;
	int c;

	mv_stream_remove_table(s, MV_WALL_TABLE);
	if (!(t = mv_stream_add_table(s, MV_WALL_TABLE, w->n)))
		return mv_err_set(e, "partition wall: out of memory");
	for (c = 0; c < 5; c++)
		if (mv_table_add_num(t, names[c]) < 0 || !(col[c] = mv_table_num(t, names[c])))
			return mv_err_set(e, "partition wall: out of memory");
	for (c = 0; c < 3; c++)
		for (i = w->start[c]; i < w->start[c + 1]; i++)
			col[0][i] = c, col[1][i] = (double)w->node[i], col[2][i] = w->k[i],
			col[3][i] = w->eta[i], col[4][i] = w->d[i];
	return 0;
}

void
mv_wall_points_free(mv_wall_points *p)
{
	free(p->X), free(p->k), free(p->eta);
	*p = (mv_wall_points){0};
}

void
mv_wall_free(mv_wall *w)
{
	free(w->node), free(w->k), free(w->eta), free(w->d);
	*w = (mv_wall){0};
}

void
mv_wall_force(const mv_wall *w, double dt, double rho, double *const *u, double *const *f)
{
	for (int c = 0; c < 3; c++) {
		const long *node = w->node;
		const double *k = w->k, *eta = w->eta, *d = w->d;
		double *fc = f[c];
		const double *uc = u[c];
		long i;
#pragma omp parallel for schedule(static)
		for (i = w->start[c]; i < w->start[c + 1]; i++) {
			double un = uc[node[i]], a = dt * (eta[i] + 0.5 * dt * k[i]) / rho;
			fc[node[i]] -= (k[i] * (d[i] + 0.5 * dt * un) + eta[i] * un) / (1 + a);
		}
	}
}

void
mv_wall_move(mv_wall *w, double dt, double *const *um)
{
	for (int c = 0; c < 3; c++) {
		const long *node = w->node;
		const double *m = um[c];
		double *d = w->d;
		long i;
#pragma omp parallel for schedule(static)
		for (i = w->start[c]; i < w->start[c + 1]; i++)
			d[i] += dt * m[node[i]];
	}
}

double
mv_wall_max_d(const mv_wall *w)
{
	double m = 0;

	for (long i = 0; i < w->n; i++)
		m = fmax(m, fabs(w->d[i]));
	return m;
}

double
mv_wall_stiffness(const mv_wall *w, double dt, double rho)
{
	double m = 0;

	for (long i = 0; i < w->n; i++)
		m = fmax(m, dt * (w->eta[i] + 0.5 * dt * w->k[i]) / rho);
	return m;
}
