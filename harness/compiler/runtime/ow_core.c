/* FMU runtime core: values, evaluation cache, event iteration, CVODE.
 *
 * Why our own runtime instead of CasADi's FMU sources: CasADi 3.8 writes
 * FMI 3.0 Model Exchange only, evaluates every variable of the model for each
 * right-hand side, and offers no solver.  Here the solver's callbacks evaluate
 * only what they need (derivatives and event indicators together, the
 * Jacobian in one call, parametric subexpressions once), and the same code
 * serves FMI 2.0 and 3.0, Model Exchange and Co-Simulation.
 */
#define _POSIX_C_SOURCE 200809L
#include "ow_core.h"

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "ow_kernels.h"
#include "ow_sparse.h"

#define M OW_MODEL
/* Event iteration: more passes than this means the discrete values chatter. */
#define OW_MAX_EVENT_ITERATIONS 100
#define OW_MAX_SOLVER_STEPS 100000
/* Below this many states the dense LU is as fast as any. */
#define OW_SPARSE_MIN_STATES 24

static double now_seconds(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* ------------------------------------------------------------------ logging */

void ow_logf(ow_instance* inst, ow_status status, const char* category, const char* fmt, ...) {
    char text[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    if (inst->log) inst->log(inst, status, category, text);
}

ow_status ow_fail(ow_instance* inst, const char* fmt, ...) {
    char text[2048];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    inst->mode = OW_FAILED;
    if (inst->log) inst->log(inst, OW_ERROR, "logStatusError", text);
    return OW_ERROR;
}

/* ---------------------------------------------------------- instantiation */

static void work_size(int (*work)(ow_int*, ow_int*, ow_int*, ow_int*), ow_int* a, ow_int* r, ow_int* i, ow_int* w) {
    ow_int sa = 0, sr = 0, si = 0, sw = 0;
    work(&sa, &sr, &si, &sw);
    if (sa > *a) *a = sa;
    if (sr > *r) *r = sr;
    if (si > *i) *i = si;
    if (sw > *w) *w = sw;
}

/* CasADi's compressed pattern is {nrow, ncol, colind[ncol+1], row[nnz]}, except that a
 * dense matrix is stored as {nrow, ncol, 1} (colind[0] is 0 for every other pattern). */
static int jac_is_dense(void) { return ow_jac_sparsity_out(0)[2] == 1; }

static int jac_nnz(void) {
    const ow_int* sp = ow_jac_sparsity_out(0);
    return jac_is_dense() ? (int)(sp[0] * sp[1]) : (int)sp[2 + sp[1]];
}

static double* zeros(size_t n) { return calloc(n ? n : 1, sizeof(double)); }

static void defaults(ow_instance* inst) {
    memcpy(inst->v, M.start, sizeof(double) * (size_t)M.n_real);
    memset(inst->set_by_user, 0, (size_t)M.n_real);
    memset(inst->warned, 0, (size_t)(M.n_assertions ? M.n_assertions : 1));
    memset(inst->stats, 0, sizeof inst->stats);
    memset(inst->seconds, 0, sizeof inst->seconds);
    memset(inst->step_limits, 0, sizeof(long long) * (size_t)(M.n_states ? M.n_states : 1));
    inst->t = M.start_time;
    inst->start_time = M.start_time;
    inst->stop_time = M.stop_time;
    inst->stop_time_defined = 0;
    inst->tolerance = M.start[M.vr_tolerance];
    inst->cache_valid = 0;
    inst->out_valid = 0;
    inst->next_event_time = INFINITY;
    inst->init_pending = 0;
    inst->terminated = 0;
    inst->end_checked = 0;
    inst->inputs_changed = 0;
    inst->mode = OW_INSTANTIATED;
}

ow_instance* ow_instantiate(const char* name, int co_simulation, ow_log_fn log, void* importer) {
    ow_instance* inst = calloc(1, sizeof *inst);
    if (!inst) return NULL;
    inst->name = strdup(name ? name : "");
    inst->co_simulation = co_simulation;
    inst->log = log;
    inst->importer = importer;
    size_t nx = (size_t)M.n_states;
    inst->v = zeros((size_t)M.n_real);
    inst->set_by_user = calloc((size_t)M.n_real, 1);
    inst->warned = calloc((size_t)(M.n_assertions ? M.n_assertions : 1), 1);
    inst->q = zeros((size_t)M.n_q);
    inst->xdot = zeros(nx);
    inst->z = zeros((size_t)M.n_event_indicators);
    inst->z_sides = calloc((size_t)(M.n_event_indicators ? M.n_event_indicators : 1), 1);
    inst->d_new = zeros((size_t)M.n_discrete);
    inst->x_new = zeros(nx);
    inst->start_buf = zeros(nx + (size_t)M.n_discrete);
    inst->cache_x = zeros(nx);
    inst->jac_nz = zeros((size_t)jac_nnz());
    inst->step_limits = calloc(nx ? nx : 1, sizeof(long long));
    ow_int a = 0, r = 0, i = 0, w = 0;
    work_size(ow_pre_work, &a, &r, &i, &w);
    work_size(ow_ode_work, &a, &r, &i, &w);
    work_size(ow_ind_work, &a, &r, &i, &w);
    work_size(ow_jac_work, &a, &r, &i, &w);
    work_size(ow_out_work, &a, &r, &i, &w);
    work_size(ow_check_work, &a, &r, &i, &w);
    work_size(ow_update_work, &a, &r, &i, &w);
    work_size(ow_start_work, &a, &r, &i, &w);
    inst->arg = calloc((size_t)a + 1, sizeof(double*));
    inst->res = calloc((size_t)r + 1, sizeof(double*));
    inst->iw = calloc((size_t)i + 1, sizeof(ow_int));
    inst->w = zeros((size_t)w);
    if (!inst->name || !inst->v || !inst->set_by_user || !inst->warned || !inst->q || !inst->xdot || !inst->z || !inst->z_sides || !inst->start_buf ||
        !inst->d_new || !inst->x_new || !inst->cache_x || !inst->jac_nz || !inst->arg || !inst->res ||
        !inst->iw || !inst->w || !inst->step_limits) {
        ow_free(inst);
        return NULL;
    }
    defaults(inst);
    return inst;
}

static void free_solver(ow_instance* inst) {
    if (inst->cvode) CVodeFree(&inst->cvode);
    if (inst->linsol) SUNLinSolFree((SUNLinearSolver)inst->linsol);
    if (inst->matrix) SUNMatDestroy((SUNMatrix)inst->matrix);
    if (inst->y) N_VDestroy((N_Vector)inst->y);
    if (inst->abstol) N_VDestroy((N_Vector)inst->abstol);
    if (inst->local_errors) N_VDestroy((N_Vector)inst->local_errors);
    if (inst->error_weights) N_VDestroy((N_Vector)inst->error_weights);
    if (inst->sunctx) {
        SUNContext ctx = (SUNContext)inst->sunctx;
        SUNContext_Free(&ctx);
    }
    inst->cvode = inst->linsol = inst->matrix = inst->y = inst->abstol = inst->sunctx = NULL;
    inst->local_errors = inst->error_weights = NULL;
    free(inst->sparse_pattern);
    free(inst->jac_entry);
    inst->sparse_pattern = NULL;
    inst->jac_entry = NULL;
    inst->sparse = 0;
}

void ow_free(ow_instance* inst) {
    if (!inst) return;
    free_solver(inst);
    free((void*)inst->name);
    free(inst->v);
    free(inst->set_by_user);
    free(inst->warned);
    free(inst->q);
    free(inst->xdot);
    free(inst->z);
    free(inst->z_sides);
    free(inst->start_buf);
    free(inst->d_new);
    free(inst->x_new);
    free(inst->cache_x);
    free(inst->jac_nz);
    free(inst->arg);
    free(inst->res);
    free(inst->iw);
    free(inst->w);
    free(inst->step_limits);
    free(inst);
}

ow_status ow_reset(ow_instance* inst) {
    free_solver(inst);
    defaults(inst);
    return OW_OK;
}

/* -------------------------------------------------------------- evaluation */

static double* states(ow_instance* inst) { return inst->v + M.state_offset; }

/* Without a branch per value (|NaN| <= DBL_MAX is false too), so that the compiler can vectorise it. */
static int finite_all(const double* a, int n) {
    int ok = 1;
    for (int i = 0; i < n; i++) ok &= fabs(a[i]) <= DBL_MAX;
    return ok;
}

static double* discrete(ow_instance* inst) { return inst->v + M.discrete_offset; }

/* q from the parameters and the discrete memory d (v + 1 holds both, in a row). */
static void evaluate_q(ow_instance* inst) {
    inst->arg[0] = inst->v + 1;
    inst->res[0] = inst->q;
    ow_pre(inst->arg, inst->res, inst->iw, inst->w, 0);
    inst->cache_valid = 0;
    inst->out_valid = 0;
}

/* q; before the run starts, also the start values that depend on the
 * parameters (a state the importer set keeps its value). */
static void evaluate_parameters(ow_instance* inst) {
    if (inst->mode == OW_INSTANTIATED || inst->mode == OW_INITIALIZATION) {
        inst->arg[0] = inst->v + 1;
        inst->res[0] = inst->start_buf;
        ow_start(inst->arg, inst->res, inst->iw, inst->w, 0);
        for (int i = 0; i < M.n_states; i++)
            if (!inst->set_by_user[M.state_offset + i]) states(inst)[i] = inst->start_buf[i];
        if (M.n_discrete) memcpy(discrete(inst), inst->start_buf + M.n_states, sizeof(double) * M.n_discrete);
    }
    evaluate_q(inst);
}

/* Derivatives and event indicators at (t, x), shared by the solver's
 * right-hand side and root function when they ask for the same point. */
static int evaluate_ode(ow_instance* inst, double t, const double* x) {
    int nx = M.n_states;
    if (inst->cache_valid && t == inst->cache_t && (nx == 0 || memcmp(x, inst->cache_x, sizeof(double) * nx) == 0))
        return 0;
    double t0 = now_seconds();
    inst->arg[0] = &t;
    inst->arg[1] = x;
    inst->arg[2] = inst->q;
    inst->res[0] = inst->xdot;
    inst->res[1] = inst->z;
    int flag = ow_ode(inst->arg, inst->res, inst->iw, inst->w, 0);
    inst->seconds[OW_CLOCK_RHS] += now_seconds() - t0;
    inst->stats[OW_STAT_RHS]++;
    if (nx) memcpy(inst->cache_x, x, sizeof(double) * nx);
    inst->cache_t = t;
    inst->cache_valid = 1;
    return flag;
}

static void evaluate_outputs(ow_instance* inst) {
    if (inst->out_valid) return;
    inst->arg[0] = &inst->t;
    inst->arg[1] = states(inst);
    inst->arg[2] = inst->q;
    inst->res[0] = inst->v + M.out_offset;
    double t0 = now_seconds();
    ow_out(inst->arg, inst->res, inst->iw, inst->w, 0);
    inst->seconds[OW_CLOCK_OUTPUTS] += now_seconds() - t0;
    inst->stats[OW_STAT_OUTPUTS]++;
    inst->out_valid = 1;
}

/* An assertion message with its {k} placeholders filled in ({{ and }} are literal braces). */
static void format_assertion(ow_instance* inst, const ow_assertion* a, char* out, size_t size) {
    size_t n = 0;
    for (const char* s = a->message; *s && n + 32 < size; s++) {
        if ((s[0] == '{' && s[1] == '{') || (s[0] == '}' && s[1] == '}')) {
            out[n++] = *s++;
        } else if (s[0] == '{') {
            int k = atoi(s + 1);
            const char* close = strchr(s, '}');
            if (close && k >= 0 && k < a->n_arguments) {
                n += (size_t)snprintf(out + n, size - n, "%g", inst->v[a->first_argument_vr + k]);
                s = close;
            } else {
                out[n++] = *s;
            }
        } else {
            out[n++] = *s;
        }
    }
    out[n] = 0;
}

/* NaN or infinity in the states and discrete values (and, with_outputs, in
 * every variable ow_out computes): an error naming the model, the time and
 * the variables, e.g. after sqrt or log of an invalid argument. */
static ow_status check_finite(ow_instance* inst, int with_outputs) {
    if (with_outputs) evaluate_outputs(inst);
    int ranges[3][2] = {{M.discrete_offset, M.discrete_offset + M.n_discrete},
                        {M.state_offset, M.state_offset + M.n_states},
                        {M.out_offset, with_outputs ? M.out_offset + M.n_out : M.out_offset}};
    /* One tight pass over the values first (at every output point, most of them are outputs); the names
     * only when one is not finite. */
    int all_finite = 1;
    for (int r = 0; r < 3; r++) all_finite &= finite_all(inst->v + ranges[r][0], ranges[r][1] - ranges[r][0]);
    if (all_finite) return OW_OK;
    char text[1200];
    size_t n = 0;
    int bad = 0;
    for (int pass = 0; pass < 2 && !bad; pass++) {  /* internal variables (__...) only if nothing else */
        for (int r = 0; r < 3; r++) {
            for (int k = ranges[r][0]; k < ranges[r][1]; k++) {
                if (isfinite(inst->v[k]) || (pass == 0) == (strncmp(M.names[k], "__", 2) == 0)) continue;
                if (bad < 5 && n + 1 < sizeof text)
                    n += (size_t)snprintf(text + n, sizeof text - n, "%s%s = %g", bad ? ", " : "", M.names[k],
                                          inst->v[k]);
                if (n >= sizeof text) n = sizeof text - 1;
                bad++;
            }
        }
    }
    if (!bad) return OW_OK;
    return ow_fail(inst, "%s: %d variable(s) not finite at t = %.9g: %s%s (an invalid argument of sqrt, log, "
                   "asin, ..., a division by zero, or an unstable solution)", M.model_name, bad, inst->t, text,
                   bad > 5 ? ", ..." : "");
}

/* The model's assert() statements (with end: also those of 'when terminal()'). */
static ow_status check_assertions(ow_instance* inst, int end) {
    if (!inst->out_valid && M.n_monitors) {
        inst->arg[0] = &inst->t;
        inst->arg[1] = states(inst);
        inst->arg[2] = inst->q;
        inst->res[0] = inst->v + M.monitor_offset;
        ow_check(inst->arg, inst->res, inst->iw, inst->w, 0);
    }
    char text[1800];
    size_t n = 0;
    int failed = 0;
    for (int k = 0; k < M.n_assertions; k++) {
        const ow_assertion* a = &M.assertions[k];
        if (a->at_end && !end) continue;
        if (inst->v[a->flag_vr] > 0.5) {
            char one[1024];
            format_assertion(inst, a, one, sizeof one);
            if (a->is_warning) {
                if (!inst->warned[k])
                    ow_logf(inst, OW_WARNING, "logStatusWarning", "%s: warning at t = %.9g: %s", M.model_name,
                            inst->t, one);
                inst->warned[k] = 1;
                continue;
            }
            n += (size_t)snprintf(text + n, sizeof text - n, "%s%s", failed ? "; " : "", one);
            if (n >= sizeof text) n = sizeof text - 1;
            failed = 1;
        }
    }
    if (failed) return ow_fail(inst, "%s: assertion failed at t = %.9g: %s", M.model_name, inst->t, text);
    return OW_OK;
}

/* The assertions, the Newton residuals and the finiteness of states and discrete values at the
 * current point: an error names the time and the cause; a warning-level assertion is logged
 * once and the simulation goes on. */
static ow_status check_point(ow_instance* inst) {
    ow_status s = check_assertions(inst, 0);
    if (s != OW_OK) return s;
    for (int k = 0; k < M.n_residuals; k++) {
        double r = fabs(inst->v[M.residuals[k].vr]);
        if (!(r <= M.newton_residual_limit))
            return ow_fail(inst, "%s: the Newton iteration for %s did not converge at t = %.9g (residual %.3g)",
                           M.model_name, M.residuals[k].unknowns, inst->t, r);
    }
    return check_finite(inst, 0);
}

/* --------------------------------------------------------------- set / get */

static int is_clock(unsigned int vr) { return (int)vr >= M.vr_seconds && (int)vr < M.vr_seconds + OW_N_CLOCKS; }

ow_status ow_get_real(ow_instance* inst, const unsigned int vr[], size_t n, double values[]) {
    int need_outputs = 0;
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= (unsigned)M.n_real) return ow_fail(inst, "%s: no Float64 variable with value reference %u",
                                                         M.model_name, vr[i]);
        if ((int)vr[i] >= M.out_offset && !is_clock(vr[i])) need_outputs = 1;
    }
    if (need_outputs && !inst->out_valid) {
        if (inst->mode == OW_INSTANTIATED || inst->mode == OW_INITIALIZATION) evaluate_parameters(inst);
        /* Co-Simulation evaluates the outputs when they are first read after a step, not in the step
         * itself (an importer that reads a few states pays nothing for them), and checks them then. */
        if (inst->co_simulation && inst->mode == OW_STEP) {
            ow_status s = check_finite(inst, 1);
            if (s != OW_OK) return s;
        } else {
            evaluate_outputs(inst);
        }
    }
    for (size_t i = 0; i < n; i++)
        values[i] = vr[i] == 0 ? inst->t : is_clock(vr[i]) ? inst->seconds[vr[i] - (unsigned)M.vr_seconds] : inst->v[vr[i]];
    return OW_OK;
}

