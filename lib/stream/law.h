/* law.h: tension laws of links, T(L) >= 0 along the link, and dT/dL.
 *
 *   decreasing   T = tmax (1 - 1/(1 + L^2/lscale^2))   (design; the paper's
 *                discrete law times du dv for leaflet links)
 *   collagen     E = L/rest - 1; T = 0 (E < 0), kappa (e^{lambda E} - 1)
 *                (E < estar), kappa ((e^{lambda estar} - 1) +
 *                lambda e^{lambda estar} (E - estar)) above: C^1 at estar
 *   collagen_run the authors' affine variant (mv-model(7) section 6):
 *                kappa 4643.4 (e^{49.9643 E} - 1) below E = 0.145,
 *                kappa 3.25e8 (E - 0.125) above, 0 for E < 0
 *   linear       T = kappa (L - rest)  (may be negative: compression)
 */
#ifndef MV_LAW_H
#define MV_LAW_H

enum { MV_LAW_DECREASING, MV_LAW_COLLAGEN, MV_LAW_COLLAGEN_RUN, MV_LAW_LINEAR, MV_NLAWS };

typedef struct {
	int law;
	double k;        /* tmax (decreasing, dyn) or kappa (dyn; dyn/cm linear) */
	double len;      /* lscale (decreasing) or rest length (cm) */
	double lambda;   /* collagen only */
	double estar;    /* collagen only */
} mv_law;

#define MV_COLLAGEN_LAMBDA 49.9643
#define MV_COLLAGEN_ESTAR 0.145
/* The run's law multiplies its k by this below E = 0.145, as the
 * authors' registered spring function does: their .spring file holds k. */
#define MV_COLLAGEN_RUN_FACTOR 4643.4

/* Tension at length L; *dT (if not NULL) gets dT/dL. */
double mv_law_tension(const mv_law *w, double L, double *dT);
/* Stored energy U(L) = integral of T from the law's zero-tension length
 * (rest; 0 for decreasing) to L (erg), so T = dU/dL. */
double mv_law_energy(const mv_law *w, double L);
/* Law code of a name ("decreasing", ...), -1 if unknown. */
int mv_law_code(const char *name);
const char *mv_law_name(int law);

#endif
