/* equil.c: residual and analytic Jacobian of the equilibrium equations
 * (equil.h; mv-model(7) section 5).
 *
 * Link a-b with tension T(L), d = X_b - X_a, e = d/L: the force on a is
 * T e, on b -T e; its Jacobian block B = T'(L) e e^T + (T/L)(I - e e^T)
 * enters dF_a/dX_a = -B, dF_a/dX_b = +B and symmetrically.  Pressure at a
 * leaflet point with A = X_{j+1} - X_{j-1}, C = X_{k+1} - X_{k-1}:
 * F = -p m A x C, so dF/dX_{j+-1} = +-p m [C]x and dF/dX_{k+-1} = -+p m [A]x
 * ([v]x the cross-product matrix); a point standing in for a missing
 * neighbour takes that block.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "design/equil.h"
#include "base/err.h"
#include "stream/force.h"
#include "stream/law.h"
#include "design/mesh.h"
#include "design/newton.h"
#include "base/opt.h"
#include "design/sparse.h"
#include "stream/stream.h"
#include "design/uv.h"

enum { S_SELF, S_JP, S_JM, S_KP, S_KM };

struct mv_equil {
	long nv, nu;       /* vertices; free points */
	long *uid;         /* per vertex: free point index, -1 when fixed */
	double *X;         /* 3 nv: the stream's positions (fixed ones used) */
	long nl;
	long *la, *lb;     /* link ends */
	mv_law *law;
	long np;           /* pressure points */
	long (*st)[5];     /* their stencils: vertex indices S_* */
	double *m;         /* their factors m_j m_k */
};

static const double *
pos(const mv_equil *q, const double *x, long v)
{
	return q->uid[v] >= 0 ? x + 3 * q->uid[v] : q->X + 3 * v;
}

static int
is_fixed(const char *region)
{
	return !strcmp(region, MV_REGION_RING) || !strcmp(region, MV_REGION_PAPILLARY);
}

static int
read_vertices(mv_equil *q, const mv_table *v, mv_err *e)
{
	const double *x = mv_table_num(v, "x"), *y = mv_table_num(v, "y"), *z = mv_table_num(v, "z");
	const mv_col *reg = mv_table_word(v, "region");
	long i;

	if (!x || !y || !z || !reg)
		return mv_err_set(e, "vertices: need number columns x y z and word column region");
	q->nv = v->n;
	if (!(q->uid = mv_alloc((size_t)q->nv, sizeof *q->uid)) ||
	    !(q->X = mv_alloc(3 * (size_t)q->nv, sizeof *q->X)))
		return mv_err_set(e, "out of memory");
	for (i = 0; i < q->nv; i++) {
		q->X[3 * i] = x[i], q->X[3 * i + 1] = y[i], q->X[3 * i + 2] = z[i];
		q->uid[i] = is_fixed(mv_col_str(reg, i)) ? -1 : q->nu++;
	}
	if (q->nu == 0)
		return mv_err_set(e, "vertices: no free vertex (all are ring or papillary)");
	return 0;
}

static int
read_links(mv_equil *q, const mv_stream *s, mv_err *e)
{
	const mv_table *t = mv_stream_table(s, "links");
	const double *a, *b;
	long i;

	if (!t)
		return mv_err_set(e, "the stream has no links section");
	a = mv_table_num(t, "a"), b = mv_table_num(t, "b");
	if (!a || !b || !mv_table_word(t, "law"))
		return mv_err_set(e, "links: need columns a b law");
	q->nl = t->n;
	if (!(q->la = mv_alloc((size_t)q->nl, sizeof *q->la)) ||
	    !(q->lb = mv_alloc((size_t)q->nl, sizeof *q->lb)))
		return mv_err_set(e, "out of memory");
	for (i = 0; i < q->nl; i++)
		q->la[i] = (long)a[i], q->lb[i] = (long)b[i];
	return mv_force_laws(s, &q->law, e);
}