static int is_input(int k) { return k >= M.input_offset && k < M.input_offset + M.n_inputs; }

static const char* type_name(int type) {
    return type == OW_TYPE_REAL ? "Float64/Real" : type == OW_TYPE_INTEGER ? "Integer" : "Boolean";
}

/* One value from the importer: an input at any time (a change is an event, see inputs_changed), a
 * parameter or a state's start value before the run; anything else is an error naming the variable. */
static ow_status set_one(ow_instance* inst, unsigned int vr, double value, int type) {
    if (vr >= (unsigned)M.n_real) return ow_fail(inst, "%s: no variable with value reference %u", M.model_name, vr);
    int k = (int)vr;
    const char* name = M.names[k];
    int before_run = inst->mode == OW_INSTANTIATED || inst->mode == OW_INITIALIZATION;
    int input = is_input(k);
    int is_discrete = k >= M.discrete_offset && k < M.discrete_offset + M.n_discrete;
    int is_parameter = k >= 1 && k < M.state_offset && !is_discrete && !input;
    int is_state = k >= M.state_offset && k < M.state_offset + M.n_states;
    if (!is_parameter && !is_state && !input)
        return ow_fail(inst, "%s: %s cannot be set: it is computed by the model (only inputs, parameters and "
                       "start values of states are set)", M.model_name, name);
    if (M.types[k] != type)
        return ow_fail(inst, "%s: %s is a %s variable, set as %s", M.model_name, name, type_name(M.types[k]),
                       type_name(type));
    if (inst->mode == OW_TERMINATED)
        return ow_fail(inst, "%s: %s set after the simulation ended", M.model_name, name);
    if (is_parameter && !before_run)
        return ow_fail(inst, "%s: the parameter %s is fixed after initialisation", M.model_name, name);
    if (is_state && !before_run && inst->co_simulation)
        return ow_fail(inst, "%s: the state %s of a Co-Simulation FMU cannot be set after initialisation "
                       "(use fmi2SetFMUstate/fmi3SetFMUState)", M.model_name, name);
    if (input && !isfinite(value))
        return ow_fail(inst, "%s: the input %s = %g at t = %.9g is not finite", M.model_name, name, value, inst->t);
    if (input && inst->v[k] != value) inst->inputs_changed = 1;
    inst->v[k] = value;
    if (before_run) inst->set_by_user[k] = 1;
    return OW_OK;
}

