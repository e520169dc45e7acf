/* sparse.c: the one UMFPACK wrapper (sparse.h).
 *
 * Triplets (Ti, Tj, Tx) are kept in assembly order.  A new pattern gives the
 * compressed columns (Ap, Ai) and Map: triplet t lands in Ax[Map[t]]
 * (duplicates summed), so refilling a known pattern is one scatter.  The
 * symbolic object belongs to the pattern; a new pattern frees it.  Ti, Tj
 * and Map are 32-bit (an order and a count of entries below 2^31): at
 * N = 512 the first assembly's 9.6 million triplets are then 230 MB of
 * fresh pages instead of 310, and its time is mostly page faults.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <umfpack.h>

#include "mv.h"

typedef SuiteSparse_long sp_int;   /* UMFPACK's index type, hidden here */
typedef int32_t tr_int;            /* triplet rows, columns and slots */

struct mv_sparse {
	long n;
	long nt, cap;         /* triplets of this assembly; capacity */
	long npat;            /* triplets of the built pattern (0: none) */
	int same;             /* this assembly follows the built pattern so far */
	tr_int *Ti, *Tj, *Map;
	double *Tx;
	sp_int *Ap, *Ai;
	double *Ax;
	void *symbolic, *numeric;
	double control[UMFPACK_CONTROL], info[UMFPACK_INFO];
	mv_sparse_stats st;
};

static const char *
status_text(int status)
{
	switch (status) {
	case UMFPACK_OK: return "ok";
	case UMFPACK_WARNING_singular_matrix: return "singular matrix";
	case UMFPACK_WARNING_determinant_underflow: return "determinant underflow";
	case UMFPACK_WARNING_determinant_overflow: return "determinant overflow";
	case UMFPACK_ERROR_out_of_memory: return "out of memory";
	case UMFPACK_ERROR_invalid_Numeric_object: return "invalid numeric object";
	case UMFPACK_ERROR_invalid_Symbolic_object: return "invalid symbolic object";
	case UMFPACK_ERROR_argument_missing: return "argument missing";
	case UMFPACK_ERROR_n_nonpositive: return "matrix order not positive";
	case UMFPACK_ERROR_invalid_matrix: return "invalid matrix";
	case UMFPACK_ERROR_different_pattern: return "pattern changed";
	case UMFPACK_ERROR_invalid_system: return "invalid system";
	case UMFPACK_ERROR_invalid_permutation: return "invalid permutation";
	case UMFPACK_ERROR_ordering_failed: return "ordering failed";
	case UMFPACK_ERROR_internal_error: return "internal error";
	default: return "unknown UMFPACK status";
	}
}

/* UMFPACK allocates a new numeric object (100s of MB at N = 512) for every
 * factorization.  glibc serves such blocks by mmap and returns them on
 * free, so each factorization page-faults all of it afresh: measured, that
 * tripled the factorization time.  Keeping freed memory in the heap lets
 * the next factorization reuse it. */
static void
keep_freed_memory(void)
{
#ifdef __GLIBC__
	static int done;

	if (!done) {
		mallopt(M_MMAP_MAX, 0);
		mallopt(M_TRIM_THRESHOLD, 1 << 30);
		done = 1;
	}
#endif
}

mv_sparse *
mv_sparse_new(long n, int ordering, int strategy)
{
	static const int ord[] = {UMFPACK_ORDERING_AMD, UMFPACK_ORDERING_METIS,
	                          UMFPACK_ORDERING_CHOLMOD, UMFPACK_ORDERING_BEST,
	                          UMFPACK_ORDERING_NONE};
	static const int strat[] = {UMFPACK_STRATEGY_AUTO, UMFPACK_STRATEGY_SYMMETRIC,
	                            UMFPACK_STRATEGY_UNSYMMETRIC};
	mv_sparse *A;

	if (ordering == MV_ORDER_AUTO)
		ordering = n < MV_ORDER_AUTO_N ? MV_ORDER_AMD : MV_ORDER_METIS;
	if (n < 1 || n > INT32_MAX || ordering < 0 || ordering > MV_ORDER_NONE || strategy < 0 ||
	    strategy > MV_STRAT_UNSYMMETRIC || !(A = mv_alloc(1, sizeof *A)))
		return NULL;
	keep_freed_memory();
	A->n = n;
	A->st.n = n;
	if (!(A->Ap = mv_alloc((size_t)n + 1, sizeof *A->Ap))) {
		free(A);
		return NULL;
	}
	umfpack_dl_defaults(A->control);
	A->control[UMFPACK_ORDERING] = ord[ordering];
	A->control[UMFPACK_STRATEGY] = strat[strategy];
	return A;
}

