/* Vector and sparse-matrix kernels for CVODE, compiled with the runtime (see ow_kernels.h). */
#include "ow_kernels.h"

#include <math.h>
#include <string.h>

#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

/* ------------------------------------------------------------- vectors */

#define LEN(v) NV_LENGTH_S(v)
#define DATA(v) NV_DATA_S(v)

static void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
    sunindextype n = LEN(x);
    const realtype* xd = DATA(x);
    const realtype* yd = DATA(y);
    realtype* zd = DATA(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = a * xd[i] + b * yd[i];
}

static void constant(realtype c, N_Vector z) {
    sunindextype n = LEN(z);
    realtype* zd = DATA(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = c;
}

static void product(N_Vector x, N_Vector y, N_Vector z) {
    sunindextype n = LEN(x);
    const realtype* xd = DATA(x);
    const realtype* yd = DATA(y);
    realtype* zd = DATA(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = xd[i] * yd[i];
}

static void quotient(N_Vector x, N_Vector y, N_Vector z) {
    sunindextype n = LEN(x);
    const realtype* xd = DATA(x);
    const realtype* yd = DATA(y);
    realtype* zd = DATA(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = xd[i] / yd[i];
}

static void scale(realtype c, N_Vector x, N_Vector z) {
    sunindextype n = LEN(x);
    const realtype* xd = DATA(x);
    realtype* zd = DATA(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = c * xd[i];
}

static void absolute(N_Vector x, N_Vector z) {
    sunindextype n = LEN(x);
    const realtype* xd = DATA(x);
    realtype* zd = DATA(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = fabs(xd[i]);
}

static void inverse(N_Vector x, N_Vector z) {
    sunindextype n = LEN(x);
    const realtype* xd = DATA(x);
    realtype* zd = DATA(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = 1.0 / xd[i];
}

static void add_constant(N_Vector x, realtype b, N_Vector z) {
    sunindextype n = LEN(x);
    const realtype* xd = DATA(x);
    realtype* zd = DATA(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = xd[i] + b;
}

static realtype dot(N_Vector x, N_Vector y) {
    sunindextype n = LEN(x);
    const realtype* xd = DATA(x);
    const realtype* yd = DATA(y);
    realtype s = 0.0;
    for (sunindextype i = 0; i < n; i++) s += xd[i] * yd[i];
    return s;
}

static realtype max_norm(N_Vector x) {
    sunindextype n = LEN(x);
    const realtype* xd = DATA(x);
    realtype m = 0.0;
    for (sunindextype i = 0; i < n; i++)
        if (fabs(xd[i]) > m) m = fabs(xd[i]);
    return m;
}

static realtype weighted_square_sum(N_Vector x, N_Vector w) {
    sunindextype n = LEN(x);
    const realtype* xd = DATA(x);
    const realtype* wd = DATA(w);
    realtype s = 0.0;
    for (sunindextype i = 0; i < n; i++) {
        realtype p = xd[i] * wd[i];
        s += p * p;
    }
    return s;
}

static realtype wrms_norm(N_Vector x, N_Vector w) { return sqrt(weighted_square_sum(x, w) / (realtype)LEN(x)); }

static realtype minimum(N_Vector x) {
    sunindextype n = LEN(x);
    const realtype* xd = DATA(x);
    realtype m = xd[0];
    for (sunindextype i = 1; i < n; i++)
        if (xd[i] < m) m = xd[i];
    return m;
}

static void compare(realtype c, N_Vector x, N_Vector z) {
    sunindextype n = LEN(x);
    const realtype* xd = DATA(x);
    realtype* zd = DATA(z);
    for (sunindextype i = 0; i < n; i++) zd[i] = fabs(xd[i]) >= c ? 1.0 : 0.0;
}

static booleantype inverse_test(N_Vector x, N_Vector z) {
    sunindextype n = LEN(x);
    const realtype* xd = DATA(x);
    realtype* zd = DATA(z);
    booleantype ok = SUNTRUE;
    for (sunindextype i = 0; i < n; i++) {
        if (xd[i] == 0.0) ok = SUNFALSE;
        else zd[i] = 1.0 / xd[i];
    }
    return ok;
}

/* z = sum_j c[j]*X[j]; z may be X[0]. */
static int linear_combination(int nv, realtype* c, N_Vector* X, N_Vector z) {
    sunindextype n = LEN(z);
    realtype* zd = DATA(z);
    if (nv == 1) {
        scale(c[0], X[0], z);
        return 0;
    }
    if (nv == 2) {
        linear_sum(c[0], X[0], c[1], X[1], z);
        return 0;
    }
    for (sunindextype i = 0; i < n; i++) {
        realtype s = c[0] * DATA(X[0])[i];
        for (int j = 1; j < nv; j++) s += c[j] * DATA(X[j])[i];
        zd[i] = s;
    }
    return 0;
}

/* Z[j] = a[j]*x + Y[j]; Z[j] may be Y[j]. */
static int scale_add_multi(int nv, realtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
    sunindextype n = LEN(x);
    const realtype* xd = DATA(x);
    for (int j = 0; j < nv; j++) {
        const realtype* yd = DATA(Y[j]);
        realtype* zd = DATA(Z[j]);
        realtype aj = a[j];
        for (sunindextype i = 0; i < n; i++) zd[i] = aj * xd[i] + yd[i];
    }
    return 0;
}

static int dot_multi(int nv, N_Vector x, N_Vector* Y, realtype* d) {
    for (int j = 0; j < nv; j++) d[j] = dot(x, Y[j]);
    return 0;
}

void ow_use_vector_kernels(N_Vector v) {
    N_Vector_Ops ops = v->ops;
    ops->nvlinearsum = linear_sum;
    ops->nvconst = constant;
    ops->nvprod = product;
    ops->nvdiv = quotient;
    ops->nvscale = scale;
    ops->nvabs = absolute;
    ops->nvinv = inverse;
    ops->nvaddconst = add_constant;
    ops->nvdotprod = dot;
    ops->nvmaxnorm = max_norm;
    ops->nvwrmsnorm = wrms_norm;
    ops->nvmin = minimum;
    ops->nvcompare = compare;
    ops->nvinvtest = inverse_test;
    ops->nvlinearcombination = linear_combination;
    ops->nvscaleaddmulti = scale_add_multi;
    ops->nvdotprodmulti = dot_multi;
    ops->nvdotprodlocal = dot;
    ops->nvmaxnormlocal = max_norm;
    ops->nvminlocal = minimum;
    ops->nvinvtestlocal = inverse_test;
    ops->nvwsqrsumlocal = weighted_square_sum;
}

/* ------------------------------------------------ sparse (CSC) matrices */

/* SUNDIALS' own versions, for the cases these kernels do not cover. */
static SUNMatrix (*sparse_clone)(SUNMatrix);
static int (*sparse_copy)(SUNMatrix, SUNMatrix);
static int (*sparse_scale_add_identity)(realtype, SUNMatrix);

static int matrix_zero(SUNMatrix A) {
    SUNMatrixContent_Sparse a = SM_CONTENT_S(A);
    memset(a->data, 0, sizeof(realtype) * (size_t)a->NNZ);
    memset(a->indexvals, 0, sizeof(sunindextype) * (size_t)a->NNZ);
    memset(a->indexptrs, 0, sizeof(sunindextype) * (size_t)(a->NP + 1));
    return 0;
}

/* B = A, where B has room for A's entries (as every matrix of one CVODE run has). */
static int matrix_copy(SUNMatrix A, SUNMatrix B) {
    SUNMatrixContent_Sparse a = SM_CONTENT_S(A), b = SM_CONTENT_S(B);
    sunindextype nz = a->indexptrs[a->NP];
    if (a->sparsetype != b->sparsetype || a->NP != b->NP || b->NNZ < nz) return sparse_copy(A, B);
    memcpy(b->indexptrs, a->indexptrs, sizeof(sunindextype) * (size_t)(a->NP + 1));
    memcpy(b->indexvals, a->indexvals, sizeof(sunindextype) * (size_t)nz);
    memcpy(b->data, a->data, sizeof(realtype) * (size_t)nz);
    return 0;
}

/* A = c*A + I, where every diagonal entry is in A's pattern (else SUNDIALS' version, which adds them). */
static int matrix_scale_add_identity(realtype c, SUNMatrix A) {
    SUNMatrixContent_Sparse a = SM_CONTENT_S(A);
    if (a->sparsetype != CSC_MAT || a->M != a->N) return sparse_scale_add_identity(c, A);
    sunindextype n = a->NP;
    const sunindextype* colptr = a->indexptrs;
    const sunindextype* row = a->indexvals;
    for (sunindextype j = 0; j < n; j++) {
        int diagonal = 0;
        for (sunindextype k = colptr[j]; k < colptr[j + 1]; k++)
            if (row[k] == j) { diagonal = 1; break; }
        if (!diagonal) return sparse_scale_add_identity(c, A);
    }
    realtype* data = a->data;
    sunindextype nz = colptr[n];
    for (sunindextype k = 0; k < nz; k++) data[k] *= c;
    for (sunindextype j = 0; j < n; j++)
        for (sunindextype k = colptr[j]; k < colptr[j + 1]; k++)
            if (row[k] == j) { data[k] += 1.0; break; }
    return 0;
}

/* SUNDIALS' clone of a sparse matrix makes a new ops table (CVODE keeps a clone of the Jacobian). */
static SUNMatrix matrix_clone(SUNMatrix A) {
    SUNMatrix B = sparse_clone(A);
    if (B) ow_use_sparse_kernels(B);
    return B;
}

void ow_use_sparse_kernels(SUNMatrix A) {
    if (A->ops->clone == matrix_clone) return;
    sparse_clone = A->ops->clone;
    sparse_copy = A->ops->copy;
    sparse_scale_add_identity = A->ops->scaleaddi;
    A->ops->clone = matrix_clone;
    A->ops->zero = matrix_zero;
    A->ops->copy = matrix_copy;
    A->ops->scaleaddi = matrix_scale_add_identity;
}

/* ------------------------------------------- dense matrices and their LU */

/* SUNDIALS' dense LU (SUNDlsMat_denseGETRF/GETRS: column-major, partial
 * pivoting), the same operations in the same order, compiled here. */
static sunindextype dense_getrf(realtype** a, sunindextype n, sunindextype* p) {
    for (sunindextype k = 0; k < n; k++) {
        realtype* col_k = a[k];
        sunindextype l = k;
        for (sunindextype i = k + 1; i < n; i++)
            if (fabs(col_k[i]) > fabs(col_k[l])) l = i;
        p[k] = l;
        if (col_k[l] == 0.0) return k + 1;
        if (l != k) {
            for (sunindextype i = 0; i < n; i++) {
                realtype tmp = a[i][l];
                a[i][l] = a[i][k];
                a[i][k] = tmp;
            }
        }
        realtype mult = 1.0 / col_k[k];
        for (sunindextype i = k + 1; i < n; i++) col_k[i] *= mult;
        for (sunindextype j = k + 1; j < n; j++) {
            realtype* col_j = a[j];
            realtype a_kj = col_j[k];
            if (a_kj != 0.0)
                for (sunindextype i = k + 1; i < n; i++) col_j[i] -= a_kj * col_k[i];
        }
    }
    return 0;
}

static void dense_getrs(realtype** a, sunindextype n, const sunindextype* p, realtype* b) {
    for (sunindextype k = 0; k < n; k++) {
        sunindextype pk = p[k];
        if (pk != k) {
            realtype tmp = b[k];
            b[k] = b[pk];
            b[pk] = tmp;
        }
    }
    for (sunindextype k = 0; k < n - 1; k++) {
        const realtype* col_k = a[k];
        realtype bk = b[k];
        for (sunindextype i = k + 1; i < n; i++) b[i] -= col_k[i] * bk;
    }
    for (sunindextype k = n - 1; k > 0; k--) {
        const realtype* col_k = a[k];
        b[k] /= col_k[k];
        realtype bk = b[k];
        for (sunindextype i = 0; i < k; i++) b[i] -= col_k[i] * bk;
    }
    b[0] /= a[0][0];
}

/* The dense solver's setup and solve (SUNLinSolSetup_Dense, SUNLinSolSolve_Dense) on these kernels. */
static int dense_setup(SUNLinearSolver S, SUNMatrix A) {
    SUNLinearSolverContent_Dense c = (SUNLinearSolverContent_Dense)S->content;
    if (SM_ROWS_D(A) != SM_COLUMNS_D(A) || SM_ROWS_D(A) != c->N) {
        c->last_flag = SUNLS_ILL_INPUT;
        return SUNLS_ILL_INPUT;
    }
    c->last_flag = dense_getrf(SM_COLS_D(A), c->N, c->pivots);
    return c->last_flag > 0 ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

static int dense_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype tol) {
    (void)tol;
    SUNLinearSolverContent_Dense c = (SUNLinearSolverContent_Dense)S->content;
    if (x != b) memcpy(NV_DATA_S(x), NV_DATA_S(b), sizeof(realtype) * (size_t)c->N);
    dense_getrs(SM_COLS_D(A), c->N, c->pivots, NV_DATA_S(x));
    c->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

static SUNMatrix (*dense_clone)(SUNMatrix);

static int dense_copy(SUNMatrix A, SUNMatrix B) {
    if (SM_ROWS_D(A) != SM_ROWS_D(B) || SM_COLUMNS_D(A) != SM_COLUMNS_D(B)) return SUNMAT_ILL_INPUT;
    memcpy(SM_DATA_D(B), SM_DATA_D(A), sizeof(realtype) * (size_t)SM_LDATA_D(A));
    return SUNMAT_SUCCESS;
}

static int dense_scale_add_identity(realtype c, SUNMatrix A) {
    realtype* data = SM_DATA_D(A);
    sunindextype n = SM_LDATA_D(A), rows = SM_ROWS_D(A), cols = SM_COLUMNS_D(A);
    for (sunindextype k = 0; k < n; k++) data[k] *= c;
    for (sunindextype j = 0; j < cols && j < rows; j++) data[j * rows + j] += 1.0;
    return SUNMAT_SUCCESS;
}

static int dense_zero(SUNMatrix A) {
    memset(SM_DATA_D(A), 0, sizeof(realtype) * (size_t)SM_LDATA_D(A));
    return SUNMAT_SUCCESS;
}

static SUNMatrix dense_matrix_clone(SUNMatrix A) {
    SUNMatrix B = dense_clone(A);
    if (B) {
        B->ops->clone = dense_matrix_clone;
        B->ops->copy = dense_copy;
        B->ops->scaleaddi = dense_scale_add_identity;
        B->ops->zero = dense_zero;
    }
    return B;
}

void ow_use_dense_kernels(SUNLinearSolver S, SUNMatrix A) {
    S->ops->setup = dense_setup;
    S->ops->solve = dense_solve;
    if (A->ops->clone != dense_matrix_clone) dense_clone = A->ops->clone;
    A->ops->clone = dense_matrix_clone;
    A->ops->copy = dense_copy;
    A->ops->scaleaddi = dense_scale_add_identity;
    A->ops->zero = dense_zero;
}
