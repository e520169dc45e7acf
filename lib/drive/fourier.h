/* fourier.h: Fourier coefficients of real periodic samples (the small
 * one-dimensional transforms of the driving pressures; the fluid solver's
 * transforms live in fft.h). */
#ifndef MV_FOURIER_H
#define MV_FOURIER_H

#include "base/err.h"

/* Complex coefficients c_j = (1/m) sum_{k<m} x_k exp(-2 pi i j k / m) for
 * j = 0..nkeep of m real samples x (nkeep <= m/2), into re[0..nkeep] and
 * im[0..nkeep].  For x_k = f(kT/m), f = a0 + sum a_j cos + b_j sin, this
 * gives a_j = 2 re_j, b_j = -2 im_j up to aliasing.  0, or 1 with e. */
int mv_fourier_coeffs(const double *x, long m, long nkeep, double *re, double *im, mv_err *e);

#endif
