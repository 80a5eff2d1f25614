/* CVODE's vector, matrix and dense-LU kernels, compiled with the runtime.
 *
 * Debian's libsundials_cvode.a (6.4.1) is built without optimisation: its
 * disassembly keeps every local variable on the stack (gcc -O0), and for
 * the platforms' 20 to 90 states its serial vector operations, called a few
 * dozen times per step, took about a third of a run, and its dense LU
 * back-substitution a quarter of a single-roller platform's.  SUNDIALS lets
 * a program supply the operations of a vector, matrix or linear solver
 * through their ops tables (the documented way to add one's own); these
 * functions replace the hot operations of the serial vector, the sparse and
 * dense matrices and the dense LU solver with the same definitions (SUNDIALS'
 * user guide; the LU in the same order of operations) in loops that gcc
 * optimises, and add the fused vector operations (linear combination,
 * scale-add-multi) that CVODE otherwise runs as loops of single ones.  The
 * content stays SUNDIALS' (serial vector, CSC and dense matrix, dense
 * solver), so everything else (NV_DATA_S, clones, which copy the ops
 * table) works unchanged. */
#ifndef OW_KERNELS_H
#define OW_KERNELS_H

#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

/* Before CVodeInit / CVodeSVtolerances: the vectors CVODE clones inherit the table. */
void ow_use_vector_kernels(N_Vector v);
/* Zero, copy and A = c*A + I of a SUNSparseMatrix (CSC), and of its clones. */
void ow_use_sparse_kernels(SUNMatrix A);
/* The dense LU factorisation and solve of a SUNLinSol_Dense, and copy, zero and
 * A = c*A + I of its SUNDenseMatrix and of the matrix's clones. */
void ow_use_dense_kernels(SUNLinearSolver S, SUNMatrix A);

#endif
