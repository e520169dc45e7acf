/* ibsim.h: one fluid run as a scene describes it: the fluid, its initial
 * field, the uniform driving force at each half step, the diagnostics
 * row.  (The immersed structure joins here in the next part.) */
#ifndef MV_IBSIM_H
#define MV_IBSIM_H

#define MV_IBSIM_MAXCOL 12

typedef struct {
	mv_scene sc;
	mv_fluid fl;
	mv_series drive;
	int have_drive, meter_index, ncol;
	const char *col[MV_IBSIM_MAXCOL];
} mv_ibsim;

/* Builds the fluid and its initial field; reads the drive series. */
int mv_ibsim_init(mv_ibsim *s, const mv_scene *sc, mv_err *e);
void mv_ibsim_free(mv_ibsim *s);
/* Sets the uniform force for t^{n+1/2} and takes one step. */
int mv_ibsim_step(mv_ibsim *s, mv_err *e);
/* The diagnostics of the current state, in the order of s->col. */
void mv_ibsim_row(mv_ibsim *s, double *vals);

#endif