/* Stencil of the point v at (j, k); 0, or 1 when a neighbour is missing. */
static int
stencil(mv_equil *q, const mv_layout *L, const long *g, long v, long j, long k)
{
	long *st = q->st[q->np], jp = mv_layout_neighbour(L, j, k, 1),
	     jm = mv_layout_neighbour(L, j, k, -1);
	int kp = mv_layout_exists(L, j, k + 1), km = mv_layout_exists(L, j, k - 1);

	st[S_SELF] = v;
	st[S_JP] = jp ? g[(k - 1) * L->N + jp - 1] : v;
	st[S_JM] = jm ? g[(k - 1) * L->N + jm - 1] : v;
	st[S_KP] = kp ? g[k * L->N + j - 1] : v;
	st[S_KM] = km ? g[(k - 2) * L->N + j - 1] : v;
	q->m[q->np] = (jp && jm ? 0.5 : 1.0) * (kp && km ? 0.5 : 1.0);
	q->np++;
	return st[S_JP] < 0 || st[S_JM] < 0 || st[S_KP] < 0 || st[S_KM] < 0;
}

static int
read_stencils(mv_equil *q, const mv_stream *s, mv_err *e)
{
	const mv_table *v = mv_stream_table(s, "vertices");
	const double *j = mv_table_num(v, "j"), *k = mv_table_num(v, "k");
	mv_layout L;
	char row[96];
	long N, i, *g;
	int bad = 0;

	if (!j || !k || !mv_meta_get(s, "N"))
		return 0;
	if (mv_meta_long(s, "N", &N, e))
		return 1;
	if (N < 32 || !mv_opt_is_pow2(N))
		return mv_err_set(e, "metadata N: %ld is not a power of two >= 32", N);
	if (mv_layout_of(&L, s, N, e))
		return 1;
	if (!(g = mv_uv_grid(&L, j, k, q->nv)) ||
	    !(q->st = mv_alloc((size_t)q->nu, sizeof *q->st)) ||
	    !(q->m = mv_alloc((size_t)q->nu, sizeof *q->m))) {
		free(g);
		return mv_err_set(e, "out of memory");
	}
	for (i = 0; i < q->nv && !bad; i++)
		if (q->uid[i] >= 0 && j[i] >= 1 && k[i] >= 1) {
			if (!mv_layout_exists(&L, (long)j[i], (long)k[i]))
				bad = mv_err_set(e, "%s: (j, k) = (%g, %g) is not a mesh point",
				                 mv_table_row(v, i, row, sizeof row), j[i], k[i]);
			else if (stencil(q, &L, g, i, (long)j[i], (long)k[i]))
				bad = mv_err_set(e, "%s: a mesh neighbour of (%g, %g) is missing",
				                 mv_table_row(v, i, row, sizeof row), j[i], k[i]);
		}
	free(g);
	return bad;
}

int
mv_equil_new(mv_equil **out, const mv_stream *s, mv_err *e)
{
	const mv_table *v = mv_stream_table(s, "vertices");
	mv_equil *q;

	*out = NULL;
	if (!v)
		return mv_err_set(e, "the stream has no vertices section");
	if (!(q = mv_alloc(1, sizeof *q)))
		return mv_err_set(e, "out of memory");
	if (read_vertices(q, v, e) || read_links(q, s, e) || read_stencils(q, s, e)) {
		mv_equil_free(q);
		return 1;
	}
	*out = q;
	return 0;
}

void
mv_equil_free(mv_equil *q)
{
	if (!q)
		return;
	free(q->uid);
	free(q->X);
	free(q->la);
	free(q->lb);
	free(q->law);
	free(q->st);
	free(q->m);
	free(q);
}

void
mv_equil_get_sizes(const mv_equil *q, mv_equil_sizes *z)
{
	z->points = q->nu;
	z->leaflet = q->np;
	z->fixed = q->nv - q->nu;
	z->links = q->nl;
	z->unknowns = 3 * q->nu;
}

void
mv_equil_start(const mv_equil *q, double *x)
{
	long i;

	for (i = 0; i < q->nv; i++)
		if (q->uid[i] >= 0)
			memcpy(x + 3 * q->uid[i], q->X + 3 * i, 3 * sizeof *x);
}

/* Link l: d = X_b - X_a, its length and tension (and dT/dL). */
static double
link_state(const mv_equil *q, const double *x, long l, double d[3], double *L, double *dT)
{
	const double *a = pos(q, x, q->la[l]), *b = pos(q, x, q->lb[l]);

	d[0] = b[0] - a[0], d[1] = b[1] - a[1], d[2] = b[2] - a[2];
	*L = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
	return mv_law_tension(&q->law[l], *L, dT);
}

static void
add3(double *F, long u, const double v[3], double sign)
{
	if (u < 0)
		return;
	F[3 * u] += sign * v[0], F[3 * u + 1] += sign * v[1], F[3 * u + 2] += sign * v[2];
}

