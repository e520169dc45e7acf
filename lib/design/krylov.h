/* krylov.h: GMRES for A x = b, right-preconditioned by the last LU
 * factorization held in A (sparse.h): each iteration is one product with
 * the assembled A and one solve with the (possibly older) factors.  With
 * the factors of a nearby matrix -- the previous Newton step's Jacobian --
 * it converges in a few iterations, far cheaper than a new factorization.
 */
#ifndef MV_KRYLOV_H
#define MV_KRYLOV_H

#include "base/err.h"
#include "design/sparse.h"

typedef struct mv_krylov mv_krylov;

/* Workspace for order n and at most m iterations (no restart). */
mv_krylov *mv_krylov_new(long n, long m);
void mv_krylov_free(mv_krylov *k);
/* x with |A x - b|_2 <= eta |b|_2 (x = 0 at the start).  Returns 0 with
 * *its the iterations used and *ok = 1 when reached within m, else *ok = 0
 * (x is then the best of the m iterations); 1 with e on a solve failure. */
int mv_krylov_solve(mv_krylov *k, mv_sparse *A, const double *b, double eta, double *x,
                    long *its, int *ok, mv_err *e);

#endif