/* After the importer's values: q again if an input changed during the run (before it, initialisation does). */
static void values_set(ow_instance* inst) {
    if (inst->inputs_changed && inst->mode != OW_INSTANTIATED && inst->mode != OW_INITIALIZATION) evaluate_q(inst);
    inst->cache_valid = 0;
    inst->out_valid = 0;
}

ow_status ow_set_real(ow_instance* inst, const unsigned int vr[], size_t n, const double values[]) {
    for (size_t i = 0; i < n; i++) {
        ow_status s = set_one(inst, vr[i], values[i], OW_TYPE_REAL);
        if (s != OW_OK) return s;
    }
    values_set(inst);
    return OW_OK;
}

ow_status ow_set_integer(ow_instance* inst, const unsigned int vr[], size_t n, const int values[]) {
    for (size_t i = 0; i < n; i++) {
        ow_status s = set_one(inst, vr[i], (double)values[i], OW_TYPE_INTEGER);
        if (s != OW_OK) return s;
    }
    values_set(inst);
    return OW_OK;
}

ow_status ow_set_boolean(ow_instance* inst, const unsigned int vr[], size_t n, const int values[]) {
    for (size_t i = 0; i < n; i++) {
        ow_status s = set_one(inst, vr[i], values[i] ? 1.0 : 0.0, OW_TYPE_BOOLEAN);
        if (s != OW_OK) return s;
    }
    values_set(inst);
    return OW_OK;
}

/* What CVODE counts itself (since its last restart) of the statistic OW_STAT_k; 0 for the others. */
static long cvode_count(void* cvode, int k) {
    long n = 0;
    switch (k) {
        case OW_STAT_STEPS: CVodeGetNumSteps(cvode, &n); break;
        case OW_STAT_NEWTON_FAILURES: CVodeGetNumNonlinSolvConvFails(cvode, &n); break;
        case OW_STAT_ERROR_TEST_FAILURES: CVodeGetNumErrTestFails(cvode, &n); break;
        case OW_STAT_NEWTON_ITERATIONS: CVodeGetNumNonlinSolvIters(cvode, &n); break;
        case OW_STAT_LINEAR_SETUPS: CVodeGetNumLinSolvSetups(cvode, &n); break;
        default: break;
    }
    return n;
}

/* Integer variables (also enumerations) and the solver statistics after the last Float64. */
ow_status ow_get_integer(ow_instance* inst, const unsigned int vr[], size_t n, int values[]) {
    for (size_t i = 0; i < n; i++) {
        if (vr[i] < (unsigned)M.n_real && M.types[vr[i]] == OW_TYPE_INTEGER) {
            if (inst->mode == OW_INSTANTIATED || inst->mode == OW_INITIALIZATION) evaluate_parameters(inst);
            values[i] = (int)llround(inst->v[vr[i]]);
            continue;
        }
        int k = (int)vr[i] - M.n_real;
        if (k < 0 || k >= OW_N_STATS)
            return ow_fail(inst, "%s: no Integer variable with value reference %u", M.model_name, vr[i]);
        long long s = inst->stats[k] + (inst->cvode ? cvode_count(inst->cvode, k) : 0);
        values[i] = s > 2147483647LL ? 2147483647 : (int)s;
    }
    return OW_OK;
}

ow_status ow_get_boolean(ow_instance* inst, const unsigned int vr[], size_t n, int values[]) {
    for (size_t i = 0; i < n; i++) {
        if (vr[i] >= (unsigned)M.n_real || M.types[vr[i]] != OW_TYPE_BOOLEAN)
            return ow_fail(inst, "%s: no Boolean variable with value reference %u", M.model_name, vr[i]);
        if (inst->mode == OW_INSTANTIATED || inst->mode == OW_INITIALIZATION) evaluate_parameters(inst);
        values[i] = inst->v[vr[i]] > 0.5;
    }
    return OW_OK;
}

/* ------------------------------------------------------------ initialisation */

