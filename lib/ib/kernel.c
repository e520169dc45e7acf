/* kernel.c: IB delta kernels, mv-fluid(7) section 1.
 *
 * IB_3, IB_4 and IB_5 have closed forms (one square root gives all the
 * weights of a point).  IB_6 is defined by its conditions: with d_j the
 * distances to its six nodes, sum w = 1, sum w d = 0, sum w d^2 = K6,
 * sum w d^3 = 0, the even-odd condition sum (-1)^j w_j = 0, and the
 * constant sum of squares sum w^2 = C6.  The five linear conditions leave
 * a line w = a + t v; the quadratic picks t (the root continuous with the
 * reference values).  Derivatives d phi / d r (for the divergence-free
 * interpolation, dfib.h): IB_3 and IB_4 by differentiating the closed
 * forms, IB_5 its fast form, IB_6 its conditions (ib6_dweights).
 */
#include <math.h>
#include <string.h>

#include "ib/kernel.h"

static const char *names[MV_NKERNELS] = {"ib3", "ib4", "ib5", "ib6"};

const char *
mv_kernel_name(int kind)
{
	return kind >= 0 && kind < MV_NKERNELS ? names[kind] : "?";
}

int
mv_kernel_support(int kind)
{
	return kind + 3;
}

static double
k5(void)
{
	return (38 - sqrt(69.0)) / 60;
}

static double
k6(void)
{
	return 59.0 / 60 - sqrt(29.0) / 20;
}

double
mv_kernel_moment2(int kind)
{
	/* IB_3 and IB_4 have no constant second moment (it varies with the
	 * point's offset: 1/4..1/3 and 1/2..0.543) */
	return kind == MV_KERNEL_IB5 ? k5() : kind == MV_KERNEL_IB6 ? k6() : NAN;
}

double
mv_kernel_sumsq(int kind)
{
	double K;

	switch (kind) {
	case MV_KERNEL_IB3:
		return 0.5;
	case MV_KERNEL_IB4:
		return 3.0 / 8;
	case MV_KERNEL_IB5:
		K = k5();
		return 41.0 / 64 - 5 * K / 8 + K * K / 4;
	default:
		K = k6();
		return 67.0 / 128 - 11 * K / 32 + 3 * K * K / 32;
	}
}

static double
ib4_phi(double r)
{
	r = fabs(r);
	if (r <= 1)
		return (3 - 2 * r + sqrt(1 + 4 * r - 4 * r * r)) / 8;
	if (r <= 2)
		return (5 - 2 * r - sqrt(-7 + 12 * r - 4 * r * r)) / 8;
	return 0;
}

static double
ib3_phi(double r)
{
	r = fabs(r);
	if (r < 0.5)
		return (1 + sqrt(1 - 3 * r * r)) / 3;
	if (r < 1.5)
		return (5 - 3 * r - sqrt(1 - 3 * (1 - r) * (1 - r))) / 6;
	return 0;
}

/* d phi / d r of IB_4 and IB_3 (odd in r). */
static double
ib4_dphi(double r)
{
	double a = fabs(r), d = 0;

	if (a <= 1)
		d = (-1 + (1 - 2 * a) / sqrt(1 + 4 * a - 4 * a * a)) / 4;
	else if (a <= 2)
		d = (-1 - (3 - 2 * a) / sqrt(-7 + 12 * a - 4 * a * a)) / 4;
	return r < 0 ? -d : d;
}

static double
ib3_dphi(double r)
{
	double a = fabs(r), t = 1 - a, d = 0;

	if (a < 0.5)
		d = -a / sqrt(1 - 3 * a * a);
	else if (a < 1.5)
		d = -(1 + t / sqrt(1 - 3 * t * t)) / 2;
	return r < 0 ? -d : d;
}

