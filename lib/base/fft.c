/* fft.c: FFTW behind one module: plan cache and threads.
 *
 * A plan is made once per (rank, sizes, strides, kinds, alignment,
 * threads) on a scratch array of the same alignment, so planning never
 * touches caller data (FFTW_MEASURE overwrites its arrays), and executed
 * with fftw_execute_r2r on any array of that shape. */
#include <fftw3.h>
#include <omp.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include "base/err.h"
#include "base/fft.h"

typedef struct {
	int rank, n[3], kind[3], align, threads;
	long stride[3];
	fftw_plan plan;
} entry;

static entry *cache;
static int ncache, cachecap, nthreads = 1, planner = FFTW_ESTIMATE, threads_ready;

int
mv_fft_setup(int threads, int measure, mv_err *e)
{
	if (threads < 1)
		return mv_err_set(e, "fft: thread count %d < 1", threads);
	if (!threads_ready) {
		if (!fftw_init_threads())
			return mv_err_set(e, "fft: fftw_init_threads failed");
		threads_ready = 1;
	}
	nthreads = threads;
	omp_set_num_threads(threads);   /* the grid loops share the count */
	planner = measure ? FFTW_MEASURE : FFTW_ESTIMATE;
	return 0;
}

/* Grid arrays are large and often a power of two long, each mapped on
 * its own pages, so they would all start at one offset in a page and the
 * same index of several arrays (the streams of one stencil loop) would
 * compete for one cache set.  So the i-th array starts 1 + (7 i mod 64)
 * cache lines into its block (the alignment FFTW wants is kept), with
 * the block's own address in the line before it for mv_fft_free. */
enum { LINE = 64, STAGGER = 64 };
static atomic_uint allocs;

double *
mv_fft_alloc(long n)
{
	size_t bytes = (size_t)(n > 0 ? n : 1) * sizeof(double);
	size_t off = LINE * (1 + (7 * (size_t)atomic_fetch_add(&allocs, 1)) % STAGGER);
	char *block = fftw_malloc(bytes + LINE * (STAGGER + 1));
	double *p;

	if (!block)
		return NULL;
	p = (double *)(block + off);
	((char **)p)[-1] = block;
	memset(p, 0, bytes);
	return p;
}

void
mv_fft_free(double *p)
{
	if (p)
		fftw_free(((char **)p)[-1]);
}

static fftw_r2r_kind
fftw_kind(int k)
{
	static const fftw_r2r_kind map[] = {FFTW_R2HC,    FFTW_HC2R,    FFTW_RODFT00, FFTW_RODFT10,
	                                    FFTW_RODFT01, FFTW_REDFT10, FFTW_REDFT01};
	return map[k];
}

double
mv_fft_logical(int kind, int n)
{
	if (kind == MV_FFT_R2HC || kind == MV_FFT_HC2R)
		return n;
	if (kind == MV_FFT_DST1)
		return 2.0 * (n + 1);
	return 2.0 * n;
}

static int
same(const entry *c, int rank, const int *n, const long *stride, const int *kind, int align)
{
	int a;

	if (c->rank != rank || c->align != align || c->threads != nthreads)
		return 0;
	for (a = 0; a < rank; a++)
		if (c->n[a] != n[a] || c->stride[a] != stride[a] || c->kind[a] != kind[a])
			return 0;
	return 1;
}

/* Plans on scratch memory spanning the block, offset to data's alignment. */
static fftw_plan
make_plan(int rank, const int *n, const long *stride, const int *kind, int align)
{
	fftw_iodim dims[3];
	fftw_r2r_kind k[3];
	fftw_plan plan;
	long extent = 1, shift = align / (long)sizeof(double);
	double *scratch;
	int a;

	for (a = 0; a < rank; a++) {
		dims[a].n = n[a];
		dims[a].is = dims[a].os = (int)stride[a];
		k[a] = fftw_kind(kind[a]);
		extent += (long)(n[a] - 1) * stride[a];
	}
	if (!(scratch = fftw_alloc_real((size_t)(extent + shift + 1))))
		return NULL;
	fftw_plan_with_nthreads(nthreads);
	plan = fftw_plan_guru_r2r(rank, dims, 0, NULL, scratch + shift, scratch + shift, k,
	                          (unsigned)planner | FFTW_DESTROY_INPUT);
	fftw_free(scratch);
	return plan;
}

