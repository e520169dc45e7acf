/* fit.h: the design's coefficients fitted by an optimizer, with exact
 * gradients by the adjoint of the equilibrium equations (paper, "Values
 * of coefficients": automated tuning, the step the authors asked for).
 *
 * The variables are s_i = p_i / p0_i, the varied coefficients over their
 * start.  Every link coefficient of mv-mesh (tmax, lscale) is a product of
 * powers of the parameters (mesh.c), so tmax_l(s) = tmax_l(1) prod s_i^E_il
 * with exponents read off meshes rebuilt with each coefficient doubled
 * (and checked halved); dF/ds is then analytic: dT/dtmax = T/tmax,
 * dT/dlscale = -(L/lscale) dT/dL.
 *
 * The objective Phi(X, s) is a sum of weighted penalties on the loaded
 * valve X(s) (F(X; s) = 0): a target valve (least squares over the free
 * vertices, weighted per region), the free edges' gap to the other
 * leaflet (the judge's measure, judge.h), tension bounds per link region.
 * Gradient: dPhi/ds = dPhi/ds_explicit - lam . dF/ds with J^T lam = dPhi/dX,
 * J the Jacobian at the solution, solved with the factors Newton made
 * (no extra factorization).  Bounds on s are the optimizer's constraints.
 */
#ifndef MV_FIT_H
#define MV_FIT_H

#include "base/err.h"
#include "design/newton.h"
#include "design/params.h"
#include "stream/stream.h"

#define MV_FIT_MAXVARY 48
#define MV_FIT_MAXTENSION 16

enum { MV_FIT_ANT, MV_FIT_POST };
/* Target weights per vertex region. */
enum { MV_FIT_W_ANT, MV_FIT_W_POST, MV_FIT_W_CHORDAE, MV_FIT_NW };

typedef struct {
	char region[32];   /* a link region of the stream */
	double lo, hi;     /* dyn; hi INFINITY: no upper bound */
} mv_fit_tension;

typedef struct {
	/* (w_target / 2) sum_v w_region(v) |X_v - Y_v|^2 over free vertices (cm^2) */
	const mv_stream *target;
	double w_target, w_region[MV_FIT_NW];
	/* (w_coapt / 2) sum max(0, d_i - dist)^2 over the free-edge points of
	 * leaflet side (coapt[side] = 1), d_i to the nearest vertex of the other
	 * leaflet; dist 0: the ring's point spacing (the judge's "touching") */
	int coapt[2];
	double coapt_dist, w_coapt;
	/* (w_tension / 2) sum ((T - hi)/hi)^2 above hi, ((lo - T)/hi)^2 below
	 * lo (hi infinite: scaled by lo) over the region's links (cm^2 per unit) */
	mv_fit_tension tension[MV_FIT_MAXTENSION];
	int ntension;
	double w_tension;
} mv_fit_goals;

typedef struct {
	int m;                            /* varied coefficients */
	char key[MV_FIT_MAXVARY][32];
	double lo[MV_FIT_MAXVARY], hi[MV_FIT_MAXVARY];   /* bounds on the coefficients */
} mv_fit_vary;

/* The optimizers: NLopt's SLSQP (bounds; a quasi-Newton SQP, the default:
 * fastest to the 1e-6 recovery), L-BFGS-B-like LBFGS (bounds), MMA. */
enum { MV_FIT_SLSQP, MV_FIT_LBFGS, MV_FIT_MMA };

typedef struct {
	int algorithm;      /* MV_FIT_* */
	double xtol_rel;    /* stop when a step moves every s_i by less (1e-10) */
	double ftol_rel;    /* or Phi by less, relatively (1e-14) */
	long maxeval;       /* most evaluations (200) */
	mv_newton_opts nw;  /* the equilibrium solves */
} mv_fit_opts;

typedef struct {
	long eval;          /* 1-based */
	double phi, gnorm;  /* objective, |dPhi/ds|_2 */
	double step;        /* max_i |s_i - s_i(previous evaluation)| */
	int has_grad;       /* the optimizer asked for the gradient */
	int no_equilibrium; /* none found: phi is the penalty */
	int moved[3];       /* the coefficients furthest from the start (-1: none) */
	const double *s;    /* the variables */
} mv_fit_step;

typedef struct {
	long evals, solves, factorizations, adjoint_solves;
	long failed_solves;  /* evaluations without an equilibrium */
	long adjoint_factorizations;   /* made by the adjoint solves: 0 */
	double phi0, phi, gnorm;
	double misfit;      /* max over free vertices |X - Y| with a target (cm), else 0 */
	double t_solve, t_adjoint, t_total;   /* seconds */
	int status;         /* NLopt's result code */
	const char *why;    /* its words */
} mv_fit_result;

typedef struct mv_fit mv_fit;

void mv_fit_defaults(mv_fit_opts *o);
/* Names of keys, or region names (anterior posterior hoops edge chordae)
 * for all of theirs, comma separated, appended to v with the parameter
 * reader's range as bounds; 0, or 1 with e naming the unknown word. */
int mv_fit_vary_parse(mv_fit_vary *v, const mv_params *p0, const char *list, mv_err *e);
/* The problem: the mesh stream s (made by mv-mesh with p0: checked), the
 * load p (dyn/cm^2), goals g (target kept, not copied). */
int mv_fit_new(mv_fit **f, const mv_stream *s, const mv_params *p0, const mv_fit_vary *v,
               double p, const mv_fit_goals *g, const mv_fit_opts *o, mv_err *e);
void mv_fit_free(mv_fit *f);
int mv_fit_size(const mv_fit *f);
/* Phi and dPhi/ds (grad may be NULL) at s: solves the equilibrium from
 * the last solution.  0; 2 with e when no equilibrium was found there (the
 * coefficients are past a fold of the design: the optimizer is told a
 * large value); 1 with e on other failures. */
int mv_fit_eval(mv_fit *f, const double *s, double *phi, double *grad, mv_err *e);
/* The same gradient by central differences of step h in every s_i (two
 * solves each), for comparison. */
int mv_fit_grad_fd(mv_fit *f, const double *s, double h, double *grad, mv_err *e);
/* Runs the optimizer from s (in: start, usually all 1; out: the best),
 * report (may be NULL) after every evaluation. */
int mv_fit_run(mv_fit *f, double *s, void (*report)(void *ctx, const mv_fit_step *st),
               void *ctx, mv_fit_result *r, mv_err *e);
/* Gauss-Newton Hessian of the target term at the last evaluation: H (m x m,
 * row-major) = w S^T W S, S = dX/ds by forward solves with the factors. */
int mv_fit_hessian(mv_fit *f, double *H, mv_err *e);
/* Its eigenvalues, ascending, into val[m] and the eigenvectors into the
 * columns of vec (m x m, row-major): a direction of curvature near zero is
 * a combination of coefficients the geometry does not tell apart. */
int mv_fit_hessian_eigen(mv_fit *f, double *val, double *vec, mv_err *e);
/* The loaded valve of the last evaluation into out (a copy of the mesh
 * stream: positions, length, tension, tmax, lscale, metadata pressure,
 * residual, iterations) and its coefficients into p (a copy of p0). */
int mv_fit_store(const mv_fit *f, mv_stream *out, mv_params *p, mv_err *e);
/* The counts so far (evaluations, solves, factorizations, seconds). */
const mv_fit_result *mv_fit_counts(const mv_fit *f);
/* Key of varied coefficient i; its start. */
const char *mv_fit_key(const mv_fit *f, int i);
double mv_fit_start(const mv_fit *f, int i);

#endif
