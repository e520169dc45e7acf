/* checkpoint.h: the fluid's complete state in one file, so a restarted run
 * reproduces the uninterrupted one bit for bit.  A text header (format
 * version, the fluid's fingerprint: grid, boundaries, rho, mu, dt,
 * convection, viscosity treatment, exact pressure; step), the raw doubles of u, p^{n-1/2}
 * and the previous step's explicit terms, and an "end" line. */
#ifndef MV_CHECKPOINT_H
#define MV_CHECKPOINT_H

#define MV_CHECKPOINT_VERSION 1

/* Writes atomically (path.tmp, then rename), so the last good file
 * survives a failed write. */
int mv_checkpoint_write(const mv_fluid *fl, const char *path, mv_err *e);
/* Loads into fl, which must have been made from the same scene; a
 * different version or fingerprint is an error naming the difference. */
int mv_checkpoint_read(mv_fluid *fl, const char *path, mv_err *e);

#endif
