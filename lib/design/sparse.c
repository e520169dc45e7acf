/* sparse.c: the one SuiteSparse wrapper, UMFPACK and CHOLMOD (sparse.h).
 *
 * Triplets (Ti, Tj, Tx) are kept in assembly order.  A new pattern gives the
 * compressed columns (Ap, Ai) and Map: triplet t lands in Ax[Map[t]]
 * (duplicates summed), so refilling a known pattern is one scatter.  The
 * symbolic object belongs to the pattern; a new pattern frees it.  Ti, Tj
 * and Map are 32-bit (an order and a count of entries below 2^31): at
 * N = 512 the first assembly's 9.6 million triplets are then 230 MB of
 * fresh pages instead of 310, and its time is mostly page faults.
 *
 * A matrix whose values are exactly symmetric, with a diagonal of one sign,
 * is first tried by CHOLMOD's supernodal Cholesky (of -A when the diagonal
 * is negative, as for a force Jacobian at p = 0): at N = 512, run serial,
 * it factors in 0.24 s and solves in 19 ms where UMFPACK's LU of the same
 * matrix takes 0.53 s and 38 ms.  A matrix that is not definite falls back
 * to the LU, and the pattern is not tried again.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <cholmod.h>
#include <omp.h>
#include <umfpack.h>

#include "base/clock.h"
#include "base/err.h"
#include "design/sparse.h"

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
	int factor;           /* MV_FACTOR_* */
	int lu_ordering, lu_strategy;   /* what UMFPACK's analysis chose */
	int ordering;         /* MV_ORDER_*, resolved */
	/* Cholesky: the pattern's transposed slots (NULL: not built), whether
	 * it is symmetric (-1: not known yet) and worth trying (0 after a
	 * matrix that was not definite); CHOLMOD's state, the factor (its
	 * analysis reused per pattern), whether it is the current one, the
	 * sign it factored (sign A is definite), values and solve workspace */
	sp_int *tslot;
	int sym_pattern, try_chol, chol_current;
	double chol_sign, *cx;
	cholmod_common cc;
	int cc_started;
	cholmod_factor *L;
	cholmod_dense *B, *X, *Y, *E;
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
	A->ordering = ordering;
	A->factor = MV_FACTOR_AUTO;
	A->sym_pattern = -1;
	A->try_chol = 1;
	return A;
}

void
mv_sparse_set_factor(mv_sparse *A, int kind)
{
	A->factor = kind;
}

static void
drop_factors(mv_sparse *A, int symbolic_too)
{
	if (A->numeric)
		umfpack_dl_free_numeric(&A->numeric);
	A->chol_current = 0;
	if (!symbolic_too)
		return;
	if (A->symbolic)
		umfpack_dl_free_symbolic(&A->symbolic);
	if (A->L)
		cholmod_l_free_factor(&A->L, &A->cc);
	free(A->tslot);
	free(A->cx);
	A->tslot = NULL;
	A->cx = NULL;
	A->sym_pattern = -1;
	A->try_chol = 1;
}

