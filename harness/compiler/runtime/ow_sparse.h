/* A sparse direct linear solver for CVODE's Newton matrix M = I - gamma*J.
 *
 * The pattern of M (the Jacobian's, plus the diagonal) is fixed for a model,
 * so the elimination order (minimum degree on the symmetrised pattern), the
 * fill-in and the list of operations of the LU factorisation are worked out
 * once, when the solver is created; each set-up then runs that list, and each
 * solve two sparse triangular substitutions.  There is no pivoting: M is
 * I - gamma*J, whose diagonal dominates for the steps CVODE takes; a pivot
 * that is small against its row falls back to a dense LU with partial
 * pivoting for that set-up (SUNDIALS' own), so the result is never less
 * robust than the dense solver's.
 *
 * For a platform with individual-roller wheels the Jacobian is an arrow: every
 * roller's states couple to the body's twelve and to each other's only through
 * them; eliminated first, the rollers cost a few hundred operations each, and
 * the factorisation of the 4 x 6 roller forklift (88 states) takes about a
 * tenth of the dense one. */
#ifndef OW_SPARSE_H
#define OW_SPARSE_H

#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_types.h>

typedef struct ow_sparse_plan ow_sparse_plan;

/* The elimination plan for the n x n pattern (CSC: colptr[n+1], rowind[nnz],
 * the diagonal included); NULL when out of memory. */
ow_sparse_plan* ow_sparse_analyse(sunindextype n, const sunindextype* colptr, const sunindextype* rowind);
/* Multiply-adds of one factorisation with the plan (to choose between the sparse and the dense solver). */
double ow_sparse_flops(const ow_sparse_plan* plan);
void ow_sparse_plan_free(ow_sparse_plan* plan);

/* A SUNLinearSolver (direct, matrix-based) that factors SUNSparseMatrix CSC
 * matrices of the analysed pattern; it takes over the plan. */
SUNLinearSolver ow_sparse_solver(SUNContext ctx, ow_sparse_plan* plan);
/* How many set-ups fell back to the dense LU (small pivot). */
long ow_sparse_dense_fallbacks(SUNLinearSolver solver);

#endif
