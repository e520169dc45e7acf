/* kernel.h: immersed boundary delta kernels phi(r), r in grid units
 * (mv-fluid(7) section 1): IB_3, IB_4 (Peskin 2002), IB_5 (the paper's; Bao,
 * Kaiser, Kaye, Peskin), IB_6.  A d-dimensional weight is the product of
 * 1D weights divided by h^d. */
#ifndef MV_KERNEL_H
#define MV_KERNEL_H

#include <math.h>

enum { MV_KERNEL_IB3, MV_KERNEL_IB4, MV_KERNEL_IB5, MV_KERNEL_IB6, MV_NKERNELS };
#define MV_KERNEL_MAXW 6

/* The name of kernel kind: "ib3" .. "ib6", "?" if unknown. */
const char *mv_kernel_name(int kind);
/* Number of grid nodes a point touches per direction (3, 4, 5, 6). */
int mv_kernel_support(int kind);
/* Weights of a point at grid coordinate s (node i sits at s = i): the
 * first node *first and w[0 .. support-1] for nodes first, first+1, ... */
void mv_kernel_weights(int kind, double s, long *first, double w[MV_KERNEL_MAXW]);
/* The same weights and their derivatives dw[j] = phi'(s - node) (d/ds,
 * per grid unit).  Every kernel here is C^1 (IB_3 and IB_4 only that:
 * their phi'' jumps; IB_5 and IB_6 smoother), so dw is continuous in s,
 * also where the node range shifts (phi' = 0 at the support's ends). */
void mv_kernel_dweights(int kind, double s, long *first, double w[MV_KERNEL_MAXW],
                        double dw[MV_KERNEL_MAXW]);
/* IB_5's weights as mv_kernel_weights gives them, inline for the point
 * loops: the fast form (one sqrt gives all five), its polynomials in
 * Horner form with the constants folded and no divisions (the written
 * form of mv-fluid(7) costs about three times as many instructions; they agree
 * to round-off).  phi_0(r) = [136 - 40K - 40r^2 + sqrt 2 sqrt(D(r^2))]/280
 * = P0 + P1 r^2 + sqrt(Q(r^2)), Q = 2 D / 280^2; w_-2, w_2 = (e +- o)/12,
 * w_-1, w_1 = (m +- q)/6. */
static inline void
mv_kernel_ib5(double s, long *first, double *w)
{
	static const double K = 0.4948896022846988;   /* (38 - sqrt 69)/60 to the last bit */
	static const double P0 = (136 - 40 * K) / 280, P1 = -40.0 / 280, S = 2.0 / (280.0 * 280.0);
	static const double Q0 = S * (3123 - 6840 * K + 3600 * K * K), Q1 = S * (-12440 + 25680 * K - 12600 * K * K),
	                    Q2 = S * (8080 - 8400 * K), Q3 = S * -1400;
	double n = floor(s + 0.5), r = s - n, r2 = r * r;
	double p = P0 + P1 * r2 + sqrt(Q0 + r2 * (Q1 + r2 * (Q2 + r2 * Q3)));
	double e = (2 * K - 2) + 2 * p + 2 * r2, o = r * ((1 - 3 * K) - r2);
	double m = (4 - K) - 4 * p - r2, q = r * ((3 * K - 4) + r2);

	*first = (long)n - 2;
	w[0] = (e + o) * (1.0 / 12);
	w[1] = (m + q) * (1.0 / 6);
	w[2] = p;
	w[3] = (m - q) * (1.0 / 6);
	w[4] = (e - o) * (1.0 / 12);
}
/* phi(r) itself, for any real r. */
double mv_kernel_phi(int kind, double r);
/* Second moment K (IB_5, IB_6; NAN for IB_3, IB_4, whose second moment
 * is not constant) and the constant sum of squares of the kernel. */
double mv_kernel_moment2(int kind);
double mv_kernel_sumsq(int kind);

#endif
