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

#define MV_VERSION "0.1.0"
#define MV_FORMAT_MAJOR 1

#include "err.h"
#include "opt.h"
#include "cli.h"
#include "stream.h"
#include "data.h"
#include "ring.h"
#include "params.h"
#include "mesh.h"
#include "info.h"
#include "law.h"
#include "num.h"
#include "kernel.h"
#include "text.h"
#include "fourier.h"
#include "pressure.h"
#include "spline.h"
#include "wav.h"
#include "flux.h"
#include "fft.h"
#include "grid.h"
#include "stokes.h"
#include "advect.h"
#include "fluid.h"
#include "flows.h"
#include "scene.h"
#include "series.h"
#include "checkpoint.h"
#include "snapshot.h"
#include "ibsim.h"
#include "clock.h"
#include "force.h"
#include "remesh.h"
#include "thicken.h"
#include "vtk.h"
#include "intersect.h"
#include "partition.h"
#include "sparse.h"
#include "newton.h"
#include "equil.h"
#include "uv.h"
#include "clisolve.h"
#include "constitute.h"
#include "interact.h"
#include "meter.h"
#include "dfib.h"
#include "ib.h"
#include "membrane.h"
#include "coupled.h"
#include "krylov.h"
#include "ibamr.h"

#endif
