/* ib.c: the immersed structure and the midpoint step of ib.h. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "base/clock.h"
#include "ib/dfib.h"
#include "base/err.h"
#include "fluid/fluid.h"
#include "stream/force.h"
#include "fluid/grid.h"
#include "ib/ib.h"
#include "ib/interact.h"
#include "stream/law.h"
#include "fluid/stokes.h"
#include "stream/stream.h"

static int
alloc_arrays(mv_ib *ib, mv_err *e)
{
	size_t n3 = 3 * (size_t)ib->n + 1, nl = (ib->links ? (size_t)ib->links->n : 0) + 1;

	ib->X = mv_alloc(n3, sizeof *ib->X), ib->U = mv_alloc(n3, sizeof *ib->U);
	ib->Xh = mv_alloc(n3, sizeof *ib->Xh), ib->F = mv_alloc(n3, sizeof *ib->F);
	ib->Ua = mv_alloc(n3, sizeof *ib->Ua);
	ib->T = mv_alloc(nl, sizeof *ib->T), ib->L = mv_alloc(nl, sizeof *ib->L);
	if (!ib->X || !ib->U || !ib->Xh || !ib->F || !ib->Ua || !ib->T || !ib->L)
		return mv_err_set(e, "structure: out of memory for %ld vertices", ib->n);
	return 0;
}

int
mv_ib_init(mv_ib *ib, mv_stream *s, int dim, mv_err *e)
{
	const mv_table *v = mv_stream_table(s, "vertices");
	const double *xyz[3];
	long i;
	int d;

	*ib = (mv_ib){.s = s};
	if (!v || !(xyz[0] = mv_table_num(v, "x")) || !(xyz[1] = mv_table_num(v, "y")) ||
	    !(xyz[2] = mv_table_num(v, "z")))
		return mv_err_set(e, "structure: no vertices with x y z");
	ib->n = v->n;
	ib->links = mv_stream_table(s, "links");
	if (ib->links && ib->links->n && mv_force_laws(s, &ib->law, e))
		return mv_err_prefix(e, "structure");
	if (mv_force_targets_read(s, &ib->tg, e) || alloc_arrays(ib, e))
		return mv_err_prefix(e, "structure");
	for (i = 0; i < ib->n; i++)
		for (d = 0; d < 3; d++)
			ib->X[3 * i + d] = d < dim ? xyz[d][i] : 0;
	return 0;
}

/* The wall of the points given, else of the stream's table. */
static int
attach_wall(mv_ib *ib, const mv_grid *g, int kernel, mv_err *e)
{
	const mv_table *t = mv_stream_table(ib->s, MV_WALL_TABLE);
	const mv_wall_points *p = &ib->wall_points;
	int rc = 0;

	if (p->n)
		rc = mv_wall_from_points(&ib->wall, g, kernel, p->n, p->X, p->k, p->eta, e);
	else if (t)
		rc = mv_wall_from_table(&ib->wall, g, t, e);
	mv_wall_points_free(&ib->wall_points);
	mv_stream_remove_table(ib->s, MV_WALL_TABLE);   /* saved anew with each checkpoint */
	return rc ? mv_err_prefix(e, "structure") : 0;
}

int
mv_ib_attach(mv_ib *ib, const mv_grid *g, int kernel, double margin, mv_err *e)
{
	int c;

	if (mv_interact_init(&ib->it, g, kernel, e))
		return 1;
	ib->it.margin = margin;
	for (c = 0; c < g->dim; c++)
		if (!(ib->um[c] = mv_grid_alloc(&g->u[c])))
			return mv_err_set(e, "structure: out of memory for the mean velocity");
	return attach_wall(ib, g, kernel, e);
}

void
mv_ib_wall_points(mv_ib *ib, mv_wall_points *p)
{
	mv_wall_points_free(&ib->wall_points);
	ib->wall_points = *p;
	*p = (mv_wall_points){0};
}

int
mv_ib_wall_save(mv_ib *ib, mv_err *e)
{
	return ib->wall.n && mv_wall_save(&ib->wall, ib->s, e);
}

