/* sparse.h: the one SuiteSparse wrapper: a square sparse matrix assembled from
 * triplets (duplicates summed), factored by LU, solved.
 *
 * The assembler calls mv_sparse_begin, then mv_sparse_add for every entry
 * in the same order each time.  The first assembly (or one whose sequence
 * of (row, column) differs) builds the compressed-column pattern and a
 * triplet-to-column map; later assemblies only scatter values through the
 * map.  The symbolic analysis is done once per pattern and reused by every
 * numeric factorization.
 */
#ifndef MV_SPARSE_H
#define MV_SPARSE_H

#include "base/err.h"

/* Orderings; auto: AMD below MV_ORDER_AUTO_N unknowns (its analysis is
 * cheaper and its fill no worse there), METIS above (half AMD's flops at
 * N = 512). */
enum { MV_ORDER_AMD, MV_ORDER_METIS, MV_ORDER_CHOLMOD, MV_ORDER_BEST, MV_ORDER_NONE,
       MV_ORDER_AUTO };
#define MV_ORDER_AUTO_N 10000
enum { MV_STRAT_AUTO, MV_STRAT_SYMMETRIC, MV_STRAT_UNSYMMETRIC };
/* Factorizations: auto tries a Cholesky (CHOLMOD) of A or -A when A is
 * exactly symmetric with a diagonal of one sign, and falls back to the LU
 * (UMFPACK) when it is not definite; lu is always the LU. */
enum { MV_FACTOR_AUTO, MV_FACTOR_LU };

typedef struct mv_sparse mv_sparse;

typedef struct {
	long n;           /* order */
	long ntrip;       /* triplets per assembly */
	long nnz;         /* entries of the matrix (structural) */
	double lu_nnz;    /* entries of L + U (last numeric factorization; a
	                     Cholesky's L and L') */
	double rcond;     /* reciprocal condition estimate (last numeric) */
	double flops;     /* flops of the last numeric factorization */
	long nsymbolic;   /* symbolic analyses so far */
	long nnumeric;    /* numeric factorizations so far */
	long ncholesky;   /* of them Cholesky factorizations */
	long nsolve;      /* solves so far (mv_sparse_solve and _solve_factor) */
	double t_symbolic, t_numeric, t_solve;   /* seconds, accumulated */
	int ordering_used, strategy_used;        /* UMFPACK's codes */
} mv_sparse_stats;

/* A matrix of order n; ordering MV_ORDER_*, strategy MV_STRAT_*. */
mv_sparse *mv_sparse_new(long n, int ordering, int strategy);
void mv_sparse_free(mv_sparse *A);
/* Starts an assembly. */
void mv_sparse_begin(mv_sparse *A);
/* Room for ntrip triplets per assembly (an assembler that knows its
 * count saves the growth of the first one).  0, or 1 when out of memory. */
int mv_sparse_reserve(mv_sparse *A, long ntrip);
/* Adds v at (i, j), 0-based.  0, or 1 when out of memory or range. */
int mv_sparse_add(mv_sparse *A, long i, long j, double v);
/* Adds sign * B (3 x 3, row-major) at rows i..i+2, columns j..j+2. */
int mv_sparse_add_block(mv_sparse *A, long i, long j, const double B[9], double sign);
/* Ends an assembly: builds or refills the compressed columns. */
int mv_sparse_finish(mv_sparse *A, mv_err *e);
/* y = A x (after mv_sparse_finish). */
void mv_sparse_mul(const mv_sparse *A, const double *x, double *y);
/* LU factorization of the assembled matrix; a singular or non-finite
 * matrix is a failure, with UMFPACK's status and rcond in e. */
int mv_sparse_factor(mv_sparse *A, mv_err *e);
/* Solves A x = b with the last factorization and at most the set number
 * of iterative refinement steps (UMFPACK's default 2). */
int mv_sparse_solve(mv_sparse *A, const double *b, double *x, mv_err *e);
/* Solves A^T x = b with the last factorization (no new one) and the
 * refinement of mv_sparse_solve against the assembled values: the
 * adjoint solve at a solution whose Jacobian was factored one Newton step
 * before (mv-fit). */
int mv_sparse_solve_transpose(mv_sparse *A, const double *b, double *x, mv_err *e);
/* MV_FACTOR_* (auto). */
void mv_sparse_set_factor(mv_sparse *A, int kind);
/* Most iterative refinement steps of mv_sparse_solve (0: none). */
void mv_sparse_set_refine(mv_sparse *A, int steps);
/* 1 when a factorization exists (it stays valid when new values are
 * assembled, so it can precondition the new matrix). */
int mv_sparse_has_factor(const mv_sparse *A);
/* x = LU^-1 b with the last factorization, no refinement: the factors
 * alone, whatever values were assembled since. */
int mv_sparse_solve_factor(mv_sparse *A, const double *b, double *x, mv_err *e);
void mv_sparse_get_stats(const mv_sparse *A, mv_sparse_stats *st);
/* Codes of option words: "amd" "metis" "cholmod" "best" "none" "auto"; "auto"
 * "symmetric" "unsymmetric".  -1 if unknown. */
int mv_sparse_ordering_code(const char *name);
int mv_sparse_strategy_code(const char *name);
const char *mv_sparse_ordering_name(int umfpack_code);
const char *mv_sparse_strategy_name(int umfpack_code);

#endif
