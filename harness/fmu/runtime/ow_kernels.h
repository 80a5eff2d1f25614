/* CVODE's vector and sparse-matrix kernels, compiled with the runtime.
 *
 * Debian's libsundials_cvode.a (6.4.1) is built without optimisation: its
 * disassembly keeps every local variable on the stack (gcc -O0), and for
 * the platforms' 20 to 90 states its serial vector operations, called a few
 * dozen times per step, took about a third of a run.  SUNDIALS lets a
 * program supply the operations of a vector or matrix through their ops
 * tables (the documented way to add an N_Vector or SUNMatrix of one's own);
 * these functions replace the serial vector's and the sparse matrix's hot
 * operations, same definitions (SUNDIALS' user guide), with loops that gcc
 * optimises, and add the fused operations (linear combination, scale-add-
 * multi) that CVODE otherwise runs as loops of single ones.  The content
 * stays SUNDIALS' serial vector and CSC matrix, so everything else (NV_DATA_S,
 * clones, which copy the ops table) works unchanged. */
#ifndef OW_KERNELS_H
#define OW_KERNELS_H

#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

/* Before CVodeInit / CVodeSVtolerances: the vectors CVODE clones inherit the table. */
void ow_use_vector_kernels(N_Vector v);
/* Zero, copy and A = c*A + I of a SUNSparseMatrix (CSC), and of its clones. */
void ow_use_sparse_kernels(SUNMatrix A);

#endif
