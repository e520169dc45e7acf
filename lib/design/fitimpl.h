/* fitimpl.h: the fitting problem's state, shared by fit.c (the problem,
 * the adjoint), fitgoal.c (the objective) and fitopt.c (the optimizer),
 * private to those three, not part of the public API (mv.h). */
#ifndef MV_FITIMPL_H
#define MV_FITIMPL_H

#include "design/equil.h"
#include "design/fit.h"
#include "design/newton.h"
#include "design/sparse.h"

struct mv_fit {
	mv_fit_opts o;
	double p;                        /* load, dyn/cm^2 */
	long N, n, nl, nv;               /* unknowns, links, vertices */
	int m;
	char key[MV_FIT_MAXVARY][32];
	double p0[MV_FIT_MAXVARY], lo[MV_FIT_MAXVARY], hi[MV_FIT_MAXVARY];   /* bounds on s */
	double s_ok[MV_FIT_MAXVARY];     /* s of xok, whose links' L, T, dT are */
	int state_ok;                    /* in L, T, dT */
	mv_equil *q;
	mv_newton_fn fn;
	mv_sparse *J;
	double *tmax0, *ls0;             /* the start's link coefficients (s = 1) */
	double *tok, *lok, *tnew, *lnew; /* the laws of the last solution; wanted */
	double *et, *el;                 /* exponents, m x nl: of tmax, of lscale */
	double *x, *xok;                 /* the solution; the last one solved */
	int solved;                      /* xok is an equilibrium of tok, lok */
	double *lam, *g, *F;             /* adjoint; dPhi/dX; a work vector (n) */
	double *w, *c, *T, *L, *dT;      /* per link */
	double res;                      /* |F| of the last solve */
	long iterations;
	/* goals */
	mv_fit_goals goals;
	double *Y, *wx;                  /* target per unknown; weight per free point */
	long *edge, nedge;               /* free-edge points: unknown offsets; side in edge_side */
	int *edge_side;
	long *other, nother[2];          /* other leaflet's points per side: offsets */
	int *lreg;                       /* per link its tension goal, -1 none */
	double coapt_dist;
	mv_fit_result r;
};

/* Checks g on the stream s (every goal measurable there) and sets it up. */
int mv_fit_goals_setup(mv_fit *f, const mv_stream *s, const mv_fit_goals *g, mv_err *e);
/* Phi at the solution (links' L, T, dT filled); f->g = dPhi/dX; gs +=
 * dPhi/ds explicit. */
double mv_fit_objective(mv_fit *f, const double *s, double *gs);
/* dT_l/ds_i at the solution. */
double mv_fit_dtension(const mv_fit *f, long l, int i, const double *s);

#endif
