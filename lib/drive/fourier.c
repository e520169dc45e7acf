/* fourier.c: mv_fourier_coeffs, by the real-to-complex transform of
 * fft.c (the one FFTW wrapper) scaled by 1/m. */
#include "base/err.h"
#include "base/fft.h"
#include "drive/fourier.h"

int
mv_fourier_coeffs(const double *x, long m, long nkeep, double *re, double *im, mv_err *e)
{
	long j;

	if (m < 2 || m > (1L << 30) || nkeep < 0 || nkeep > m / 2)
		return mv_err_set(e, "fourier: %ld samples cannot give %ld harmonics", m, nkeep);
	if (mv_fft_r2c(x, m, nkeep, re, im))
		return mv_err_set(e, "fourier: cannot plan a transform of %ld samples", m);
	for (j = 0; j <= nkeep; j++) {
		re[j] /= (double)m;
		im[j] /= (double)m;
	}
	return 0;
}