static void
drop_factors(mv_sparse *A, int symbolic_too)
{
	if (A->numeric)
		umfpack_dl_free_numeric(&A->numeric);
	if (symbolic_too && A->symbolic)
		umfpack_dl_free_symbolic(&A->symbolic);
}

void
mv_sparse_free(mv_sparse *A)
{
	if (!A)
		return;
	drop_factors(A, 1);
	free(A->Ti);
	free(A->Tj);
	free(A->Tx);
	free(A->Map);
	free(A->Ap);
	free(A->Ai);
	free(A->Ax);
	free(A);
}

/* While an assembly follows the built pattern, values go straight into Ax
 * (no second pass); Tx keeps them too, for a pattern that turns out new. */
void
mv_sparse_begin(mv_sparse *A)
{
	A->nt = 0;
	A->same = A->npat > 0;
	if (A->same)
		memset(A->Ax, 0, (size_t)A->Ap[A->n] * sizeof *A->Ax);
}

int
mv_sparse_reserve(mv_sparse *A, long ntrip)
{
	tr_int *ti, *tj;
	double *tx;

	if (ntrip <= A->cap)
		return 0;
	if (ntrip > INT32_MAX)
		return 1;
	if (!(ti = mv_grow(A->Ti, (size_t)ntrip, sizeof *ti)))
		return 1;
	A->Ti = ti;
	if (!(tj = mv_grow(A->Tj, (size_t)ntrip, sizeof *tj)))
		return 1;
	A->Tj = tj;
	if (!(tx = mv_grow(A->Tx, (size_t)ntrip, sizeof *tx)))
		return 1;
	A->Tx = tx;
	A->cap = ntrip;
	return 0;
}

int
mv_sparse_add(mv_sparse *A, long i, long j, double v)
{
	long t = A->nt;

	if (A->same) {
		if (t < A->npat && A->Ti[t] == i && A->Tj[t] == j) {
			A->Ax[A->Map[t]] += v;
			A->Tx[t] = v;
			A->nt = t + 1;
			return 0;
		}
		A->same = 0;
	}
	if (i < 0 || j < 0 || i >= A->n || j >= A->n ||
	    (t == A->cap && mv_sparse_reserve(A, A->cap ? 2 * A->cap : 1024)))
		return 1;
	A->Ti[t] = (tr_int)i;
	A->Tj[t] = (tr_int)j;
	A->Tx[t] = v;
	A->nt = t + 1;
	return 0;
}

/* 1 when the next 9 triplets of the built pattern are this block's. */
static int
block_follows(const mv_sparse *A, long i, long j)
{
	const tr_int *ti = A->Ti + A->nt, *tj = A->Tj + A->nt;
	int a, b, bad = 0;

	if (!A->same || A->nt + 9 > A->npat)
		return 0;
	for (a = 0; a < 3; a++)
		for (b = 0; b < 3; b++)
			bad |= (ti[3 * a + b] != i + a) | (tj[3 * a + b] != j + b);
	return !bad;
}

int
mv_sparse_add_block(mv_sparse *A, long i, long j, const double B[9], double sign)
{
	const tr_int *map = A->Map + A->nt;
	double *tx = A->Tx + A->nt;
	int a, b, k;

	if (block_follows(A, i, j)) {
		for (k = 0; k < 9; k++) {
			tx[k] = sign * B[k];
			A->Ax[map[k]] += tx[k];
		}
		A->nt += 9;
		return 0;
	}
	for (a = 0; a < 3; a++)
		for (b = 0; b < 3; b++)
			if (mv_sparse_add(A, i + a, j + b, sign * B[3 * a + b]))
				return 1;
	return 0;
}

/* Sorts n row indices (few per column: insertion sort). */
static void
sort_rows(sp_int *r, long n)
{
	long a, b;

	for (a = 1; a < n; a++) {
		sp_int ra = r[a];
		for (b = a; b > 0 && r[b - 1] > ra; b--)
			r[b] = r[b - 1];
		r[b] = ra;
	}
}

