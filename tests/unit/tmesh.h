/* tmesh.h: test helper: the design problem of mv-ring | mv-mesh at N with
 * the default coefficients (NULL after printing the reason). */
#ifndef MV_TMESH_H
#define MV_TMESH_H

static mv_stream *
t_mesh(long N)
{
	mv_ring_opts ro;
	mv_stream *ring = NULL, *s = NULL;
	mv_params p;
	mv_err e;

	mv_ring_defaults(&ro);
	ro.N = N;
	if (mv_ring_build(&ro, &ring, &e) || mv_params_defaults(&p, &e) ||
	    mv_mesh_build(ring, &p, &s, &e))
		printf("# mesh N = %ld: %s\n", N, e.msg);
	mv_stream_free(ring);
	return s;
}

#endif
