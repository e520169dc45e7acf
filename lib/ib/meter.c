/* meter.c: the flow meter of meter.h (mv-fluid(7) section 6).  Each patch's
 * velocity is the trilinear interpolant of the staggered components; the
 * two nodes bracketing a point along an axis are found directly from the
 * boundary kind (no tables), so a call allocates nothing. */
#include <math.h>
#include <stdlib.h>

#include "base/err.h"
#include "fluid/grid.h"
#include "ib/meter.h"

/* bracket's nodes i[] (weights w[]) where one may be no interior point:
 * wrapped on a periodic axis; on a wall axis a wall face weighs 0 and a
 * ghost cell is the first cell with the boundary's parity. */
static void
edge_nodes(const mv_grid *g, int d, int face, int i[2], double w[2])
{
	int n = g->n[d], k;

	if (g->bc[d] != MV_BC_PERIODIC && face && i[0] >= n)
		i[0] = n - 1, i[1] = n, w[0] = 0, w[1] = 1;   /* on the far wall */
	for (k = 0; k < 2; k++) {
		if (g->bc[d] == MV_BC_PERIODIC)
			i[k] = i[k] < 0 ? i[k] + n : i[k] >= n ? i[k] - n : i[k];
		else if (face)   /* faces 0..n stored, the wall faces hold no unknown */
			w[k] *= i[k] == 0 || i[k] == n ? 0 : 1;
		else if (i[k] < 0 || i[k] >= n) {
			i[k] = i[k] < 0 ? 0 : n - 1;
			w[k] *= g->bc[d] == MV_BC_FREESLIP ? 1 : -1;
		}
	}
}

/* The two nodes bracketing coordinate v (inside the box) along axis d
 * (< dim) for the staggering with faces normal to d (face 1) or cell
 * centres there (face 0): indices i[] into that staggering's stored
 * points and weights w[] (linear weights times the ghost parity). */
static void
bracket(const mv_grid *g, int d, int face, double v, int i[2], double w[2])
{
	double t = (v - g->lo[d]) / g->h[d] - (face ? 0 : 0.5);
	int i0 = (int)(t + 1) - 1;   /* floor(t), as t >= -1/2 */

	t -= i0;
	i[0] = i0, i[1] = i0 + 1, w[0] = 1 - t, w[1] = t;
	if (i0 < 1 || i0 + 1 >= g->n[d])   /* near the seam or a wall */
		edge_nodes(g, d, face, i, w);
}

/* v wrapped into the box along a periodic axis, else moved onto the wall
 * it lies beyond (if any). */
static double
inside(const mv_grid *g, int d, double v)
{
	double lo = g->lo[d], hi = lo + g->n[d] * g->h[d];

	if (v >= lo && v < hi)
		return v;
	if (g->bc[d] == MV_BC_PERIODIC)
		return mv_grid_wrap(g, d, v);
	return v < lo ? lo : hi;
}

/* The weighted sum over the 4 (2D) or 8 corners of s's stored points
 * i[d][0..1] with weights w[d][0..1] (axes >= dim: i = {0, 0}, w = {1, 0}). */
static double
corners(const mv_grid *g, const mv_stag *s, const double *uc, const int *const *i,
        const double *const *w)
{
	double sum = 0;
	int a, b;

	for (b = 0; b < (g->dim == 3 ? 2 : 1); b++)
		for (a = 0; a < 2; a++) {
			const double *r = uc + i[1][a] * s->st[1] + i[2][b] * s->st[2];
			sum += w[2][b] * w[1][a] * (w[0][0] * r[i[0][0]] + w[0][1] * r[i[0][1]]);
		}
	return sum;
}

double
mv_meter_trilinear(const mv_grid *g, int c, const double *uc, const double *x)
{
	int i[3][2] = {{0, 0}, {0, 0}, {0, 0}}, d;
	double w[3][2] = {{1, 0}, {1, 0}, {1, 0}};

	for (d = 0; d < g->dim; d++)
		if (!isfinite(x[d]))
			return NAN;
	for (d = 0; d < g->dim; d++)
		bracket(g, d, d == c, inside(g, d, x[d]), i[d], w[d]);
	return corners(g, &g->u[c], uc, (const int *[3]){i[0], i[1], i[2]},
	               (const double *[3]){w[0], w[1], w[2]});
}