int
mv_ib_divfree(mv_ib *ib, mv_err *e)
{
	if (!(ib->df = mv_alloc(1, sizeof *ib->df)))
		return mv_err_set(e, "structure: out of memory");
	return mv_dfib_init(ib->df, ib->it.g, ib->it.kind, e);
}

void
mv_ib_free(mv_ib *ib)
{
	mv_stream_free(ib->s);
	free(ib->law);
	mv_force_targets_free(&ib->tg);
	mv_interact_free(&ib->it);
	for (int c = 0; c < 3; c++)
		mv_grid_dealloc(ib->um[c]);
	if (ib->df)
		mv_dfib_free(ib->df);
	mv_wall_free(&ib->wall);
	mv_wall_points_free(&ib->wall_points);
	free(ib->df);
	free(ib->X), free(ib->U), free(ib->Xh), free(ib->F), free(ib->Ua), free(ib->T), free(ib->L);
	*ib = (mv_ib){0};
}

static int
prepare(mv_ib *ib, const double *X, double t, mv_err *e)
{
	if (ib->df ? mv_dfib_prepare(ib->df, ib->n, X, e) : mv_interact_prepare(&ib->it, ib->n, X, e))
		return mv_err_prefix(e, "t = %.9g s: structure", t);
	return 0;
}

/* U = J u at the points of the last prepare. */
static int
velocity(mv_ib *ib, double *const *u, double *U, double t, mv_err *e)
{
	if (!ib->df) {
		mv_interact_interp(&ib->it, u, U);
		return 0;
	}
	if (mv_dfib_potential(ib->df, u, e))
		return mv_err_prefix(e, "t = %.9g s", t);
	mv_dfib_interp(ib->df, U);
	return 0;
}

static int
interp(mv_ib *ib, const double *X, double *const *u, double *U, double t, mv_err *e)
{
	return prepare(ib, X, t, e) || velocity(ib, u, U, t, e);
}

int
mv_ib_start(mv_ib *ib, mv_fluid *fl, mv_err *e)
{
	ib->time = mv_fluid_time(fl);
	return interp(ib, ib->X, fl->u, ib->U, ib->time, e);
}

int
mv_ib_force(mv_ib *ib, const double *X, const double *U, double t, double *F, mv_err *e)
{
	if (ib->law) {
		if (mv_force_links_at(ib->links, ib->law, ib->n, X, F, ib->T, ib->L, e))
			return mv_err_prefix(e, "t = %.9g s: structure", t);
	} else {
		memset(F, 0, 3 * (size_t)ib->n * sizeof *F);
	}
	mv_force_targets_add(&ib->tg, X, U, t, F);
	return 0;
}

/* Adds the seconds since *t0 to the cost of part k, and restarts *t0. */
static void
lap(mv_ib *ib, int k, double *t0)
{
	double now = mv_clock_now();

	ib->cost[k] += now - *t0;
	*t0 = now;
}

/* um = (u^n + u^{n+1})/2 after the fluid's step (which leaves u^n in
 * its work arrays w: no copy of u^n kept), so that one interpolation
 * gives U^{n+1/2} (J is linear: round-off apart, the mean of the two
 * interpolations). */
static void
mean_u(mv_ib *ib, const mv_fluid *fl)
{
	const mv_grid *g = ib->it.g;

#pragma omp parallel   /* one region for all components: each start wakes the threads */
	for (int c = 0; c < g->dim; c++) {
		double *m = ib->um[c];
		const double *un = fl->w[c], *v = fl->u[c];
		long q, size = g->u[c].size;
#pragma omp for simd schedule(static) nowait
		for (q = 0; q < size; q++)
			m[q] = 0.5 * (un[q] + v[q]);
	}
}

