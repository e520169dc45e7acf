/* kernel.h: immersed boundary delta kernels phi(r), r in grid units
 * (IB.md section 1): IB_3, IB_4 (Peskin 2002), IB_5 (the paper's; Bao,
 * Kaiser, Kaye, Peskin), IB_6.  A d-dimensional weight is the product of
 * 1D weights divided by h^d. */
#ifndef MV_KERNEL_H
#define MV_KERNEL_H

enum { MV_KERNEL_IB3, MV_KERNEL_IB4, MV_KERNEL_IB5, MV_KERNEL_IB6, MV_NKERNELS };
#define MV_KERNEL_MAXW 6

/* Kernel code of "ib3" .. "ib6", -1 if unknown. */
int mv_kernel_code(const char *name);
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
/* phi(r) itself, for any real r. */
double mv_kernel_phi(int kind, double r);
/* Second moment K (IB_5, IB_6; NAN for IB_3, IB_4, whose second moment
 * is not constant) and the constant sum of squares of the kernel. */
double mv_kernel_moment2(int kind);
double mv_kernel_sumsq(int kind);

#endif