/* u . dA at point x, as mv_meter_trilinear per component, but the
 * brackets along each axis for faces (f = 1) and for centres (f = 0) are
 * shared by the components: 6 instead of 9. */
static double
patch_flux(const mv_grid *g, double *const *u, const double *x, const double *dA)
{
	int i[2][3][2] = {{{0, 0}, {0, 0}, {0, 0}}, {{0, 0}, {0, 0}, {0, 0}}}, c, d, f;
	double w[2][3][2] = {{{1, 0}, {1, 0}, {1, 0}}, {{1, 0}, {1, 0}, {1, 0}}}, q = 0;

	for (d = 0; d < g->dim; d++) {
		double v = inside(g, d, x[d]);
		for (f = 0; f < 2; f++)
			bracket(g, d, f, v, i[f][d], w[f][d]);
	}
	for (c = 0; c < g->dim; c++) {   /* faces along c, centres along the others */
		const int *ic[3] = {i[c == 0][0], i[c == 1][1], i[c == 2][2]};
		const double *wc[3] = {w[c == 0][0], w[c == 1][1], w[c == 2][2]};
		q += corners(g, &g->u[c], u[c], ic, wc) * dA[c];
	}
	return q;
}

static void
cross(const double *a, const double *b, double *out)
{
	out[0] = a[1] * b[2] - a[2] * b[1];
	out[1] = a[2] * b[0] - a[0] * b[2];
	out[2] = a[0] * b[1] - a[1] * b[0];
}

/* 1 with e unless n >= 3, every coordinate (and velocity) is finite and
 * no point lies beyond a wall. */
static int
check_ring(const mv_grid *g, long n, const double *P, const double *UP, mv_err *e)
{
	long m;
	int d;

	if (n < 3)
		return mv_err_set(e, "meter: %ld perimeter points, a polygon needs 3", n);
	for (m = 0; m < n; m++)
		for (d = 0; d < 3; d++) {
			double v = P[3 * m + d], lo = g->lo[d], hi = lo + g->n[d] * g->h[d];
			if (!isfinite(v))
				return mv_err_set(e, "meter: perimeter point %ld: coordinate %c is not finite",
				                  m, "xyz"[d]);
			if (UP && !isfinite(UP[3 * m + d]))
				return mv_err_set(e, "meter: perimeter point %ld: velocity %c is not finite", m,
				                  "xyz"[d]);
			if (d < g->dim && g->bc[d] != MV_BC_PERIODIC && (v < lo || v > hi))
				return mv_err_set(e, "meter: perimeter point %ld at (%.6g, %.6g, %.6g) is outside "
				                  "the walls at %c = %g and %g",
				                  m, P[3 * m], P[3 * m + 1], P[3 * m + 2], "xyz"[d], lo, hi);
		}
	return 0;
}

/* Centroid xc of the perimeter points and the web's ring count. */
static int
web_size(const mv_grid *g, long n, const double *P, double *xc, int *nweb, mv_err *e)
{
	double h = g->h[0], span = 0, r2 = 0;
	long m;
	int d;

	for (d = 0; d < 3; d++) {
		xc[d] = 0;
		for (m = 0; m < n; m++)
			xc[d] += P[3 * m + d];
		xc[d] /= n;
	}
	for (d = 0; d < g->dim; d++)
		h = fmin(h, g->h[d]), span += g->n[d] * g->h[d];
	for (m = 0; m < n; m++) {
		const double *p = P + 3 * m;
		double dx = p[0] - xc[0], dy = p[1] - xc[1], dz = p[2] - xc[2];
		r2 = fmax(r2, dx * dx + dy * dy + dz * dz);
	}
	if (sqrt(r2) > span)   /* also bounds the work */
		return mv_err_set(e, "meter: ring radius %g cm is wider than the box (%g cm)", sqrt(r2),
		                  span);
	*nweb = 2 * (int)ceil(sqrt(r2) / h);
	if (*nweb < 1)
		*nweb = 1;
	return 0;
}

/* Point k of the web's spoke from perimeter point p toward xc in steps
 * dx; the last one is xc itself, so the centre patches are triangles. */
static void
spoke(const double *p, const double *dx, int k, int nweb, const double *xc, double *out)
{
	for (int d = 0; d < 3; d++)
		out[d] = k == nweb ? xc[d] : p[d] + k * dx[d];
}

