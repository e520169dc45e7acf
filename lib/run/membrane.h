/* membrane.h: structures the scenes generate (mv-fluid(7) section 4): closed
 * curves of zero-rest-length linear links, concentric layers of them. */
#ifndef MV_MEMBRANE_H
#define MV_MEMBRANE_H

#include "base/err.h"
#include "run/scene.h"
#include "stream/stream.h"

/* Builds the scene's structure (membrane, ellipse, cylinder; scene.h).
 * Each layer l = 0 .. layers-1 is the curve (a + o_l) cos t, (b + o_l)
 * sin t about the centre, o_l = (l - (layers-1)/2) spacing h, with
 * np = round(2 pi sqrt(a b) / (ds h)) points (counter-clockwise) and link
 * kappa = stiffness / layers, rest 0; so a circle's pressure jump is
 * 2 stiffness sin(pi/np) ~ stiffness ds h / R whatever the layers.  The
 * cylinder stacks such circles along z (periodic) every ds h, with no
 * links between rings.  *ncurves gets the number of closed curves.
 * Vertex columns x y z region layer; links a b region law kappa rest;
 * metadata structure, layers, spacing, points_per_curve, curves. */
#define MV_MEMBRANE_MAXPOINTS 1000000
/* More than MV_MEMBRANE_MAXPOINTS points in all is refused. */
int mv_membrane_build(const mv_scene *sc, mv_stream **out, long *ncurves, mv_err *e);

#endif
