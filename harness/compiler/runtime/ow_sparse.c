/* Sparse LU without pivoting in a minimum-degree order, with a dense fallback (see ow_sparse.h). */
#include "ow_sparse.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <sundials/sundials_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

/* A pivot smaller than this, relative to the largest entry of its row of M,
 * sends the set-up to the dense LU with partial pivoting. */
#define OW_PIVOT_RATIO 1e-8

struct ow_sparse_plan {
    sunindextype n, nnz;
    sunindextype* colptr;    /* the pattern of M (CSC), to check each matrix against */
    sunindextype* rowind;
    int* perm;               /* perm[k]: the unknown eliminated k-th */
    int* entry_pos;          /* CSC entry -> position of its value in lu */
    int* entry_row;          /* CSC entry -> its permuted row (for the pivot check) */
    int n_lu;                /* entries of the filled pattern */
    int* diag;               /* diag[k]: position of u_kk */
    int* l_start;            /* L(k) = entries l_start[k] .. l_start[k+1]-1 of l_pos/l_row */
    int* l_pos;
    int* l_row;
    int* u_start;            /* U(k) likewise, of u_pos/u_col */
    int* u_pos;
    int* u_col;
    long n_upd;
    int* upd;                /* per k, per i in L(k), per j in U(k): the position of a_ij */
};

typedef struct {
    ow_sparse_plan* plan;
    double* lu;              /* values of the filled pattern, permuted */
    double* rowmax;          /* largest |m_kj| of each permuted row of M */
    double* y;               /* permuted right-hand side */
    realtype** dense;        /* fallback: column-major copy of M and its pivots */
    sunindextype* pivots;
    int use_dense;
    long fallbacks;
    sunindextype last_flag;
} ow_sparse_content;

void ow_sparse_plan_free(ow_sparse_plan* p) {
    if (!p) return;
    free(p->colptr); free(p->rowind); free(p->perm); free(p->entry_pos); free(p->entry_row); free(p->diag);
    free(p->l_start); free(p->l_pos); free(p->l_row); free(p->u_start); free(p->u_pos); free(p->u_col);
    free(p->upd);
    free(p);
}

double ow_sparse_flops(const ow_sparse_plan* p) { return p ? (double)p->n_upd : 0.0; }

