/* wav.h: sound files (RIFF WAVE, 16-bit PCM, mono). */
#ifndef MV_WAV_H
#define MV_WAV_H

#include "base/err.h"

/* Writes n samples x (clipped to [-1, 1], scaled by 32767 and rounded) at
 * rate samples/s to path.  0, or 1 with e. */
int mv_wav_write(const char *path, const double *x, long n, long rate, mv_err *e);

#endif