/* u . dA over the web's patches of edge pa -> pb; A += their dA. */
static double
edge_flux(const mv_grid *g, double *const *u, const double *pa, const double *pb,
          const double *xc, int nweb, double *A)
{
	double da[3], db[3], x[4][3], q = 0;
	int d, k;

	for (d = 0; d < 3; d++)
		da[d] = (xc[d] - pa[d]) / nweb, db[d] = (xc[d] - pb[d]) / nweb;
	spoke(pa, da, 0, nweb, xc, x[3]);   /* the outer edge of ring 0 */
	spoke(pb, db, 0, nweb, xc, x[2]);
	for (k = 0; k < nweb; k++) {
		double d02[3], d13[3], dA[3], mid[3];
		for (d = 0; d < 3; d++)   /* this ring's outer edge: the last ring's inner one */
			x[0][d] = x[3][d], x[1][d] = x[2][d];
		spoke(pb, db, k + 1, nweb, xc, x[2]);
		spoke(pa, da, k + 1, nweb, xc, x[3]);
		for (d = 0; d < 3; d++) {
			d02[d] = x[2][d] - x[0][d], d13[d] = x[3][d] - x[1][d];
			/* the bimedians meet at the corners' mean (the centre triangles
			 * count X_c twice, as the quad they are with X2 = X3) */
			mid[d] = 0.25 * (x[0][d] + x[1][d] + x[2][d] + x[3][d]);
		}
		cross(d02, d13, dA);   /* the loop's exact vector area, times 2 */
		for (d = 0; d < 3; d++) {
			dA[d] *= 0.5;
			A[d] += dA[d];
		}
		q += patch_flux(g, u, mid, dA);
	}
	return q;
}

/* The flux the moving polygon sweeps: per fan triangle (xc, P_m, P_m+1)
 * the mean of its corners' velocities (xc's the mean one) times its
 * vector area, exact for velocities linear over the triangle. */
static double
swept_flux(long n, const double *P, const double *UP, const double *xc)
{
	double uc[3] = {0, 0, 0}, q = 0;
	long m;
	int d;

	for (m = 0; m < n; m++)
		for (d = 0; d < 3; d++)
			uc[d] += UP[3 * m + d] / n;
	for (m = 0; m < n; m++) {
		const double *pa = P + 3 * m, *pb = P + 3 * ((m + 1) % n);
		const double *ua = UP + 3 * m, *ub = UP + 3 * ((m + 1) % n);
		double ra[3], rb[3], tri[3];
		for (d = 0; d < 3; d++)
			ra[d] = xc[d] - pa[d], rb[d] = xc[d] - pb[d];
		cross(ra, rb, tri);
		for (d = 0; d < 3; d++)
			q += (ua[d] + ub[d] + uc[d]) / 3 * 0.5 * tri[d];
	}
	return q;
}

int
mv_meter_flux(const mv_grid *g, double *const *u, long n, const double *P, const double *UP,
              double *flux, double area[3], mv_err *e)
{
	double xc[3], A[3] = {0, 0, 0}, q = 0, *qe, *Ae;
	long m;
	int nweb = 1, d;

	if (check_ring(g, n, P, UP, e) || web_size(g, n, P, xc, &nweb, e))
		return 1;
	qe = mv_alloc((size_t)n, sizeof *qe), Ae = mv_alloc(3 * (size_t)n, sizeof *Ae);
	if (!qe || !Ae) {
		free(qe), free(Ae);
		return mv_err_set(e, "meter: out of memory");
	}
	/* the edges' webs in parallel, summed in edge order: the same flux
	 * for any thread count */
#pragma omp parallel for schedule(static)
	for (m = 0; m < n; m++) {
		Ae[3 * m] = Ae[3 * m + 1] = Ae[3 * m + 2] = 0;
		qe[m] = edge_flux(g, u, P + 3 * m, P + 3 * ((m + 1) % n), xc, nweb, Ae + 3 * m);
	}
	for (m = 0; m < n; m++) {
		q += qe[m];
		for (d = 0; d < 3; d++)
			A[d] += Ae[3 * m + d];
	}
	free(qe), free(Ae);
	if (UP)
		q -= swept_flux(n, P, UP, xc);
	*flux = q;
	if (area)
		for (d = 0; d < 3; d++)
			area[d] = A[d];
	return 0;
}
