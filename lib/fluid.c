/* fluid.c: the Navier-Stokes step of fluid.h, its diagnostics and guard. */
#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <string.h>

#include "mv.h"

static const char axis_name[] = "xyz";

int
mv_fluid_init(mv_fluid *fl, const mv_fluid_opts *o, mv_err *e)
{
	double hmin = INFINITY;
	int c, d;

	*fl = (mv_fluid){0};
	if (!(o->rho > 0) || !(o->mu >= 0) || !(o->dt > 0) || !isfinite(o->rho + o->mu + o->dt))
		return mv_err_set(e, "fluid: need rho > 0, mu >= 0, dt > 0 (got %g, %g, %g)", o->rho,
		                  o->mu, o->dt);
	if (mv_grid_init(&fl->g, o->dim, o->n, o->h, o->lo, o->bc, e))
		return 1;
	fl->rho = o->rho, fl->mu = o->mu, fl->dt = o->dt, fl->convect = o->convect;
	for (d = 0; d < o->dim; d++)
		hmin = fmin(hmin, o->h[d]);
	fl->visc_number = o->mu * o->dt / (o->rho * hmin * hmin);
	fl->visc = o->visc;
	if (fl->visc == MV_VISC_AUTO)
		fl->visc = fl->visc_number <= o->explicit_limit ? MV_VISC_EXPLICIT : MV_VISC_IMPLICIT;
	for (c = 0; c < fl->g.dim; c++) {
		const mv_stag *s = &fl->g.u[c];
		if (!(fl->u[c] = mv_grid_alloc(s)) || !(fl->f[c] = mv_grid_alloc(s)) ||
		    !(fl->eold[c] = mv_grid_alloc(s)) || !(fl->w[c] = mv_grid_alloc(s)))
			return mv_err_set(e, "fluid: out of memory");
	}
	if (!(fl->p = mv_grid_alloc(&fl->g.p)) || !(fl->div = mv_grid_alloc(&fl->g.p)) ||
	    !(fl->phi = mv_grid_alloc(&fl->g.p)) ||
	    !(fl->div_done = calloc((size_t)mv_grid_rows(&fl->g.p), 1)))
		return mv_err_set(e, "fluid: out of memory");
	for (d = 0; d < o->dim; d++)
		fl->exact |= o->exact && o->bc[d] != MV_BC_PERIODIC && fl->visc == MV_VISC_IMPLICIT;
	for (c = 0; c < 6 && fl->exact; c++)
		if ((c < 3 && !(fl->cgp[c] = mv_grid_alloc(&fl->g.p))) ||
		    (c % 3 < fl->g.dim && !(fl->cgu[c] = mv_grid_alloc(&fl->g.u[c % 3]))))
			return mv_err_set(e, "fluid: out of memory");
	return 0;
}

void
mv_fluid_free(mv_fluid *fl)
{
	int c;

	for (c = 0; c < 3; c++) {
		mv_fft_free(fl->u[c]);
		mv_fft_free(fl->f[c]);
		mv_fft_free(fl->eold[c]);
		mv_fft_free(fl->w[c]);
	}
	for (c = 0; c < 6; c++) {
		if (c < 3)
			mv_fft_free(fl->cgp[c]);
		mv_fft_free(fl->cgu[c]);
	}
	mv_fft_free(fl->p);
	mv_fft_free(fl->div);
	mv_fft_free(fl->phi);
	free(fl->div_done);
	mv_fft_free(fl->tile_mem);
	mv_grid_free(&fl->g);
	*fl = (mv_fluid){0};
}

double
mv_fluid_time(const mv_fluid *fl)
{
	return fl->t_base + (double)(fl->step - fl->step_base) * fl->dt;
}

/* The arrays and constants of component c that the predictor's combine
 * reads, made once per call of predictor_rows. */
typedef struct {
	const double *u, *f;
	double *e, *w;
	double a, b, rho, dt, mu, F, gs;
} comb;

