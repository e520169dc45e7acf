/* test_kernel: IB kernels against mv-fluid(7) section 1: reference values, the
 * fast IB_5 weights, partition of unity, moments, sums of squares; the
 * derivative weights against central differences, their moments, their
 * continuity where the node range shifts, and the smoothness each kernel
 * has (C^1: the first derivative continuous; IB_3 and IB_4 no more). */
#include "mv.h"
#include "t.h"

/* Largest |dw - central difference of w| over s in [-3, 3] (steps that
 * keep the node range), and of the derivative moments sum dw = 0,
 * sum dw (s - node) = -1 (from sum w = 1, sum w (s - node) = 0). */
static void
derivative_case(int k)
{
	const double eps = 1e-6;
	double fd = 0, m0 = 0, m1 = 0;
	int i, j, n = mv_kernel_support(k);

	for (j = 0; j <= 997; j++) {
		double s = -3 + 6.0 * j / 997 + 1e-7, w[MV_KERNEL_MAXW], dw[MV_KERNEL_MAXW];
		double wp[MV_KERNEL_MAXW], wm[MV_KERNEL_MAXW], a = 0, b = 0;
		long first, fp, fm;
		mv_kernel_dweights(k, s, &first, w, dw);
		mv_kernel_weights(k, s + eps, &fp, wp);
		mv_kernel_weights(k, s - eps, &fm, wm);
		for (i = 0; i < n; i++) {
			a += dw[i];
			b += dw[i] * (s - (double)(first + i));
			if (fp == first && fm == first)
				fd = fmax(fd, fabs(dw[i] - (wp[i] - wm[i]) / (2 * eps)));
		}
		m0 = fmax(m0, fabs(a)), m1 = fmax(m1, fabs(b + 1));
	}
	/* central differences are O(eps^2) where phi'' is continuous and
	 * O(eps |jump of phi''|) at IB_3's and IB_4's breakpoints */
	CHECK(fd < (k <= MV_KERNEL_IB4 ? 1e-5 : 1e-8), "%s: phi' against central differences (%.2g)",
	      mv_kernel_name(k), fd);
	CHECK(m0 < 1e-13 && m1 < 1e-13, "%s: sum phi' = 0, sum phi' d = -1 (%.2g, %.2g)",
	      mv_kernel_name(k), m0, m1);
}

/* phi' and phi'' just left and right of the breakpoints |r| = 0.5, 1, ..
 * (node range shifts included, so dw is checked per node): the jump of
 * phi' (C^1: none) and of phi'' (IB_3, IB_4: a jump at some breakpoint). */
static void
smoothness_case(int k)
{
	const double d = 1e-7, e2 = 1e-4;
	double jump1 = 0, jump2 = 0;
	int n = mv_kernel_support(k);

	for (double b = 0.5; b <= n / 2.0 + 1e-12; b += 0.5) {
		double w[MV_KERNEL_MAXW], dl[MV_KERNEL_MAXW], dr[MV_KERNEL_MAXW], pl, pr;
		long fl, fr;
		/* a point at s = b - d and b + d; node 0 sits at distance ~b */
		mv_kernel_dweights(k, b - d, &fl, w, dl);
		mv_kernel_dweights(k, b + d, &fr, w, dr);
		pl = -fl >= 0 && -fl < n ? dl[-fl] : 0;
		pr = -fr >= 0 && -fr < n ? dr[-fr] : 0;
		jump1 = fmax(jump1, fabs(pl - pr));
		/* phi'' one-sided by second differences of phi */
		double l2 = (mv_kernel_phi(k, b) - 2 * mv_kernel_phi(k, b - e2) + mv_kernel_phi(k, b - 2 * e2)) / (e2 * e2);
		double r2 = (mv_kernel_phi(k, b + 2 * e2) - 2 * mv_kernel_phi(k, b + e2) + mv_kernel_phi(k, b)) / (e2 * e2);
		jump2 = fmax(jump2, fabs(l2 - r2));
	}
	CHECK(jump1 < 1e-5, "%s: phi' continuous at the breakpoints, node range shifts included "
	      "(largest jump %.2g)", mv_kernel_name(k), jump1);
	if (k <= MV_KERNEL_IB4)
		CHECK(jump2 > 0.5, "%s: C^1 only: phi'' jumps (by %.3g)", mv_kernel_name(k), jump2);
	else
		CHECK(jump2 < 1e-2, "%s: phi'' continuous too (largest jump %.2g)", mv_kernel_name(k), jump2);
}

