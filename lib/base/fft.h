/* fft.h: the one FFTW wrapper.  Separable real-to-real transforms of
 * strided blocks (periodic DFT in halfcomplex form, sine and cosine kinds
 * for walls), plans cached per shape, kinds, alignment and thread count,
 * threads through fftw3_omp.  Transforms are unnormalised. */
#ifndef MV_FFT_H
#define MV_FFT_H

#include "base/err.h"

enum {
	MV_FFT_R2HC,   /* periodic DFT, halfcomplex out (logical size n) */
	MV_FFT_HC2R,   /* its inverse, unnormalised */
	MV_FFT_DST1,   /* RODFT00, its own inverse (logical size 2(n+1)) */
	MV_FFT_DST2,   /* RODFT10 (logical size 2n) */
	MV_FFT_DST3,   /* RODFT01, inverse of DST2 */
	MV_FFT_DCT2,   /* REDFT10 (logical size 2n) */
	MV_FFT_DCT3    /* REDFT01, inverse of DCT2 */
};

/* Sets the thread count (>= 1) of FFTW and of the OpenMP grid loops, and
 * the planner (measure = 0: FFTW_ESTIMATE,
 * deterministic; 1: FFTW_MEASURE).  Plans made earlier stay cached. */
int mv_fft_setup(int nthreads, int measure, mv_err *e);
/* Arrays for transforms: SIMD-aligned, zeroed; n doubles, each starting a
 * different number of cache lines into its pages (fft.c). */
double *mv_fft_alloc(long n);
void mv_fft_free(double *p);
/* In-place transform of the rank-dimensional block at data: axis a has
 * n[a] points spaced stride[a] doubles apart and transform kind[a]. */
int mv_fft_r2r(int rank, const int *n, const long *stride, const int *kind, double *data,
               mv_err *e);
/* The same separable transform of a block whose first (slowest) axis is
 * periodic, in complex form: forward (kind[0] MV_FFT_R2HC, the other
 * axes' forward kinds) returns the library's buffer holding, for k = 0 ..
 * n[0]/2 and the other axes' indices (the last fastest), the complex
 * coefficient k (re, im: the halfcomplex pair of frequency k) of the
 * other axes' transform; backward (kind[0] MV_FFT_HC2R, the backward
 * kinds) transforms that buffer back into data, unnormalised.  Rank 2 or
 * 3.  NULL or 1 with e set on failure. */
double *mv_fft_rc_forward(int rank, const int *n, const long *stride, const int *kind, double *data,
                          mv_err *e);
int mv_fft_rc_backward(int rank, const int *n, const long *stride, const int *kind, double *data,
                       mv_err *e);
/* Logical size of a kind on n points (the factor forward∘inverse gives). */
double mv_fft_logical(int kind, int n);
/* The unnormalised complex transform X_j = sum_{k<m} x_k exp(-2 pi i j k
 * / m) of m real samples x, j = 0 .. nkeep (<= m/2), into re and im: a
 * plan of its own per call (FFTW_ESTIMATE: it never overwrites x and
 * gives the same result run to run).  1 if it cannot be planned. */
int mv_fft_r2c(const double *x, long m, long nkeep, double *re, double *im);
/* Frees every cached plan. */
void mv_fft_cleanup(void);

#endif