/* d w_j / d s of the fast IB_5 form at offset r from the nearest node. */
static void
ib5_dweights(double r, double *dw)
{
	double K = k5(), r2 = r * r, r3 = r2 * r, r5 = r3 * r2;
	double disc = 3123 - 6840 * K + 3600 * K * K - 12440 * r2 + 25680 * K * r2 -
	              12600 * K * K * r2 + 8080 * r2 * r2 - 8400 * K * r2 * r2 - 1400 * r2 * r2 * r2;
	double ddisc = 2 * r * (-12440 + 25680 * K - 12600 * K * K) + 4 * r3 * (8080 - 8400 * K) -
	               8400 * r5;
	double dp = (-80 * r + sqrt(2.0) * ddisc / (2 * sqrt(disc))) / 280;

	dw[0] = (2 * dp + 1 - 3 * K + 4 * r - 3 * r2) / 12;
	dw[1] = (-4 * dp - 4 + 3 * K - 2 * r + 3 * r2) / 6;
	dw[2] = dp;
	dw[3] = (-4 * dp + 4 - 3 * K - 2 * r - 3 * r2) / 6;
	dw[4] = (2 * dp - 1 + 3 * K + 4 * r + 3 * r2) / 12;
}

/* Solves the 5x5 system A x = b by Gaussian elimination with pivoting. */
static void
solve5(double A[5][5], double b[5], double x[5])
{
	int i, j, k;

	for (k = 0; k < 5; k++) {
		int p = k;
		for (i = k + 1; i < 5; i++)
			if (fabs(A[i][k]) > fabs(A[p][k]))
				p = i;
		for (j = 0; j < 5; j++) {
			double t = A[k][j];
			A[k][j] = A[p][j];
			A[p][j] = t;
		}
		double t = b[k];
		b[k] = b[p];
		b[p] = t;
		for (i = k + 1; i < 5; i++) {
			double f = A[i][k] / A[k][k];
			for (j = k; j < 5; j++)
				A[i][j] -= f * A[k][j];
			b[i] -= f * b[k];
		}
	}
	for (i = 4; i >= 0; i--) {
		double sum = b[i];
		for (j = i + 1; j < 5; j++)
			sum -= A[i][j] * x[j];
		x[i] = sum / A[i][i];
	}
}

/* The line of vectors meeting IB_6's five linear conditions (rows:
 * sums of w d^0 .. w d^3 and the even-odd sum) with right sides rhs, at
 * distances d_j = s - node_j: a (with a_5 = 0) + t v (v_5 = 1 fixes its
 * scale). */
static void
ib6_line(const double d[6], const double rhs[5], double a[6], double v[6])
{
	double A[5][5], b[5], x[5];
	int i, j;

	for (int pass = 0; pass < 2; pass++) {
		double z = pass;   /* pass 0: particular (w_5 = 0), pass 1: + direction */
		for (j = 0; j < 5; j++) {
			A[0][j] = 1;
			A[1][j] = d[j];
			A[2][j] = d[j] * d[j];
			A[3][j] = d[j] * d[j] * d[j];
			A[4][j] = j % 2 ? -1 : 1;
		}
		double last[5] = {1, d[5], d[5] * d[5], d[5] * d[5] * d[5], -1};
		for (i = 0; i < 5; i++)
			b[i] = (pass ? 0 : rhs[i]) - z * last[i];
		solve5(A, b, x);
		for (j = 0; j < 5; j++)
			(pass ? v : a)[j] = x[j];
		(pass ? v : a)[5] = z;
	}
}

/* Distances s - node of IB_6's six nodes floor(s)-2 .. floor(s)+3. */
static void
ib6_distances(double s, long *first, double d[6])
{
	double f = floor(s);

	*first = (long)f - 2;
	for (int j = 0; j < 6; j++)
		d[j] = s - f + 2 - j;
}

