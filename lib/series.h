/* series.h: a plain two-column time series "t value" (the driving
 * pressure difference, t in s, value in mmHg), linearly interpolated and
 * held constant outside its range.  Stands in until mv-pressure's Fourier
 * series (lib/pressure.h) lands. */
#ifndef MV_SERIES_H
#define MV_SERIES_H

typedef struct {
	double *t, *v;
	long n;
} mv_series;

/* Reads path: '#' comments, two finite numbers a line, t increasing. */
int mv_series_read(mv_series *s, const char *path, mv_err *e);
double mv_series_eval(const mv_series *s, double t);
void mv_series_free(mv_series *s);

#endif