/* w = the right-hand side (implicit) or u* (explicit) on one pass of a
 * row, from en = E^n and lap = L u_c (implicit) of the pass, E^{n-1} in
 * eold (replaced by E^n on the way: nothing else reads it, so one array
 * holds both), the body forces and the pressure gradient (hi - lo) / h;
 * the flags select the loop.  Without force, f holds +0 everywhere:
 * adding the constant +0 in its place gives the same bits without
 * reading f. */
static inline __attribute__((always_inline)) void
combine_loop(const comb *cb, long at, int len, const double *en, const double *lap,
             const double *hi, const double *lo, int impl, int any_explicit, int force)
{
	const double *u = cb->u + at, *f = cb->f + at;
	double *e = cb->e + at, *w = cb->w + at, rho = cb->rho, dt = cb->dt, mu = cb->mu;
	double a = cb->a, b = cb->b, F = cb->F, gs = cb->gs;

#pragma omp simd
	for (int i = 0; i < len; i++) {
		double ex = 0, fi = force ? f[i] : 0.0;
		if (any_explicit) {
			ex = a * en[i] + b * e[i];
			e[i] = en[i];
		}
		w[i] = (impl ? rho / dt * u[i] + 0.5 * mu * lap[i] + ex + fi + F
		             : u[i] + dt / rho * (ex + fi + F)) +
		       gs * (hi[i] - lo[i]);
	}
}

/* combine_loop with its flags made constants. */
static inline __attribute__((always_inline)) void
combine(const comb *cb, long at, int len, const double *en, const double *lap, const double *hi,
        const double *lo, int impl, int any_explicit, int force)
{
	if (impl && any_explicit && force)
		combine_loop(cb, at, len, en, lap, hi, lo, 1, 1, 1);
	else if (impl && any_explicit)
		combine_loop(cb, at, len, en, lap, hi, lo, 1, 1, 0);
	else if (impl && force)
		combine_loop(cb, at, len, en, lap, hi, lo, 1, 0, 1);
	else if (impl)
		combine_loop(cb, at, len, en, lap, hi, lo, 1, 0, 0);
	else if (force)
		combine_loop(cb, at, len, en, lap, hi, lo, 0, 1, 1);
	else
		combine_loop(cb, at, len, en, lap, hi, lo, 0, 1, 0);
}

/* Rows ja .. jb - 1 of component c at plane k, pass by pass: E^n = -rho
 * (u . grad) u_c [+ mu L u_c with explicit viscosity] (with implicit
 * viscosity L u_c apart), from erows and lrows (row j at (j - ja) stride,
 * from mv_advect_band) with convection, else made here into buffers of
 * the pass; then w_c = the right-hand side (implicit) or u* before the
 * projection while they are in cache. */
MV_SIMD_CLONES static void
predictor_rows(mv_fluid *fl, int c, int k, int ja, int jb, const double *erows,
               const double *lrows, long stride, int any_explicit)
{
	const mv_grid *g = &fl->g;
	const mv_stag *s = &g->u[c];
	double buf[MV_ROW_PAD], enbuf[MV_ROW_CHUNK], lapbuf[MV_ROW_CHUNK];
	int impl = fl->visc == MV_VISC_IMPLICIT, t0, end = s->lo[0] + s->cnt[0], j, jlo, jhi;
	comb cb = {.u = fl->u[c], .f = fl->f[c], .e = fl->eold[c], .w = fl->w[c],
	           .a = fl->have_old ? 1.5 : 1, .b = fl->have_old ? -0.5 : 0, .rho = fl->rho,
	           .dt = fl->dt, .mu = fl->mu, .F = fl->force[c]};

	cb.gs = (impl ? -1 : -cb.dt / cb.rho) / g->h[c];
	if (k < s->lo[2] || k >= s->lo[2] + s->cnt[2])
		return;
	jlo = ja > s->lo[1] ? ja : s->lo[1];   /* the rows of unknowns among them */
	jhi = jb < s->lo[1] + s->cnt[1] ? jb : s->lo[1] + s->cnt[1];
	for (j = jlo; j < jhi; j++) {
		long base = j * s->st[1] + k * s->st[2];
		for (t0 = s->lo[0]; t0 < end; t0 += MV_ROW_CHUNK) {
			int len = end - t0 < MV_ROW_CHUNK ? end - t0 : MV_ROW_CHUNK;
			const double *hi, *lo, *en = enbuf, *lap = lapbuf;
			if (erows) {
				en = erows + (j - ja) * stride + (t0 - s->lo[0]);
				lap = impl ? lrows + (j - ja) * stride + (t0 - s->lo[0]) : NULL;
			} else {
				mv_grid_lap_pass(g, s, fl->u[c], j, k, t0, len, 0, impl ? 1 : fl->mu,
				                 impl ? lapbuf : enbuf);
			}
			mv_grid_grad_rows(g, c, fl->p, j, k, t0, len, buf, &hi, &lo);
			combine(&cb, base + t0, len, en, lap, hi, lo, impl, any_explicit, fl->f_used);
		}
	}
}

