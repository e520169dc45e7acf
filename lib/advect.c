/* advect.c: upwind-biased advective-form convection on the MAC grid.
 * Second order overall (the velocity average is), third order in the
 * derivative, and dissipative enough to stay bounded at Re ~ 3000 on
 * coarse grids (the paper's run used upwind PPM in advective form).
 *
 * Per row one vector loop over all directions: the x neighbours come from
 * copies of the rows padded with their ghosts, so no point reads a
 * neighbour table and every offset is a row constant. */
#include <math.h>
#include <string.h>

#include "mv.h"


/* One axis' neighbour offsets and parities at one point (o = -2..2). */
typedef struct {
	long off[5];
	double sg[5];
} nbrs;

static const nbrs plain = {{-2, -1, 0, 1, 2}, {1, 1, 1, 1, 1}};

static inline void
nbrs_at(const mv_stag *s, int d, int i, nbrs *n)
{
	int o;

	for (o = 0; o < 5; o++) {
		n->off[o] = s->nb[d][o * s->m[d] + i];
		n->sg[o] = s->sg[d][o * s->m[d] + i];
	}
}

/* a d u / d x_d at q, upwind-biased by the sign of a (ih = 1 / 12h). */
static inline double
upwind(const double *u, long q, const nbrs *n, double a, double ih)
{
	double um2 = n->sg[0] * u[q + n->off[0]], um1 = n->sg[1] * u[q + n->off[1]], u0 = u[q];
	double up1 = n->sg[3] * u[q + n->off[3]], up2 = n->sg[4] * u[q + n->off[4]];
	double cen = -up2 + 8 * up1 - 8 * um1 + um2;
	double dis = up2 - 4 * up1 + 6 * u0 - 4 * um1 + um2;

	return ih * (a * cen + fabs(a) * dis);
}

/* x points per pass: the padded row copies of a pass fit on the stack. */
enum { CHUNK = 256, PAD = CHUNK + 4 };

/* One pass over x indices t0 .. t0 + len - 1 of a row of component c.
 * Everything is indexed by i = t - t0: the x derivative reads U, a copy
 * of the u_c row padded with the ghosts of the x tables (U[i - 2] ..
 * U[i + 2]), the y and z derivatives read X (the u_c row) at row-constant
 * offsets; the advecting velocity of direction d != c is the average
 * P[i] + Q[i] + R[i] + S[i] of four u_d values (padded copies where the
 * offset is along x), in the order of the formula. */
typedef struct {
	const double *U, *X;
	const double *P[3], *Q[3], *R[3], *S[3];
	nbrs along[3];
	double ih[3];
	int len;
} pass;

/* buf[t - t0 + 2] = the row r of s at x index t for t0 - 2 <= t < t0 + len
 * + 2: stored points as they are, beyond them the ghosts the x tables give. */
static void
pad(const mv_stag *s, const double *r, int t0, int len, double *buf)
{
	int m = s->m[0], lo = t0 - 2, hi = t0 + len + 2, a = lo < 0 ? 0 : lo, b = hi > m ? m : hi, t;

	memcpy(buf + (a - lo), r + a, (size_t)(b - a) * sizeof *buf);
	MV_GRID_FOR_OUTSIDE (t, lo, hi, a, b) {
		int i = t < 0 ? 0 : m - 1, o = t - i;
		buf[t - lo] = s->sg[0][(o + 2) * m + i] * r[i + s->nb[0][(o + 2) * m + i]];
	}
}

