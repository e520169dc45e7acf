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

/* Length of link r: |X_b - X_a| (cm). */
double mv_force_length(const mv_table *v, const mv_table *l, long r);

#endif
