/* newton.h: Newton's method with a line search and continuation in a load
 * parameter p, over any residual/Jacobian pair (paper: appendix "Numerical
 * method for construction of the model mitral valve"; mv-model(7) section 5).
 *
 * The default options are the reference run's recipe: converged once
 * |F|_2 < tol, then at most `polish` further steps; each step solves
 * J d = -F exactly (sparse LU) and takes the first s = 1, 1/2, ... 2^-maxhalve
 * with |F(x + s d)|_2 < |F(x)|_2; no such s ends a converged solve normally
 * and fails an unconverged one.  A failed solve at the goal p restarts from
 * the initial x at p_easy, then steps toward the goal from the last
 * pressure that passed, dividing the increment by 4 on every failure.
 * Options make it faster: an inexact Newton-Krylov step and a tangent
 * continuation from a known equilibrium.
 */
#ifndef MV_NEWTON_H
#define MV_NEWTON_H

#include "base/err.h"
#include "design/sparse.h"

typedef struct {
	long n;   /* unknowns */
	/* F(x; p) into F[n].  0, or 1 with e. */
	int (*residual)(void *ctx, const double *x, double p, double *F, mv_err *e);
	/* J = dF/dx at (x; p), assembled into J (mv_sparse_begin .. finish). */
	int (*jacobian)(void *ctx, const double *x, double p, mv_sparse *J, mv_err *e);
	void *ctx;
} mv_newton_fn;

/* Line searches: the recipe's first decrease, or the best of all trial s. */
enum { MV_LINE_FIRST, MV_LINE_BEST };

typedef struct {
	long iter;      /* step number, counted over the whole solve (1-based) */
	double p;       /* load of this step */
	double res;     /* |F|_2 after the step */
	double s;       /* step length taken */
	double sec;     /* wall seconds of this step */
	int start;      /* 1: the start of a load (iter = steps so far, s = 0) */
} mv_newton_step;

typedef struct {
	double tol;          /* absolute |F|_2 for convergence (1e-3) */
	double rtol;         /* or |F|_2 < rtol |F(x0)|_2 (0: off) */
	long polish;         /* further steps once converged (10) */
	double stall;        /* once converged, stop after a step that reduces
	                        |F| by less than this factor (0: off) */
	long maxit;          /* most steps per load (100) */
	int maxhalve;        /* line search down to s = 2^-maxhalve (20) */
	int line;            /* MV_LINE_* (first) */
	long maxcont;        /* most continuation solves after p_easy (20; < 0:
	                        no continuation, a failure at the goal fails) */
	double p_easy;       /* continuation start (0) */
	/* Inexact Newton (0: off, every step factors): solve J d = -F by GMRES
	 * preconditioned with the last factorization, at most `krylov`
	 * iterations to |J d + F| <= eta |F|, eta by Eisenstat and Walker's
	 * second choice capped at krylov_eta (1e-2); factor anew when
	 * that fails, when the last GMRES needed more than krylov/2
	 * iterations, when its direction fails the line search, and at the
	 * first step of a load other than the factorization's. */
	long krylov;
	double krylov_eta;
	/* Tangent continuation (0: off): x is an equilibrium at p_from; step
	 * the load to the goal in `track` steps at first (halved on a failure,
	 * at most maxcont + 1 in a row; doubled after an easy step that
	 * follows no failure), each a tangent predictor (J dx/dp =
	 * -dF/dp with the current factors, dF/dp by a difference, exact for F
	 * affine in p) and a corrector: at most track_maxit steps (6) to 1e-4
	 * of the predictor's |F| on the way, the full options at the goal. */
	long track;
	long track_maxit;
	double p_from;
	/* Called after every accepted step (may be NULL). */
	void (*report)(void *rctx, const mv_newton_step *st);
	void *rctx;
} mv_newton_opts;

typedef struct {
	long iterations;     /* accepted steps, all loads */
	long continuations;  /* solves beyond the first attempt at the goal */
	long factorizations; /* numeric LU factorizations */
	long krylov_its;     /* GMRES iterations, all steps */
	long loads;          /* pressure steps of the tangent continuation */
	double res0, res;    /* |F|_2 at the start and the end */
	double p;            /* load reached */
	double t_assemble, t_line, t_total;   /* seconds */
} mv_newton_result;

void mv_newton_defaults(mv_newton_opts *o);
/* Solves F(x; p_goal) = 0 from x (n values, overwritten by the solution).
 * J is a matrix of order n (its pattern and symbolic analysis are reused).
 * On failure x is left at the start and e names the step, load and reason. */
int mv_newton_solve(const mv_newton_fn *f, double *x, double p_goal, const mv_newton_opts *o,
                    mv_sparse *J, mv_newton_result *r, mv_err *e);
/* The Taylor test: for each eps[i], err[i] = |F(x + eps psi) - F(x) -
 * eps J psi|_2, which falls as eps^2 for an exact Jacobian. */
int mv_newton_taylor(const mv_newton_fn *f, const double *x, double p, const double *psi,
                     int neps, const double *eps, double *err, mv_sparse *J, mv_err *e);
/* A reproducible random direction: n values uniform in [-1, 1]. */
void mv_newton_random(double *psi, long n, unsigned long seed);
/* |v|_2 of n values. */
double mv_newton_norm(const double *v, long n);

#endif
