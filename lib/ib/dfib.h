/* dfib.h: divergence-free velocity interpolation and force spreading on a
 * 2D doubly periodic MAC grid (Bao, Donev, Griffith, McQueen, Peskin, "An
 * immersed boundary method with divergence-free velocity interpolation
 * and force spreading", J. Comput. Phys. 347 (2017)).
 *
 * A discretely divergence-free face field u is its mean plus the discrete
 * curl of a streamfunction psi on the cell corners (nodes x_n = lo + (i, j) h):
 *   u = ubar + R psi,   R psi = (d_y psi, -d_x psi)  (one-cell differences),
 *   -L psi = C u,       C u = d_x v - d_y u           (vorticity at nodes),
 * L the 5-point node Laplacian (C R = -L; R is the adjoint of C in plain
 * sums), psi of zero mean.  The interpolated velocity is the continuum
 * curl of the interpolated streamfunction,
 *   U(X) = ubar + grad_perp_X Psi(X),  Psi(X) = sum_n psi_n delta_h(x_n - X) h_x h_y,
 * so it is exactly divergence-free as a field of X (a closed curve moving
 * with it keeps its area but for its polygon and time-step errors), and a
 * uniform u is interpolated exactly.  The kernel must be C^1: every kernel
 * of kernel.h is.  Spreading is its adjoint in <f, u>_h = sum f u h_x h_y,
 *   f = (sum_k F_k) / |box| + R (-L)^-1 q / (h_x h_y),
 *   q_n = sum_k F_k . (phi_x phi_y' / h_y, -phi_x' phi_y / h_x)(x_n - X_k),
 * so <S F, u>_h = <F, J u> and the coupling conserves energy.  S F is
 * discretely divergence-free: the fluid's pressure carries none of the
 * structure's normal load (no pressure jump across a membrane).
 * Restrictions: dim 2, both axes periodic (mv_dfib_init refuses others). */
#ifndef MV_DFIB_H
#define MV_DFIB_H

#include "base/err.h"
#include "fluid/grid.h"

typedef struct {
	const mv_grid *g;
	int kind, sup;             /* kernel, nodes per axis */
	long np, cap;
	int *first;                /* [2 p + d]: first node along d, wrapped into 0..n-1 */
	double *w, *dw;            /* [(2 p + d) MAXW + j]: phi and phi' (per grid unit) */
	double *psi;               /* node field: the streamfunction of the last potential */
	double *work;              /* node field: the spread's */
	double mean[2];            /* ubar of the last interpolation (cm/s) */
} mv_dfib;

/* For grid g (kept by pointer) and kernel kind; 1 with e unless g is 2D
 * and doubly periodic. */
int mv_dfib_init(mv_dfib *df, const mv_grid *g, int kind, mv_err *e);
void mv_dfib_free(mv_dfib *df);
/* Kernel values and derivatives at np points X[3p + d] (cm; z unused);
 * 1 when a coordinate is not finite. */
int mv_dfib_prepare(mv_dfib *df, long np, const double *X, mv_err *e);
/* df->psi and df->mean of u: the streamfunction (-L)^-1 C u and ubar.
 * Fails only if FFTW cannot plan. */
int mv_dfib_potential(mv_dfib *df, double *const *u, mv_err *e);
/* U[3p + c] = J u (cm/s, c = 0, 1) at the prepared points, u the field of
 * the last mv_dfib_potential (one potential serves several sets of
 * points). */
void mv_dfib_interp(const mv_dfib *df, double *U);
/* f[c] += S F (dyn/cm^2) for F[3p + c] (dyn). */
int mv_dfib_spread(mv_dfib *df, const double *F, double *const *f, mv_err *e);
/* omega = C u at the nodes (1/s; node (i, j) at index i + j n_x). */
void mv_dfib_vorticity(const mv_grid *g, double *const *u, double *omega);
/* u[c] += R psi (the discrete curl of node field psi). */
void mv_dfib_curl_add(const mv_grid *g, const double *psi, double *const *u);

#endif