int
mv_fft_r2r(int rank, const int *n, const long *stride, const int *kind, double *data, mv_err *e)
{
	int align = fftw_alignment_of(data), i;
	entry *c;

	if (rank < 1 || rank > 3)
		return mv_err_set(e, "fft: rank %d not in 1..3", rank);
	if (!threads_ready && mv_fft_setup(1, 0, e))
		return 1;
	for (i = 0; i < ncache; i++)
		if (same(&cache[i], rank, n, stride, kind, align))
			break;
	if (i == ncache) {
		if (ncache == cachecap) {
			entry *grown = mv_grow(cache, (size_t)(cachecap ? 2 * cachecap : 16), sizeof *cache);
			if (!grown)
				return mv_err_set(e, "fft: out of memory for plans");
			cache = grown;
			cachecap = cachecap ? 2 * cachecap : 16;
		}
		c = &cache[ncache];
		if (!(c->plan = make_plan(rank, n, stride, kind, align)))
			return mv_err_set(e, "fft: FFTW could not plan a rank-%d transform", rank);
		c->rank = rank;
		c->align = align;
		c->threads = nthreads;
		memcpy(c->n, n, (size_t)rank * sizeof *n);
		memcpy(c->stride, stride, (size_t)rank * sizeof *stride);
		memcpy(c->kind, kind, (size_t)rank * sizeof *kind);
		ncache++;
	}
	fftw_execute_r2r(cache[i].plan, data, data);
	return 0;
}

/* The complex form of a block whose slowest axis is periodic: the
 * periodic axis by r2c (much faster in FFTW than a strided halfcomplex
 * one), the other axes' r2r kinds on the real and imaginary parts of its
 * output, kept in one buffer of the last shape used. */
typedef struct {
	entry k;                /* shape, kinds, alignment, threads (k.plan unused) */
	int forward;
	fftw_plan axis, rest;   /* the periodic axis; the others on the complex buffer */
} rc_entry;

static rc_entry *rcache;
static int nrcache, rcachecap;
static fftw_complex *cbuf;
static long cbuf_len;

/* Points of the other axes (all but axis 0) and the complex buffer's
 * stride of axis a (compact, the last axis fastest). */
static long
rest_points(int rank, const int *n)
{
	long m = 1;

	for (int a = 1; a < rank; a++)
		m *= n[a];
	return m;
}

static long
cstride(int rank, const int *n, int a)
{
	long st = 1;

	for (int b = a + 1; b < rank; b++)
		st *= n[b];
	return st;
}

/* The two plans of a forward (r2c, then the kinds) or backward (the
 * kinds, then c2r) transform, made on scratch arrays as make_plan's. */
static int
make_rc(rc_entry *c)
{
	const entry *k = &c->k;
	int rank = k->rank, nc = k->n[0] / 2 + 1, a;
	long m = rest_points(rank, k->n), extent = 1, shift = k->align / (long)sizeof(double);
	fftw_iodim axis = {k->n[0], (int)k->stride[0], (int)m}, loops[2], dims[2], hloops[2];
	fftw_r2r_kind kinds[2];
	unsigned flags = (unsigned)planner | FFTW_DESTROY_INPUT;
	double *scratch;
	fftw_complex *cs;

	for (a = 0; a < rank; a++)
		extent += (long)(k->n[a] - 1) * k->stride[a];
	for (a = 1; a < rank; a++) {
		int cs_a = (int)cstride(rank, k->n, a);
		loops[a - 1] = c->forward ? (fftw_iodim){k->n[a], (int)k->stride[a], cs_a}
		                          : (fftw_iodim){k->n[a], cs_a, (int)k->stride[a]};
		dims[a - 1] = (fftw_iodim){k->n[a], 2 * cs_a, 2 * cs_a};
		kinds[a - 1] = fftw_kind(k->kind[a]);
	}
	hloops[0] = (fftw_iodim){nc, (int)(2 * m), (int)(2 * m)};
	hloops[1] = (fftw_iodim){2, 1, 1};
	scratch = fftw_alloc_real((size_t)(extent + shift + 1));
	cs = fftw_alloc_complex((size_t)(nc * m));
	if (!scratch || !cs) {
		fftw_free(scratch), fftw_free(cs);
		return 1;
	}
	fftw_plan_with_nthreads(nthreads);
	if (c->forward) {
		c->axis = fftw_plan_guru_dft_r2c(1, &axis, rank - 1, loops, scratch + shift, cs, flags);
	} else {
		axis.is = (int)m, axis.os = (int)k->stride[0];
		c->axis = fftw_plan_guru_dft_c2r(1, &axis, rank - 1, loops, cs, scratch + shift, flags);
	}
	c->rest = fftw_plan_guru_r2r(rank - 1, dims, 2, hloops, (double *)cs, (double *)cs, kinds, flags);
	fftw_free(scratch), fftw_free(cs);
	if (c->axis && c->rest)
		return 0;
	if (c->axis)
		fftw_destroy_plan(c->axis);
	if (c->rest)
		fftw_destroy_plan(c->rest);
	return 1;
}

