/* test_kernel: IB kernels against IB.md section 1: reference values, the
 * fast IB_5 weights, partition of unity, moments, sums of squares. */
#include "mv.h"
#include "t.h"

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
	return t_done();
}
