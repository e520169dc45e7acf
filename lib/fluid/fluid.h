/* fluid.h: the incompressible Navier-Stokes time step on the MAC grid
 * (mv-fluid(7) section 2 step 4):
 *   rho (u* - u^n)/dt = -G p^{n-1/2} + (mu/2) L (u* + u^n) + AB2(E) + f + F
 *   L_p phi = (rho/dt) D u*,  u^{n+1} = u* - (dt/rho) G phi,
 *   p^{n+1/2} = p^{n-1/2} + phi - (mu/2) D u*,
 * with E = -rho (u . grad) u (Adams-Bashforth 2; Euler on the first step),
 * f the body-force arrays (the immersed boundary's hook) and F a uniform
 * force density.  Implicit viscosity is Crank-Nicolson by three fast
 * Helmholtz solves; explicit viscosity moves mu L u^n into E and saves
 * them.  The pressure step is incremental in rotational form: exact (the
 * coupled Stokes solve) when every axis is periodic or viscosity is
 * explicit, O(dt^2) tangential slip at walls with implicit viscosity
 * (mv_fluid_diag reports it), or, with opts.exact, the coupled solve of
 * coupled.h (no slip, a few more Helmholtz solves).  Units cgs.
 */
#ifndef MV_FLUID_H
#define MV_FLUID_H

#include "base/err.h"
#include "fluid/grid.h"

enum { MV_VISC_AUTO, MV_VISC_IMPLICIT, MV_VISC_EXPLICIT };

typedef struct {
	int dim, n[3], bc[3];
	double h[3], lo[3];
	double rho, mu, dt;        /* g/cm^3, poise, s */
	int convect;               /* 0: Stokes (no convection work) */
	int visc;                  /* MV_VISC_* */
	double explicit_limit;     /* auto: explicit when mu dt / (rho h^2) <= this */
	int exact;                 /* walls, implicit viscosity: coupled solve (coupled.h) */
} mv_fluid_opts;

typedef struct {
	mv_grid g;
	double rho, mu, dt;
	int convect, visc;         /* visc: IMPLICIT or EXPLICIT once made */
	double visc_number;        /* mu dt / (rho h_min^2) */
	double *u[3];              /* velocity at t = step dt (cm/s) */
	double *p;                 /* pressure at t - dt/2 (dyn/cm^2) */
	double *f[3];              /* body force density the step adds (dyn/cm^3) */
	int f_used;                /* 0 (as made): f is all zero and the step reads none
	                              of it; whoever writes f sets it (mv_fluid_straightener
	                              and mv_ib_step do) */
	double force[3];           /* uniform body force density the step adds */
	double *eold[3];           /* explicit terms of the last step (the next one's E^{n-1};
	                              each step replaces them with its own as it goes) */
	int have_old;
	long step;
	double t_base;             /* time = t_base + (step - step_base) dt: a restart with */
	long step_base;            /* another dt goes on from its time (checkpoint.h) */
	double *w[3], *div, *phi;  /* work (u^n after a step); phi: last pressure increment */
	struct mv_predict *pred;   /* the predictor's sweep state (predict.c) */
	int exact;                 /* coupled solve in use (walls, implicit viscosity) */
	int cg_iters;              /* its iterations in the last step */
	double *cgp[3], *cgu[6];   /* its work: pressure-space and velocity-space */
} mv_fluid;

typedef struct {
	double t, ke;              /* s; kinetic energy (erg, per cm in 2D) */
	double umax, divmax, cfl;  /* max |u_c|; max |D u| (1/s); dt sum_c max|u_c|/h_c */
	double slip;               /* max tangential wall velocity left by the last step
	                              (0 where the pressure step is exact) */
} mv_fluid_diag;

int mv_fluid_init(mv_fluid *fl, const mv_fluid_opts *o, mv_err *e);
void mv_fluid_free(mv_fluid *fl);
/* One step: u^n -> u^{n+1}, using f and force as set by the caller;
 * u^n is left in w. */
int mv_fluid_step(mv_fluid *fl, mv_err *e);
/* f = 0 (in parallel). */
void mv_fluid_clear_force(mv_fluid *fl);
double mv_fluid_time(const mv_fluid *fl);
/* Diagnostics of the current state (uses the divergence work array). */
void mv_fluid_diag_get(mv_fluid *fl, mv_fluid_diag *d);
/* Volume flux (cm^3/s, cm^2/s in 2D) of component c through its face plane i. */
double mv_fluid_flux(const mv_fluid *fl, int c, int i);
/* Adds the paper's flow straightener to f: s = -eta (u - wbar e_axis)
 * scaled by (1 + cos(pi (x_axis - at) / h)) / 2 where |x_axis - at| < h
 * (h the spacing along axis, distances periodic on a periodic axis), wbar
 * the mean of u_axis when wbar is NAN, else wbar (cm/s).  Uses the
 * current u (explicit in the step). */
void mv_fluid_straightener(mv_fluid *fl, int axis, double at, double eta, double wbar);
/* 0 if every velocity is finite and the CFL number is <= cfl_max; else 1
 * with e saying what, at which step, time and grid point. */
int mv_fluid_guard(const mv_fluid *fl, double cfl_max, mv_err *e);

#endif