int
mv_ib_step(mv_ib *ib, mv_fluid *fl, mv_err *e)
{
	double dt = fl->dt, th = ib->time + 0.5 * dt, t0 = mv_clock_now();
	long i, n3 = 3 * ib->n;

#pragma omp parallel for simd schedule(static)
	for (i = 0; i < n3; i++)
		ib->Xh[i] = ib->X[i] + 0.5 * dt * ib->U[i];
	if (mv_ib_force(ib, ib->Xh, ib->U, th, ib->F, e))
		return 1;
	lap(ib, MV_IB_COST_FORCE, &t0);
	/* one set of weights at X^{n+1/2}: the spread, then after the step
	 * U^{n+1/2} = J (u^n + u^{n+1})/2 */
	if (prepare(ib, ib->Xh, th, e))
		return 1;
	lap(ib, MV_IB_COST_WEIGHTS, &t0);
	fl->f_used = 1;
	if (!ib->df)
		mv_interact_spread(&ib->it, ib->F, fl->f);
	else if (mv_dfib_spread(ib->df, ib->F, fl->f, e))
		return mv_err_prefix(e, "t = %.9g s", th);
	lap(ib, MV_IB_COST_SPREAD, &t0);
	if (ib->wall.n) {
		mv_wall_force(&ib->wall, dt, fl->rho, fl->u, fl->f);
		lap(ib, MV_IB_COST_WALL, &t0);
	}
	if (mv_fluid_step(fl, e))
		return 1;
	lap(ib, MV_IB_COST_FLUID, &t0);
	mean_u(ib, fl);
	if (velocity(ib, ib->um, ib->Ua, th, e))
		return 1;
#pragma omp parallel for simd schedule(static)
	for (i = 0; i < n3; i++)
		ib->X[i] += dt * ib->Ua[i];
	ib->time = mv_fluid_time(fl);
	lap(ib, MV_IB_COST_INTERP, &t0);
	if (ib->wall.n) {
		mv_wall_move(&ib->wall, dt, ib->um);
		lap(ib, MV_IB_COST_WALL, &t0);
	}
	if (prepare(ib, ib->X, ib->time, e))
		return 1;
	lap(ib, MV_IB_COST_WEIGHTS, &t0);
	if (velocity(ib, fl->u, ib->U, ib->time, e))
		return 1;
	lap(ib, MV_IB_COST_INTERP, &t0);
	return 0;
}

/* The targets' anchors at t = 0 into tx ty tz: a restart must not anchor
 * them at the moved vertices. */
static int
sync_targets(mv_ib *ib)
{
	static const char *const names[3] = {"tx", "ty", "tz"};
	mv_table *t = mv_stream_table(ib->s, "targets");
	long i;
	int d;

	if (!t || !ib->tg.n)
		return 0;
	for (d = 0; d < 3; d++) {
		double *c;
		if (mv_table_add_num(t, names[d]) < 0)
			return 1;
		c = mv_table_num(t, names[d]);
		for (i = 0; i < ib->tg.n; i++)
			c[i] = ib->tg.X0[3 * i + d];
	}
	return 0;
}

int
mv_ib_sync(mv_ib *ib, mv_err *e)
{
	mv_table *v = mv_stream_table(ib->s, "vertices"), *l = (mv_table *)ib->links;
	static const char *const names[3] = {"x", "y", "z"}, *const vel[3] = {"ux", "uy", "uz"};
	long i;
	int d;

	for (d = 0; d < 3; d++) {
		double *c = mv_table_num(v, names[d]), *u;
		if (mv_table_add_num(v, vel[d]) < 0)
			return mv_err_set(e, "structure: out of memory");
		u = mv_table_num(v, vel[d]);
		for (i = 0; i < ib->n; i++)
			c[i] = ib->X[3 * i + d], u[i] = ib->U[3 * i + d];
	}
	if (mv_meta_set(ib->s, "time", "%.17g", ib->time) || sync_targets(ib))
		return mv_err_set(e, "structure: out of memory");
	if (!l || !l->n)
		return 0;
	if (mv_ib_force(ib, ib->X, ib->U, ib->time, ib->F, e))
		return 1;
	if (mv_table_add_num(l, "tension") < 0 || mv_table_add_num(l, "length") < 0)
		return mv_err_set(e, "structure: out of memory");
	memcpy(mv_table_num(l, "tension"), ib->T, (size_t)l->n * sizeof *ib->T);
	memcpy(mv_table_num(l, "length"), ib->L, (size_t)l->n * sizeof *ib->L);
	return 0;
}