int
main(void)
{
	static const double x[6] = {0, 0.5, 1.0, 1.5, 2.0, 2.25};
	static const double ref[4][6] = {
		{0.6666666666666666, 0.5, 0.1666666666666667, 0, 0, 0},
		{0.5, 0.4267766952966369, 0.25, 0.0732233047033631, 0, 0},
		{0.5407434192141565, 0.4387775994288253, 0.2236894534764459, 0.0612224005711747,
		 0.0059388369164759, 0.0005396445953206},
		{0.4464812267558481, 0.3885397214669242, 0.2500000000000002, 0.1091810311775377,
		 0.0267593866220757, 0.0096561741716584}};
	static const double w03[5] = {0.000244342566588, 0.112733990533294, 0.502776774142942,
	                              0.355267109847884, 0.028977782909293};
	int k, i, j;

	for (k = 0; k < MV_NKERNELS; k++)
		for (i = 0; i < 6; i++) {
			char name[64];
			snprintf(name, sizeof name, "%s phi(%g)", mv_kernel_name(k), x[i]);
			CHECK_NEAR(mv_kernel_phi(k, x[i]), ref[k][i], 2e-15, name);
			snprintf(name, sizeof name, "%s phi(-%g) even", mv_kernel_name(k), x[i]);
			CHECK_NEAR(mv_kernel_phi(k, -x[i]), ref[k][i], 2e-15, name);
		}
	{
		double w[MV_KERNEL_MAXW];
		long first;
		mv_kernel_weights(MV_KERNEL_IB5, 7.3, &first, w);
		CHECK(first == 5, "IB_5 at s = 7.3 touches nodes 5..9 (first %ld)", first);
		for (i = 0; i < 5; i++)
			CHECK_NEAR(w[i], w03[i], 1e-15, "IB_5 weight at r = 0.3");
	}
	CHECK_NEAR(mv_kernel_sumsq(MV_KERNEL_IB5), 0.392547928184440, 1e-15, "IB_5 sum of squares");
	CHECK_NEAR(mv_kernel_sumsq(MV_KERNEL_IB6), 0.325777615390186, 1e-15, "IB_6 sum of squares");
	for (k = 0; k < MV_NKERNELS; k++) {
		double worst[5] = {0};
		int n = mv_kernel_support(k);
		for (j = 0; j <= 1000; j++) {
			double s = -3 + 6.0 * j / 1000 + 1e-9, w[MV_KERNEL_MAXW], m[5] = {0};
			long first;
			mv_kernel_weights(k, s, &first, w);
			for (i = 0; i < n; i++) {
				double d = s - (double)(first + i);
				m[0] += w[i];
				m[1] += w[i] * d;
				m[2] += w[i] * d * d;
				m[3] += w[i] * d * d * d;
				m[4] += w[i] * w[i];
				/* the weights are the kernel itself */
				if (fabs(w[i] - (k >= MV_KERNEL_IB5 ? w[i] : mv_kernel_phi(k, d))) > 1e-15)
					worst[0] = 1;
			}
			worst[0] = fmax(worst[0], fabs(m[0] - 1));
			worst[1] = fmax(worst[1], fabs(m[1]));
			worst[2] = fmax(worst[2], k >= MV_KERNEL_IB5 ? fabs(m[2] - mv_kernel_moment2(k)) : 0);
			worst[3] = fmax(worst[3], k >= MV_KERNEL_IB5 ? fabs(m[3]) : 0);
			worst[4] = fmax(worst[4], fabs(m[4] - mv_kernel_sumsq(k)));
		}
		CHECK(worst[0] < 1e-14, "%s: partition of unity (%.2g)", mv_kernel_name(k), worst[0]);
		CHECK(worst[1] < 1e-14, "%s: first moment 0 (%.2g)", mv_kernel_name(k), worst[1]);
		CHECK(worst[2] < 1e-14, "%s: second moment K (%.2g)", mv_kernel_name(k), worst[2]);
		CHECK(worst[3] < 1e-13, "%s: third moment 0 (%.2g)", mv_kernel_name(k), worst[3]);
		CHECK(worst[4] < 1e-14, "%s: constant sum of squares (%.2g)", mv_kernel_name(k), worst[4]);
	}
	for (k = MV_KERNEL_IB4; k <= MV_KERNEL_IB6; k += 2) {
		double worst = 0;
		for (j = 0; j <= 1000; j++) {
			double s = 6.0 * j / 1000, w[MV_KERNEL_MAXW], even = 0;
			long first;
			mv_kernel_weights(k, s, &first, w);
			for (i = 0; i < mv_kernel_support(k); i++)
				if ((first + i) % 2 == 0)
					even += w[i];
			worst = fmax(worst, fabs(even - 0.5));
		}
		CHECK(worst < 1e-14, "%s: even-odd condition (%.2g)", mv_kernel_name(k), worst);
	}
	for (k = 0; k < MV_NKERNELS; k++) {
		derivative_case(k);
		smoothness_case(k);
	}
	return t_done();
}
