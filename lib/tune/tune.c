/* tune.c: the tuning session (tune.h): warm-started design solves,
 * continuation in the coefficients, undo and redo. */
#include <math.h>
#include <stdarg.h>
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
#include "design/uv.h"
#include "design/solve.h"
#include "design/nested.h"
#include "design/constitute.h"
#include "base/clock.h"
#include "tune/tune.h"

typedef struct {
	mv_tune_design d;
	double *x;          /* the solution: n values */
	long n;
	mv_tune_info info;
} entry;

struct mv_tune {
	mv_solve so;
	mv_stream *ring;    /* the ring at the current N */
	mv_stream *valve;   /* the current design, solved */
	mv_sparse *J;       /* kept between solves at one N: one symbolic analysis */
	long Jn;
	entry hist[MV_TUNE_HISTORY];
	int nh, cur;        /* entries; the current one */
	long rev;
	mv_tune_info last;  /* of the last change, undo or redo */
};

/* A solve under way: the design's mesh (then its valve), its problem, the
 * unknowns, what it took. */
typedef struct {
	mv_stream *m;
	mv_equil *q;
	double *x;
	mv_tune_info in;
	double t0;
} work;

static void
work_init(work *w)
{
	memset(w, 0, sizeof *w);
	w->t0 = mv_clock_now();
}

/* The ring at N (the default ring of mv-ring), rebuilt when N changes. */
static int
ring_at(mv_tune *t, long N, mv_err *e)
{
	mv_ring_opts ro;
	long have = 0;
	mv_err ignore;

	if (t->ring && !mv_meta_long(t->ring, "N", &have, &ignore) && have == N)
		return 0;
	mv_stream_free(t->ring);
	t->ring = NULL;
	mv_ring_defaults(&ro);
	ro.N = N;
	return mv_ring_build(&ro, &t->ring, e);
}

/* The Newton matrix of order n, kept while n stays. */
static int
matrix(mv_tune *t, long n, mv_err *e)
{
	if (t->J && t->Jn == n)
		return 0;
	mv_sparse_free(t->J);
	if (!(t->J = mv_solve_matrix(&t->so, n)))
		return mv_err_set(e, "out of memory");
	t->Jn = n;
	return 0;
}

static int
check_design(const mv_tune_design *d, mv_err *e)
{
	if (d->N < 32 || d->N > MV_TUNE_MAXN || !mv_opt_is_pow2(d->N))
		return mv_err_set(e, "N %ld: expected a power of two in [32, %d]", d->N, MV_TUNE_MAXN);
	if (!(fabs(d->p) <= 1e3 * MV_MMHG))
		return mv_err_set(e, "pressure %g mmHg: expected at most 1000 mmHg in magnitude",
		                  d->p / MV_MMHG);   /* in the unit -p and the page take */
	return 0;
}

/* The mesh of d and its problem; *x (if x) gets the mesh's initial guess. */
static int
problem(mv_tune *t, const mv_tune_design *d, mv_stream **m, mv_equil **q, double **x, mv_err *e)
{
	mv_equil_sizes z;

	*m = NULL;
	*q = NULL;
	if (ring_at(t, d->N, e) || mv_mesh_build(t->ring, &d->par, m, e) || mv_equil_new(q, *m, e))
		return 1;
	mv_equil_get_sizes(*q, &z);
	if (matrix(t, z.unknowns, e))
		return 1;
	if (x && !(*x = mv_alloc((size_t)z.unknowns, sizeof **x)))
		return mv_err_set(e, "out of memory");
	if (x)
		mv_equil_start(*q, *x);
	return 0;
}

/* x (the solution of q) into the stream m, with the metadata of
 * mv-equilibrium's output. */
static int
store(const mv_equil *q, const double *x, const mv_tune_info *in, double p, mv_stream *m,
      mv_err *e)
{
	if (mv_equil_store(q, x, m, e))
		return 1;
	mv_meta_set_double(m, "pressure", p);
	mv_meta_set(m, "residual", "%.6e", in->res);
	mv_meta_set(m, "iterations", "%ld", in->iterations);
	return 0;
}

/* One Newton solve of q at p from x (overwritten on success).  full: the
 * session's options; else a stage of a continuation, which stops at
 * convergence and fails fast (the stages make their own continuation). */
static int
newton(mv_tune *t, mv_equil *q, double p, double *x, int full, mv_tune_info *in, mv_err *e)
{
	mv_newton_opts nw = t->so.nw;
	mv_newton_result r;
	mv_newton_fn f;

	if (!full) {
		nw.polish = 0;
		nw.stall = 0;
		nw.maxcont = 0;
	}
	nw.report = NULL;
	mv_equil_fn(q, &f);
	if (mv_newton_solve(&f, x, p, &nw, t->J, &r, e))
		return 1;
	in->iterations += r.iterations;
	in->stages++;
	in->res = r.res;
	return 0;
}