/* Compressed columns (rows sorted, duplicates summed) and Map from the
 * triplets: a new pattern.  A counting sort of the triplets by column,
 * then per column: its distinct rows (a row marker), sorted, and each
 * triplet's slot. */
static int
build_pattern(mv_sparse *A, mv_err *e)
{
	long n = A->n, nt = A->nt, j, t, q, q0, nnz = 0;
	size_t cap = (size_t)(nt > 0 ? nt : 1);
	sp_int *start = NULL, *mark = NULL, *slot = NULL, *ai;
	tr_int *order = NULL, *map;
	double *ax;
	int rc = 1;

	drop_factors(A, 1);
	A->npat = 0;
	if (!(start = mv_alloc((size_t)n + 1, sizeof *start)) ||
	    !(order = mv_alloc(cap, sizeof *order)) || !(mark = mv_alloc((size_t)n, sizeof *mark)) ||
	    !(slot = mv_alloc((size_t)n, sizeof *slot)) || !(map = mv_grow(A->Map, cap, sizeof *map))) {
		mv_err_set(e, "sparse matrix: out of memory");
		goto done;
	}
	A->Map = map;
	if (!(ai = mv_grow(A->Ai, cap, sizeof *ai))) {
		mv_err_set(e, "sparse matrix: out of memory");
		goto done;
	}
	A->Ai = ai;
	for (t = 0; t < nt; t++)
		start[A->Tj[t] + 1]++;
	for (j = 0; j < n; j++)
		start[j + 1] += start[j];
	for (t = 0; t < nt; t++)
		order[start[A->Tj[t]]++] = (tr_int)t;   /* start[j] moves to column j's end */
	for (j = 0; j < n; j++)
		mark[j] = -1;
	for (j = 0, q0 = 0; j < n; q0 = start[j++]) {
		long first = nnz;
		A->Ap[j] = nnz;
		for (q = q0; q < start[j]; q++)
			if (mark[A->Ti[order[q]]] != j) {
				mark[A->Ti[order[q]]] = j;
				ai[nnz++] = A->Ti[order[q]];
			}
		sort_rows(ai + first, nnz - first);
		for (t = first; t < nnz; t++)
			slot[ai[t]] = t;
		for (q = q0; q < start[j]; q++)
			map[order[q]] = (tr_int)slot[A->Ti[order[q]]];
	}
	A->Ap[n] = nnz;
	if (!(ax = mv_grow(A->Ax, (size_t)(nnz > 0 ? nnz : 1), sizeof *ax))) {
		mv_err_set(e, "sparse matrix: out of memory");
		goto done;
	}
	A->Ax = ax;
	memset(A->Ax, 0, (size_t)nnz * sizeof *A->Ax);
	for (t = 0; t < nt; t++)
		A->Ax[map[t]] += A->Tx[t];
	A->npat = nt;
	A->st.ntrip = nt;
	A->st.nnz = nnz;
	rc = 0;
done:
	free(start), free(order), free(mark), free(slot);
	return rc;
}

int
mv_sparse_finish(mv_sparse *A, mv_err *e)
{
	if (!A->same || A->nt != A->npat)
		return build_pattern(A, e);
	return 0;
}

void
mv_sparse_mul(const mv_sparse *A, const double *x, double *y)
{
	long j;
	sp_int p;

	memset(y, 0, (size_t)A->n * sizeof *y);
	for (j = 0; j < A->n; j++)
		for (p = A->Ap[j]; p < A->Ap[j + 1]; p++)
			y[A->Ai[p]] += A->Ax[p] * x[j];
}

static int
finite_values(const mv_sparse *A)
{
	long p, nnz = (long)A->Ap[A->n];

	for (p = 0; p < nnz; p++)
		if (!isfinite(A->Ax[p]))
			return 0;
	return 1;
}