ow_status ow_setup(ow_instance* inst, int tolerance_defined, double tolerance, double start_time,
                   int stop_time_defined, double stop_time) {
    if (!isfinite(start_time)) return ow_fail(inst, "%s: the start time %g is not finite", M.model_name, start_time);
    if (stop_time_defined && !(stop_time >= start_time))
        return ow_fail(inst, "%s: the stop time %g is before the start time %g", M.model_name, stop_time, start_time);
    if (tolerance_defined && !inst->set_by_user[M.vr_tolerance]) {
        if (!(tolerance > 0) || !isfinite(tolerance))
            return ow_fail(inst, "%s: the relative tolerance %g is not positive", M.model_name, tolerance);
        inst->v[M.vr_tolerance] = tolerance;
    }
    inst->start_time = inst->t = start_time;
    inst->stop_time_defined = stop_time_defined;
    inst->stop_time = stop_time;
    return OW_OK;
}

ow_status ow_enter_initialization(ow_instance* inst) {
    inst->mode = OW_INITIALIZATION;
    return OW_OK;
}

static ow_status start_solver(ow_instance* inst);

static ow_status event_iteration(ow_instance* inst, int initial, int* states_changed);

ow_status ow_exit_initialization(ow_instance* inst) {
    double tol = inst->v[M.vr_tolerance], hmax = inst->v[M.vr_max_step];
    if (!(tol > 0) || !isfinite(tol))
        return ow_fail(inst, "%s: solver.tolerance = %g is invalid: the relative tolerance must be > 0",
                       M.model_name, tol);
    if (!(hmax > 0))
        return ow_fail(inst, "%s: solver.maxStep = %g is invalid: the maximum step must be > 0", M.model_name, hmax);
    inst->tolerance = tol;
    inst->inputs_changed = 0;
    evaluate_parameters(inst);
    /* The initial event iteration: initial() is true, the when-clauses whose
     * condition holds initial() or a sample() instant may fire, no other (their
     * condition memory starts true, see harness/compiler/update.py). */
    int jumped = 0;
    ow_status s = event_iteration(inst, 1, &jumped);
    if (s != OW_OK) return s;
    inst->mode = inst->co_simulation ? OW_STEP : OW_EVENT;
    /* Model Exchange: the importer's first updateDiscreteStates completes this iteration. */
    inst->init_pending = !inst->co_simulation;
    inst->out_valid = 0;
    s = check_point(inst);
    if (s == OW_OK) s = check_finite(inst, 1);
    if (s != OW_OK) return s;
    if (inst->co_simulation) return start_solver(inst);
    return OW_OK;
}

/* ------------------------------------------------------------ event update */

/* One pass of ow_update: the new discrete values and states from the held ones.
 * *changed: d changed (then q is recomputed for the next pass). */
static void update_pass(ow_instance* inst, int* changed, int* states_changed) {
    inst->arg[0] = &inst->t;
    inst->arg[1] = states(inst);
    inst->arg[2] = inst->q;
    inst->arg[3] = discrete(inst);
    inst->res[0] = inst->x_new;
    inst->res[1] = inst->d_new;
    inst->res[2] = &inst->next_event_time;
    ow_update(inst->arg, inst->res, inst->iw, inst->w, 0);
    *states_changed = M.n_states && memcmp(inst->x_new, states(inst), sizeof(double) * M.n_states) != 0;
    if (*states_changed) memcpy(states(inst), inst->x_new, sizeof(double) * M.n_states);
    *changed = M.n_discrete && memcmp(inst->d_new, discrete(inst), sizeof(double) * M.n_discrete) != 0;
    if (*changed) memcpy(discrete(inst), inst->d_new, sizeof(double) * M.n_discrete);
    if (*changed || *states_changed) evaluate_q(inst);
}

/* Passes until nothing changes any more; the error names what kept changing. */
static ow_status settle(ow_instance* inst, int* states_changed) {
    for (int pass = 0; pass < OW_MAX_EVENT_ITERATIONS; pass++) {
        int changed = 0, jumped = 0;
        update_pass(inst, &changed, &jumped);
        *states_changed |= jumped;
        if (!changed && !jumped) return OW_OK;
    }
    /* One more pass, to name what changes in it (start_buf is free after initialisation). */
    double* before = inst->start_buf;
    memcpy(before, discrete(inst), sizeof(double) * M.n_discrete);
    int changed = 0, jumped = 0;
    update_pass(inst, &changed, &jumped);
    char text[600];
    size_t n = 0;
    for (int k = 0; k < M.n_discrete && n + 1 < sizeof text; k++)
        if (before[k] != discrete(inst)[k])
            n += (size_t)snprintf(text + n, sizeof text - n, " %s", M.names[M.discrete_offset + k]);
    return ow_fail(inst, "%s: the event iteration at t = %.9g did not settle after %d passes (still changing:%s)",
                   M.model_name, inst->t, OW_MAX_EVENT_ITERATIONS, n ? text : " the states after reinit");
}

/* The whole event iteration at the current time: with __event = 1 (sample()
 * instants are true), then with __event = 0, so that the memory of the
 * when-conditions holds their values between events; then the asserts. */
static ow_status event_iteration(ow_instance* inst, int initial, int* states_changed) {
    *states_changed = 0;
    if (M.n_discrete == 0) return OW_OK;
    double* d = discrete(inst);
    /* The flags change only where the model reads them (then q depends on them). */
    int flags = (initial && (M.uses_flags & OW_USES_INITIAL)) || (M.uses_flags & OW_USES_SAMPLE);
    if (flags) {
        d[OW_D_INITIAL] = initial ? 1.0 : 0.0;
        d[OW_D_EVENT] = 1.0;
        evaluate_q(inst);
    }
    ow_status s = settle(inst, states_changed);
    if (s != OW_OK) return s;
    if (flags) {
        d[OW_D_INITIAL] = 0.0;
        d[OW_D_EVENT] = 0.0;
        evaluate_q(inst);
        s = settle(inst, states_changed);
        if (s != OW_OK) return s;
    }
    inst->cache_valid = 0;
    inst->out_valid = 0;
    int fired = (int)llround(d[M.n_discrete - 1]);
    if (fired > 0 && !inst->terminated) {
        inst->terminated = 1;
        ow_logf(inst, OW_OK, "logEvents", "terminate() at t = %.17g: %s", inst->t,
                fired <= M.n_terminates ? M.terminate_messages[fired - 1] : "");
        return ow_check_end(inst);
    }
    return OW_OK;
}

/* logStepLimits.  CVODE calls its error-weight function after each successful step, before it tries the next
 * (and once at its start); the weights it passes are still those the step just taken was tested with, and
 * CVodeGetEstLocalErrors gives that step's local errors.  So counting_weights first counts that step against the
 * state whose weighted local error was the largest, the state that set its size, and then sets the weights as
 * CVodeSVtolerances would, 1/(rtol*|y| + atol): CVODE takes the same steps as without the count. */
static void count_last_step(ow_instance* inst, const double* weights) {
    long steps = 0;
    if (CVodeGetNumSteps(inst->cvode, &steps) < 0 || steps <= inst->counted_steps) return;
    inst->counted_steps = steps;
    N_Vector errors = inst->local_errors;
    if (CVodeGetEstLocalErrors(inst->cvode, errors) < 0) return;
    const double* e = NV_DATA_S(errors);
    int largest = 0;
    double most = -1.0;
    for (int i = 0; i < M.n_states; i++) {
        double weighted = fabs(e[i] * weights[i]);
        if (weighted > most) {
            most = weighted;
            largest = i;
        }
    }
    inst->step_limits[largest]++;
}

static int counting_weights(N_Vector y, N_Vector weights, void* data) {
    ow_instance* inst = data;
    double* w = NV_DATA_S(weights);
    count_last_step(inst, w);
    const double* x = NV_DATA_S(y);
    N_Vector abstol = inst->abstol;
    const double* atol = NV_DATA_S(abstol);
    for (int i = 0; i < M.n_states; i++) {
        double scale = inst->tolerance * fabs(x[i]) + atol[i];
        if (!(scale > 0)) return -1;
        w[i] = 1.0 / scale;
    }
    return 0;
}