/* D u* on the cell rows [r0, r1) into phi (the pressure solve's input)
 * and, where mu2 != 0 (the rotational term), div. */
static void
divergence_rows(mv_fluid *fl, long r0, long r1, double mu2)
{
	long n = fl->g.p.cnt[0];

	mv_grid_div_rows(&fl->g, fl->w, r0, r1, fl->phi);
	if (mu2 != 0)
		for (long q = r0 * n; q < r1 * n; q++)
			fl->div[q] = fl->phi[q];
}

/* Where a thread's predictor sweep is: its cell rows [r0, r1), taken band
 * by band (y rows [j0, j1)), plane by plane; made up to row (j, k). */
typedef struct {
	long r0, r1;
	int j0, j1, j, k;
} sweep;

/* Whether the sweep has made the face rows (j, k) of w yet. */
static int
swept(const mv_grid *g, const sweep *s, int j, int k)
{
	long r = j + (long)k * g->p.cnt[1];

	if (r < s->r0 || r >= s->r1 || j >= s->j1)
		return 0;
	return j < s->j0 || k < s->k || (k == s->k && j <= s->j);
}

/* Whether the sweep has made the face rows of w that D u* on cell row
 * (j, k) reads: (j, k), y + 1 and z + 1 (wrapped on periodic axes). */
static int
div_ready(const mv_grid *g, const sweep *s, int j, int k)
{
	int ny = g->p.cnt[1], nz = g->p.cnt[2], jn = j, kn = k;

	if (j + 1 < ny)
		jn = j + 1;
	else if (g->bc[1] == MV_BC_PERIODIC)
		jn = 0;
	if (g->dim == 3 && k + 1 < nz)
		kn = k + 1;
	else if (g->dim == 3 && g->bc[2] == MV_BC_PERIODIC)
		kn = 0;
	return swept(g, s, j, k) && swept(g, s, jn, k) && swept(g, s, j, kn);
}

/* D u* on those cell rows (j, k), j in [ja, jb), whose inputs the sweep
 * has made, in runs of consecutive rows (marked in div_done, so the pass
 * after the sweep knows they are done). */
static void
divergence_try(mv_fluid *fl, const sweep *s, int ja, int jb, int k)
{
	long ny = fl->g.p.cnt[1], run = -1;

	for (int j = ja < 0 ? 0 : ja; k >= 0 && j <= jb; j++) {
		int ready = j < jb && div_ready(&fl->g, s, j, k);
		long r = j + k * ny;
		if (ready && run < 0)
			run = r;
		if (!ready && run >= 0) {
			divergence_rows(fl, run, r, 0);
			memset(fl->div_done + run, 1, (size_t)(r - run));
			run = -1;
		}
	}
}

/* Rows per band of the sweep: a band's tile_bufs (the ring's planes of
 * the components with two ghost rows either side, E and L of its rows)
 * fit in about BAND_BYTES of L2, so each plane of u is fetched from
 * memory once. */
enum { BAND_BYTES = 256 * 1024 };

/* Doubles per thread for tile_bufs with bands of band rows. */
static long
tile_doubles(const mv_grid *g, int band)
{
	return mv_advect_ring_doubles(g, band) + 2L * band * mv_advect_ring_stride(g);
}

