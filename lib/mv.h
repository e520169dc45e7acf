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

/* ---- err: one error message, built in one place ---------------------- */
typedef struct {
	char msg[1024];
} mv_err;

/* Formats msg into e (printf style).  Returns 1 so callers can
 * `return mv_err_set(e, ...)`. */
int mv_err_set(mv_err *e, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
/* Prefixes e->msg with "prefix: ". Returns 1. */
int mv_err_prefix(mv_err *e, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

/* ---- mem: allocation that reports instead of crashing ---------------- */
void *mv_alloc(size_t n, size_t size);            /* zeroed; NULL on fail */
void *mv_grow(void *p, size_t n, size_t size);    /* realloc n*size */
char *mv_strdup(const char *s);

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
#include "dfib.h"
#include "ib.h"
#include "membrane.h"
#include "coupled.h"
#include "krylov.h"

#endif