/* A x C of the stencil's differences. */
static void
pressure_cross(const mv_equil *q, const double *x, long i, double A[3], double C[3], double AC[3])
{
	const long *st = q->st[i];
	const double *jp = pos(q, x, st[S_JP]), *jm = pos(q, x, st[S_JM]);
	const double *kp = pos(q, x, st[S_KP]), *km = pos(q, x, st[S_KM]);
	int c;

	for (c = 0; c < 3; c++)
		A[c] = jp[c] - jm[c], C[c] = kp[c] - km[c];
	AC[0] = A[1] * C[2] - A[2] * C[1];
	AC[1] = A[2] * C[0] - A[0] * C[2];
	AC[2] = A[0] * C[1] - A[1] * C[0];
}

static int
residual(void *ctx, const double *x, double p, double *F, mv_err *e)
{
	const mv_equil *q = ctx;
	double d[3], A[3], C[3], AC[3], L, T;
	long l, i;

	if (p != 0 && !q->st)
		return mv_err_set(e, "a pressure load needs the mesh columns j, k and metadata N");
	memset(F, 0, 3 * (size_t)q->nu * sizeof *F);
	for (l = 0; l < q->nl; l++) {
		T = link_state(q, x, l, d, &L, NULL);
		if (L == 0)
			continue;
		d[0] *= T / L, d[1] *= T / L, d[2] *= T / L;
		add3(F, q->uid[q->la[l]], d, 1);
		add3(F, q->uid[q->lb[l]], d, -1);
	}
	for (i = 0; i < q->np && p != 0; i++) {
		pressure_cross(q, x, i, A, C, AC);
		add3(F, q->uid[q->st[i][S_SELF]], AC, -p * q->m[i]);
	}
	return 0;
}

/* Adds sign * B at block (row vertex r, column vertex c) when both are free. */
static int
add_block(const mv_equil *q, mv_sparse *J, long r, long c, const double B[9], double sign)
{
	long ur = q->uid[r], uc = q->uid[c];

	return ur >= 0 && uc >= 0 && mv_sparse_add_block(J, 3 * ur, 3 * uc, B, sign);
}

/* The link's Jacobian block B = T' e e^T + (T/L)(I - e e^T); returns L. */
static double
link_matrix(const mv_equil *q, const double *x, long l, double B[9])
{
	const double *a = pos(q, x, q->la[l]), *b = pos(q, x, q->lb[l]);
	double d[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};

	return mv_force_link_block(&q->law[l], d, 0, B);
}

static int
link_blocks(const mv_equil *q, const double *x, long l, mv_sparse *J)
{
	double B[9];
	long a = q->la[l], b = q->lb[l];

	link_matrix(q, x, l, B);
	return add_block(q, J, a, a, B, -1) || add_block(q, J, a, b, B, 1) ||
	       add_block(q, J, b, b, B, -1) || add_block(q, J, b, a, B, 1);
}

/* s [v]x into B. */
static void
cross_matrix(const double v[3], double s, double B[9])
{
	B[0] = 0, B[1] = -s * v[2], B[2] = s * v[1];
	B[3] = s * v[2], B[4] = 0, B[5] = -s * v[0];
	B[6] = -s * v[1], B[7] = s * v[0], B[8] = 0;
}

/* p m [C]x and p m [A]x of pressure point i. */
static void
pressure_matrices(const mv_equil *q, const double *x, double p, long i, double BA[9],
                  double BC[9])
{
	double A[3], C[3], AC[3];

	pressure_cross(q, x, i, A, C, AC);
	cross_matrix(C, p * q->m[i], BC);
	cross_matrix(A, p * q->m[i], BA);
}

static int
pressure_blocks(const mv_equil *q, const double *x, double p, long i, mv_sparse *J)
{
	const long *st = q->st[i];
	double BA[9], BC[9];

	pressure_matrices(q, x, p, i, BA, BC);
	return add_block(q, J, st[S_SELF], st[S_JP], BC, 1) ||
	       add_block(q, J, st[S_SELF], st[S_JM], BC, -1) ||
	       add_block(q, J, st[S_SELF], st[S_KP], BA, -1) ||
	       add_block(q, J, st[S_SELF], st[S_KM], BA, 1);
}

/* The pressure blocks are added even at p = 0 so that the pattern, and
 * with it the symbolic analysis, is the same at every load. */
