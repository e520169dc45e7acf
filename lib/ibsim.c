/* ibsim.c: a scene's fluid run (ibsim.h).  The drive series gives the
 * pressure difference P(t) (mmHg) across the box along drive_axis; its
 * force density is -P / (box length), as in the paper's setup. */
#include <math.h>
#include <string.h>

#include "mv.h"

static void
columns(mv_ibsim *s)
{
	const mv_scene *sc = &s->sc;
	int d, walls = 0;

	for (d = 0; d < sc->dim; d++)
		walls |= sc->bc[d] != MV_BC_PERIODIC;
	s->ncol = 0;
	s->col[s->ncol++] = "step";
	s->col[s->ncol++] = "t";
	s->col[s->ncol++] = "ke";
	s->col[s->ncol++] = "umax";
	s->col[s->ncol++] = "divmax";
	s->col[s->ncol++] = "cfl";
	if (walls)
		s->col[s->ncol++] = "slip";
	if (s->fl.exact)
		s->col[s->ncol++] = "cg_iters";
	if (sc->init == MV_INIT_TAYLOR_GREEN)
		s->col[s->ncol++] = "tg_error";
	if (sc->meter_axis >= 0) {
		s->col[s->ncol++] = "flux";
		s->col[s->ncol++] = "mean";
	}
}

int
mv_ibsim_init(mv_ibsim *s, const mv_scene *sc, mv_err *e)
{
	mv_fluid_opts o;
	int a = sc->plane[0], b = sc->plane[1];

	memset(s, 0, sizeof *s);
	s->sc = *sc;
	if (mv_scene_check(sc, e))
		return 1;
	mv_scene_fluid_opts(sc, &o);
	if (mv_fluid_init(&s->fl, &o, e))
		return 1;
	if (sc->init == MV_INIT_TAYLOR_GREEN)
		mv_flow_taylor_green(&s->fl.g, a, b, sc->init_u, 2 * M_PI * sc->init_waves / sc->size[a],
		                     sc->mu / sc->rho, 0, s->fl.u);
	else if (sc->init == MV_INIT_SHEAR_LAYER)
		mv_flow_shear_layer(&s->fl.g, a, b, sc->init_u, sc->init_delta, sc->init_eps, s->fl.u);
	if (*sc->drive) {
		if (mv_series_read(&s->drive, sc->drive, e))
			return 1;
		s->have_drive = 1;
	}
	if (sc->meter_axis >= 0) {
		int m = sc->meter_axis, n = sc->n[m];
		long i = lround((sc->meter_at - sc->lo[m]) / (sc->size[m] / n));
		s->meter_index = (int)(sc->bc[m] == MV_BC_PERIODIC ? (i % n + n) % n : i < 1 ? 1 : i >= n ? n - 1 : i);
	}
	columns(s);
	return 0;
}

void
mv_ibsim_free(mv_ibsim *s)
{
	mv_fluid_free(&s->fl);
	mv_series_free(&s->drive);
}

int
mv_ibsim_step(mv_ibsim *s, mv_err *e)
{
	const mv_scene *sc = &s->sc;
	int d;

	for (d = 0; d < sc->dim; d++)
		s->fl.force[d] = sc->force[d];
	if (s->have_drive) {
		double th = (s->fl.step + 0.5) * sc->dt;
		s->fl.force[sc->drive_axis] -= mv_series_eval(&s->drive, th) * MV_MMHG / sc->size[sc->drive_axis];
	}
	if (sc->straightener) {
		int c;
		for (c = 0; c < sc->dim; c++)
			memset(s->fl.f[c], 0, (size_t)s->fl.g.u[c].size * sizeof *s->fl.f[c]);
		mv_fluid_straightener(&s->fl, sc->drive_axis, sc->straightener_at,
		                      sc->straightener_eta > 0 ? sc->straightener_eta : sc->rho / (4 * sc->dt));
	}
	return mv_fluid_step(&s->fl, e);
}

void
mv_ibsim_row(mv_ibsim *s, double *vals)
{
	const mv_scene *sc = &s->sc;
	mv_fluid_diag dg;
	int n = 0;

	mv_fluid_diag_get(&s->fl, &dg);
	vals[n++] = (double)s->fl.step;
	vals[n++] = dg.t;
	vals[n++] = dg.ke;
	vals[n++] = dg.umax;
	vals[n++] = dg.divmax;
	vals[n++] = dg.cfl;
	if (n < s->ncol && !strcmp(s->col[n], "slip"))
		vals[n++] = dg.slip;
	if (s->fl.exact)
		vals[n++] = s->fl.cg_iters;
	if (sc->init == MV_INIT_TAYLOR_GREEN) {
		int a = sc->plane[0], b = sc->plane[1];
		vals[n++] = mv_flow_taylor_green_error(&s->fl.g, a, b, sc->init_u,
		                                       2 * M_PI * sc->init_waves / sc->size[a],
		                                       sc->mu / sc->rho, dg.t, s->fl.u);
	}
	if (sc->meter_axis >= 0) {
		double area = 1, flux = mv_fluid_flux(&s->fl, sc->meter_axis, s->meter_index);
		int d;
		for (d = 0; d < sc->dim; d++)
			if (d != sc->meter_axis)
				area *= sc->size[d];
		vals[n++] = flux;
		vals[n++] = flux / area;
	}
}
