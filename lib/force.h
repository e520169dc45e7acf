/* force.h: the tension law of every link of a stream, and the net link
 * force on every vertex (the tension part of the equilibrium equations,
 * MODEL.md sections 5 and 6). */
#ifndef MV_FORCE_H
#define MV_FORCE_H

/* The law of each link from its columns: law decreasing reads tmax and
 * lscale; collagen, collagen_run and linear read kappa and rest; collagen
 * also reads the metadata lambda and estar.  *out is an array of
 * links->n laws (the caller frees it).  0, or 1 naming the first bad link. */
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
/* Stored energy of the links at X (erg): sum of mv_law_energy. */
double mv_force_energy(const mv_table *l, const mv_law *w, const double *X);

/* Target points (MODEL.md 7.4, IB.md section 2): vertex v tied to its
 * target X_t(t) = X0 + t V by the Kelvin-Voigt element
 *   F = (k + eta (X_t - X).(U_t - U) / |X_t - X|^2) (X_t - X),  U_t = V,
 * a spring of zero rest length and a dashpot along the same line. */
typedef struct {
	long n;
	long *v;             /* vertex of each target */
	double *k, *eta;     /* dyn/cm, dyn s/cm */
	double *X0, *V;      /* 3n: target at t = 0 (cm), its velocity (cm/s) */
} mv_targets;

/* From the stream's targets section (columns vertex, k, eta; optional
 * tx ty tz, the target position, default the vertex's; vx vy vz, its
 * prescribed velocity, default 0).  No section: n = 0.  0 or 1. */
int mv_force_targets_read(const mv_stream *s, mv_targets *t, mv_err *e);
void mv_force_targets_free(mv_targets *t);
/* F[3v + d] += the target force at time t (s) for positions X and
 * velocities U (U NULL: no dashpot). */
void mv_force_targets_add(const mv_targets *t, const double *X, const double *U, double time,
                          double *F);
/* Spring energy sum k |X_t - X|^2 / 2 (erg). */
double mv_force_targets_energy(const mv_targets *t, const double *X, double time);

/* Length of link r: |X_b - X_a| (cm). */
double mv_force_length(const mv_table *v, const mv_table *l, long r);

#endif