/* Appends to the change description, cut off when full. */
static void
describe(char *buf, size_t size, const char *fmt, ...)
{
	size_t n = strlen(buf);
	va_list ap;

	if (n + 1 >= size)
		return;
	if (n)
		snprintf(buf + n, size - n, "; ");
	n = strlen(buf);
	va_start(ap, fmt);
	vsnprintf(buf + n, size - n, fmt, ap);
	va_end(ap);
}

/* What differs from a to b, into buf ("" when nothing). */
static void
differences(const mv_tune_design *a, const mv_tune_design *b, char *buf, size_t size)
{
	int i, k;

	buf[0] = 0;
	if (a->N != b->N)
		describe(buf, size, "N %ld -> %ld", a->N, b->N);
	if (a->p != b->p)
		describe(buf, size, "pressure %.6g -> %.6g mmHg", a->p / MV_MMHG, b->p / MV_MMHG);
	for (i = 0; i < b->par.n; i++) {
		const mv_param *pb = &b->par.p[i], *pa = mv_params_find(&a->par, pb->key);
		for (k = 0; pa && k < pb->n; k++)
			if (pa->v[k] != pb->v[k]) {
				describe(buf, size, "%s[%d] %.9g -> %.9g", pb->key, k + 1, pa->v[k], pb->v[k]);
				break;
			}
	}
}

/* The design a fraction s of the way from a to b (b itself at s = 1). */
static void
blend(const mv_tune_design *a, const mv_tune_design *b, double s, mv_tune_design *out)
{
	int i, k;

	*out = *b;
	if (s >= 1)
		return;
	out->p = a->p + s * (b->p - a->p);
	for (i = 0; i < out->par.n; i++) {
		mv_param *po = &out->par.p[i];
		const mv_param *pa = mv_params_find(&a->par, po->key);
		for (k = 0; pa && pa->n == po->n && k < po->n; k++)
			po->v[k] = pa->v[k] + s * (po->v[k] - pa->v[k]);
	}
}

/* Solves the design at s of the way from a to d from x (a solution at
 * the last fraction reached); full at the goal.  The stream and problem
 * at the goal go to *m, *q. */
static int
stage(mv_tune *t, const mv_tune_design *a, const mv_tune_design *d, double s, double *x,
      mv_tune_info *in, mv_stream **m, mv_equil **q, mv_err *e)
{
	mv_tune_design b;
	int rc;

	blend(a, d, s, &b);
	rc = problem(t, &b, m, q, NULL, e) || newton(t, *q, b.p, x, s >= 1, in, e);
	if (rc || s < 1) {
		mv_equil_free(*q);
		mv_stream_free(*m);
		*q = NULL;
		*m = NULL;
	}
	return rc;
}

/* Continuation in the coefficients from the current design a to d: the
 * whole way at first; after a failure a quarter of the step, after a
 * success twice it, from the last fraction that passed.  x in: a's
 * solution; out: d's. */
static int
continued(mv_tune *t, const mv_tune_design *a, const mv_tune_design *d, double *x, long n,
          mv_tune_info *in, mv_stream **m, mv_equil **q, mv_err *e)
{
	double done = 0, step = 1, *y = mv_alloc((size_t)n, sizeof *y);
	long tries;
	mv_err last;

	if (!y)
		return mv_err_set(e, "out of memory");
	for (tries = 0; done < 1 && tries < MV_TUNE_STAGES; tries++) {
		double s = fmin(1, done + step);
		memcpy(y, x, (size_t)n * sizeof *y);
		if (stage(t, a, d, s, y, in, m, q, &last)) {
			step /= 4;
			continue;
		}
		memcpy(x, y, (size_t)n * sizeof *x);
		done = s;
		step *= 2;
	}
	free(y);
	if (done < 1)
		return mv_err_set(e, "no solution after %ld tries (%.3g of the way): %s", tries, done,
		                  last.msg);
	return 0;
}

/* The last resort: d from the mesh's own guess, as mv-equilibrium solves it. */
static int
cold(mv_tune *t, const mv_tune_design *d, work *w, mv_err *e)
{
	free(w->x);
	mv_equil_free(w->q);
	mv_stream_free(w->m);
	w->x = NULL;
	w->q = NULL;
	w->m = NULL;
	w->in.warm = 0;
	return problem(t, d, &w->m, &w->q, &w->x, e) || newton(t, w->q, d->p, w->x, 1, &w->in, e);
}

