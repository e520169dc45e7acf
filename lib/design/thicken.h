/* thicken.h: the layered structure for the fluid (mv-model(7) sections 7.3
 * and 7.4; paper, appendix "Thickening the structure"). */
#ifndef MV_THICKEN_H
#define MV_THICKEN_H

#include "base/err.h"
#include "stream/stream.h"

typedef struct {
	long layers;        /* copies, >= 1 (3) */
	double spacing;     /* s: layer c lies at z - c s (cm, > 0) */
	double tie_rest;    /* rest length of the ties (cm; <= 0: the spacing) */
	double tie_k;       /* tie stiffness before the division by layers
	                       (dyn/cm; <= 0: 2e4 tau/(256 N)) */
	int extra_tie;      /* the run's off-by-one: also tie the first
	                       partition vertex (region net_*) of each layer pair */
	int still;          /* no papillary motion: no motion section, no
	                       moving column */
	double shift[3];    /* the roots' systole-to-diastole displacement (cm;
	                       1.25 0 0.25) */
	double times[5];    /* diastole start and full, systole start and full,
	                       cycle (s; 0 0.1 0.46 0.5 0.8), increasing */
} mv_thicken_opts;

void mv_thicken_defaults(mv_thicken_opts *o);

/* Builds out from in: layers copies of every vertex (column layer added,
 * z shifted), of every link (kappa, tmax and a tension column divided
 * by layers; valve links,
 * then the ties to the layer above, then partition links, per layer) and
 * of the targets (k, eta divided by layers).  Ties are linear links
 * (region and kind tie) between vertex i of layers c - 1 and c for every
 * valve vertex (regions other than net_*).  Without a targets section
 * one is made (mv-model(7) section 7.4): ring and net_* vertices k = 2048 tau/N^2,
 * eta = k/5000; papillary roots k = 40 tau/128, eta = k/500 (totals over
 * the layers).  Unless still, the papillary motion of mv-model(7) section 7.5
 * (mv_force_motion_paper of shift and times) is written as the motion
 * section and the targets at region papillary vertices are marked moving
 * (column moving, replacing any of the input's).  Metadata layers,
 * spacing, tie_rest, tie_kappa. */
int mv_thicken_build(const mv_stream *in, const mv_thicken_opts *o, mv_stream **out, mv_err *e);

#endif