static int
band_rows(const mv_fluid *fl)
{
	const mv_grid *g = &fl->g;
	int ny = g->p.cnt[1], b = ny, bands;

	if (fl->band > 0)
		return fl->band < ny ? fl->band : ny;
	while (b > 4 && tile_doubles(g, b) * (long)sizeof(double) > BAND_BYTES)
		b--;
	bands = (ny + b - 1) / b;
	return (ny + bands - 1) / bands;
}

/* A thread's buffers for the sweep: the ring, and E and L of a tile's
 * rows of one component (the ring's stride a row). */
typedef struct {
	mv_advect_ring ring;
	double *e, *lap;
} tile_bufs;

/* The predictor rows of one sweep (cell rows; every row of unknown faces
 * is one), tile by tile: a band's rows at one plane.  With convection E
 * of the tile first, per component (mv_advect_band), then row by row the
 * rest, with D u* fused where fuse_div says: in 3D of cell row (j, k - 1)
 * once (j, k) is made (and of the band's previous row there at a band's
 * first row), in 2D of row j - 1. */
static void
sweep_rows(mv_fluid *fl, sweep *s, tile_bufs *tb, int any_explicit, int fuse_div)
{
	const mv_grid *g = &fl->g;
	int ny = g->p.cnt[1], band = band_rows(fl), three = g->dim == 3, c;
	int kfirst = (int)(s->r0 / ny), klast = (int)((s->r1 - 1) / ny);
	int impl = fl->visc == MV_VISC_IMPLICIT;

	for (s->j0 = 0; s->j0 < ny; s->j0 += band) {
		s->j1 = s->j0 + band < ny ? s->j0 + band : ny;
		for (s->k = kfirst; s->k <= klast; s->k++) {
			long kb = (long)s->k * ny;
			int ja = s->j0 > s->r0 - kb ? s->j0 : (int)(s->r0 - kb);
			int jb = s->j1 < s->r1 - kb ? s->j1 : (int)(s->r1 - kb);
			if (ja >= jb)
				continue;
			if (fl->convect)
				mv_advect_ring_load(&tb->ring, g, fl->u, s->j0, s->j1, s->k);
			for (c = 0; c < g->dim; c++) {
				if (fl->convect)
					mv_advect_band(g, &tb->ring, &fl->adv, c, s->k, ja, jb, tb->e,
					               impl ? tb->lap : NULL);
				predictor_rows(fl, c, s->k, ja, jb, fl->convect ? tb->e : NULL,
				               fl->convect && impl ? tb->lap : NULL, tb->ring.stride,
				               any_explicit);
			}
			s->j = jb - 1;   /* the tile is made */
			if (fuse_div && three)
				divergence_try(fl, s, ja == s->j0 ? ja - 1 : ja, jb, s->k - 1);
			else if (fuse_div)
				divergence_try(fl, s, ja - 1, jb - 1, s->k);
		}
	}
}

/* Makes fl's per-thread sweep buffers (once, or for more threads). */
static int
tile_alloc(mv_fluid *fl, int threads)
{
	long need = (long)threads * tile_doubles(&fl->g, band_rows(fl));

	if (need <= fl->tile_len)
		return 0;
	mv_fft_free(fl->tile_mem);
	fl->tile_len = 0;
	if (!(fl->tile_mem = mv_fft_alloc(need)))
		return 1;
	fl->tile_len = need;
	return 0;
}

/* This thread's tile_bufs in fl's memory. */
static void
tile_bufs_init(mv_fluid *fl, int id, tile_bufs *tb)
{
	const mv_grid *g = &fl->g;
	int band = band_rows(fl);
	double *mem = fl->tile_mem + (long)id * tile_doubles(g, band);

	mv_advect_ring_init(&tb->ring, g, band, mem);
	mem += mv_advect_ring_doubles(g, band);
	tb->e = mem;
	tb->lap = mem + (long)band * tb->ring.stride;
}