/* The last step, before CVODE forgets it (a restart after an event, the end of the run). */
static void count_pending_step(ow_instance* inst) {
    if (!inst->log_step_limits || !inst->cvode || !inst->error_weights) return;
    if (CVodeGetErrWeights(inst->cvode, inst->error_weights) < 0) return;
    N_Vector weights = inst->error_weights;
    count_last_step(inst, NV_DATA_S(weights));
}

/* logStepLimits: one message per state that set a step, "<count> steps set by <name>", when the run ends. */
static void log_step_limits(ow_instance* inst) {
    if (!inst->log_step_limits) return;
    count_pending_step(inst);
    for (int i = 0; i < M.n_states; i++)
        if (inst->step_limits[i])
            ow_logf(inst, OW_OK, "logStepLimits", "%lld steps set by %s", inst->step_limits[i], M.state_names[i]);
}

ow_status ow_check_end(ow_instance* inst) {
    if (inst->end_checked || inst->mode == OW_FAILED || inst->mode == OW_INSTANTIATED) return OW_OK;
    inst->end_checked = 1;
    log_step_limits(inst);
    inst->out_valid = 0;
    return check_assertions(inst, 1);
}

/* The side of zero of every event indicator at the last event (-1, 0, +1), to tell at the next one whether
 * a relation switched (Model Exchange: valuesOfContinuousStatesChanged). */
static int side(double z) { return (z > 0) - (z < 0); }

static void remember_branches(ow_instance* inst) {
    if (!M.n_event_indicators) return;
    evaluate_ode(inst, inst->t, states(inst));
    for (int k = 0; k < M.n_event_indicators; k++) inst->z_sides[k] = (signed char)side(inst->z[k]);
}

static int branch_switched(ow_instance* inst) {
    if (!M.n_event_indicators) return 0;
    evaluate_ode(inst, inst->t, states(inst));
    for (int k = 0; k < M.n_event_indicators; k++)
        if (side(inst->z[k]) != inst->z_sides[k]) return 1;
    return 0;
}

ow_status ow_update_discrete(ow_instance* inst, int* again, int* states_changed, int* terminate,
                             int* next_time_defined, double* next_time) {
    ow_status s = OW_OK;
    *states_changed = 0;
    if (inst->init_pending) {
        inst->init_pending = 0;  /* done in exitInitializationMode */
    } else {
        s = event_iteration(inst, 0, states_changed);
        if (s == OW_OK) s = check_point(inst);
        if (s == OW_OK) s = check_finite(inst, 1);
        /* A relation switched since the last event: the right-hand side changed its branch, and an
         * importer's integrator must restart here as after a jump of the states. */
        if (s == OW_OK && branch_switched(inst)) *states_changed = 1;
    }
    if (s == OW_OK) remember_branches(inst);
    *again = 0;
    *terminate = inst->terminated;
    *next_time_defined = isfinite(inst->next_event_time) && !inst->terminated;
    *next_time = *next_time_defined ? inst->next_event_time : 0.0;
    return s;
}

/* ---------------------------------------------------------- Model Exchange */

ow_status ow_set_time(ow_instance* inst, double t) {
    inst->t = t;
    inst->out_valid = 0;
    return OW_OK;
}

ow_status ow_set_states(ow_instance* inst, const double x[], size_t n) {
    if (n != (size_t)M.n_states)
        return ow_fail(inst, "%s: %zu states set, the model has %d", M.model_name, n, M.n_states);
    if (n) memcpy(states(inst), x, sizeof(double) * n);
    inst->out_valid = 0;
    return OW_OK;
}

ow_status ow_get_states(ow_instance* inst, double x[], size_t n) {
    if (n != (size_t)M.n_states)
        return ow_fail(inst, "%s: %zu states asked for, the model has %d", M.model_name, n, M.n_states);
    if (n) memcpy(x, states(inst), sizeof(double) * n);
    return OW_OK;
}

ow_status ow_get_derivatives(ow_instance* inst, double dx[], size_t n) {
    if (n != (size_t)M.n_states)
        return ow_fail(inst, "%s: %zu derivatives asked for, the model has %d", M.model_name, n, M.n_states);
    evaluate_ode(inst, inst->t, states(inst));
    if (n) memcpy(dx, inst->xdot, sizeof(double) * n);
    return OW_OK;
}

ow_status ow_get_event_indicators(ow_instance* inst, double z[], size_t n) {
    if (n != (size_t)M.n_event_indicators)
        return ow_fail(inst, "%s: %zu event indicators asked for, the model has %d", M.model_name, n,
                       M.n_event_indicators);
    evaluate_ode(inst, inst->t, states(inst));
    if (n) memcpy(z, inst->z, sizeof(double) * n);
    return OW_OK;
}

ow_status ow_get_nominals(ow_instance* inst, double nominals[], size_t n) {
    (void)inst;
    for (size_t i = 0; i < n; i++) nominals[i] = (int)i < M.n_states ? M.state_nominals[i] : 1.0;
    return OW_OK;
}

ow_status ow_completed_step(ow_instance* inst, int* enter_event_mode, int* terminate) {
    *enter_event_mode = 0;
    *terminate = 0;
    inst->stats[OW_STAT_STEPS]++;
    return check_point(inst);
}

/* ------------------------------------------------------------- CVODE (CS) */

static int rhs(realtype t, N_Vector y, N_Vector ydot, void* data) {
    ow_instance* inst = data;
    int nx = M.n_states;
    double* out = NV_DATA_S(ydot);
    if (nx == 0) { out[0] = 0.0; return 0; }  /* the dummy state of a model without states */
    if (evaluate_ode(inst, t, NV_DATA_S(y)) != 0) return -1;
    memcpy(out, inst->xdot, sizeof(double) * nx);
    /* Not finite: let CVODE retry with a smaller step before it gives up. */
    return finite_all(out, nx) ? 0 : 1;
}

/* The event indicators: from the cache where the right-hand side was just
 * evaluated at (t, y), else from ow_ind alone (CVODE checks the roots at the
 * corrected state of each step, which no right-hand side has seen). */
static int roots(realtype t, N_Vector y, realtype* g, void* data) {
    ow_instance* inst = data;
    int nx = M.n_states;
    const double* x = nx ? NV_DATA_S(y) : NULL;
    inst->stats[OW_STAT_ROOT_EVALS]++;
    if (inst->cache_valid && t == inst->cache_t && (nx == 0 || memcmp(x, inst->cache_x, sizeof(double) * nx) == 0)) {
        memcpy(g, inst->z, sizeof(double) * M.n_event_indicators);
        return 0;
    }
    double t0 = now_seconds();
    inst->arg[0] = &t;
    inst->arg[1] = x;
    inst->arg[2] = inst->q;
    inst->res[0] = g;
    int flag = ow_ind(inst->arg, inst->res, inst->iw, inst->w, 0);
    inst->seconds[OW_CLOCK_ROOTS] += now_seconds() - t0;
    return flag ? -1 : 0;
}