void
mv_sparse_free(mv_sparse *A)
{
	if (!A)
		return;
	drop_factors(A, 1);
	if (A->cc_started) {
		cholmod_l_free_dense(&A->B, &A->cc);
		cholmod_l_free_dense(&A->X, &A->cc);
		cholmod_l_free_dense(&A->Y, &A->cc);
		cholmod_l_free_dense(&A->E, &A->cc);
		cholmod_l_finish(&A->cc);
	}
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

/* The slot of entry (j, i) for every entry (i, j), once per pattern;
 * sym_pattern 0 when some (j, i) is missing. */
static int
transpose_slots(mv_sparse *A)
{
	sp_int p, nnz = A->Ap[A->n];
	long j;

	if (!(A->tslot = mv_alloc((size_t)(nnz > 0 ? nnz : 1), sizeof *A->tslot)))
		return 1;
	A->sym_pattern = 1;
	for (j = 0; j < A->n; j++)
		for (p = A->Ap[j]; p < A->Ap[j + 1]; p++) {
			sp_int i = A->Ai[p], lo = A->Ap[i], hi = A->Ap[i + 1];
			while (lo < hi) {   /* rows are sorted: bisect column i for row j */
				sp_int m = lo + (hi - lo) / 2;
				if (A->Ai[m] < j)
					lo = m + 1;
				else
					hi = m;
			}
			if (lo == A->Ap[i + 1] || A->Ai[lo] != j) {
				A->sym_pattern = 0;
				return 0;
			}
			A->tslot[p] = lo;
		}
	return 0;
}

/* +1 or -1 when the values are exactly symmetric and the diagonal is of
 * that sign throughout (necessary for sign A to be definite), else 0. */
static double
definite_sign(mv_sparse *A)
{
	int pos = 0, neg = 0;
	long j;
	sp_int p;

	if (A->sym_pattern < 0 && transpose_slots(A))
		return 0;   /* out of memory for the slots: the LU needs none */
	if (!A->sym_pattern)
		return 0;
	for (j = 0; j < A->n; j++)
		for (p = A->Ap[j]; p < A->Ap[j + 1]; p++) {
			if (A->Ax[p] != A->Ax[A->tslot[p]])
				return 0;
			if (A->Ai[p] == j) {
				if (!(A->Ax[p] != 0))
					return 0;
				pos |= A->Ax[p] > 0;
				neg |= A->Ax[p] < 0;
			}
		}
	return pos == neg ? 0 : pos ? 1 : -1;
}

/* Debian's CHOLMOD asks OpenMP for 4 threads in its supernodal loops
 * whatever the cores; on 2 cores that doubled its factorization time at
 * N = 512.  Its calls run with no parallel region active (its BLAS
 * threads are OpenBLAS's own): the levels to restore. */
static int
serial_begin(void)
{
	int levels = omp_get_max_active_levels();

	omp_set_max_active_levels(0);
	return levels;
}

static void
start_cholmod(mv_sparse *A)
{
	static const int ord[] = {CHOLMOD_AMD, CHOLMOD_METIS, -1, -1, CHOLMOD_NATURAL};

	cholmod_l_start(&A->cc);
	A->cc.print = 0;   /* a matrix that is not definite is an answer here */
	/* always LL': the simplicial default of small matrices is an LDL' that
	 * factors indefinite ones without pivoting, unstable and unnoticed */
	A->cc.supernodal = CHOLMOD_SUPERNODAL;
	if (ord[A->ordering] >= 0) {
		A->cc.nmethods = 1;
		A->cc.method[0].ordering = ord[A->ordering];
	} else if (A->ordering == MV_ORDER_BEST) {
		A->cc.nmethods = 3;   /* AMD, METIS, NESDIS: the least fill */
		A->cc.method[0].ordering = CHOLMOD_AMD;
		A->cc.method[1].ordering = CHOLMOD_METIS;
		A->cc.method[2].ordering = CHOLMOD_NESDIS;
	}
	A->cc_started = 1;
}

/* CHOLMOD's Cholesky of sign A (its analysis once per pattern).  Not
 * definite: chol_current stays 0 and the pattern is not tried again. */
static int
cholesky(mv_sparse *A, double sign, mv_err *e)
{
	/* CHOLMOD's natural, given, amd, metis, nesdis, colamd as UMFPACK's */
	static const int used[] = {UMFPACK_ORDERING_NONE,  UMFPACK_ORDERING_GIVEN,
	                           UMFPACK_ORDERING_AMD,   UMFPACK_ORDERING_METIS,
	                           UMFPACK_ORDERING_METIS, UMFPACK_ORDERING_AMD};
	cholmod_sparse S = {0};
	sp_int p, nnz = A->Ap[A->n];
	double t0;
	int levels;

	if (!A->cc_started)
		start_cholmod(A);
	if (!A->cx && !(A->cx = mv_alloc((size_t)(nnz > 0 ? nnz : 1), sizeof *A->cx)))
		return mv_err_set(e, "sparse matrix: out of memory");
	for (p = 0; p < nnz; p++)
		A->cx[p] = sign * A->Ax[p];
	S.nrow = S.ncol = (size_t)A->n;
	S.nzmax = (size_t)nnz;
	S.p = A->Ap, S.i = A->Ai, S.x = A->cx;
	S.stype = 1;   /* the upper triangle */
	S.itype = CHOLMOD_LONG, S.xtype = CHOLMOD_REAL, S.dtype = CHOLMOD_DOUBLE;
	S.sorted = S.packed = 1;
	levels = serial_begin();
	if (!A->L) {
		t0 = mv_clock_now();
		A->L = cholmod_l_analyze(&S, &A->cc);
		A->st.t_symbolic += mv_clock_now() - t0;
		A->st.nsymbolic++;
	}
	t0 = mv_clock_now();
	if (A->L)
		cholmod_l_factorize(&S, A->L, &A->cc);
	A->st.t_numeric += mv_clock_now() - t0;
	omp_set_max_active_levels(levels);
	if (!A->L)
		return mv_err_set(e, "Cholesky analysis failed (CHOLMOD status %d)", A->cc.status);
	if (A->cc.status == CHOLMOD_NOT_POSDEF) {
		A->try_chol = 0;
		return 0;
	}
	if (A->cc.status != CHOLMOD_OK)
		return mv_err_set(e, "Cholesky factorization failed (CHOLMOD status %d)", A->cc.status);
	A->st.nnumeric++;
	A->st.ncholesky++;
	A->chol_current = 1;
	A->chol_sign = sign;
	A->st.rcond = cholmod_l_rcond(A->L, &A->cc);
	A->st.lu_nnz = 2 * A->cc.lnz - (double)A->n;   /* L and L' as an LU would hold them */
	A->st.flops = A->cc.fl;
	A->st.ordering_used = A->L->ordering >= 0 && A->L->ordering < 6 ? used[A->L->ordering]
	                                                                   : UMFPACK_ORDERING_GIVEN;
	A->st.strategy_used = UMFPACK_STRATEGY_SYMMETRIC;
	return 0;
}

static int
lu(mv_sparse *A, mv_err *e)
{
	double t0;
	int status;

	if (!A->symbolic) {
		t0 = mv_clock_now();
		status = umfpack_dl_symbolic(A->n, A->n, A->Ap, A->Ai, A->Ax, &A->symbolic,
		                             A->control, A->info);
		A->st.t_symbolic += mv_clock_now() - t0;
		if (status != UMFPACK_OK)
			return mv_err_set(e, "symbolic analysis: %s", status_text(status));
		A->st.nsymbolic++;
		A->lu_ordering = (int)A->info[UMFPACK_ORDERING_USED];
		A->lu_strategy = (int)A->info[UMFPACK_STRATEGY_USED];
	}
	A->st.ordering_used = A->lu_ordering;
	A->st.strategy_used = A->lu_strategy;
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

int
mv_sparse_factor(mv_sparse *A, mv_err *e)
{
	double sign;

	if (!A->npat)
		return mv_err_set(e, "sparse matrix: factor before assembly");
	if (!finite_values(A))
		return mv_err_set(e, "Jacobian has non-finite entries");
	drop_factors(A, 0);
	if (A->factor == MV_FACTOR_AUTO && A->try_chol && (sign = definite_sign(A)) != 0) {
		if (cholesky(A, sign, e))
			return 1;
		if (A->chol_current)
			return 0;
	}
	return lu(A, e);
}

/* x = A^-1 b by the Cholesky factor of sign A (B holds a copy of b:
 * CHOLMOD takes no const; X, Y, E are solve2's reused workspace). */
static int
chol_solve(mv_sparse *A, const double *b, double *x)
{
	const double *sol;
	long i;
	int ok, levels;

	if (!A->B && !(A->B = cholmod_l_allocate_dense((size_t)A->n, 1, (size_t)A->n, CHOLMOD_REAL,
	                                               &A->cc)))
		return 1;
	memcpy(A->B->x, b, (size_t)A->n * sizeof *b);
	levels = serial_begin();
	ok = cholmod_l_solve2(CHOLMOD_A, A->L, A->B, NULL, &A->X, NULL, &A->Y, &A->E, &A->cc);
	omp_set_max_active_levels(levels);
	if (!ok)
		return 1;
	sol = A->X->x;
	for (i = 0; i < A->n; i++)
		x[i] = sol[i] / A->chol_sign;
	return 0;
}

/* The Cholesky solve and at most irstep steps of iterative refinement
 * against the assembled values, while each at least halves |b - A x|. */
static int
chol_refined(mv_sparse *A, const double *b, double *x, long irstep)
{
	double *r = NULL, *dx = NULL, last = INFINITY, now;
	long i, k;
	int rc = 1;

	if (chol_solve(A, b, x))
		return 1;
	if (irstep <= 0)
		return 0;
	if (!(r = mv_alloc((size_t)A->n, sizeof *r)) || !(dx = mv_alloc((size_t)A->n, sizeof *dx)))
		goto done;
	for (k = 0; k < irstep; k++) {
		mv_sparse_mul(A, x, r);
		for (i = 0, now = 0; i < A->n; i++) {
			r[i] = b[i] - r[i];
			now += r[i] * r[i];
		}
		if (!(now < 0.25 * last) || now == 0)
			break;
		last = now;
		if (chol_solve(A, r, dx))
			goto done;
		for (i = 0; i < A->n; i++)
			x[i] += dx[i];
	}
	rc = 0;
done:
	free(r), free(dx);
	return rc;
}

/* One solve of system sys (UMFPACK_A or UMFPACK_At) with `irstep`
 * refinement steps at most; a Cholesky factor is of a symmetric matrix,
 * its own transpose. */
static int
solve_with(mv_sparse *A, int sys, const double *b, double *x, double irstep, mv_err *e)
{
	double t0 = mv_clock_now(), control[UMFPACK_CONTROL];
	int status;

	if (A->chol_current) {
		status = chol_refined(A, b, x, (long)irstep);
		A->st.t_solve += mv_clock_now() - t0;
		A->st.nsolve++;
		return status ? mv_err_set(e, "Cholesky solve failed (CHOLMOD status %d)", A->cc.status)
		              : 0;
	}
	if (!A->numeric)
		return mv_err_set(e, "sparse matrix: solve before factorization");
	memcpy(control, A->control, sizeof control);
	control[UMFPACK_IRSTEP] = irstep;
	status = umfpack_dl_solve(sys, A->Ap, A->Ai, A->Ax, x, b, A->numeric, control,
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
	return solve_with(A, UMFPACK_A, b, x, A->control[UMFPACK_IRSTEP], e);
}

int
mv_sparse_solve_transpose(mv_sparse *A, const double *b, double *x, mv_err *e)
{
	return solve_with(A, UMFPACK_At, b, x, A->control[UMFPACK_IRSTEP], e);
}

int
mv_sparse_solve_factor(mv_sparse *A, const double *b, double *x, mv_err *e)
{
	return solve_with(A, UMFPACK_A, b, x, 0, e);
}

void
mv_sparse_set_refine(mv_sparse *A, int steps)
{
	A->control[UMFPACK_IRSTEP] = steps < 0 ? 0 : steps;
}

int
mv_sparse_has_factor(const mv_sparse *A)
{
	return A->numeric != NULL || A->chol_current;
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
