/* fourier.c: the FFTW real-to-complex transform behind mv_fourier_coeffs.
 * Plans use FFTW_ESTIMATE: they are made once per call, never overwrite
 * the input and give the same result run to run. */
#include <fftw3.h>
#include <string.h>

#include "err.h"
#include "fourier.h"

int
mv_fourier_coeffs(const double *x, long m, long nkeep, double *re, double *im, mv_err *e)
{
	double *in;
	fftw_complex *out;
	fftw_plan plan;
	long j;

	if (m < 2 || m > (1L << 30) || nkeep < 0 || nkeep > m / 2)
		return mv_err_set(e, "fourier: %ld samples cannot give %ld harmonics", m, nkeep);
	in = fftw_malloc((size_t)m * sizeof *in);
	out = fftw_malloc((size_t)(m / 2 + 1) * sizeof *out);
	plan = in && out ? fftw_plan_dft_r2c_1d((int)m, in, out, FFTW_ESTIMATE) : NULL;
	if (!plan) {
		fftw_free(in);
		fftw_free(out);
		return mv_err_set(e, "fourier: cannot plan a transform of %ld samples", m);
	}
	memcpy(in, x, (size_t)m * sizeof *in);
	fftw_execute(plan);
	for (j = 0; j <= nkeep; j++) {
		re[j] = out[j][0] / (double)m;
		im[j] = out[j][1] / (double)m;
	}
	fftw_destroy_plan(plan);
	fftw_free(in);
	fftw_free(out);
	return 0;
}
