/* mv.h: the one public header of libmv, the mvtools library.
 *
 * Conventions: functions are mv_<module>_<verb>; they never exit or print
 * (except the cli module, which formats diagnostics for programs); on
 * failure they return non-zero and fill an mv_err.  Units are cgs.
 * Module headers below hold each module's declarations.
 */
#ifndef MV_H
#define MV_H

#include <stddef.h>
#include <stdio.h>

/* Layers, lowest first: a module uses only modules of its own layer or
 * below (mv-intro(7) has the table).  The solver's private headers
 * (grid_rows.h, advect_ring.h, predict.h, simd.h) are not here. */
/* foundation: errors, numbers, text, data files, programs' conventions,
 * the FFTW wrapper */
#include "version.h"
#include "err.h"
#include "opt.h"
#include "num.h"
#include "text.h"
#include "json.h"
#include "data.h"
#include "clock.h"
#include "cli.h"
#include "fft.h"
/* the stream and its views */
#include "stream.h"
#include "info.h"
#include "law.h"
#include "force.h"
#include "vtk.h"
#include "pvd.h"
/* the design: ring, mesh, equilibrium, constitutive law, fluid structure */
#include "ring.h"
#include "params.h"
#include "mesh.h"
#include "uv.h"
#include "sparse.h"
#include "krylov.h"
#include "newton.h"
#include "equil.h"
#include "relax.h"
#include "nested.h"
#include "clisolve.h"
#include "constitute.h"
#include "intersect.h"
#include "remesh.h"
#include "thicken.h"
#include "partition.h"
/* the tuner (mv-tune): live design solves, what a tuner judges, the page's
 * server */
#include "judge.h"
#include "tune.h"
#include "tunejson.h"
#include "tunesrv.h"
/* the drive and the flow through the ring */
#include "fourier.h"
#include "pressure.h"
#include "drive.h"
#include "spline.h"
#include "flux.h"
#include "wav.h"
/* the fluid */
#include "grid.h"
#include "stokes.h"
#include "advect.h"
#include "fluid.h"
#include "coupled.h"
#include "flows.h"
/* the structure in the fluid */
#include "kernel.h"
#include "interact.h"
#include "dfib.h"
#include "meter.h"
#include "ib.h"
/* the run */
#include "scene.h"
#include "membrane.h"
#include "checkpoint.h"
#include "snapshot.h"
#include "ibsim.h"
#include "ibamr.h"

#endif
