/* test_tune.c: the tuning session against solves from scratch: a warm
 * change lands on the valve a cold solve of the new design finds, undo
 * and redo restore exact solutions, refused changes change nothing, the
 * written parameter file reads back to the same coefficients. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "base/opt.h"
#include "stream/stream.h"
#include "design/params.h"
#include "design/ring.h"
#include "design/mesh.h"
#include "design/sparse.h"
#include "design/newton.h"
#include "design/equil.h"
#include "design/solve.h"
#include "design/constitute.h"
#include "tune/tune.h"
#include "t.h"

static mv_solve so;

/* The valve of d solved from the mesh's guess, as mv-equilibrium does. */
static mv_stream *
cold(const mv_tune_design *d)
{
	mv_ring_opts ro;
	mv_stream *ring = NULL, *s = NULL;
	mv_solve c = so;
	mv_err e;

	mv_ring_defaults(&ro);
	ro.N = d->N;
	c.quiet = 1;
	if (mv_ring_build(&ro, &ring, &e) || mv_mesh_build(ring, &d->par, &s, &e) ||
	    mv_solve_stream(&c, s, d->p, &e))
		fprintf(stderr, "cold: %s\n", e.msg);
	mv_stream_free(ring);
	return s;
}

/* Largest distance between the vertices of a and b (cm); inf if they differ in count. */
static double
gap(const mv_stream *a, const mv_stream *b)
{
	const mv_table *va = mv_stream_table(a, "vertices"), *vb = mv_stream_table(b, "vertices");
	const char *ax[3] = {"x", "y", "z"};
	double worst = 0;
	long i;
	int k;

	if (!va || !vb || va->n != vb->n)
		return INFINITY;
	for (k = 0; k < 3; k++) {
		const double *p = mv_table_num(va, ax[k]), *q = mv_table_num(vb, ax[k]);
		for (i = 0; i < va->n; i++)
			worst = fmax(worst, fabs(p[i] - q[i]));
	}
	return worst;
}

static void
scale(mv_tune_design *d, const char *key, double f)
{
	mv_param *p = (mv_param *)mv_params_find(&d->par, key);

	p->v[0] *= f;
}

static void
test_change_undo(mv_tune *t, const mv_tune_design *d0)
{
	mv_tune_design d1 = *d0;
	mv_stream *c1 = NULL, *v0 = NULL;
	mv_err e;
	long it_cold;

	v0 = cold(d0);
	CHECK(gap(mv_tune_valve(t), v0) < 1e-12, "the first solve is mv-equilibrium's (gap %.3g cm)",
	      gap(mv_tune_valve(t), v0));
	it_cold = mv_tune_last(t)->iterations;
	scale(&d1, "alpha_ant", 1.05);
	CHECK(!mv_tune_change(t, &d1, &e), "alpha_ant +5%% solves");
	c1 = cold(&d1);
	CHECK(gap(mv_tune_valve(t), c1) < 1e-7, "warm alpha_ant +5%%: the cold valve to %.3g cm",
	      gap(mv_tune_valve(t), c1));
	CHECK(mv_tune_last(t)->warm && mv_tune_last(t)->iterations < it_cold,
	      "warm: %ld Newton steps, cold %ld", mv_tune_last(t)->iterations, it_cold);
	CHECK(strstr(mv_tune_last(t)->changed, "alpha_ant[1] 1.75 -> 1.8375") != NULL,
	      "the change is named: %s", mv_tune_last(t)->changed);
	CHECK(!mv_tune_undo(t, &e) && gap(mv_tune_valve(t), v0) < 1e-12 &&
	          mv_params_get(&mv_tune_current(t)->par, "alpha_ant") == 1.75,
	      "undo: the first valve and design again");
	CHECK(!strcmp(mv_tune_last(t)->changed, "alpha_ant[1] 1.8375 -> 1.75") &&
	          mv_tune_last(t)->iterations == 0,
	      "undo names its own step, nothing solved: '%s', %ld steps", mv_tune_last(t)->changed,
	      mv_tune_last(t)->iterations);
	CHECK(!mv_tune_redo(t, &e) && gap(mv_tune_valve(t), c1) < 1e-7 && mv_tune_redos(t) == 0,
	      "redo: the changed valve again");
	CHECK(!strcmp(mv_tune_last(t)->changed, "alpha_ant[1] 1.75 -> 1.8375"),
	      "redo names its step: '%s'", mv_tune_last(t)->changed);
	CHECK(mv_tune_redo(t, &e) && strstr(e.msg, "nothing to redo"), "redo at the end: %s", e.msg);
	CHECK(mv_tune_rev(t) == 3 && mv_tune_undos(t) == 1, "rev %ld undos %d", mv_tune_rev(t),
	      mv_tune_undos(t));
	mv_stream_free(c1);
	mv_stream_free(v0);
}

