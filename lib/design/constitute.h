/* constitute.h: the collagen constitutive law assigned to a loaded valve
 * (paper: "Constitutive law", equation (constitutive_summary); mv-model(7)
 * section 6).
 *
 * Every link of the loaded (design) configuration gets the exponential-
 * linear collagen law with rest length R = L/(1 + E0) (L its loaded length)
 * and kappa chosen so that tau(E0) equals the link's design tension
 * T_design (its current law at L): the unloaded valve is then the p = 0
 * equilibrium of these links.
 */
#ifndef MV_CONSTITUTE_H
#define MV_CONSTITUTE_H

#include "base/err.h"
#include "stream/stream.h"

typedef struct {
	int law;        /* MV_LAW_COLLAGEN (default) or MV_LAW_COLLAGEN_RUN */
	double lambda;  /* 49.9643 */
	double estar;   /* 0.145 */
	double strain;  /* E0, the design strain: 0.16 */
} mv_constitute_opts;

void mv_constitute_defaults(mv_constitute_opts *o);
/* Replaces every link's law of s (at its current positions) by the
 * collagen law: law word, columns kappa (dyn) and rest (cm), metadata
 * lambda, estar, strain.  The old law's columns pass through. */
int mv_constitute_assign(mv_stream *s, const mv_constitute_opts *o, mv_err *e);
/* Link column strain = length/rest - 1 (needs columns length, rest). */
int mv_constitute_strain(mv_stream *s, mv_err *e);

#endif