ow_sparse_plan* ow_sparse_analyse(sunindextype n, const sunindextype* colptr, const sunindextype* rowind) {
    sunindextype nnz = colptr[n];
    ow_sparse_plan* p = calloc(1, sizeof *p);
    unsigned char* adj = calloc((size_t)n * (size_t)n, 1);  /* symmetric pattern, filled as we eliminate */
    int* degree = calloc((size_t)n, sizeof(int));
    unsigned char* done = calloc((size_t)n, 1);
    int* iperm = calloc((size_t)n, sizeof(int));
    int* nb = calloc((size_t)n, sizeof(int));
    int* pos = NULL;
    if (!p || !adj || !degree || !done || !iperm || !nb) goto fail;
    p->n = n;
    p->nnz = nnz;
    p->colptr = malloc(sizeof(sunindextype) * (size_t)(n + 1));
    p->rowind = malloc(sizeof(sunindextype) * (size_t)(nnz ? nnz : 1));
    p->perm = malloc(sizeof(int) * (size_t)n);
    if (!p->colptr || !p->rowind || !p->perm) goto fail;
    memcpy(p->colptr, colptr, sizeof(sunindextype) * (size_t)(n + 1));
    memcpy(p->rowind, rowind, sizeof(sunindextype) * (size_t)nnz);
    for (sunindextype c = 0; c < n; c++)
        for (sunindextype k = colptr[c]; k < colptr[c + 1]; k++) {
            sunindextype r = rowind[k];
            if (r != c && !adj[r * n + c]) {
                adj[r * n + c] = adj[c * n + r] = 1;
                degree[r]++;
                degree[c]++;
            }
        }
    /* Minimum degree (ties: the lower index), eliminating on the graph itself. */
    for (sunindextype s = 0; s < n; s++) {
        int v = -1;
        for (int i = 0; i < n; i++)
            if (!done[i] && (v < 0 || degree[i] < degree[v])) v = i;
        p->perm[s] = v;
        iperm[v] = (int)s;
        done[v] = 1;
        int m = 0;
        for (int u = 0; u < n; u++)
            if (!done[u] && adj[(size_t)v * n + u]) nb[m++] = u;
        for (int a = 0; a < m; a++) {
            degree[nb[a]]--;
            for (int b = a + 1; b < m; b++) {
                size_t ab = (size_t)nb[a] * n + nb[b];
                if (!adj[ab]) {
                    adj[ab] = adj[(size_t)nb[b] * n + nb[a]] = 1;
                    degree[nb[a]]++;
                    degree[nb[b]]++;
                }
            }
        }
    }
    /* Positions of the filled pattern's entries, in the permuted numbering. */
    pos = malloc(sizeof(int) * (size_t)n * (size_t)n);
    if (!pos) goto fail;
    int count = 0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            pos[(size_t)i * n + j] = (i == j || adj[(size_t)p->perm[i] * n + p->perm[j]]) ? count++ : -1;
    p->n_lu = count;
    p->diag = malloc(sizeof(int) * (size_t)n);
    p->l_start = malloc(sizeof(int) * (size_t)(n + 1));
    p->u_start = malloc(sizeof(int) * (size_t)(n + 1));
    p->l_pos = malloc(sizeof(int) * (size_t)(count + 1));
    p->l_row = malloc(sizeof(int) * (size_t)(count + 1));
    p->u_pos = malloc(sizeof(int) * (size_t)(count + 1));
    p->u_col = malloc(sizeof(int) * (size_t)(count + 1));
    p->entry_pos = malloc(sizeof(int) * (size_t)(nnz ? nnz : 1));
    p->entry_row = malloc(sizeof(int) * (size_t)(nnz ? nnz : 1));
    if (!p->diag || !p->l_start || !p->u_start || !p->l_pos || !p->l_row || !p->u_pos || !p->u_col ||
        !p->entry_pos || !p->entry_row)
        goto fail;
    int nl = 0, nu = 0;
    long nupd = 0;
    for (int k = 0; k < n; k++) {
        p->diag[k] = pos[(size_t)k * n + k];
        p->l_start[k] = nl;
        p->u_start[k] = nu;
        for (int i = k + 1; i < n; i++)
            if (pos[(size_t)i * n + k] >= 0) { p->l_pos[nl] = pos[(size_t)i * n + k]; p->l_row[nl++] = i; }
        for (int j = k + 1; j < n; j++)
            if (pos[(size_t)k * n + j] >= 0) { p->u_pos[nu] = pos[(size_t)k * n + j]; p->u_col[nu++] = j; }
        nupd += (long)(nl - p->l_start[k]) * (long)(nu - p->u_start[k]);
    }
    p->l_start[n] = nl;
    p->u_start[n] = nu;
    p->n_upd = nupd;
    p->upd = malloc(sizeof(int) * (size_t)(nupd ? nupd : 1));
    if (!p->upd) goto fail;
    long q = 0;
    for (int k = 0; k < n; k++)
        for (int a = p->l_start[k]; a < p->l_start[k + 1]; a++)
            for (int b = p->u_start[k]; b < p->u_start[k + 1]; b++)
                p->upd[q++] = pos[(size_t)p->l_row[a] * n + p->u_col[b]];
    for (sunindextype c = 0; c < n; c++)
        for (sunindextype k = colptr[c]; k < colptr[c + 1]; k++) {
            int r = iperm[rowind[k]];
            p->entry_pos[k] = pos[(size_t)r * n + iperm[c]];
            p->entry_row[k] = r;
        }
    free(pos); free(adj); free(degree); free(done); free(iperm); free(nb);
    return p;
fail:
    free(pos); free(adj); free(degree); free(done); free(iperm); free(nb);
    ow_sparse_plan_free(p);
    return NULL;
}