static void
test_refused(mv_tune *t)
{
	mv_tune_design d = *mv_tune_current(t);
	const mv_stream *before = mv_tune_valve(t);
	long rev = mv_tune_rev(t);
	mv_err e;

	d.N = 48;
	CHECK(mv_tune_change(t, &d, &e) && strstr(e.msg, "power of two"), "N 48 refused: %s", e.msg);
	d = *mv_tune_current(t);
	scale(&d, "ell", 1e-9);   /* lengths far below the mesh spacing: no equilibrium near */
	CHECK(mv_tune_change(t, &d, &e) && strstr(e.msg, "from the mesh:"), "ell 4.6e-9 fails: %.120s",
	      e.msg);
	d = *mv_tune_current(t);
	CHECK(mv_tune_rev(t) == rev && mv_tune_valve(t) == before &&
	          mv_params_get(&d.par, "ell") == 4.6,
	      "refused changes: rev %ld, same valve", mv_tune_rev(t));
}

/* A large step (pressure to a quarter) and a new N land where cold solves do. */
static void
test_large(mv_tune *t)
{
	mv_tune_design d = *mv_tune_current(t);
	mv_stream *c = NULL;
	mv_err e;

	d.p = 25 * MV_MMHG;
	scale(&d, "alpha_post", 2);
	CHECK(!mv_tune_change(t, &d, &e), "alpha_post x2 at 25 mmHg solves");
	c = cold(&d);
	CHECK(gap(mv_tune_valve(t), c) < 1e-7, "large step (%ld stages): the cold valve to %.3g cm",
	      mv_tune_last(t)->stages, gap(mv_tune_valve(t), c));
	mv_stream_free(c);
	/* from the last solution no step reaches it; from the mesh it solves */
	d = *mv_tune_current(t);
	d.p = 100 * MV_MMHG;
	mv_params_set(&d.par, "alpha_post=1", &e);
	mv_params_set(&d.par, "alpha_ant=0.3", &e);
	CHECK(!mv_tune_change(t, &d, &e), "alpha_ant 0.3 solves");
	c = cold(&d);
	CHECK(gap(mv_tune_valve(t), c) < 1e-7, "alpha_ant 0.3 (%s, %ld stages): the cold valve to %.3g cm",
	      mv_tune_last(t)->warm ? "warm" : "cold", mv_tune_last(t)->stages, gap(mv_tune_valve(t), c));
	mv_stream_free(c);
	mv_params_set(&d.par, "alpha_ant=1.75", &e);
	d.N = 64;
	CHECK(!mv_tune_change(t, &d, &e), "N 32 -> 64 solves");
	c = cold(&d);
	CHECK(gap(mv_tune_valve(t), c) < 1e-7, "N 64 from N 32: the cold valve to %.3g cm",
	      gap(mv_tune_valve(t), c));
	mv_stream_free(c);
}

static void
test_params_file(const mv_tune *t)
{
	const mv_tune_design *d = mv_tune_current(t);
	char path[] = "/tmp/test_tune_XXXXXX";
	mv_params back;
	mv_err e;
	FILE *f;
	int fd = mkstemp(path), i, k, same = 1;

	f = fd >= 0 ? fdopen(fd, "w") : NULL;
	CHECK(f && !mv_tune_write_params(d, f, &e) && !fclose(f), "the parameter file is written");
	CHECK(!mv_params_defaults(&back, &e) && !mv_params_read(&back, path, 0, &e),
	      "mv-mesh's reader takes it");
	for (i = 0; i < d->par.n; i++)
		for (k = 0; k < d->par.p[i].n; k++)
			same &= mv_params_find(&back, d->par.p[i].key)->v[k] == d->par.p[i].v[k];
	CHECK(same && back.n == d->par.n, "every coefficient reads back exactly");
	remove(path);
}

int
main(void)
{
	mv_tune_design d;
	mv_tune *t = NULL;
	mv_err e;

	mv_tune_defaults(&so);
	d.N = 32;
	d.p = 100 * MV_MMHG;
	if (mv_params_defaults(&d.par, &e) || mv_tune_new(&t, &d, &so, &e)) {
		CHECK(0, "the session starts: %s", e.msg);
		return t_done();
	}
	test_change_undo(t, &d);
	test_refused(t);
	test_large(t);
	test_params_file(t);
	mv_tune_free(t);
	return t_done();
}