/* The predictor of every component in one sweep over the cell rows, tile
 * by tile (a band of band_rows rows at one plane: the components share
 * the ring's planes of u and the rows of p while they are in cache).
 * With fuse_div (explicit
 * viscosity: u* is final here), D u* of each cell row follows as soon as
 * this thread has the rows it reads (a plane later, while they are in
 * cache); the few rows whose neighbours are in the next band at the
 * thread's last plane or another thread's wait for the barrier.  Which
 * rows wait depends on the thread count, their values do not. */
static int
predictor(mv_fluid *fl, int any_explicit, int fuse_div, mv_err *e)
{
	const mv_grid *g = &fl->g;
	const mv_stag *ps = &g->p;
	long rows = mv_grid_rows(ps);

	if (tile_alloc(fl, omp_get_max_threads()))
		return mv_err_set(e, "fluid: out of memory for the predictor's buffers");
	mv_advect_coef_init(g, -fl->rho, fl->visc == MV_VISC_IMPLICIT ? 1 : fl->mu, &fl->adv);
#pragma omp parallel
	{
		sweep s = {0};
		tile_bufs tb;
		mv_thread_rows(rows, &s.r0, &s.r1);
		tile_bufs_init(fl, omp_get_thread_num(), &tb);
		if (s.r0 < s.r1)
			sweep_rows(fl, &s, &tb, any_explicit, fuse_div);
		if (fuse_div) {
#pragma omp barrier
			for (long r = s.r0, run = -1; r <= s.r1; r++) {
				int left = r < s.r1 && !fl->div_done[r];
				if (left && run < 0)
					run = r;
				if (!left && run >= 0)
					divergence_rows(fl, run, r, 0), run = -1;
			}
			memset(fl->div_done + s.r0, 0, (size_t)(s.r1 - s.r0));
		}
	}
	return 0;
}

/* After the pressure solve, one sweep over the cell rows, a plane of
 * them at a time (whose rows of phi the components share while in
 * cache): w = u* - (dt/rho) G phi in place on the face rows of each
 * component (every unknown face row is a cell row; in place, no line of a
 * separate u is fetched only to be overwritten), and p += phi - mu2 D u*
 * on the cell rows (one run of cells: p stores the cells only). */
MV_SIMD_CLONES static void
correct(mv_fluid *fl, double mu2)
{
	const mv_grid *g = &fl->g;
	const mv_stag *ps = &g->p;
	const double *phi = fl->phi, *div = fl->div;
	double *p = fl->p, sc = -fl->dt / fl->rho;
	long rows = mv_grid_rows(ps), n = ps->cnt[0], ny = ps->cnt[1];

#pragma omp parallel
	{
		long r0, r1;
		mv_thread_rows(rows, &r0, &r1);
		for (long ra = r0; ra < r1; ra += ny) {
			long rb = ra + ny < r1 ? ra + ny : r1;
			for (int c = 0; c < g->dim; c++)
				mv_grid_grad_add_rows(g, c, phi, sc, ra, rb, fl->w[c]);
			if (mu2 != 0) {
#pragma omp simd
				for (long q = ra * n; q < rb * n; q++)
					p[q] += phi[q] - mu2 * div[q];
			} else {
#pragma omp simd
				for (long q = ra * n; q < rb * n; q++)
					p[q] += phi[q];
			}
		}
	}
}

/* u = u* - (dt/rho) G phi with L_p phi = (rho/dt) D u*; p updated.
 * have_div: the predictor has put D u* in phi already. */
static int
project(mv_fluid *fl, int have_div, mv_err *e)
{
	const mv_grid *g = &fl->g;
	const mv_stag *ps = &g->p;
	double mu2 = fl->visc == MV_VISC_IMPLICIT ? 0.5 * fl->mu : 0;

	if (!have_div)
#pragma omp parallel
	{
		long r0, r1;
		mv_thread_rows(mv_grid_rows(ps), &r0, &r1);
		divergence_rows(fl, r0, r1, mu2);
	}
	if (mv_stokes_solve(g, ps, fl->phi, 0, -fl->dt / fl->rho, e))
		return 1;
	correct(fl, mu2);
	return 0;
}