static int
jacobian(void *ctx, const double *x, double p, mv_sparse *J, mv_err *e)
{
	const mv_equil *q = ctx;
	long l, i;

	mv_sparse_begin(J);
	if (mv_sparse_reserve(J, 36 * (q->nl + q->np)))
		return mv_err_set(e, "Jacobian assembly: out of memory");
	for (l = 0; l < q->nl; l++)
		if (link_blocks(q, x, l, J))
			return mv_err_set(e, "Jacobian assembly: out of memory");
	for (i = 0; i < q->np; i++)
		if (pressure_blocks(q, x, p, i, J))
			return mv_err_set(e, "Jacobian assembly: out of memory");
	return 0;
}

static void
add_diag(double *D, const mv_equil *q, long v, const double B[9], double sign)
{
	long u = q->uid[v];
	int k;

	if (u >= 0)
		for (k = 0; k < 9; k++)
			D[9 * u + k] += sign * B[k];
}

static void
shortest(double *Lmin, const mv_equil *q, long v, double L)
{
	long u = q->uid[v];

	if (u >= 0 && L < Lmin[u])
		Lmin[u] = L;
}

/* D[9 u ..] = the diagonal 3 x 3 block of J at free point u, Lmin[u] its
 * shortest link. */
static void
diagonal_blocks(const mv_equil *q, const double *x, double p, double *D, double *Lmin)
{
	const long *st;
	double B[9], BA[9], BC[9], L;
	long l, i;

	memset(D, 0, 9 * (size_t)q->nu * sizeof *D);
	for (i = 0; i < q->nu; i++)
		Lmin[i] = INFINITY;
	for (l = 0; l < q->nl; l++) {
		L = link_matrix(q, x, l, B);
		add_diag(D, q, q->la[l], B, -1);
		add_diag(D, q, q->lb[l], B, -1);
		shortest(Lmin, q, q->la[l], L);
		shortest(Lmin, q, q->lb[l], L);
	}
	for (i = 0; i < q->np && p != 0; i++) {
		st = q->st[i];
		pressure_matrices(q, x, p, i, BA, BC);
		/* a point standing in for a missing neighbour */
		if (st[S_JP] == st[S_SELF])
			add_diag(D, q, st[S_SELF], BC, 1);
		if (st[S_JM] == st[S_SELF])
			add_diag(D, q, st[S_SELF], BC, -1);
		if (st[S_KP] == st[S_SELF])
			add_diag(D, q, st[S_SELF], BA, -1);
		if (st[S_KM] == st[S_SELF])
			add_diag(D, q, st[S_SELF], BA, 1);
	}
}

/* x_u -= omega D_u^-1 F_u for every free point with a regular block, the
 * move capped at a quarter of the point's shortest link: where a block is
 * nearly singular (a slack direction) the local step would overshoot. */
static void
jacobi_sweep(const mv_equil *q, const double *D, const double *Lmin, const double *F,
             double omega, double *x)
{
	long u;
	int a;
	double len, cap;

	for (u = 0; u < q->nu; u++) {
		const double *M = D + 9 * u, *f = F + 3 * u;
		double c[9], det, d[3];
		c[0] = M[4] * M[8] - M[5] * M[7], c[1] = M[2] * M[7] - M[1] * M[8];
		c[2] = M[1] * M[5] - M[2] * M[4], c[3] = M[5] * M[6] - M[3] * M[8];
		c[4] = M[0] * M[8] - M[2] * M[6], c[5] = M[2] * M[3] - M[0] * M[5];
		c[6] = M[3] * M[7] - M[4] * M[6], c[7] = M[1] * M[6] - M[0] * M[7];
		c[8] = M[0] * M[4] - M[1] * M[3];
		det = M[0] * c[0] + M[1] * c[3] + M[2] * c[6];
		if (!(fabs(det) > 0))
			continue;
		for (a = 0; a < 3; a++)
			d[a] = omega * (c[3 * a] * f[0] + c[3 * a + 1] * f[1] + c[3 * a + 2] * f[2]) / det;
		len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
		cap = len > 0.25 * Lmin[u] ? 0.25 * Lmin[u] / len : 1;
		for (a = 0; a < 3; a++)
			x[3 * u + a] -= cap * d[a];
	}
}

