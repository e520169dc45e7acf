/* drive.h: the drive of a run, the pressure difference P(t) (mmHg, t in
 * s) read from either file mv-pressure(1) writes (not to be confused
 * with pressure.h's mv_pressure_harmonics, one of the two, or with the
 * flow samples of flux.h, mv_flux_samples): the Fourier series of
 * --coefficients (lib/drive/pressure.h; periodic), or a plain two-column table
 * "t dp" (linearly interpolated, held constant outside its range).  The
 * first data line tells them apart: one number (the period) or two. */
#ifndef MV_DRIVE_H
#define MV_DRIVE_H

#include "base/err.h"
#include "drive/pressure.h"

typedef struct {
	double *t, *v;                /* table */
	long n;
	int fourier;                  /* 1: the series below */
	mv_pressure_harmonics fs;
} mv_drive;

/* Reads path: '#' comments; a table needs t increasing. */
int mv_drive_read(mv_drive *s, const char *path, mv_err *e);
double mv_drive_eval(const mv_drive *s, double t);
void mv_drive_free(mv_drive *s);

#endif