/* The cached entry of this transform, made if new; NULL when out of
 * memory or FFTW cannot plan it. */
static rc_entry *
rc_plans(int forward, int rank, const int *n, const long *stride, const int *kind, int align)
{
	rc_entry *c;
	int i;

	for (i = 0; i < nrcache; i++)
		if (rcache[i].forward == forward && same(&rcache[i].k, rank, n, stride, kind, align))
			return &rcache[i];
	if (nrcache == rcachecap) {
		rc_entry *grown = mv_grow(rcache, (size_t)(rcachecap ? 2 * rcachecap : 8), sizeof *rcache);
		if (!grown)
			return NULL;
		rcache = grown;
		rcachecap = rcachecap ? 2 * rcachecap : 8;
	}
	c = &rcache[nrcache];
	*c = (rc_entry){.k = {.rank = rank, .align = align, .threads = nthreads}, .forward = forward};
	memcpy(c->k.n, n, (size_t)rank * sizeof *n);
	memcpy(c->k.stride, stride, (size_t)rank * sizeof *stride);
	memcpy(c->k.kind, kind, (size_t)rank * sizeof *kind);
	if (make_rc(c))
		return NULL;
	nrcache++;
	return c;
}

double *
mv_fft_rc_forward(int rank, const int *n, const long *stride, const int *kind, double *data,
                  mv_err *e)
{
	long len = (n[0] / 2 + 1) * rest_points(rank, n);
	rc_entry *c;

	if (rank < 2 || rank > 3 || kind[0] != MV_FFT_R2HC)
		return mv_err_set(e, "fft: complex form needs rank 2 or 3 and a periodic first axis"), NULL;
	if (!threads_ready && mv_fft_setup(1, 0, e))
		return NULL;
	if (len > cbuf_len) {
		fftw_free(cbuf);
		if (!(cbuf = fftw_alloc_complex((size_t)len)))
			return cbuf_len = 0, mv_err_set(e, "fft: out of memory"), NULL;
		cbuf_len = len;
	}
	if (!(c = rc_plans(1, rank, n, stride, kind, fftw_alignment_of(data))))
		return mv_err_set(e, "fft: FFTW could not plan a rank-%d complex-form transform", rank), NULL;
	fftw_execute_dft_r2c(c->axis, data, cbuf);
	fftw_execute_r2r(c->rest, (double *)cbuf, (double *)cbuf);
	return (double *)cbuf;
}

int
mv_fft_rc_backward(int rank, const int *n, const long *stride, const int *kind, double *data,
                   mv_err *e)
{
	rc_entry *c;

	if (!cbuf || kind[0] != MV_FFT_HC2R)
		return mv_err_set(e, "fft: no complex form to transform back");
	if (!(c = rc_plans(0, rank, n, stride, kind, fftw_alignment_of(data))))
		return mv_err_set(e, "fft: FFTW could not plan a rank-%d complex-form transform", rank);
	fftw_execute_r2r(c->rest, (double *)cbuf, (double *)cbuf);
	fftw_execute_dft_c2r(c->axis, cbuf, data);
	return 0;
}

void
mv_fft_cleanup(void)
{
	int i;

	for (i = 0; i < ncache; i++)
		fftw_destroy_plan(cache[i].plan);
	free(cache);
	cache = NULL;
	ncache = cachecap = 0;
	for (i = 0; i < nrcache; i++)
		fftw_destroy_plan(rcache[i].axis), fftw_destroy_plan(rcache[i].rest);
	free(rcache);
	rcache = NULL;
	nrcache = rcachecap = 0;
	fftw_free(cbuf);
	cbuf = NULL, cbuf_len = 0;
	if (threads_ready)
		fftw_cleanup_threads();
	threads_ready = 0;
}

int
mv_fft_r2c(const double *x, long m, long nkeep, double *re, double *im)
{
	double *in = fftw_malloc((size_t)m * sizeof *in);
	fftw_complex *out = fftw_malloc((size_t)(m / 2 + 1) * sizeof *out);
	fftw_plan plan = in && out ? fftw_plan_dft_r2c_1d((int)m, in, out, FFTW_ESTIMATE) : NULL;

	if (plan) {
		memcpy(in, x, (size_t)m * sizeof *in);
		fftw_execute(plan);
		for (long j = 0; j <= nkeep; j++)
			re[j] = out[j][0], im[j] = out[j][1];
		fftw_destroy_plan(plan);
	}
	fftw_free(in);
	fftw_free(out);
	return !plan;
}
