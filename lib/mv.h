/* mv.h: the one public header of libmv, the mvtools library.
 *
 * Conventions: functions are mv_<module>_<verb>; they never exit or print
 * (except base/cli, which formats diagnostics for programs, and
 * design/clisolve and design/solve, the solving programs' help and
 * progress lines); on
 * failure they return non-zero and fill an mv_err.  Units are cgs.
 * Module headers below hold each module's declarations.
 */
#ifndef MV_H
#define MV_H

#include <stddef.h>
#include <stdio.h>

/* One folder of lib/ per layer, in the order below; a module includes only
 * headers of its own folder and of the folders its layer may use (the
 * table in mv-intro(7); tests/cli/headers.sh checks every include against
 * it).  The private headers (base/simd.h, fluid/grid_rows.h,
 * fluid/advect_ring.h, fluid/predict.h) are not here. */
/* base/: the foundation: errors, strict numbers, text, JSON, data files, programs'
 * conventions, the FFTW wrapper */
#include "base/version.h"
#include "base/err.h"
#include "base/opt.h"
#include "base/num.h"
#include "base/text.h"
#include "base/json.h"
#include "base/data.h"
#include "base/clock.h"
#include "base/afile.h"
#include "base/cli.h"
#include "base/fft.h"
/* stream/: the stream and its views: the mv stream, its report, tension laws and
 * forces, VTK */
#include "stream/stream.h"
#include "stream/info.h"
#include "stream/law.h"
#include "stream/force.h"
#include "stream/vtk.h"
#include "stream/pvd.h"
/* design/: the design: ring, mesh, equilibrium, constitutive law, the structure
 * for the fluid */
#include "design/ring.h"
#include "design/params.h"
#include "design/mesh.h"
#include "design/uv.h"
#include "design/sparse.h"
#include "design/krylov.h"
#include "design/newton.h"
#include "design/equil.h"
#include "design/relax.h"
#include "design/nested.h"
#include "design/solve.h"
#include "design/clisolve.h"
#include "design/constitute.h"
#include "design/intersect.h"
#include "design/remesh.h"
#include "design/thicken.h"
#include "design/partition.h"
#include "design/fit.h"
/* tune/: the tuner (mv-tune): live design solves, what a tuner judges, the
 * page's server */
#include "tune/judge.h"
#include "tune/tune.h"
#include "tune/tunejson.h"
#include "tune/tunesrv.h"
/* drive/: the drive: pressures, their Fourier series, a run's drive */
#include "drive/fourier.h"
#include "drive/pressure.h"
#include "drive/drive.h"
/* flow/: a run's flow through the ring: its table, splines, sound */
#include "flow/spline.h"
#include "flow/flux.h"
#include "flow/wav.h"
/* fluid/: the fluid: staggered grid, fast solves, the Navier-Stokes step */
#include "fluid/grid.h"
#include "fluid/stokes.h"
#include "fluid/advect.h"
#include "fluid/fluid.h"
#include "fluid/coupled.h"
#include "fluid/flows.h"
/* ib/: the structure in the fluid: kernels, spreading and interpolation, the
 * meter, the immersed boundary step */
#include "ib/kernel.h"
#include "ib/interact.h"
#include "ib/dfib.h"
#include "ib/meter.h"
#include "ib/wall.h"
#include "ib/ib.h"
/* run/: the run: scenes, checkpoints, snapshots, the valve in its chamber, the
 * time loop, IBAMR export */
#include "run/scene.h"
#include "run/membrane.h"
#include "run/checkpoint.h"
#include "run/snapshot.h"
#include "run/chamber.h"
#include "run/ibsim.h"
#include "run/ibamr.h"

#endif
