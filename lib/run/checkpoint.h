/* checkpoint.h: everything a run needs to go on, in one file, so a
 * restarted run reproduces the uninterrupted one bit for bit.
 *
 *   mv-checkpoint 3
 *   fluid <grid, boundaries, rho, mu, convection, viscosity, exact pressure>
 *   step S have_old H doubles D dt <hex> t_base <hex> step_base B
 *   <D raw doubles: u, p^{n-1/2}, the last step's explicit terms>
 *   run <the run's physics as one line (ibsim.c): kernel, drive, ...>
 *   state K <K hex doubles: the run's scalars (ibsim.c says which)>
 *   structure BYTES
 *   <BYTES of mv stream: positions, velocities, target anchors, motion>
 *   checksum <FNV-1a 64 of every byte above, hex>
 *   end
 *
 * Written atomically (PATH.tmp, then rename), so the last good file
 * survives a failed write or a kill.  Read whole and checked (checksum,
 * version, sizes) before anything of it is used. */
#ifndef MV_CHECKPOINT_H
#define MV_CHECKPOINT_H

#include <stddef.h>
#include <stdint.h>

#include "base/err.h"
#include "fluid/fluid.h"
#include "stream/stream.h"

#define MV_CHECKPOINT_VERSION 3
#define MV_CHECKPOINT_MAXSTATE 16

/* A checkpoint read and checked, not yet loaded into a fluid. */
typedef struct {
	char path[512];
	char *buf;                 /* the whole file */
	size_t len;
	char fluid[1024], run[1024];
	long step, step_base, doubles;
	int have_old;
	double dt, t_base;
	size_t fluid_at;           /* offset of the raw doubles in buf */
	double state[MV_CHECKPOINT_MAXSTATE];
	int nstate;
	mv_stream *structure;      /* NULL: none (taken by whoever clears it) */
} mv_checkpoint;

/* Writes fl, the run line, nstate scalars and the structure (NULL: none)
 * to path atomically. */
int mv_checkpoint_write(const mv_fluid *fl, const char *run, const double *state, int nstate,
                        const mv_stream *structure, const char *path, mv_err *e);
/* Reads and checks path (checksum, version, layout); parses the structure. */
int mv_checkpoint_open(mv_checkpoint *ck, const char *path, mv_err *e);
/* Loads the fluid state into fl (made from the same scene: the fluid line
 * must match).  With another dt than the checkpoint's, the time goes on
 * from the checkpoint's and the first step is Euler in the explicit
 * terms (have_old 0). */
int mv_checkpoint_load(const mv_checkpoint *ck, mv_fluid *fl, mv_err *e);
void mv_checkpoint_close(mv_checkpoint *ck);
/* FNV-1a 64 of n bytes at p, going on from h (MV_CHECKPOINT_HASH_START
 * to begin): the file's checksum, and a fingerprint of a run's inputs. */
#define MV_CHECKPOINT_HASH_START 14695981039346656037u
uint64_t mv_checkpoint_hash(uint64_t h, const void *p, size_t n);

#endif