/* A new mesh: the current solution interpolated, smoothed, the full solve. */
static int
regrid(mv_tune *t, const mv_tune_design *d, work *w, mv_err *e)
{
	double res[2];

	return problem(t, d, &w->m, &w->q, NULL, e) || mv_uv_guess(t->valve, w->m, e) ||
	       !(w->x = mv_alloc((size_t)t->Jn, sizeof *w->x)) ||
	       (mv_equil_start(w->q, w->x),
	        mv_equil_smooth(w->q, w->x, d->p, MV_NESTED_SWEEPS, 0.5, res, e)) ||
	       newton(t, w->q, d->p, w->x, 1, &w->in, e);
}

static void
entry_free(entry *h)
{
	free(h->x);
	h->x = NULL;
}

/* Makes (d, x, info) the current entry after the current one, dropping
 * the redo entries and, when full, the oldest; takes x. */
static void
push(mv_tune *t, const mv_tune_design *d, double *x, long n, const mv_tune_info *in)
{
	int i;

	for (i = t->cur + 1; i < t->nh; i++)
		entry_free(&t->hist[i]);
	t->nh = t->nh ? t->cur + 1 : 0;
	if (t->nh == MV_TUNE_HISTORY) {
		entry_free(&t->hist[0]);
		memmove(t->hist, t->hist + 1, (size_t)(t->nh - 1) * sizeof *t->hist);
		t->nh--;
	}
	t->hist[t->nh].d = *d;
	t->hist[t->nh].x = x;
	t->hist[t->nh].n = n;
	t->hist[t->nh].info = *in;
	t->cur = t->nh++;
}

/* Installs the solved stream m of the current entry. */
static void
install(mv_tune *t, mv_stream *m)
{
	mv_stream_free(t->valve);
	t->valve = m;
}

void
mv_tune_defaults(mv_solve *so)
{
	mv_solve_defaults(so, 20, 0);
	so->nw.polish = 0;
	so->nw.krylov = 20;
	so->refine = 0;
}

/* After the solve w (rc its status): its solution into its stream, and
 * the design d, the solution and the stream the current ones; on failure
 * w freed. */
static int
keep(mv_tune *t, const mv_tune_design *d, int rc, work *w, mv_err *e)
{
	w->in.seconds = mv_clock_now() - w->t0;
	rc = rc || store(w->q, w->x, &w->in, d->p, w->m, e);
	mv_equil_free(w->q);
	if (rc) {
		free(w->x);
		mv_stream_free(w->m);
		return 1;
	}
	push(t, d, w->x, t->Jn, &w->in);
	install(t, w->m);
	t->last = w->in;
	return 0;
}

/* The first solve of the session, from the mesh's guess. */
static int
first(mv_tune *t, const mv_tune_design *d, mv_err *e)
{
	work w;
	int rc;

	work_init(&w);
	snprintf(w.in.changed, sizeof w.in.changed, "start");
	rc = problem(t, d, &w.m, &w.q, &w.x, e) || newton(t, w.q, d->p, w.x, 1, &w.in, e);
	return keep(t, d, rc, &w, e);
}

int
mv_tune_new(mv_tune **out, const mv_tune_design *d, const mv_solve *so, mv_err *e)
{
	mv_tune *t;

	*out = NULL;
	if (check_design(d, e))
		return 1;
	if (!(t = mv_alloc(1, sizeof *t)))
		return mv_err_set(e, "out of memory");
	t->so = *so;
	if (first(t, d, e)) {
		mv_tune_free(t);
		return 1;
	}
	*out = t;
	return 0;
}

void
mv_tune_free(mv_tune *t)
{
	int i;

	if (!t)
		return;
	for (i = 0; i < t->nh; i++)
		entry_free(&t->hist[i]);
	mv_stream_free(t->ring);
	mv_stream_free(t->valve);
	mv_sparse_free(t->J);
	free(t);
}

/* The change to d solved into w: from the current solution, else from
 * the mesh. */
static int
solve_change(mv_tune *t, const mv_tune_design *d, work *w, mv_err *e)
{
	const entry *h = &t->hist[t->cur];
	char warm[sizeof e->msg];
	mv_err last;
	int rc;

	/* a new N or edge_rows is a new mesh: no continuation from x */
	if (d->N != h->d.N ||
	    mv_params_get(&d->par, "edge_rows") != mv_params_get(&h->d.par, "edge_rows"))
		rc = regrid(t, d, w, e);
	else if (!(w->x = mv_alloc((size_t)h->n, sizeof *w->x)))
		return mv_err_set(e, "out of memory");
	else {
		memcpy(w->x, h->x, (size_t)h->n * sizeof *w->x);
		rc = continued(t, &h->d, d, w->x, h->n, &w->in, &w->m, &w->q, e);
	}
	if (!rc || !cold(t, d, w, &last))
		return 0;
	snprintf(warm, sizeof warm, "%s", e->msg);
	return mv_err_set(e, "from the last solution: %.400s; from the mesh: %.400s", warm,
	                  last.msg);
}

