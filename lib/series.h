/* series.h: the driving pressure difference P(t) (mmHg, t in s) of a run,
 * from either file mv-pressure(1) writes: the Fourier series of
 * --coefficients (lib/pressure.h; periodic), or a plain two-column table
 * "t dp" (linearly interpolated, held constant outside its range).  The
 * first data line tells them apart: one number (the period) or two. */
#ifndef MV_SERIES_H
#define MV_SERIES_H

#include "err.h"
#include "pressure.h"

typedef struct {
	double *t, *v;                /* table */
	long n;
	int fourier;                  /* 1: the series below */
	mv_pressure_series fs;
} mv_series;

/* Reads path: '#' comments; a table needs t increasing. */
int mv_series_read(mv_series *s, const char *path, mv_err *e);
double mv_series_eval(const mv_series *s, double t);
void mv_series_free(mv_series *s);

#endif