/* The upwind term of direction d; own: the advecting velocity is u_c. */
#define TERM(d, own, u, nb)                                                                 \
	upwind(u, i, nb, (own) ? ps->X[i] : 0.25 * (P##d[i] + Q##d[i] + R##d[i] + S##d[i]), \
	       ps->ih[d])

/* The vector loop of one pass; c and dim are constants where it is called,
 * so it specialises. */
static inline __attribute__((always_inline)) void
pass_loop(const pass *ps, double *out, int c, int dim)
{
	const double *P0 = ps->P[0], *Q0 = ps->Q[0], *R0 = ps->R[0], *S0 = ps->S[0];
	const double *P1 = ps->P[1], *Q1 = ps->Q[1], *R1 = ps->R[1], *S1 = ps->S[1];
	const double *P2 = ps->P[2], *Q2 = ps->Q[2], *R2 = ps->R[2], *S2 = ps->S[2];
	const double *U = ps->U, *X = ps->X;
	nbrs y = ps->along[1], z = dim == 3 ? ps->along[2] : plain;

#pragma omp simd
	for (int i = 0; i < ps->len; i++) {
		double v = 0;
		v += TERM(0, c == 0, U, &plain);
		v += TERM(1, c == 1, X, &y);
		if (dim == 3)
			v += TERM(2, c == 2, X, &z);
		out[i] = v;
	}
}

MV_SIMD_CLONES static void
pass_run(const pass *ps, double *out, int c, int dim)
{
	if (dim == 2) {
		if (c == 0)
			pass_loop(ps, out, 0, 2);
		else
			pass_loop(ps, out, 1, 2);
	} else if (c == 0) {
		pass_loop(ps, out, 0, 3);
	} else if (c == 1) {
		pass_loop(ps, out, 1, 3);
	} else {
		pass_loop(ps, out, 2, 3);
	}
}

void
mv_advect_row(const mv_grid *g, double *const *u, double scale, int c, int j, int k, double *out)
{
	const mv_stag *s = &g->u[c];
	double buf[5][PAD];
	int d, t0, ijk[3] = {0, j, k}, end = s->lo[0] + s->cnt[0];
	pass ps;

	for (d = 0; d < 3; d++) {
		ps.ih[d] = scale / (12 * g->h[d]);
		ps.P[d] = ps.Q[d] = ps.R[d] = ps.S[d] = NULL;
	}
	for (d = 1; d < g->dim; d++)
		nbrs_at(s, d, ijk[d], &ps.along[d]);
	for (t0 = s->lo[0]; t0 < end; t0 += CHUNK) {
		const double *uc = u[c] + j * s->st[1] + k * s->st[2];
		int nb = 1;
		ps.len = end - t0 < CHUNK ? end - t0 : CHUNK;
		pad(s, uc, t0, ps.len, buf[0]);
		ps.U = buf[0] + 2, ps.X = uc + t0;
		for (d = 0; d < g->dim; d++) {
			const mv_stag *sd = &g->u[d];
			const double *ad = u[d] + j * sd->st[1] + k * sd->st[2];
			long o1 = c ? sd->nb[c][1 * sd->m[c] + ijk[c]] : 0;   /* -1 along c */
			long o2 = d ? sd->nb[d][3 * sd->m[d] + ijk[d]] : 0;   /* +1 along d */
			if (d == c)
				continue;
			if (c == 0 && t0 >= 1) {   /* x - 1 stays in the row (walls): no copy */
				ps.P[d] = ad + t0, ps.Q[d] = ad + t0 - 1;
				ps.R[d] = ad + o2 + t0, ps.S[d] = ad + o2 + t0 - 1;
			} else if (c == 0) {    /* ad[t] + ad[t - 1] + ad[t + o2] + ad[t - 1 + o2] */
				pad(sd, ad, t0, ps.len, buf[nb]);
				pad(sd, ad + o2, t0, ps.len, buf[nb + 1]);
				ps.P[d] = buf[nb] + 2, ps.Q[d] = buf[nb] + 1;
				ps.R[d] = buf[nb + 1] + 2, ps.S[d] = buf[nb + 1] + 1;
				nb += 2;
			} else if (d == 0 && t0 + ps.len < sd->m[0]) {   /* x + 1 in the row */
				ps.P[d] = ad + t0, ps.Q[d] = ad + o1 + t0;
				ps.R[d] = ad + t0 + 1, ps.S[d] = ad + o1 + t0 + 1;
			} else if (d == 0) {    /* ad[t] + ad[t + o1] + ad[t + 1] + ad[t + o1 + 1] */
				pad(sd, ad, t0, ps.len, buf[nb]);
				pad(sd, ad + o1, t0, ps.len, buf[nb + 1]);
				ps.P[d] = buf[nb] + 2, ps.Q[d] = buf[nb + 1] + 2;
				ps.R[d] = buf[nb] + 3, ps.S[d] = buf[nb + 1] + 3;
				nb += 2;
			} else {                /* offsets along y, z only: the rows themselves */
				ps.P[d] = ad + t0, ps.Q[d] = ad + t0 + o1;
				ps.R[d] = ad + t0 + o2, ps.S[d] = ad + t0 + o1 + o2;
			}
		}
		pass_run(&ps, out + j * s->st[1] + k * s->st[2] + t0, c, g->dim);
	}
}

void
mv_advect(const mv_grid *g, double *const *u, double scale, double *const *out)
{
	int c;

	for (c = 0; c < g->dim; c++)
		MV_GRID_FOR_ROWS (&g->u[c], j, k)
			mv_advect_row(g, u, scale, c, j, k, out[c]);
}
