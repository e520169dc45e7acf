/* fixture.h: test streams built with the library.  fx_collagen(N) is the
 * mv-mesh design stream (initial guess) turned into a collagen stream at
 * its own geometry by mv_constitute_assign, as mv-constitute does at the
 * loaded one (mv-model(7) section 6).  Its forces are then those of the
 * design law. */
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
	mv_constitute_opts o;
	mv_table *l;
	double *strain;
	mv_err e;
	long r;

	mv_constitute_defaults(&o);
	o.strain = FX_E0;
	if (!s || mv_constitute_assign(s, &o, &e)) {
		fprintf(stderr, "fixture: %s\n", s ? e.msg : "no design stream");
		mv_stream_free(s);
		return NULL;
	}
	l = mv_stream_table(s, "links");
	mv_table_add_num(l, "strain");   /* at its own geometry: E0 on every link */
	strain = mv_table_num(l, "strain");
	for (r = 0; r < l->n; r++)
		strain[r] = FX_E0;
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