static int jacobian(realtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* data, N_Vector t1, N_Vector t2,
                    N_Vector t3) {
    (void)fy; (void)t1; (void)t2; (void)t3;
    ow_instance* inst = data;
    double t0 = now_seconds();
    inst->arg[0] = &t;
    inst->arg[1] = NV_DATA_S(y);
    inst->arg[2] = inst->q;
    inst->res[0] = inst->jac_nz;
    int flag = ow_jac(inst->arg, inst->res, inst->iw, inst->w, 0);
    inst->seconds[OW_CLOCK_JACOBIAN] += now_seconds() - t0;
    inst->stats[OW_STAT_JACOBIANS]++;
    if (flag) return -1;
    const ow_int* sp = ow_jac_sparsity_out(0);
    ow_int nrow = sp[0], ncol = sp[1];
    if (inst->sparse) {
        /* CVODE zeroes the matrix, pattern included, before it asks for the Jacobian. */
        sunindextype* colptr = SM_INDEXPTRS_S(J);
        sunindextype* rowind = SM_INDEXVALS_S(J);
        realtype* data = SM_DATA_S(J);
        for (ow_int c = 0; c <= ncol; c++) colptr[c] = (sunindextype)inst->sparse_pattern[c];
        for (int k = 0; k < inst->sparse_nnz; k++) {
            rowind[k] = (sunindextype)inst->sparse_pattern[ncol + 1 + k];
            data[k] = 0.0;
        }
        int nz = jac_nnz();
        for (int k = 0; k < nz; k++) data[inst->jac_entry[k]] = inst->jac_nz[k];
    } else if (jac_is_dense()) {
        /* CasADi's compressed columns into CVODE's dense matrix. */
        for (ow_int c = 0; c < ncol; c++) memcpy(SM_COLUMN_D(J, c), inst->jac_nz + c * nrow, sizeof(double) * nrow);
    } else {
        const ow_int* colind = sp + 2;
        const ow_int* row = sp + 3 + ncol;
        SUNMatZero(J);
        for (ow_int c = 0; c < ncol; c++) {
            double* column = SM_COLUMN_D(J, c);
            for (ow_int k = colind[c]; k < colind[c + 1]; k++) column[row[k]] = inst->jac_nz[k];
        }
    }
    return finite_all(inst->jac_nz, jac_nnz()) ? 0 : 1;
}

/* The linear solver's set-ups and solves, timed (OW_CLOCK_LINEAR_SOLVER): its ops table, which SUNDIALS
 * allocates per solver and frees with free(), is replaced by a larger one that keeps the solver's own
 * set-up and solve and the clock they add to. */
typedef struct {
    struct _generic_SUNLinearSolver_Ops ops;  /* first: S->ops points here */
    int (*setup)(SUNLinearSolver, SUNMatrix);
    int (*solve)(SUNLinearSolver, SUNMatrix, N_Vector, N_Vector, realtype);
    double* seconds;
} timed_ops;

static int timed_setup(SUNLinearSolver S, SUNMatrix A) {
    timed_ops* t = (timed_ops*)S->ops;
    double t0 = now_seconds();
    int flag = t->setup(S, A);
    *t->seconds += now_seconds() - t0;
    return flag;
}

static int timed_solve(SUNLinearSolver S, SUNMatrix A, N_Vector x, N_Vector b, realtype tol) {
    timed_ops* t = (timed_ops*)S->ops;
    double t0 = now_seconds();
    int flag = t->solve(S, A, x, b, tol);
    *t->seconds += now_seconds() - t0;
    return flag;
}

static int time_linear_solver(SUNLinearSolver S, double* seconds) {
    timed_ops* t = malloc(sizeof *t);
    if (!t) return -1;
    t->ops = *S->ops;
    t->setup = S->ops->setup;
    t->solve = S->ops->solve;
    t->seconds = seconds;
    if (t->setup) t->ops.setup = timed_setup;
    t->ops.solve = timed_solve;
    free(S->ops);
    S->ops = &t->ops;
    return 0;
}

static void solver_error(int code, const char* module, const char* function, char* msg, void* data) {
    ow_instance* inst = data;
    snprintf(inst->solver_message, sizeof inst->solver_message, "%s (%s, flag %d in %s)", msg, module, code, function);
}

/* CVodeReInit clears CVODE's own counters: keep them before each restart. */
static void bank_counters(ow_instance* inst) {
    for (int k = 0; k < OW_N_STATS; k++) inst->stats[k] += cvode_count(inst->cvode, k);
}

static ow_status solver_flag(ow_instance* inst, int flag, const char* call) {
    if (flag >= 0) return OW_OK;
    return ow_fail(inst, "%s: CVODE failed in %s at t = %.9g: %s", M.model_name, call, inst->t,
                   inst->solver_message[0] ? inst->solver_message : "(no message)");
}

static double* solution(ow_instance* inst) {
    N_Vector y = inst->y;
    return NV_DATA_S(y);
}

static void load_y(ow_instance* inst) {
    double* y = solution(inst);
    if (M.n_states) memcpy(y, states(inst), sizeof(double) * M.n_states);
    else y[0] = 0.0;
}

/* The sparse solver's plan when it pays (enough states, a sparse enough LU), else NULL
 * (and the dense solver is used).  The pattern is the Jacobian's plus the diagonal. */
static ow_sparse_plan* sparse_plan(ow_instance* inst) {
    int n = M.n_states;
    if (n < OW_SPARSE_MIN_STATES || jac_is_dense()) return NULL;
    const ow_int* sp = ow_jac_sparsity_out(0);
    const ow_int* colind = sp + 2;
    const ow_int* row = sp + 3 + n;
    int nz = jac_nnz();
    long long* pattern = malloc(sizeof(long long) * (size_t)(n + 1 + nz + n));
    int* entry = malloc(sizeof(int) * (size_t)(nz ? nz : 1));
    if (!pattern || !entry) { free(pattern); free(entry); return NULL; }
    long long* colptr = pattern;
    long long* rowind = pattern + n + 1;
    int count = 0;
    for (int c = 0; c < n; c++) {
        colptr[c] = count;
        int diagonal = 0;
        for (ow_int k = colind[c]; k < colind[c + 1]; k++) {
            if (!diagonal && row[k] >= c) {
                if (row[k] > c) rowind[count++] = c;  /* the diagonal, not in the Jacobian's pattern */
                diagonal = 1;
            }
            entry[k] = count;
            rowind[count++] = row[k];
        }
        if (!diagonal) rowind[count++] = c;
    }
    colptr[n] = count;
    sunindextype* cp = malloc(sizeof(sunindextype) * (size_t)(n + 1));
    sunindextype* ri = malloc(sizeof(sunindextype) * (size_t)(count ? count : 1));
    ow_sparse_plan* plan = NULL;
    if (cp && ri) {
        for (int c = 0; c <= n; c++) cp[c] = (sunindextype)colptr[c];
        for (int k = 0; k < count; k++) ri[k] = (sunindextype)rowind[k];
        plan = ow_sparse_analyse(n, cp, ri);
    }
    free(cp);
    free(ri);
    /* The dense LU costs n^3/3 multiply-adds, without the sparse solver's indirection. */
    if (plan && ow_sparse_flops(plan) > 0.25 * (double)n * n * n / 3.0) {
        ow_sparse_plan_free(plan);
        plan = NULL;
    }
    if (!plan) { free(pattern); free(entry); return NULL; }
    inst->sparse_pattern = pattern;
    inst->sparse_nnz = count;
    inst->jac_entry = entry;
    return plan;
}

