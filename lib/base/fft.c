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

void
mv_fft_cleanup(void)
{
	int i;

	for (i = 0; i < ncache; i++)
		fftw_destroy_plan(cache[i].plan);
	free(cache);
	cache = NULL;
	ncache = cachecap = 0;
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
