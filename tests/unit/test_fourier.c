/* test_fourier: FFTW coefficients of sampled trigonometric polynomials. */
#include <math.h>

#include "mv.h"
#include "t.h"

int
main(void)
{
	enum { M = 64 };
	double x[M], re[M / 2 + 1], im[M / 2 + 1], worst = 0;
	mv_err e = {""};
	int k, j;

	for (k = 0; k < M; k++) {
		double th = 2 * M_PI * k / M;
		x[k] = 3 + 2 * cos(2 * th) - 5 * sin(7 * th) + 0.25 * cos(31 * th + 1);
	}
	CHECK(!mv_fourier_coeffs(x, M, M / 2, re, im, &e), "transform: %s", e.msg);
	CHECK_NEAR(re[0], 3, 1e-14, "mean");
	CHECK_NEAR(2 * re[2], 2, 1e-14, "a_2");
	CHECK_NEAR(-2 * im[7], -5, 1e-14, "b_7");
	CHECK_NEAR(2 * re[31], 0.25 * cos(1), 1e-14, "a_31");
	CHECK_NEAR(-2 * im[31], -0.25 * sin(1), 1e-14, "b_31");
	for (j = 0; j <= M / 2; j++)
		if (j != 0 && j != 2 && j != 7 && j != 31)
			worst = fmax(worst, hypot(re[j], im[j]));
	CHECK(worst < 1e-14, "other coefficients vanish: %.3g", worst);
	CHECK(mv_fourier_coeffs(x, M, M / 2 + 1, re, im, &e) == 1, "more harmonics than Nyquist refused: %s",
	      e.msg);
	return t_done();
}