static ow_status start_solver(ow_instance* inst) {
    int nx = M.n_states ? M.n_states : 1;
    SUNContext ctx = NULL;
    if (SUNContext_Create(NULL, &ctx) != 0) return ow_fail(inst, "%s: SUNContext_Create failed", M.model_name);
    inst->sunctx = ctx;
    inst->y = N_VNew_Serial(nx, ctx);
    inst->abstol = N_VNew_Serial(nx, ctx);
    inst->cvode = CVodeCreate(CV_BDF, ctx);
    if (!inst->y || !inst->abstol || !inst->cvode) return ow_fail(inst, "%s: out of memory for CVODE", M.model_name);
    ow_use_vector_kernels((N_Vector)inst->y);
    ow_use_vector_kernels((N_Vector)inst->abstol);
    load_y(inst);
    /* Absolute tolerance = relative tolerance x nominal, as fmpy's CVode loop has it. */
    for (int i = 0; i < nx; i++) N_VGetArrayPointer((N_Vector)inst->abstol)[i] = inst->tolerance * M.state_nominals[i];
    inst->solver_message[0] = 0;
    int flag = CVodeSetErrHandlerFn(inst->cvode, solver_error, inst);
    if (flag >= 0) flag = CVodeInit(inst->cvode, rhs, inst->t, (N_Vector)inst->y);
    if (flag >= 0) flag = CVodeSetUserData(inst->cvode, inst);
    if (flag >= 0 && inst->log_step_limits && M.n_states) {
        inst->local_errors = N_VClone((N_Vector)inst->y);
        inst->error_weights = N_VClone((N_Vector)inst->y);
        flag = inst->local_errors && inst->error_weights ? CVodeWFtolerances(inst->cvode, counting_weights) : -1;
    } else if (flag >= 0) {
        flag = CVodeSVtolerances(inst->cvode, inst->tolerance, (N_Vector)inst->abstol);
    }
    inst->counted_steps = 0;
    if (flag >= 0 && M.n_event_indicators) flag = CVodeRootInit(inst->cvode, M.n_event_indicators, roots);
    if (flag >= 0) {
        ow_sparse_plan* plan = sparse_plan(inst);
        if (plan) {
            inst->sparse = 1;
            inst->matrix = SUNSparseMatrix(nx, nx, inst->sparse_nnz, CSC_MAT, ctx);
            if (inst->matrix) ow_use_sparse_kernels((SUNMatrix)inst->matrix);
            inst->linsol = ow_sparse_solver(ctx, plan);
        } else {
            inst->matrix = SUNDenseMatrix(nx, nx, ctx);
            inst->linsol = SUNLinSol_Dense((N_Vector)inst->y, (SUNMatrix)inst->matrix, ctx);
            if (inst->matrix && inst->linsol) ow_use_dense_kernels((SUNLinearSolver)inst->linsol, (SUNMatrix)inst->matrix);
        }
        if (inst->linsol && time_linear_solver((SUNLinearSolver)inst->linsol, &inst->seconds[OW_CLOCK_LINEAR_SOLVER]))
            flag = -1;
        else
            flag = (inst->matrix && inst->linsol) ? CVodeSetLinearSolver(inst->cvode, inst->linsol, inst->matrix) : -1;
    }
    if (flag >= 0 && M.n_states) flag = CVodeSetJacFn(inst->cvode, jacobian);
    if (flag >= 0 && isfinite(inst->v[M.vr_max_step])) flag = CVodeSetMaxStep(inst->cvode, inst->v[M.vr_max_step]);
    if (flag >= 0) flag = CVodeSetMaxNumSteps(inst->cvode, OW_MAX_SOLVER_STEPS);
    if (flag >= 0) flag = CVodeSetNoInactiveRootWarn(inst->cvode);
    if (flag >= 0 && inst->stop_time_defined) flag = CVodeSetStopTime(inst->cvode, inst->stop_time);
    return solver_flag(inst, flag, "its set-up");
}

/* CVODE started afresh at the current point and states (its last step counted first: it forgets it). */
static int reinit_solver(ow_instance* inst) {
    count_pending_step(inst);
    inst->counted_steps = 0;
    load_y(inst);
    int flag = CVodeReInit(inst->cvode, inst->t, (N_Vector)inst->y);
    if (flag >= 0 && inst->stop_time_defined) flag = CVodeSetStopTime(inst->cvode, inst->stop_time);
    return flag;
}

static ow_status restart_solver(ow_instance* inst) {
    bank_counters(inst);
    inst->stats[OW_STAT_RESTARTS]++;
    return solver_flag(inst, reinit_solver(inst), "CVodeReInit");
}

ow_status ow_do_step(ow_instance* inst, double t_current, double h) {
    if (inst->mode != OW_STEP) {
        static const char* const modes[] = {"before initialisation", "in initialisation mode", "in event mode",
                                            "in continuous-time mode", "", "after terminate", "after an error"};
        return ow_fail(inst, "%s: doStep called %s (it is allowed between exitInitializationMode and terminate "
                       "of a Co-Simulation instance)", M.model_name, modes[inst->mode]);
    }
    double scale = fmax(1.0, fabs(inst->t));
    if (fabs(t_current - inst->t) > 1e-9 * scale)
        return ow_fail(inst, "%s: doStep from t = %.17g, but the FMU is at t = %.17g", M.model_name, t_current,
                       inst->t);
    if (!(h >= 0)) return ow_fail(inst, "%s: the communication step %g is negative", M.model_name, h);
    double t_end = t_current + h;
    if (h == 0) return OW_OK;
    if (inst->stop_time_defined && t_end > inst->stop_time * (1 + 1e-12) + 1e-12)
        return ow_fail(inst, "%s: doStep to t = %.17g, past the stop time %.17g", M.model_name, t_end,
                       inst->stop_time);
    /* No stop time at the communication point: the model has no inputs, so
     * CVODE may step past it and return the interpolated solution there,
     * instead of cutting its step at every output point.  Only the
     * experiment's stop time and the next sample() instant bound it. */
    if (inst->terminated) return OW_OK;  /* terminate() fired: the simulation is over */
    if (inst->inputs_changed) {
        /* The importer changed an input at this communication point: an event (when-clauses on the
         * inputs fire, the solver restarts at the new right-hand side). */
        inst->inputs_changed = 0;
        inst->stats[OW_STAT_EVENTS]++;
        if (inst->log_events) ow_logf(inst, OW_OK, "logEvents", "input event at t = %.17g", inst->t);
        int jumped = 0;
        ow_status s = event_iteration(inst, 0, &jumped);
        if (s == OW_OK) s = check_point(inst);
        if (s != OW_OK) return s;
        if (inst->terminated) return OW_OK;
        s = restart_solver(inst);
        if (s != OW_OK) return s;
    }
    double eps = 1e-13 * fmax(1.0, fabs(t_end));
    while (inst->t < t_end - eps) {
        realtype t_reached = inst->t;
        inst->solver_message[0] = 0;
        double target = t_end;
        int time_event = isfinite(inst->next_event_time) && inst->next_event_time <= t_end + eps &&
                         inst->next_event_time > inst->t;
        if (time_event) {
            target = inst->next_event_time;
            int f = CVodeSetStopTime(inst->cvode, target);
            if (f < 0) return solver_flag(inst, f, "CVodeSetStopTime");
        }
        int flag = CVode(inst->cvode, target, (N_Vector)inst->y, &t_reached, CV_NORMAL);
        if (flag < 0) {
            inst->t = t_reached;
            return solver_flag(inst, flag, "CVode");
        }
        int at_time_event = time_event && flag != CV_ROOT_RETURN && t_reached >= target - eps;
        inst->t = at_time_event ? target : t_reached;
        if (M.n_states) memcpy(states(inst), solution(inst), sizeof(double) * M.n_states);
        inst->cache_valid = 0;
        inst->out_valid = 0;
        if (flag == CV_ROOT_RETURN || at_time_event) {
            inst->stats[OW_STAT_EVENTS]++;
            if (inst->log_events)
                ow_logf(inst, OW_OK, "logEvents", "%s event at t = %.17g", at_time_event ? "time" : "state", inst->t);
            ow_status s = check_point(inst);  /* left limit */
            if (s != OW_OK) return s;
            int jumped = 0;
            s = event_iteration(inst, 0, &jumped);
            if (s != OW_OK) return s;
            s = check_point(inst);  /* the outputs are evaluated and checked when they are read */
            if (s != OW_OK) return s;
            if (inst->terminated) return OW_OK;  /* ends at this event, inst->t */
            s = restart_solver(inst);
            if (s != OW_OK) return s;
        } else {
            break;  /* reached t_end */
        }
    }
    inst->t = t_end;
    inst->out_valid = 0;
    ow_status s = check_point(inst);  /* the states' finiteness; the outputs' is checked when they are read */
    if (s == OW_OK && inst->stop_time_defined && t_end >= inst->stop_time - 1e-12 * fmax(1.0, fabs(inst->stop_time)))
        s = ow_check_end(inst);
    return s;
}

/* --------------------------------------------------------------- FMU state */

