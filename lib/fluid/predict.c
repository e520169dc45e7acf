/* predict.c: the predictor of the fluid step (fluid.h), the first half
 * of the step before the pressure solve: per component c
 *   E^n = -rho (u . grad) u_c [+ mu L u_c with explicit viscosity],
 *   w_c = rho/dt u_c + (mu/2) L u_c + 3/2 E^n - 1/2 E^{n-1} + f_c + F_c - G_c p
 *         (implicit viscosity: the right-hand side of its solves), or
 *   w_c = u_c + dt/rho (3/2 E^n - 1/2 E^{n-1} + f_c + F_c - G_c p) (explicit),
 * E^{n-1} replaced by E^n on the way (Euler on the first step).
 *
 * mv_fluid_predict is the cache-blocked sweep the step uses: the rows of
 * a band at one plane at a time, the advection by the ring of padded
 * planes (advect_ring.h), D u* fused in where it is final.
 * mv_fluid_predict_ref is the same arithmetic row by row on one thread,
 * D u* after the whole sweep: the tests check the two give the same
 * bits. */
#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <string.h>

#include "fluid/advect_ring.h"
#include "base/err.h"
#include "base/fft.h"
#include "fluid/fluid.h"
#include "fluid/grid.h"
#include "fluid/grid_rows.h"
#include "fluid/predict.h"
#include "base/simd.h"

/* The sweep's state, kept from step to step (made on the first). */
struct mv_predict {
	mv_advect_coef adv;        /* the advection's constants, made each step */
	unsigned char *div_done;   /* per cell row: D u* made in the sweep */
	int band;                  /* rows per band; 0: as many as fit in L2 */
	double *tile_mem;          /* the per-thread buffers, tile_len doubles */
	long tile_len;
};

static int
pred_alloc(mv_fluid *fl)
{
	if (fl->pred)
		return 0;
	if (!(fl->pred = calloc(1, sizeof *fl->pred)))
		return 1;
	if (!(fl->pred->div_done = calloc((size_t)mv_grid_rows(&fl->g.p), 1))) {
		free(fl->pred), fl->pred = NULL;
		return 1;
	}
	return 0;
}

void
mv_fluid_predict_free(mv_fluid *fl)
{
	if (!fl->pred)
		return;
	free(fl->pred->div_done);
	mv_fft_free(fl->pred->tile_mem);
	free(fl->pred);
	fl->pred = NULL;
}

int
mv_fluid_predict_band(mv_fluid *fl, int rows)
{
	if (pred_alloc(fl))
		return 1;
	fl->pred->band = rows;
	return 0;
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

/* D u* on the cell rows [r0, r1) into phi (the pressure solve's input). */
static void
div_phi(mv_fluid *fl, long r0, long r1)
{
	mv_grid_div_rows(&fl->g, fl->w, r0, r1, fl->phi);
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
			div_phi(fl, run, r);
			memset(fl->pred->div_done + run, 1, (size_t)(r - run));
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

	if (fl->pred->band > 0)
		return fl->pred->band < ny ? fl->pred->band : ny;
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
					mv_advect_band(g, &tb->ring, &fl->pred->adv, c, s->k, ja, jb, tb->e,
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

	if (need <= fl->pred->tile_len)
		return 0;
	mv_fft_free(fl->pred->tile_mem);
	fl->pred->tile_len = 0;
	if (!(fl->pred->tile_mem = mv_fft_alloc(need)))
		return 1;
	fl->pred->tile_len = need;
	return 0;
}

/* This thread's tile_bufs in fl's memory. */
static void
tile_bufs_init(mv_fluid *fl, int id, tile_bufs *tb)
{
	const mv_grid *g = &fl->g;
	int band = band_rows(fl);
	double *mem = fl->pred->tile_mem + (long)id * tile_doubles(g, band);

	mv_advect_ring_init(&tb->ring, g, band, mem);
	mem += mv_advect_ring_doubles(g, band);
	tb->e = mem;
	tb->lap = mem + (long)band * tb->ring.stride;
}

/* The predictor of every component in one sweep over the cell rows, tile
 * by tile (a band of band_rows rows at one plane: the components share
 * the ring's planes of u and the rows of p while they are in cache).
 * With fuse_div (explicit viscosity: u* is final here), D u* of each
 * cell row follows as soon as this thread has the rows it reads (a plane later, while they are in
 * cache); the few rows whose neighbours are in the next band at the
 * thread's last plane or another thread's wait for the barrier.  Which
 * rows wait depends on the thread count, their values do not. */
int
mv_fluid_predict(mv_fluid *fl, int fuse_div, mv_err *e)
{
	const mv_grid *g = &fl->g;
	const mv_stag *ps = &g->p;
	long rows = mv_grid_rows(ps);
	int any_explicit = fl->convect || fl->visc == MV_VISC_EXPLICIT;

	if (pred_alloc(fl) || tile_alloc(fl, omp_get_max_threads()))
		return mv_err_set(e, "fluid: out of memory for the predictor's buffers");
	mv_advect_coef_init(g, -fl->rho, fl->visc == MV_VISC_IMPLICIT ? 1 : fl->mu, &fl->pred->adv);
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
				int left = r < s.r1 && !fl->pred->div_done[r];
				if (left && run < 0)
					run = r;
				if (!left && run >= 0)
					div_phi(fl, run, r), run = -1;
			}
			memset(fl->pred->div_done + s.r0, 0, (size_t)(s.r1 - s.r0));
		}
	}
	return 0;
}

int
mv_fluid_predict_ref(mv_fluid *fl, int fuse_div, mv_err *e)
{
	const mv_grid *g = &fl->g;
	int ny = g->p.cnt[1], nz = g->p.cnt[2], any_explicit = fl->convect || fl->visc == MV_VISC_EXPLICIT;
	int impl = fl->visc == MV_VISC_IMPLICIT, stride = mv_advect_ring_stride(g), j, k, c;
	double *mem = mv_fft_alloc(mv_advect_ring_doubles(g, 1) + 2L * stride), *er, *lr;
	mv_advect_ring ring;
	mv_advect_coef adv;

	if (!mem)
		return mv_err_set(e, "fluid: out of memory for the predictor's buffers");
	er = mem + mv_advect_ring_doubles(g, 1), lr = er + stride;
	mv_advect_ring_init(&ring, g, 1, mem);
	mv_advect_coef_init(g, -fl->rho, impl ? 1 : fl->mu, &adv);
	for (k = 0; k < nz; k++)
		for (j = 0; j < ny; j++) {
			if (fl->convect)
				mv_advect_ring_load(&ring, g, fl->u, j, j + 1, k);
			for (c = 0; c < g->dim; c++) {
				if (fl->convect)
					mv_advect_band(g, &ring, &adv, c, k, j, j + 1, er, impl ? lr : NULL);
				predictor_rows(fl, c, k, j, j + 1, fl->convect ? er : NULL,
				               fl->convect && impl ? lr : NULL, stride, any_explicit);
			}
		}
	if (fuse_div)
		div_phi(fl, 0, mv_grid_rows(&g->p));
	mv_fft_free(mem);
	return 0;
}
