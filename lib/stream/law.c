/* law.c: the tension laws of law.h (paper: equation of the decreasing
 * tension law; section 4, the exponential-linear collagen law). */
#include <math.h>
#include <string.h>

#include "stream/law.h"

static const char *names[MV_NLAWS] = {"decreasing", "collagen", "collagen_run", "linear"};

int
mv_law_code(const char *name)
{
	int i;

	for (i = 0; i < MV_NLAWS; i++)
		if (!strcmp(names[i], name))
			return i;
	return -1;
}

const char *
mv_law_name(int law)
{
	return law >= 0 && law < MV_NLAWS ? names[law] : "?";
}

/* T = k L^2/(s^2 + L^2), the same as k (1 - 1/(1 + L^2/s^2)). */
static double
decreasing(const mv_law *w, double L, double *dT)
{
	double s2 = w->len * w->len, d = s2 + L * L;

	if (dT)
		*dT = w->k * 2 * L * s2 / (d * d);
	return w->k * L * L / d;
}

static double
collagen(const mv_law *w, double L, double *dT)
{
	double E = L / w->len - 1, el, es;

	if (E < 0) {
		if (dT)
			*dT = 0;
		return 0;
	}
	if (E < w->estar) {
		el = exp(w->lambda * E);
		if (dT)
			*dT = w->k * w->lambda * el / w->len;
		return w->k * (el - 1);
	}
	es = exp(w->lambda * w->estar);
	if (dT)
		*dT = w->k * w->lambda * es / w->len;
	return w->k * ((es - 1) + w->lambda * es * (E - w->estar));
}

static double
collagen_run(const mv_law *w, double L, double *dT)
{
	double E = L / w->len - 1, el;

	if (E < 0) {
		if (dT)
			*dT = 0;
		return 0;
	}
	if (E < 0.145) {
		el = exp(49.9643 * E);
		if (dT)
			*dT = w->k * MV_COLLAGEN_RUN_FACTOR * 49.9643 * el / w->len;
		return w->k * MV_COLLAGEN_RUN_FACTOR * (el - 1);
	}
	if (dT)
		*dT = w->k * 3.25e8 / w->len;
	return w->k * 3.25e8 * (E - 0.125);
}

double
mv_law_tension(const mv_law *w, double L, double *dT)
{
	switch (w->law) {
	case MV_LAW_DECREASING:
		return decreasing(w, L, dT);
	case MV_LAW_COLLAGEN:
		return collagen(w, L, dT);
	case MV_LAW_COLLAGEN_RUN:
		return collagen_run(w, L, dT);
	default:
		if (dT)
			*dT = w->k;
		return w->k * (L - w->len);
	}
}

/* Energy of the exponential-linear law k (e^{l E} - 1) below e*, the
 * tangent line above, E = L/r - 1: the integral over L from r. */
static double
exp_linear_energy(double k, double lam, double es, double slope_scale, double r, double L)
{
	double E = L / r - 1, Ee = fmin(E, es), u;

	if (E <= 0)
		return 0;
	u = k * (r / lam * (exp(lam * Ee) - 1) - r * Ee);
	if (E > es) {
		double t0 = k * (exp(lam * es) - 1), s = slope_scale / r;
		u += t0 * r * (E - es) + 0.5 * s * r * r * (E - es) * (E - es);
	}
	return u;
}

double
mv_law_energy(const mv_law *w, double L)
{
	double s;

	switch (w->law) {
	case MV_LAW_DECREASING:
		s = w->len;
		return w->k * (L - s * atan(L / s));
	case MV_LAW_COLLAGEN:
		return exp_linear_energy(w->k, w->lambda, w->estar,
		                         w->k * w->lambda * exp(w->lambda * w->estar), w->len, L);
	case MV_LAW_COLLAGEN_RUN: {
		/* below 0.145 the exponential; above, 3.25e8 k (E - 0.125) */
		double E = L / w->len - 1, r = w->len, u;
		u = exp_linear_energy(MV_COLLAGEN_RUN_FACTOR * w->k, 49.9643, 0.145, 0, r, fmin(L, r * 1.145));
		if (E > 0.145)
			u += w->k * 3.25e8 * r * 0.5 * ((E - 0.125) * (E - 0.125) - 0.02 * 0.02);
		return u;
	}
	default:
		return 0.5 * w->k * (L - w->len) * (L - w->len);
	}
}