/* A saved state is one flat byte buffer, so that serialising it is a copy:
 * a header (magic, the model's token and sizes) and then, in a fixed order, the
 * instance's scalars, its statistics and its arrays.  Co-Simulation: CVODE's own
 * memory (its Nordsieck history) is not saved; saving restarts CVODE at the
 * saved point with the step size it was about to try, and restoring restarts it
 * the same way, so that every run from a saved state repeats, bit for bit, the
 * run that saved it. */
#define OW_STATE_MAGIC "OWSTATE1"

typedef struct {
    char magic[8];
    char token[64];
    int n_real, n_q, n_assertions, n_states;
} ow_state_header;

typedef struct {
    double t, next_event_time, seconds[OW_N_CLOCKS], start_time, stop_time, tolerance, next_step;
    int mode, init_pending, terminated, end_checked, inputs_changed, stop_time_defined, solver_running;
    long long stats[OW_N_STATS];
} ow_state_scalars;

size_t ow_state_size(void) {
    return sizeof(ow_state_header) + sizeof(ow_state_scalars) + sizeof(double) * (size_t)(M.n_real + M.n_q) +
           (size_t)M.n_real + (size_t)(M.n_assertions ? M.n_assertions : 1) + (size_t)M.n_event_indicators;
}

static void header_of_model(ow_state_header* h) {
    memset(h, 0, sizeof *h);
    memcpy(h->magic, OW_STATE_MAGIC, 8);
    strncpy(h->token, M.token, sizeof h->token - 1);
    h->n_real = M.n_real;
    h->n_q = M.n_q;
    h->n_assertions = M.n_assertions;
    h->n_states = M.n_states;
}

/* Restart CVODE at the current point, trying the step h first (0: CVODE's own estimate). */
static ow_status restart_with_step(ow_instance* inst, double h) {
    int flag = reinit_solver(inst);
    if (flag >= 0) flag = CVodeSetInitStep(inst->cvode, h);
    inst->cache_valid = 0;
    return solver_flag(inst, flag, "CVodeReInit");
}

ow_status ow_get_state(ow_instance* inst, unsigned char* out) {
    ow_state_scalars s;
    memset(&s, 0, sizeof s);
    if (inst->cvode && inst->mode == OW_STEP) {
        double h = 0.0;
        CVodeGetCurrentStep(inst->cvode, &h);
        bank_counters(inst);
        inst->stats[OW_STAT_RESTARTS]++;
        ow_status st = restart_with_step(inst, h);
        if (st != OW_OK) return st;
        s.next_step = h;
        s.solver_running = 1;
    }
    s.t = inst->t;
    s.next_event_time = inst->next_event_time;
    memcpy(s.seconds, inst->seconds, sizeof s.seconds);
    s.start_time = inst->start_time;
    s.stop_time = inst->stop_time;
    s.tolerance = inst->tolerance;
    s.mode = (int)inst->mode;
    s.init_pending = inst->init_pending;
    s.terminated = inst->terminated;
    s.end_checked = inst->end_checked;
    s.inputs_changed = inst->inputs_changed;
    s.stop_time_defined = inst->stop_time_defined;
    memcpy(s.stats, inst->stats, sizeof s.stats);
    ow_state_header h;
    header_of_model(&h);
    unsigned char* p = out;
    memcpy(p, &h, sizeof h), p += sizeof h;
    memcpy(p, &s, sizeof s), p += sizeof s;
    memcpy(p, inst->v, sizeof(double) * (size_t)M.n_real), p += sizeof(double) * (size_t)M.n_real;
    memcpy(p, inst->q, sizeof(double) * (size_t)M.n_q), p += sizeof(double) * (size_t)M.n_q;
    memcpy(p, inst->set_by_user, (size_t)M.n_real), p += (size_t)M.n_real;
    memcpy(p, inst->warned, (size_t)(M.n_assertions ? M.n_assertions : 1));
    p += (size_t)(M.n_assertions ? M.n_assertions : 1);
    if (M.n_event_indicators) memcpy(p, inst->z_sides, (size_t)M.n_event_indicators);
    inst->cache_valid = 0;
    return OW_OK;
}

ow_status ow_check_state(ow_instance* inst, const unsigned char* bytes, size_t n) {
    ow_state_header h, mine;
    header_of_model(&mine);
    if (n != ow_state_size() || !bytes)
        return ow_fail(inst, "%s: a serialized FMU state of %zu bytes, this model's have %zu", M.model_name, n,
                       ow_state_size());
    memcpy(&h, bytes, sizeof h);
    if (memcmp(&h, &mine, sizeof h) != 0)
        return ow_fail(inst, "%s: the FMU state was saved by another model or build (token or sizes differ)",
                       M.model_name);
    return OW_OK;
}

ow_status ow_set_state(ow_instance* inst, const unsigned char* bytes) {
    ow_state_scalars s;
    const unsigned char* p = bytes + sizeof(ow_state_header);
    memcpy(&s, p, sizeof s), p += sizeof s;
    memcpy(inst->v, p, sizeof(double) * (size_t)M.n_real), p += sizeof(double) * (size_t)M.n_real;
    memcpy(inst->q, p, sizeof(double) * (size_t)M.n_q), p += sizeof(double) * (size_t)M.n_q;
    memcpy(inst->set_by_user, p, (size_t)M.n_real), p += (size_t)M.n_real;
    memcpy(inst->warned, p, (size_t)(M.n_assertions ? M.n_assertions : 1));
    p += (size_t)(M.n_assertions ? M.n_assertions : 1);
    if (M.n_event_indicators) memcpy(inst->z_sides, p, (size_t)M.n_event_indicators);
    inst->t = s.t;
    inst->next_event_time = s.next_event_time;
    memcpy(inst->seconds, s.seconds, sizeof s.seconds);
    inst->start_time = s.start_time;
    inst->stop_time = s.stop_time;
    inst->tolerance = s.tolerance;
    inst->mode = (ow_mode)s.mode;
    inst->init_pending = s.init_pending;
    inst->terminated = s.terminated;
    inst->end_checked = s.end_checked;
    inst->inputs_changed = s.inputs_changed;
    inst->stop_time_defined = s.stop_time_defined;
    memcpy(inst->stats, s.stats, sizeof s.stats);
    inst->cache_valid = 0;
    inst->out_valid = 0;
    if (!inst->co_simulation) return OW_OK;
    if (!s.solver_running) {
        free_solver(inst);
        return OW_OK;
    }
    if (!inst->cvode) {
        ow_status st = start_solver(inst);
        if (st != OW_OK) return st;
    }
    return restart_with_step(inst, s.next_step);
}

/* The API layers' state calls: *state is reused when set, allocated when NULL. */
ow_status ow_save_state(ow_instance* inst, void** state) {
    if (!state) return ow_fail(inst, "%s: no place for the FMU state", M.model_name);
    if (!*state) *state = malloc(ow_state_size());
    if (!*state) return ow_fail(inst, "%s: out of memory for an FMU state", M.model_name);
    return ow_get_state(inst, *state);
}

ow_status ow_restore_state(ow_instance* inst, const void* state) {
    if (!state) return ow_fail(inst, "%s: no FMU state to restore", M.model_name);
    return ow_set_state(inst, state);
}

void ow_free_state(void** state) {
    if (!state) return;
    free(*state);
    *state = NULL;
}

ow_status ow_serialize_state(ow_instance* inst, const void* state, unsigned char* bytes, size_t size) {
    if (!state || size < ow_state_size())
        return ow_fail(inst, "%s: serializing an FMU state needs the state and %zu bytes (got %zu)", M.model_name,
                       ow_state_size(), size);
    memcpy(bytes, state, ow_state_size());
    return OW_OK;
}

ow_status ow_deserialize_state(ow_instance* inst, const unsigned char* bytes, size_t size, void** state) {
    ow_status s = ow_check_state(inst, bytes, size);
    if (s != OW_OK) return s;
    if (!*state) *state = malloc(size);
    if (!*state) return ow_fail(inst, "%s: out of memory for an FMU state", M.model_name);
    memcpy(*state, bytes, size);
    return OW_OK;
}
