/* judge.h: what a tuner looks at to judge a loaded design (paper,
 * "Results -- the model mitral valve": a solution whose leaflets meet,
 * and even cross, near their free edges is one that does not leak): how
 * the free edges meet the other leaflet, the leaflets' crossings, the
 * extremes per region of tension, length and strain, the ring and the
 * papillary roots. */
#ifndef MV_JUDGE_H
#define MV_JUDGE_H

#include "base/err.h"
#include "stream/stream.h"
#include "stream/info.h"
#include "design/intersect.h"

#define MV_JUDGE_ROOTS 8

typedef struct {
	/* Free edge: the lowest point of each column of a leaflet.  [0]
	 * anterior, [1] posterior.  gap: the largest distance from one of them
	 * to the nearest vertex of the other leaflet (cm); touching: how many
	 * are within `touch` (the ring's point spacing) of it. */
	long edge[2], touching[2];
	double gap[2], touch;
	mv_intersect cross;   /* mv-info --intersections */
	/* Per link region: tension (dyn), length (cm), strain (only where the
	 * stream has a strain column: nstrain 0 otherwise). */
	mv_info_stat tension[MV_INFO_MAXREG], length[MV_INFO_MAXREG], strain[MV_INFO_MAXREG];
	int ntension, nlength, nstrain;
	/* The ring: perimeter (cm), area (cm^2), extents in x (septal-lateral)
	 * and y (commissure to commissure), cm. */
	double perimeter, area, width_x, width_y;
	/* Distinct papillary roots (cm) and their depth below the ring plane. */
	double root[MV_JUDGE_ROOTS][3], depth[MV_JUDGE_ROOTS];
	int nroot;
	/* Links shorter than MV_JUDGE_SHORT times their law's own length
	 * (lscale of the design law, rest of the others): a valve collapsed
	 * by a coefficient far out of scale (every solve of the paper's
	 * coefficients keeps them above 0.4).  shortest: the least ratio. */
	long collapsed;
	double shortest;
} mv_judge;

#define MV_JUDGE_SHORT 0.1

/* Judges a solved design stream (mv-equilibrium's output; a stream of
 * mv-constitute too).  0, or 1 with e. */
int mv_judge_valve(const mv_stream *s, mv_judge *j, mv_err *e);

#endif