int
mv_ib_restore(mv_ib *ib, mv_err *e)
{
	static const char *const vel[3] = {"ux", "uy", "uz"};
	const mv_table *v = mv_stream_table(ib->s, "vertices");
	long i;
	int d;

	if (mv_meta_double(ib->s, "time", &ib->time, e))
		return mv_err_prefix(e, "structure restart");
	for (d = 0; d < 3; d++) {
		const double *u = mv_table_num(v, vel[d]);
		if (!u)
			return mv_err_set(e, "structure restart: no vertex column %s", vel[d]);
		for (i = 0; i < ib->n; i++)
			ib->U[3 * i + d] = u[i];
	}
	return 0;
}

double
mv_ib_area(const mv_ib *ib, int a, int b, int ncurves)
{
	const double *la, *lb;
	double sum = 0;
	long r;

	if (!ib->links || !ncurves)
		return 0;
	la = mv_table_num(ib->links, "a"), lb = mv_table_num(ib->links, "b");
	for (r = 0; r < ib->links->n; r++) {
		const double *p = ib->X + 3 * (long)la[r], *q = ib->X + 3 * (long)lb[r];
		sum += p[a] * q[b] - q[a] * p[b];
	}
	return 0.5 * sum / ncurves;
}

/* The pressure the divergence-free spread leaves to the structure:
 * phi = L^-1 D S F with the paper's S at the last step's X^{n+1/2} and F,
 * the gradient part of the force, which the standard coupling's pressure
 * carries.  NULL when out of memory. */
static double *
load_pressure(mv_ib *ib, const mv_grid *g)
{
	double *f[3] = {NULL, NULL, NULL}, *phi = mv_grid_alloc(&g->p);
	mv_err e;
	int c, ok = phi != NULL;

	for (c = 0; c < g->dim; c++)
		ok &= (f[c] = mv_grid_alloc(&g->u[c])) != NULL;
	if (ok && !mv_interact_prepare(&ib->it, ib->n, ib->Xh, &e)) {
		mv_interact_spread(&ib->it, ib->F, f);
		mv_grid_div(g, f, phi);
		ok = !mv_stokes_solve(g, &g->p, phi, 0, -1, &e);
	}
	for (c = 0; c < g->dim; c++)
		mv_grid_dealloc(f[c]);
	if (!ok) {
		mv_grid_dealloc(phi);
		return NULL;
	}
	return phi;
}

double
mv_ib_pressure_jump(mv_ib *ib, const mv_fluid *fl, double band)
{
	const mv_grid *g = &fl->g;
	const mv_stag *ps = &g->p;
	double c[2] = {0, 0}, rmin = INFINITY, rmax = 0, in = 0, out = 0, pq;
	double *phi = ib->df ? load_pressure(ib, g) : NULL;
	long i, q, nin = 0, nout = 0;

	if (ib->df && !phi)
		return NAN;

	for (i = 0; i < ib->n; i++)
		c[0] += ib->X[3 * i] / ib->n, c[1] += ib->X[3 * i + 1] / ib->n;
	for (i = 0; i < ib->n; i++) {
		double r = hypot(ib->X[3 * i] - c[0], ib->X[3 * i + 1] - c[1]);
		rmin = fmin(rmin, r), rmax = fmax(rmax, r);
	}
	for (q = 0; q < ps->size; q++) {
		int ix = (int)(q % ps->m[0]), iy = (int)(q / ps->m[0] % ps->m[1]);
		double r = hypot(mv_grid_coord(g, ps, 0, ix) - c[0], mv_grid_coord(g, ps, 1, iy) - c[1]);
		pq = fl->p[q] + (phi ? phi[q] : 0);
		if (r < rmin - band)
			in += pq, nin++;
		else if (r > rmax + band)
			out += pq, nout++;
	}
	mv_grid_dealloc(phi);
	return nin && nout ? in / nin - out / nout : NAN;
}