/* IB_6 weights w = a + t v, t from the sum of squares. */
static void
ib6_weights(double s, long *first, double *w)
{
	const double rhs[5] = {1, 0, k6(), 0, 0};
	double d[6], a[6], v[6], C = mv_kernel_sumsq(MV_KERNEL_IB6), qa = 0, qb = 0, qc = -C, t, disc;
	int j;

	ib6_distances(s, first, d);
	ib6_line(d, rhs, a, v);
	for (j = 0; j < 6; j++) {
		qa += v[j] * v[j];
		qb += 2 * a[j] * v[j];
		qc += a[j] * a[j];
	}
	disc = sqrt(fmax(qb * qb - 4 * qa * qc, 0));
	/* t is w_5, the weight of the farthest node (distance 3 - r): the
	 * kernel is the smaller non-negative root (checked against the
	 * reference values and moments in test_kernel) */
	t = (-qb + disc) / (2 * qa);
	if ((-qb - disc) / (2 * qa) >= 0)
		t = (-qb - disc) / (2 * qa);
	for (j = 0; j < 6; j++)
		w[j] = a[j] + t * v[j];
}

/* d w_j / d s of IB_6 from its conditions differentiated: the moments
 * sum w d^m = M_m (M = 1, 0, K, 0) give sum w' d^m = -m M_(m-1), the
 * even-odd sum stays 0, the constant sum of squares gives w . w' = 0. */
static void
ib6_dweights(double s, const double *w, double *dw)
{
	const double rhs[5] = {0, -1, 0, -3 * k6(), 0};
	double d[6], a[6], v[6], wa = 0, wv = 0;
	long first;
	int j;

	ib6_distances(s, &first, d);
	ib6_line(d, rhs, a, v);
	for (j = 0; j < 6; j++)
		wa += w[j] * a[j], wv += w[j] * v[j];
	for (j = 0; j < 6; j++)
		dw[j] = a[j] - wa / wv * v[j];
}

void
mv_kernel_weights(int kind, double s, long *first, double w[MV_KERNEL_MAXW])
{
	double f;
	int j;

	switch (kind) {
	case MV_KERNEL_IB3:
		f = floor(s + 0.5);
		*first = (long)f - 1;
		for (j = 0; j < 3; j++)
			w[j] = ib3_phi(s - (f - 1 + j));
		return;
	case MV_KERNEL_IB4:
		f = floor(s);
		*first = (long)f - 1;
		for (j = 0; j < 4; j++)
			w[j] = ib4_phi(s - (f - 1 + j));
		return;
	case MV_KERNEL_IB5:
		mv_kernel_ib5(s, first, w);
		return;
	default:
		ib6_weights(s, first, w);
	}
}

void
mv_kernel_dweights(int kind, double s, long *first, double w[MV_KERNEL_MAXW],
                   double dw[MV_KERNEL_MAXW])
{
	int j, n = mv_kernel_support(kind);

	mv_kernel_weights(kind, s, first, w);
	switch (kind) {
	case MV_KERNEL_IB3:
	case MV_KERNEL_IB4:
		for (j = 0; j < n; j++)
			dw[j] = (kind == MV_KERNEL_IB3 ? ib3_dphi : ib4_dphi)(s - (double)(*first + j));
		return;
	case MV_KERNEL_IB5:
		ib5_dweights(s - (double)(*first + 2), dw);
		return;
	default:
		ib6_dweights(s, w, dw);
	}
}

double
mv_kernel_phi(int kind, double r)
{
	double w[MV_KERNEL_MAXW];
	long first, node;
	int n = mv_kernel_support(kind);

	if (kind == MV_KERNEL_IB3)
		return ib3_phi(r);
	if (kind == MV_KERNEL_IB4)
		return ib4_phi(r);
	if (fabs(r) >= n / 2.0)
		return 0;
	/* phi(r) is the weight of node 0 for a point at s = r */
	mv_kernel_weights(kind, r, &first, w);
	node = -first;
	return node >= 0 && node < n ? w[node] : 0;
}
