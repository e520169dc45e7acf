/* membrane.c: the generated structures of membrane.h. */
#include <math.h>
#include <stddef.h>

#include "base/err.h"
#include "run/membrane.h"
#include "run/scene.h"
#include "stream/stream.h"

typedef struct {
	double a, b, c[3], kappa;
	long np, layers, rings;
	double dz, z0, off;   /* ring spacing and first ring; layer offset step (cm) */
} shape;

static int
fill(mv_stream *s, const shape *sh, mv_err *e)
{
	long nv = sh->np * sh->layers * sh->rings, i = 0, r = 0, l, m, j;
	mv_table *v = mv_stream_add_table(s, "vertices", nv), *t = mv_stream_add_table(s, "links", nv);
	double *x, *y, *z, *lay, *a, *b, *kap, *rest;
	mv_col *vr, *lr, *law;

	if (!v || !t || mv_table_add_num(v, "x") < 0 || mv_table_add_num(v, "y") < 0 ||
	    mv_table_add_num(v, "z") < 0 || mv_table_add_word(v, "region") < 0 ||
	    mv_table_add_num(v, "layer") < 0 || mv_table_add_num(t, "a") < 0 ||
	    mv_table_add_num(t, "b") < 0 || mv_table_add_word(t, "region") < 0 ||
	    mv_table_add_word(t, "law") < 0 || mv_table_add_num(t, "kappa") < 0 ||
	    mv_table_add_num(t, "rest") < 0)
		return mv_err_set(e, "structure: out of memory");
	x = mv_table_num(v, "x"), y = mv_table_num(v, "y"), z = mv_table_num(v, "z");
	lay = mv_table_num(v, "layer"), vr = mv_table_word(v, "region");
	a = mv_table_num(t, "a"), b = mv_table_num(t, "b"), kap = mv_table_num(t, "kappa");
	rest = mv_table_num(t, "rest"), lr = mv_table_word(t, "region"), law = mv_table_word(t, "law");
	for (m = 0; m < sh->rings; m++)
		for (l = 0; l < sh->layers; l++) {
			double o = (l - 0.5 * (sh->layers - 1)) * sh->off;
			long first = i;
			for (j = 0; j < sh->np; j++, i++, r++) {
				double th = 2 * M_PI * j / sh->np;
				x[i] = sh->c[0] + (sh->a + o) * cos(th);
				y[i] = sh->c[1] + (sh->b + o) * sin(th);
				z[i] = sh->z0 + m * sh->dz;
				lay[i] = (double)l;
				a[r] = (double)i;
				b[r] = (double)(j + 1 < sh->np ? i + 1 : first);
				kap[r] = sh->kappa;
				rest[r] = 0;
				if (mv_col_set(vr, i, "membrane") || mv_col_set(lr, r, "membrane") ||
				    mv_col_set(law, r, "linear"))
					return mv_err_set(e, "structure: out of memory");
			}
		}
	return 0;
}

int
mv_membrane_build(const mv_scene *sc, mv_stream **out, long *ncurves, mv_err *e)
{
	double h = INFINITY;
	shape sh;
	int d;

	*out = NULL;
	for (d = 0; d < sc->dim; d++)
		h = fmin(h, sc->size[d] / sc->n[d]);
	sh = (shape){.a = sc->radius[0], .layers = sc->layers, .rings = 1, .off = sc->spacing * h,
	             .c = {sc->centre[0], sc->centre[1], sc->centre[2]}};
	sh.b = sc->structure == MV_STRUCT_ELLIPSE && sc->radius[1] > 0 ? sc->radius[1] : sh.a;
	double np = 2 * M_PI * sqrt(sh.a * sh.b) / (sc->ds * h),
	       rings = sc->structure == MV_STRUCT_CYLINDER ? sc->size[2] / (sc->ds * h) : 1;
	/* refused before anything is made: ds 1e-5 asked for 6 GB of stream */
	if (!(np * rings * (double)sh.layers <= MV_MEMBRANE_MAXPOINTS))
		return mv_err_set(e, "structure: ds %g cells makes %.3g points (%.3g a curve), more than "
		                  "%g: give a larger ds", sc->ds, np * rings * (double)sh.layers, np,
		                  (double)MV_MEMBRANE_MAXPOINTS);
	sh.np = lround(np);
	sh.kappa = sc->stiffness / sc->layers;
	if (sh.np < 3 || sh.a - sh.off * 0.5 * (sh.layers - 1) <= 0 ||
	    sh.b - sh.off * 0.5 * (sh.layers - 1) <= 0)
		return mv_err_set(e, "structure: radius %g with %ld layers %g cm apart leaves no curve",
		                  sh.a, sh.layers, sh.off);
	if (sc->structure == MV_STRUCT_CYLINDER) {
		sh.rings = lround(sc->size[2] / (sc->ds * h));
		sh.dz = sc->size[2] / sh.rings;
		sh.z0 = sc->lo[2] + 0.5 * sh.dz;
	}
	if (!(*out = mv_stream_new()))
		return mv_err_set(e, "structure: out of memory");
	mv_meta_set(*out, "structure", "%s", sc->structure == MV_STRUCT_ELLIPSE ? "ellipse"
	            : sc->structure == MV_STRUCT_CYLINDER ? "cylinder" : "membrane");
	mv_meta_set_double(*out, "layers", (double)sh.layers);
	mv_meta_set_double(*out, "spacing", sh.off);
	mv_meta_set_double(*out, "points_per_curve", (double)sh.np);
	*ncurves = sh.layers * sh.rings;
	mv_meta_set_double(*out, "curves", (double)*ncurves);
	return fill(*out, &sh, e);
}