/* ---------------------------------------------------------- the solver */

#define CONTENT(S) ((ow_sparse_content*)(S)->content)

static SUNLinearSolver_Type ls_type(SUNLinearSolver S) { (void)S; return SUNLINEARSOLVER_DIRECT; }
static SUNLinearSolver_ID ls_id(SUNLinearSolver S) { (void)S; return SUNLINEARSOLVER_CUSTOM; }
static int ls_initialize(SUNLinearSolver S) { CONTENT(S)->last_flag = SUNLS_SUCCESS; return SUNLS_SUCCESS; }
static sunindextype ls_last_flag(SUNLinearSolver S) { return CONTENT(S)->last_flag; }

static int same_pattern(const ow_sparse_plan* p, SUNMatrix A) {
    if (SUNSparseMatrix_SparseType(A) != CSC_MAT || SM_COLUMNS_S(A) != p->n || SM_ROWS_S(A) != p->n) return 0;
    const sunindextype* cp = SM_INDEXPTRS_S(A);
    if (memcmp(cp, p->colptr, sizeof(sunindextype) * (size_t)(p->n + 1)) != 0) return 0;
    return memcmp(SM_INDEXVALS_S(A), p->rowind, sizeof(sunindextype) * (size_t)p->nnz) == 0;
}

static int dense_setup(ow_sparse_content* c, SUNMatrix A) {
    ow_sparse_plan* p = c->plan;
    if (!c->dense) {
        c->dense = SUNDlsMat_newDenseMat(p->n, p->n);
        c->pivots = malloc(sizeof(sunindextype) * (size_t)p->n);
        if (!c->dense || !c->pivots) return SUNLS_MEM_FAIL;
    }
    for (sunindextype j = 0; j < p->n; j++) memset(c->dense[j], 0, sizeof(realtype) * (size_t)p->n);
    const realtype* data = SM_DATA_S(A);
    for (sunindextype j = 0; j < p->n; j++)
        for (sunindextype k = p->colptr[j]; k < p->colptr[j + 1]; k++) c->dense[j][p->rowind[k]] = data[k];
    c->fallbacks++;
    c->use_dense = 1;
    sunindextype flag = SUNDlsMat_denseGETRF(c->dense, p->n, p->n, c->pivots);
    c->last_flag = flag;
    return flag ? SUNLS_LUFACT_FAIL : SUNLS_SUCCESS;
}