int
mv_sparse_factor(mv_sparse *A, mv_err *e)
{
	double t0;
	int status;

	if (!A->npat)
		return mv_err_set(e, "sparse matrix: factor before assembly");
	if (!finite_values(A))
		return mv_err_set(e, "Jacobian has non-finite entries");
	drop_factors(A, 0);
	if (!A->symbolic) {
		t0 = mv_clock_now();
		status = umfpack_dl_symbolic(A->n, A->n, A->Ap, A->Ai, A->Ax, &A->symbolic,
		                             A->control, A->info);
		A->st.t_symbolic += mv_clock_now() - t0;
		if (status != UMFPACK_OK)
			return mv_err_set(e, "symbolic analysis: %s", status_text(status));
		A->st.nsymbolic++;
		A->st.ordering_used = (int)A->info[UMFPACK_ORDERING_USED];
		A->st.strategy_used = (int)A->info[UMFPACK_STRATEGY_USED];
	}
	t0 = mv_clock_now();
	status = umfpack_dl_numeric(A->Ap, A->Ai, A->Ax, A->symbolic, &A->numeric, A->control,
	                            A->info);
	A->st.t_numeric += mv_clock_now() - t0;
	A->st.nnumeric++;
	A->st.rcond = A->info[UMFPACK_RCOND];
	A->st.lu_nnz = A->info[UMFPACK_LNZ] + A->info[UMFPACK_UNZ] - (double)A->n;
	A->st.flops = A->info[UMFPACK_FLOPS];
	if (status != UMFPACK_OK)
		return mv_err_set(e, "LU factorization: %s (rcond %.3g)", status_text(status),
		                  A->st.rcond);
	return 0;
}

/* One umfpack_dl_solve with `irstep` refinement steps at most. */
static int
solve_with(mv_sparse *A, const double *b, double *x, double irstep, mv_err *e)
{
	double t0 = mv_clock_now(), control[UMFPACK_CONTROL];
	int status;

	if (!A->numeric)
		return mv_err_set(e, "sparse matrix: solve before factorization");
	memcpy(control, A->control, sizeof control);
	control[UMFPACK_IRSTEP] = irstep;
	status = umfpack_dl_solve(UMFPACK_A, A->Ap, A->Ai, A->Ax, x, b, A->numeric, control,
	                          A->info);
	A->st.t_solve += mv_clock_now() - t0;
	A->st.nsolve++;
	if (status != UMFPACK_OK)
		return mv_err_set(e, "LU solve: %s", status_text(status));
	return 0;
}

int
mv_sparse_solve(mv_sparse *A, const double *b, double *x, mv_err *e)
{
	return solve_with(A, b, x, A->control[UMFPACK_IRSTEP], e);
}

int
mv_sparse_solve_factor(mv_sparse *A, const double *b, double *x, mv_err *e)
{
	return solve_with(A, b, x, 0, e);
}

void
mv_sparse_set_refine(mv_sparse *A, int steps)
{
	A->control[UMFPACK_IRSTEP] = steps < 0 ? 0 : steps;
}

int
mv_sparse_has_factor(const mv_sparse *A)
{
	return A->numeric != NULL;
}

void
mv_sparse_get_stats(const mv_sparse *A, mv_sparse_stats *st)
{
	*st = A->st;
}

static int
word_index(const char *const *names, int n, const char *w)
{
	int i;

	for (i = 0; i < n; i++)
		if (!strcmp(names[i], w))
			return i;
	return -1;
}

int
mv_sparse_ordering_code(const char *name)
{
	static const char *const names[] = {"amd", "metis", "cholmod", "best", "none", "auto"};

	return word_index(names, 6, name);
}

int
mv_sparse_strategy_code(const char *name)
{
	static const char *const names[] = {"auto", "symmetric", "unsymmetric"};

	return word_index(names, 3, name);
}

const char *
mv_sparse_ordering_name(int umfpack_code)
{
	switch (umfpack_code) {
	case UMFPACK_ORDERING_CHOLMOD: return "cholmod";
	case UMFPACK_ORDERING_AMD: return "amd";
	case UMFPACK_ORDERING_GIVEN: return "given";
	case UMFPACK_ORDERING_METIS: return "metis";
	case UMFPACK_ORDERING_BEST: return "best";
	case UMFPACK_ORDERING_NONE: return "none";
	default: return "?";
	}
}

const char *
mv_sparse_strategy_name(int umfpack_code)
{
	switch (umfpack_code) {
	case UMFPACK_STRATEGY_SYMMETRIC: return "symmetric";
	case UMFPACK_STRATEGY_UNSYMMETRIC: return "unsymmetric";
	default: return "?";
	}
}
