/* constitute.c: collagen law assignment (constitute.h).
 *
 * kappa = T_design / tau_1(E0), tau_1 the law with kappa = 1, R = 1
 * evaluated at L = 1 + E0, so any collagen variant of law.h plugs in. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "design/constitute.h"
#include "design/equil.h"
#include "base/err.h"
#include "stream/law.h"
#include "stream/stream.h"

void
mv_constitute_defaults(mv_constitute_opts *o)
{
	o->law = MV_LAW_COLLAGEN;
	o->lambda = MV_COLLAGEN_LAMBDA;
	o->estar = MV_COLLAGEN_ESTAR;
	o->strain = 0.16;
}

/* Design lengths and tensions of s's links, into its columns length and
 * tension (by the equilibrium module, which reads every law). */
static int
design_state(mv_stream *s, mv_err *e)
{
	mv_equil *q;
	double *x;
	mv_equil_sizes z;
	int rc;

	if (mv_equil_new(&q, s, e))
		return 1;
	mv_equil_get_sizes(q, &z);
	if (!(x = mv_alloc((size_t)z.unknowns, sizeof *x))) {
		mv_equil_free(q);
		return mv_err_set(e, "out of memory");
	}
	mv_equil_start(q, x);
	rc = mv_equil_store(q, x, s, e);
	free(x);
	mv_equil_free(q);
	return rc;
}

/* A collagen link needs a positive length, rest length, design tension
 * and stiffness: anything else is no fiber (a negative tmax upstream, a
 * law whose unit tension dwarfs the design tension). */
static int
assigned_ok(const mv_table *t, long i, double len, double ten, double rest, double kap, mv_err *e)
{
	char row[96];

	if (!(len > 0) || !(rest > 0))
		return mv_err_set(e, "%s: design length %.17g: expected > 0 (no rest length)",
		                  mv_table_row(t, i, row, sizeof row), len);
	if (!(ten > 0) || !(kap > 0) || !isfinite(kap))
		return mv_err_set(e, "%s: design tension %.17g dyn gives kappa %.17g: expected both "
		                  "finite and > 0", mv_table_row(t, i, row, sizeof row), ten, kap);
	return 0;
}

int
mv_constitute_assign(mv_stream *s, const mv_constitute_opts *o, mv_err *e)
{
	mv_table *t = mv_stream_table(s, "links");
	mv_law unit = {o->law, 1, 1, o->lambda, o->estar};
	double *kap, *rest, *len, *ten, t1;
	mv_col *law;
	long i;

	if (!(o->strain > 0) || (o->law != MV_LAW_COLLAGEN && o->law != MV_LAW_COLLAGEN_RUN))
		return mv_err_set(e, "constitute: need a collagen law and a positive design strain");
	t1 = mv_law_tension(&unit, 1 + o->strain, NULL);
	/* an infinite unit tension makes every kappa 0 beside a finite tension */
	if (!(t1 > 0) || !isfinite(t1))
		return mv_err_set(e, "constitute: the law's unit tension at the design strain %g is %g: "
		                  "expected finite and > 0 (lambda %g, estar %g)", o->strain, t1,
		                  o->lambda, o->estar);
	/* a second assignment would take the unloaded valve for the loaded one
	 * and halve every kappa: the rest lengths mark mv-constitute's output */
	if (t && mv_table_num(t, "rest"))
		return mv_err_set(e, "links: column rest: the stream already has rest lengths (the output of "
		                  "mv-constitute?): expected the loaded valve of mv-equilibrium");
	if (design_state(s, e) || mv_table_add_num(t, "kappa") < 0 || mv_table_add_num(t, "rest") < 0)
		return 1;
	kap = mv_table_num(t, "kappa"), rest = mv_table_num(t, "rest");
	len = mv_table_num(t, "length"), ten = mv_table_num(t, "tension");
	law = mv_table_word(t, "law");
	for (i = 0; i < t->n; i++) {
		rest[i] = len[i] / (1 + o->strain);
		kap[i] = ten[i] / t1;
		if (assigned_ok(t, i, len[i], ten[i], rest[i], kap[i], e))
			return 1;
		if (mv_col_set(law, i, mv_law_name(o->law)))
			return mv_err_set(e, "out of memory");
	}
	mv_meta_set_double(s, "lambda", o->lambda);
	mv_meta_set_double(s, "estar", o->estar);
	mv_meta_set_double(s, "strain", o->strain);
	return 0;
}

int
mv_constitute_strain(mv_stream *s, mv_err *e)
{
	mv_table *t = mv_stream_table(s, "links");
	const double *len, *rest;
	double *E;
	long i;

	if (!t || !(len = mv_table_num(t, "length")) || !(rest = mv_table_num(t, "rest")))
		return mv_err_set(e, "links: need columns length and rest for the strain");
	if (mv_table_add_num(t, "strain") < 0)
		return mv_err_set(e, "out of memory");
	E = mv_table_num(t, "strain");
	len = mv_table_num(t, "length"), rest = mv_table_num(t, "rest");
	for (i = 0; i < t->n; i++)
		E[i] = len[i] / rest[i] - 1;
	return 0;
}