int
mv_fluid_step(mv_fluid *fl, mv_err *e)
{
	const mv_grid *g = &fl->g;
	int c, any_explicit = fl->convect || fl->visc == MV_VISC_EXPLICIT;
	int fuse_div = fl->visc == MV_VISC_EXPLICIT && !fl->exact;

	if (predictor(fl, any_explicit, fuse_div, e))
		return mv_err_prefix(e, "step %ld", fl->step + 1);
	for (c = 0; c < g->dim; c++) {
		if (fl->visc == MV_VISC_IMPLICIT &&
		    mv_stokes_solve(g, &g->u[c], fl->w[c], fl->rho / fl->dt, 0.5 * fl->mu, e))
			return mv_err_prefix(e, "step %ld: velocity %c solve", fl->step + 1, axis_name[c]);
	}
	if (fl->exact ? mv_coupled_solve(fl, e) : project(fl, fuse_div, e))
		return mv_err_prefix(e, "step %ld: pressure solve", fl->step + 1);
	for (c = 0; c < g->dim; c++) {   /* u^{n+1} is in w (0 off the unknowns, as u) */
		double *t = fl->u[c];
		fl->u[c] = fl->w[c], fl->w[c] = t;
	}
	fl->have_old = any_explicit;
	fl->step++;
	return 0;
}

/* Sum of squares (NaN propagates) and max |v| over the stored points. */
static void
norms(const mv_stag *s, const double *v, double *sumsq, double *amax)
{
	double ss = 0, am = 0;
	long q;

#pragma omp parallel for schedule(static) reduction(+ : ss) reduction(max : am)
	for (q = 0; q < s->size; q++) {
		ss += v[q] * v[q];
		am = fmax(am, fabs(v[q]));
	}
	*sumsq = ss, *amax = am;
}

/* Tangential velocity the correction -(dt/rho) G_c phi leaves on the
 * walls normal to axis d, extrapolated linearly from the first two
 * layers of c-faces. */
static double
wall_slip(const mv_fluid *fl, int c, int d)
{
	const mv_grid *g = &fl->g;
	const mv_stag *s = &g->u[c], *ps = &g->p;
	double worst = 0, f = fl->dt / (fl->rho * g->h[c]);
	long r, rows = mv_grid_rows(s);

	for (r = 0; r < rows; r++) {
		int i, ijk[3], side;
		long base = mv_grid_row(s, r, &ijk[1], &ijk[2]);
		for (i = s->lo[0]; i < s->lo[0] + s->cnt[0]; i++) {
			ijk[0] = i;
			for (side = 0; side < 2; side++) {
				int at = side ? g->n[d] - 1 : 0, in = side ? g->n[d] - 2 : 1, layer;
				double gr[2];
				if (ijk[d] != at)
					continue;
				for (layer = 0; layer < 2; layer++) {
					int idx[3] = {ijk[0], ijk[1], ijk[2]};
					long pq;
					idx[d] = layer ? in : at;
					pq = idx[0] + idx[1] * ps->st[1] + idx[2] * ps->st[2];
					gr[layer] = fl->phi[pq] - fl->phi[pq + ps->nb[c][1 * ps->m[c] + idx[c]]];
				}
				worst = fmax(worst, f * fabs(1.5 * gr[0] - 0.5 * gr[1]));
			}
		}
		(void)base;
	}
	return worst;
}

void
mv_fluid_diag_get(mv_fluid *fl, mv_fluid_diag *d)
{
	const mv_grid *g = &fl->g;
	double vol = 1, ss, am, dummy;
	int c, a;

	*d = (mv_fluid_diag){.t = mv_fluid_time(fl)};
	for (a = 0; a < g->dim; a++)
		vol *= g->h[a];
	for (c = 0; c < g->dim; c++) {
		norms(&g->u[c], fl->u[c], &ss, &am);
		d->ke += 0.5 * fl->rho * vol * ss;
		d->umax = fmax(d->umax, am);
		d->cfl += fl->dt * am / g->h[c];
		for (a = 0; a < g->dim && fl->visc == MV_VISC_IMPLICIT && !fl->exact; a++)
			if (a != c && g->bc[a] != MV_BC_PERIODIC)
				d->slip = fmax(d->slip, wall_slip(fl, c, a));
	}
	mv_grid_div(g, fl->u, fl->div);
	norms(&g->p, fl->div, &dummy, &d->divmax);
}

