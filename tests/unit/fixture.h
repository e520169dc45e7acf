/* fixture.h: test streams built with the library.  fx_collagen(N) is the
 * mv-mesh design stream (initial guess) turned into a collagen stream at
 * its own geometry the way mv-constitute does it at the loaded one
 * (MODEL.md section 6): rest = L/(1 + E0), kappa with tau(E0) = the
 * link's design tension.  Its forces are then those of the design law. */
#ifndef MV_FIXTURE_H
#define MV_FIXTURE_H

#include <stdlib.h>

#include "mv.h"

#define FX_E0 0.16

static inline mv_stream *
fx_design(long N)
{
	mv_ring_opts ro;
	mv_params p;
	mv_stream *ring = NULL, *s = NULL;
	mv_err e;

	mv_ring_defaults(&ro);
	ro.N = N;
	if (mv_params_defaults(&p, &e) || mv_ring_build(&ro, &ring, &e) || mv_mesh_build(ring, &p, &s, &e))
		fprintf(stderr, "fixture: %s\n", e.msg);
	mv_stream_free(ring);
	return s;
}

static inline mv_stream *
fx_collagen(long N)
{
	mv_stream *s = fx_design(N);
	mv_table *l;
	mv_law *w = NULL, c = {MV_LAW_COLLAGEN, 1, 1, MV_COLLAGEN_LAMBDA, MV_COLLAGEN_ESTAR};
	double *F, *T, *L, *kappa, *rest, *strain, unit;
	mv_err e;
	long r;

	if (!s || mv_force_laws(s, &w, &e))
		return NULL;
	l = mv_stream_table(s, "links");
	F = calloc(3 * (size_t)mv_stream_table(s, "vertices")->n, sizeof *F);
	T = calloc((size_t)l->n, sizeof *T);
	L = calloc((size_t)l->n, sizeof *L);
	mv_force_links(s, w, F, T, L, &e);
	mv_table_add_num(l, "kappa");
	mv_table_add_num(l, "rest");
	mv_table_add_num(l, "strain");
	kappa = mv_table_num(l, "kappa");
	rest = mv_table_num(l, "rest");
	strain = mv_table_num(l, "strain");
	unit = mv_law_tension(&c, 1 + FX_E0, NULL);   /* tau(E0) for kappa 1 */
	for (r = 0; r < l->n; r++) {
		mv_col_set(mv_table_word(l, "law"), r, "collagen");
		rest[r] = L[r] / (1 + FX_E0);
		kappa[r] = T[r] / unit;
		strain[r] = FX_E0;
	}
	mv_meta_set_double(s, "lambda", MV_COLLAGEN_LAMBDA);
	mv_meta_set_double(s, "estar", MV_COLLAGEN_ESTAR);
	mv_meta_set_double(s, "strain", FX_E0);
	free(w);
	free(F);
	free(T);
	free(L);
	return s;
}

/* Net link force on every vertex (3 n, caller frees); NULL on error. */
static inline double *
fx_forces(const mv_stream *s, double *T)
{
	mv_law *w = NULL;
	double *F = calloc(3 * (size_t)mv_stream_table(s, "vertices")->n + 1, sizeof *F);
	mv_err e;

	if (!F || mv_force_laws(s, &w, &e) || mv_force_links(s, w, F, T, NULL, &e)) {
		fprintf(stderr, "fixture: %s\n", e.msg);
		free(F);
		F = NULL;
	}
	free(w);
	return F;
}

#endif