/* The stiffness link r adds to each of its ends (dyn/cm): dT/dL, and T/L
 * (a stretched link is also stiff sideways); its length into *L. */
static double
link_stiffness(const mv_ib *ib, const double *la, const double *lb, long r, double *L)
{
	const double *p = ib->X + 3 * (long)la[r], *q = ib->X + 3 * (long)lb[r];
	double dT, t;

	*L = sqrt((q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) +
	          (q[2] - p[2]) * (q[2] - p[2]));
	t = mv_law_tension(&ib->law[r], *L, &dT);
	return fmax(dT, *L > 0 ? t / *L : dT);
}

/* The limiting vertex's stiffness by element: its targets, and its links
 * by their kind (the kind word column; "links" for a link without one).
 * 1 when out of memory. */
static int
dt_limit(const mv_ib *ib, long v, double K, mv_ib_dt_limit *lim)
{
	const double *la = ib->law ? mv_table_num(ib->links, "a") : NULL;
	const double *lb = ib->law ? mv_table_num(ib->links, "b") : NULL;
	const mv_col *kind = ib->law ? mv_table_word(ib->links, "kind") : NULL;
	int nk = 1 + (kind ? kind->ndict : 0), best = -1;   /* bucket 0: no kind */
	double *share = mv_alloc((size_t)nk, sizeof *share), L;
	long r;

	if (!share)
		return 1;
	*lim = (mv_ib_dt_limit){.vertex = v, .k_total = K};
	snprintf(lim->kind, sizeof lim->kind, "none");
	for (r = 0; r < ib->tg.n; r++)
		if (ib->tg.v[r] == v)
			lim->k_targets += ib->tg.k[r];
	for (r = 0; la && r < ib->links->n; r++)
		if ((long)la[r] == v || (long)lb[r] == v)
			share[kind ? kind->code[r] + 1 : 0] += link_stiffness(ib, la, lb, r, &L);
	for (int c = 0; c < nk; c++)
		if (share[c] > 0 && (best < 0 || share[c] > share[best]))
			best = c;
	if (best >= 0) {
		lim->k_kind = share[best];
		snprintf(lim->kind, sizeof lim->kind, "%s", best ? kind->dict[best - 1] : "links");
	}
	free(share);
	return 0;
}

double
mv_ib_dt_estimate(const mv_ib *ib, double rho, double h, int dim, mv_ib_dt_limit *lim)
{
	double *K = mv_alloc((size_t)ib->n, sizeof *K), *ds = mv_alloc((size_t)ib->n, sizeof *ds);
	double best = INFINITY, L;
	long *deg = mv_alloc((size_t)ib->n, sizeof *deg), r, i, at = -1;

	if (!K || !ds || !deg) {
		free(K), free(ds), free(deg);
		return NAN;
	}
	if (ib->law) {
		const double *la = mv_table_num(ib->links, "a"), *lb = mv_table_num(ib->links, "b");
		for (r = 0; r < ib->links->n; r++) {
			long ends[2] = {(long)la[r], (long)lb[r]};
			double k = link_stiffness(ib, la, lb, r, &L);
			for (int j = 0; j < 2; j++)
				K[ends[j]] += k, ds[ends[j]] += L, deg[ends[j]]++;
		}
	}
	for (r = 0; r < ib->tg.n; r++)
		K[ib->tg.v[r]] += ib->tg.k[r];
	for (i = 0; i < ib->n; i++) {
		double s = deg[i] ? fmin(ds[i] / deg[i], h) : h, m = rho * pow(h, dim) * pow(s / h, dim - 1);
		if (K[i] > 0 && sqrt(m / (4 * K[i])) < best)
			best = sqrt(m / (4 * K[i])), at = i;
	}
	if (lim)
		lim->vertex = -1;
	if (lim && at >= 0 && dt_limit(ib, at, K[at], lim))
		best = NAN;   /* out of memory, as above */
	free(K), free(ds), free(deg);
	return best;
}