static int ls_setup(SUNLinearSolver S, SUNMatrix A) {
    ow_sparse_content* c = CONTENT(S);
    ow_sparse_plan* p = c->plan;
    if (!same_pattern(p, A)) {
        c->last_flag = SUNLS_ILL_INPUT;
        return SUNLS_ILL_INPUT;
    }
    double* lu = c->lu;
    memset(lu, 0, sizeof(double) * (size_t)p->n_lu);
    for (sunindextype k = 0; k < p->n; k++) c->rowmax[k] = 0.0;
    const realtype* data = SM_DATA_S(A);
    for (sunindextype k = 0; k < p->nnz; k++) {
        lu[p->entry_pos[k]] = data[k];
        double a = fabs(data[k]);
        if (a > c->rowmax[p->entry_row[k]]) c->rowmax[p->entry_row[k]] = a;
    }
    const int* upd = p->upd;
    for (sunindextype k = 0; k < p->n; k++) {
        double pivot = lu[p->diag[k]];
        if (!(fabs(pivot) > OW_PIVOT_RATIO * c->rowmax[k])) return dense_setup(c, A);
        double inv = 1.0 / pivot;
        int l0 = p->l_start[k], l1 = p->l_start[k + 1], u0 = p->u_start[k], u1 = p->u_start[k + 1];
        for (int a = l0; a < l1; a++) lu[p->l_pos[a]] *= inv;
        for (int a = l0; a < l1; a++) {
            double lik = lu[p->l_pos[a]];
            if (lik == 0.0) { upd += u1 - u0; continue; }
            for (int b = u0; b < u1; b++) lu[*upd++] -= lik * lu[p->u_pos[b]];
        }
    }
    c->use_dense = 0;
    c->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

static int ls_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype tol) {
    (void)A; (void)tol;
    ow_sparse_content* c = CONTENT(S);
    ow_sparse_plan* p = c->plan;
    realtype* xd = N_VGetArrayPointer(x);
    const realtype* bd = N_VGetArrayPointer(b);
    if (!xd || !bd) { c->last_flag = SUNLS_MEM_NULL; return SUNLS_MEM_NULL; }
    if (c->use_dense) {
        if (xd != bd) memcpy(xd, bd, sizeof(realtype) * (size_t)p->n);
        SUNDlsMat_denseGETRS(c->dense, p->n, c->pivots, xd);
        c->last_flag = SUNLS_SUCCESS;
        return SUNLS_SUCCESS;
    }
    double* y = c->y;
    const double* lu = c->lu;
    sunindextype n = p->n;
    for (sunindextype k = 0; k < n; k++) y[k] = bd[p->perm[k]];
    for (sunindextype k = 0; k < n; k++) {
        double yk = y[k];
        if (yk != 0.0)
            for (int a = p->l_start[k]; a < p->l_start[k + 1]; a++) y[p->l_row[a]] -= lu[p->l_pos[a]] * yk;
    }
    for (sunindextype k = n - 1; k >= 0; k--) {
        double s = y[k];
        for (int b = p->u_start[k]; b < p->u_start[k + 1]; b++) s -= lu[p->u_pos[b]] * y[p->u_col[b]];
        y[k] = s / lu[p->diag[k]];
    }
    for (sunindextype k = 0; k < n; k++) xd[p->perm[k]] = y[k];
    c->last_flag = SUNLS_SUCCESS;
    return SUNLS_SUCCESS;
}

static int ls_space(SUNLinearSolver S, long int* lenrw, long int* leniw) {
    ow_sparse_plan* p = CONTENT(S)->plan;
    *lenrw = (long)p->n_lu + 2 * (long)p->n;
    *leniw = p->n_upd + 4L * p->n_lu + 2L * p->nnz;
    return SUNLS_SUCCESS;
}

static int ls_free(SUNLinearSolver S) {
    if (!S) return SUNLS_SUCCESS;
    ow_sparse_content* c = CONTENT(S);
    if (c) {
        ow_sparse_plan_free(c->plan);
        free(c->lu);
        free(c->rowmax);
        free(c->y);
        if (c->dense) SUNDlsMat_destroyMat(c->dense);
        free(c->pivots);
        free(c);
    }
    S->content = NULL;
    SUNLinSolFreeEmpty(S);
    return SUNLS_SUCCESS;
}

SUNLinearSolver ow_sparse_solver(SUNContext ctx, ow_sparse_plan* plan) {
    if (!plan) return NULL;
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    ow_sparse_content* c = calloc(1, sizeof *c);
    if (!S || !c) {
        free(c);
        if (S) SUNLinSolFreeEmpty(S);
        ow_sparse_plan_free(plan);
        return NULL;
    }
    c->plan = plan;
    c->lu = calloc((size_t)plan->n_lu, sizeof(double));
    c->rowmax = calloc((size_t)plan->n, sizeof(double));
    c->y = calloc((size_t)plan->n, sizeof(double));
    S->content = c;
    S->ops->gettype = ls_type;
    S->ops->getid = ls_id;
    S->ops->initialize = ls_initialize;
    S->ops->setup = ls_setup;
    S->ops->solve = ls_solve;
    S->ops->lastflag = ls_last_flag;
    S->ops->space = ls_space;
    S->ops->free = ls_free;
    if (!c->lu || !c->rowmax || !c->y) {
        ls_free(S);
        return NULL;
    }
    return S;
}

long ow_sparse_dense_fallbacks(SUNLinearSolver S) { return S && S->content ? CONTENT(S)->fallbacks : 0; }