double
mv_fluid_flux(const mv_fluid *fl, int c, int i)
{
	const mv_grid *g = &fl->g;
	const mv_stag *s = &g->u[c];
	double sum = 0, area = 1;
	long q;
	int a;

	for (a = 0; a < g->dim; a++)
		if (a != c)
			area *= g->h[a];
	for (q = 0; q < s->size; q++) {
		int idx = (int)(q / s->st[c] % s->m[c]);
		if (idx == i)
			sum += fl->u[c][q];
	}
	return sum * area;
}

/* The straightener on component c: only the planes normal to axis within
 * h of at carry it (two or three of them), so only those are visited.
 * L > 0: the axis is periodic with that length. */
static void
straighten(mv_fluid *fl, int c, int axis, double at, double eta, double ref, double L)
{
	const mv_grid *g = &fl->g;
	const mv_stag *s = &g->u[c];
	double h = g->h[axis], *u = fl->u[c], *f = fl->f[c];
	int b = (axis + 1) % 3, e = (axis + 2) % 3, a;

	for (a = s->lo[axis]; a < s->lo[axis] + s->cnt[axis]; a++) {
		double d = mv_grid_coord(g, s, axis, a) - at, w;
		if (L > 0)
			d -= L * floor(d / L + 0.5);
		if (!(fabs(d) < h))
			continue;
		w = eta * 0.5 * (1 + cos(M_PI * d / h));
		for (int ie = s->lo[e]; ie < s->lo[e] + s->cnt[e]; ie++)
			for (int ib = s->lo[b]; ib < s->lo[b] + s->cnt[b]; ib++) {
				long q = a * s->st[axis] + ib * s->st[b] + ie * s->st[e];
				f[q] -= w * (u[q] - ref);
			}
	}
}

void
mv_fluid_straightener(mv_fluid *fl, int axis, double at, double eta, double wbar)
{
	const mv_grid *g = &fl->g;
	const mv_stag *sa = &g->u[axis];
	double h = g->h[axis], L = g->n[axis] * h;
	long q;
	int c, periodic = g->bc[axis] == MV_BC_PERIODIC;

	if (isnan(wbar)) {
		wbar = 0;
		for (q = 0; q < sa->size; q++)
			wbar += fl->u[axis][q];
		wbar /= sa->size;
	}
	fl->f_used = 1;
	for (c = 0; c < g->dim; c++)
		straighten(fl, c, axis, at, eta, c == axis ? wbar : 0, periodic ? L : 0);
}

int
mv_fluid_guard(const mv_fluid *fl, double cfl_max, mv_err *e)
{
	const mv_grid *g = &fl->g;
	double cfl = 0, ss, am[3];
	int c, at[3];

	for (c = 0; c < g->dim; c++) {
		norms(&g->u[c], fl->u[c], &ss, &am[c]);
		if (!isfinite(ss)) {
			mv_grid_absmax(&g->u[c], fl->u[c], at);
			return mv_err_set(e, "step %ld, t = %.9g s: velocity %c is not finite at face (%d, %d, %d)",
			                  fl->step, mv_fluid_time(fl), axis_name[c], at[0], at[1], at[2]);
		}
		cfl += fl->dt * am[c] / g->h[c];
	}
	if (cfl <= cfl_max)
		return 0;
	for (c = 1, at[0] = 0; c < g->dim; c++)
		if (am[c] / g->h[c] > am[at[0]] / g->h[at[0]])
			at[0] = c;
	c = at[0];
	mv_grid_absmax(&g->u[c], fl->u[c], at);
	return mv_err_set(e, "step %ld, t = %.9g s: CFL %.3g > limit %g (|%c velocity| %.4g cm/s at face (%d, %d, %d))",
	                  fl->step, mv_fluid_time(fl), cfl, cfl_max, axis_name[c], am[c], at[0], at[1], at[2]);
}