int
mv_tune_change(mv_tune *t, const mv_tune_design *d, mv_err *e)
{
	work w;

	if (check_design(d, e))
		return 1;
	work_init(&w);
	w.in.warm = 1;
	differences(&t->hist[t->cur].d, d, w.in.changed, sizeof w.in.changed);
	if (!w.in.changed[0])
		return 0;   /* the same design: nothing to solve, nothing to undo */
	if (keep(t, d, solve_change(t, d, &w, e), &w, e))
		return 1;
	t->rev++;
	return 0;
}

/* Rebuilds the valve of entry i (no solve) and makes it current. */
static int
go_to(mv_tune *t, int i, const char *what, mv_err *e)
{
	const entry *h = &t->hist[i];
	mv_stream *m = NULL;
	mv_equil *q = NULL;
	int rc;

	rc = problem(t, &h->d, &m, &q, NULL, e) || store(q, h->x, &h->info, h->d.p, m, e);
	mv_equil_free(q);
	if (rc) {
		mv_stream_free(m);
		return mv_err_prefix(e, "%s", what);
	}
	/* the entry's own change is not what this step did: an undo of
	 * N 32 -> 256 is N 256 -> 32, and nothing was solved */
	t->last = h->info;
	differences(&t->hist[t->cur].d, &h->d, t->last.changed, sizeof t->last.changed);
	t->last.iterations = t->last.stages = 0;
	t->last.seconds = 0;
	t->last.warm = 1;
	t->cur = i;
	install(t, m);
	t->rev++;
	return 0;
}

int
mv_tune_undo(mv_tune *t, mv_err *e)
{
	if (t->cur == 0)
		return mv_err_set(e, "undo: nothing to undo");
	return go_to(t, t->cur - 1, "undo", e);
}

int
mv_tune_redo(mv_tune *t, mv_err *e)
{
	if (t->cur + 1 >= t->nh)
		return mv_err_set(e, "redo: nothing to redo");
	return go_to(t, t->cur + 1, "redo", e);
}

int
mv_tune_undos(const mv_tune *t)
{
	return t->cur;
}

int
mv_tune_redos(const mv_tune *t)
{
	return t->nh - 1 - t->cur;
}

long
mv_tune_rev(const mv_tune *t)
{
	return t->rev;
}

const mv_tune_design *
mv_tune_current(const mv_tune *t)
{
	return &t->hist[t->cur].d;
}

const mv_tune_info *
mv_tune_last(const mv_tune *t)
{
	return &t->last;
}

const mv_stream *
mv_tune_valve(const mv_tune *t)
{
	return t->valve;
}

int
mv_tune_unloaded(mv_tune *t, const mv_constitute_opts *o, mv_stream **out, mv_err *e)
{
	const entry *h = &t->hist[t->cur];
	mv_solve so = t->so;
	mv_stream *m = NULL;
	mv_equil *q = NULL;
	int rc;

	/* the recipe of mv-constitute: one tangent step from the load, GMRES
	 * on the last factors, stop at the round-off floor */
	so.quiet = 1;
	so.nw.track = 1;
	so.nw.p_from = h->d.p;
	so.nw.stall = 2;
	so.nw.krylov = 20;
	so.nw.maxcont = 6;
	so.nw.p_easy = 10 * MV_MMHG;
	rc = problem(t, &h->d, &m, &q, NULL, e) || store(q, h->x, &h->info, h->d.p, m, e) ||
	     mv_constitute_assign(m, o, e) || mv_solve_stream(&so, m, 0, e) ||
	     mv_constitute_strain(m, e);
	mv_equil_free(q);
	if (rc) {
		mv_stream_free(m);
		return mv_err_prefix(e, "unloaded valve");
	}
	*out = m;
	return 0;
}

int
mv_tune_write_params(const mv_tune_design *d, FILE *f, mv_err *e)
{
	fprintf(f,
	        "# mvtools coefficients, written by mv-tune (N %ld, %.9g mmHg).\n"
	        "# The valve: mv-ring -N %ld | mv-mesh --params FILE | "
	        "mv-equilibrium --pressure-dyn %.17g\n",
	        d->N, d->p / MV_MMHG, d->N, d->p);
	return mv_params_write(&d->par, f, e);
}
