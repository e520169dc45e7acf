/* force.h: the tension law of every link of a stream, and the net link
 * force on every vertex (the tension part of the equilibrium equations,
 * mv-model(7) sections 5 and 6). */
#ifndef MV_FORCE_H
#define MV_FORCE_H

#include "base/err.h"
#include "stream/law.h"
#include "stream/stream.h"

/* The law of each link from its columns, the one reader of the link laws
 * (mv-equilibrium's, mv-constitute's and the fluid's): law decreasing
 * reads tmax and lscale; collagen, collagen_run and linear read kappa and
 * rest, finite and positive (a linear rest length may be 0); collagen
 * also reads the metadata lambda and estar (absent: the law's defaults).
 * *out is an array of links->n laws (the caller frees it).  0, or 1
 * naming the first bad link. */
int mv_force_laws(const mv_stream *s, mv_law **out, mv_err *e);

/* Net force of the links on each vertex: F[3i..3i+2] (dyn) gets the sum of
 * T(L) e over the links at vertex i, e the unit vector toward the other
 * end.  T (NULL or links->n values) gets each link's tension, L (NULL or
 * links->n) its length.  0, or 1 for a link of zero length. */
int mv_force_links(const mv_stream *s, const mv_law *w, double *F, double *T, double *L, mv_err *e);

/* The same at positions X[3i + d] (cm, nv vertices) instead of the
 * stream's x, y, z: the immersed boundary's link forces.  A link of zero
 * length contributes nothing when its law is linear with rest length 0
 * (T e = kappa (X_b - X_a) = 0), else it is an error. */
int mv_force_links_at(const mv_table *l, const mv_law *w, long nv, const double *X, double *F,
                      double *T, double *L, mv_err *e);
/* The Jacobian block of a link of law w whose ends differ by d = X_b - X_a:
 * B = T'(L) e e^T + (T/L)(I - e e^T), e = d/L, so dF_a/dX_b = B and
 * dF_a/dX_a = -B.  A link of zero length: kappa I when linear with rest
 * length 0, else 0.  convex: T' and T/L taken as at least 0, so B is
 * positive semi-definite (a stiffness that descends the energy).
 * Returns L. */
double mv_force_link_block(const mv_law *w, const double d[3], int convex, double B[9]);
/* Stored energy of the links at X (erg): sum of mv_law_energy. */
double mv_force_energy(const mv_table *l, const mv_law *w, const double *X);

/* A periodic piecewise-linear displacement d(t) (mv-model(7) section 7.5, the
 * papillary roots' motion): knots (t_j, d_j), j = 0 ... n-1, t_0 = 0,
 * t strictly increasing, period P = t_{n-1}, d_{n-1} = d_0.  n = 0: none. */
typedef struct {
	long n;
	double *t;           /* n knot times (s) */
	double *d;           /* 3n displacements (cm) */
} mv_motion;

/* Target points (mv-model(7) section 7.4-7.5, mv-fluid(7) section 2): vertex v tied to its
 * target X_t(t) = X0 + t V (+ d(t mod P) if it moves) by the Kelvin-Voigt
 * element
 *   F = (k + eta (X_t - X).(U_t - U) / |X_t - X|^2) (X_t - X),  U_t = dX_t/dt,
 * a spring of zero rest length and a dashpot along the same line. */
typedef struct {
	long n;
	long *v;             /* vertex of each target */
	double *k, *eta;     /* dyn/cm, dyn s/cm */
	double *X0, *V;      /* 3n: target at t = 0 (cm), its velocity (cm/s) */
	mv_motion motion;    /* shared by the moving targets */
	unsigned char *moving;   /* n flags 0 or 1 (moves with motion); NULL: none */
} mv_targets;

/* From the stream's targets section (columns vertex, k, eta; optional
 * tx ty tz, the target position, default the vertex's; vx vy vz, its
 * prescribed velocity, default 0; moving, 0 or 1) and motion section
 * (columns t dx dy dz, checked by mv_force_motion_check; required when a
 * moving column is).  No targets section: n = 0.  0 or 1. */
int mv_force_targets_read(const mv_stream *s, mv_targets *t, mv_err *e);
void mv_force_targets_free(mv_targets *t);
/* Target i's anchor X[3] (cm) and anchor velocity U[3] (cm/s) at time t (s). */
void mv_force_target_at(const mv_targets *t, long i, double time, double X[3], double U[3]);
/* F[3v + d] += the target force at time t (s) for positions X and
 * velocities U (U NULL: no dashpot). */
void mv_force_targets_add(const mv_targets *t, const double *X, const double *U, double time,
                          double *F);
/* Spring energy sum k |X_t - X|^2 / 2 (erg). */
double mv_force_targets_energy(const mv_targets *t, const double *X, double time);
/* Writes t's motion into s: the motion section and the targets' moving
 * column (t->n rows; the targets section is needed when t->n > 0), or,
 * when t has no motion, removes both.  0 or 1. */
int mv_force_targets_write_motion(const mv_targets *t, mv_stream *s, mv_err *e);

/* The rules of mv_motion; 1 naming the first bad knot ("motion row j", from 1). */
int mv_force_motion_check(const mv_motion *m, mv_err *e);
/* d(t mod P) into d[3] (cm) and its slope on the knot interval
 * [t_j, t_{j+1}) holding t mod P into u[3] (cm/s); zeros without motion. */
void mv_force_motion_at(const mv_motion *m, double time, double d[3], double u[3]);
/* The paper's papillary motion (mv-model(7) section 7.5) from shift[3] (cm) and
 * times[5] (s): diastole start, diastole full, systole start, systole full,
 * cycle, 0 <= T0 < T1 < T2 < T3 < T4.  d = 0 until T0, rises linearly to
 * shift at T1, holds it to T2, falls back to 0 at T3, stays 0 to T4 = P
 * (paper: 1.25 0 0.25 and 0 0.1 0.46 0.5 0.8).  *m is allocated (5 knots,
 * 6 when T0 > 0).  0 or 1 (times not increasing, out of memory). */
int mv_force_motion_paper(const double shift[3], const double times[5], mv_motion *m, mv_err *e);
void mv_force_motion_free(mv_motion *m);

/* Length of link r: |X_b - X_a| (cm). */
double mv_force_length(const mv_table *v, const mv_table *l, long r);

#endif