int
mv_equil_smooth(mv_equil *q, double *x, double p, int sweeps, double omega, double res[2],
                mv_err *e)
{
	long n = 3 * q->nu;
	double *F = mv_alloc((size_t)n, sizeof *F), *D = mv_alloc(9 * (size_t)q->nu, sizeof *D);
	double *Lmin = mv_alloc((size_t)q->nu, sizeof *Lmin);
	double *best = mv_alloc((size_t)n, sizeof *best), err, last = INFINITY;
	int k, rc = 1;

	if (!F || !D || !best || !Lmin) {
		mv_err_set(e, "out of memory");
		goto done;
	}
	memcpy(best, x, (size_t)n * sizeof *x);
	for (k = 0; k <= sweeps; k++) {
		if (residual(q, x, p, F, e))
			goto done;
		err = mv_newton_norm(F, n);
		if (k == 0)
			res[0] = err;
		/* keep the best iterate; stop once a sweep gains less than 1 % */
		if (!(err < 0.99 * last))
			break;
		last = err;
		memcpy(best, x, (size_t)n * sizeof *x);
		if (k < sweeps) {
			diagonal_blocks(q, x, p, D, Lmin);
			jacobi_sweep(q, D, Lmin, F, omega, x);
		}
	}
	memcpy(x, best, (size_t)n * sizeof *x);
	res[1] = last;
	rc = 0;
done:
	free(F), free(D), free(best), free(Lmin);
	return rc;
}

void
mv_equil_fn(mv_equil *q, mv_newton_fn *f)
{
	f->n = 3 * q->nu;
	f->residual = residual;
	f->jacobian = jacobian;
	f->ctx = q;
}

void
mv_equil_set_law(mv_equil *q, long link, double k, double len)
{
	q->law[link].k = k;
	q->law[link].len = len;
}

void
mv_equil_law_get(const mv_equil *q, long link, double *k, double *len)
{
	*k = q->law[link].k;
	*len = q->law[link].len;
}

long
mv_equil_unknown(const mv_equil *q, long v)
{
	return q->uid[v] >= 0 ? 3 * q->uid[v] : -1;
}

void
mv_equil_link(const mv_equil *q, const double *x, long l, double *L, double *T, double *dT)
{
	double d[3];

	*T = link_state(q, x, l, d, L, dT);
}

/* e_l of link l at x (0 for a link of length 0). */
static void
link_dir(const mv_equil *q, const double *x, long l, double d[3])
{
	double L, dT;

	link_state(q, x, l, d, &L, &dT);
	L = L > 0 ? 1 / L : 0;
	d[0] *= L, d[1] *= L, d[2] *= L;
}

void
mv_equil_gather(const mv_equil *q, const double *x, const double *lam, double *w)
{
	double d[3];
	long l, ua, ub;
	int c;

	for (l = 0; l < q->nl; l++) {
		link_dir(q, x, l, d);
		ua = q->uid[q->la[l]], ub = q->uid[q->lb[l]];
		for (c = 0, w[l] = 0; c < 3; c++)
			w[l] += d[c] * ((ua >= 0 ? lam[3 * ua + c] : 0) - (ub >= 0 ? lam[3 * ub + c] : 0));
	}
}

void
mv_equil_scatter(const mv_equil *q, const double *x, const double *c, double *F)
{
	double d[3];
	long l;

	for (l = 0; l < q->nl; l++) {
		if (c[l] == 0)
			continue;
		link_dir(q, x, l, d);
		add3(F, q->uid[q->la[l]], d, c[l]);
		add3(F, q->uid[q->lb[l]], d, -c[l]);
	}
}

int
mv_equil_store(const mv_equil *q, const double *x, mv_stream *s, mv_err *e)
{
	mv_table *v = mv_stream_table(s, "vertices"), *t = mv_stream_table(s, "links");
	double *X, *Y, *Z, *len, *ten, d[3];
	const double *P;
	long i;

	if (!v || !t || v->n != q->nv || t->n != q->nl)
		return mv_err_set(e, "store: the stream does not match the problem");
	if (mv_table_add_num(t, "length") < 0 || mv_table_add_num(t, "tension") < 0)
		return mv_err_set(e, "out of memory");
	X = mv_table_num(v, "x"), Y = mv_table_num(v, "y"), Z = mv_table_num(v, "z");
	len = mv_table_num(t, "length"), ten = mv_table_num(t, "tension");
	for (i = 0; i < q->nv; i++) {
		P = pos(q, x, i);
		X[i] = P[0], Y[i] = P[1], Z[i] = P[2];
	}
	for (i = 0; i < q->nl; i++)
		ten[i] = link_state(q, x, i, d, &len[i], NULL);
	return 0;
}
