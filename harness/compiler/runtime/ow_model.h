/* The contract between a model's generated C file and the FMU runtime.
 *
 * The generated file (harness/compiler/codegen.py, CasADi's code generator) defines
 * the six functions below and one ow_model_info table; the runtime knows
 * nothing else of the model.  Value references index one array of Float64
 * values laid out as
 *   [time | parameters | inputs | discrete memory d | solver settings | states | outputs of ow_out]
 * and the Integer statistics follow after the last Float64.  The functions'
 * parameter input p is [parameters | inputs | d]: between events (and between two settings of an input) the discrete values
 * are constants to the continuous part.  d (harness/compiler/update.py) is
 *   [__initial | __event | discrete variables | when-condition memory | __terminate]
 * Integer and Boolean variables live in the same array (as 0/1 for Booleans)
 * and are exposed through the typed getters (types[vr]).
 */
#ifndef OW_MODEL_H
#define OW_MODEL_H

typedef long long int ow_int;

/* CasADi's calling convention: arguments and results as arrays of pointers,
 * integer and real work vectors whose sizes *_work reports. */
#define OW_DECLARE(fn) \
    int fn(const double** arg, double** res, ow_int* iw, double* w, int mem); \
    int fn##_work(ow_int* sz_arg, ow_int* sz_res, ow_int* sz_iw, ow_int* sz_w); \
    const ow_int* fn##_sparsity_out(ow_int i);

OW_DECLARE(ow_pre)    /* (p) -> q: purely parametric subexpressions */
OW_DECLARE(ow_ode)    /* (t, x, q) -> (xdot, z) */
OW_DECLARE(ow_ind)    /* (t, x, q) -> z alone (the root function at a point no right-hand side has seen) */
OW_DECLARE(ow_jac)    /* (t, x, q) -> dxdot/dx, sparse (CasADi's compressed column format) */
OW_DECLARE(ow_out)    /* (t, x, q) -> y */
OW_DECLARE(ow_check)  /* (t, x, q) -> the assertion and residual monitors, a contiguous part of y */
OW_DECLARE(ow_update) /* (t, x, q, d_pre) -> (x_new, d, next sample() instant or +inf) */
OW_DECLARE(ow_start)  /* (p) -> (x0, d0): start values of the states and of d */

enum { OW_TYPE_REAL = 0, OW_TYPE_INTEGER = 1, OW_TYPE_BOOLEAN = 2 };
/* Fixed entries of d (offsets from discrete_offset) */
enum { OW_D_INITIAL = 0, OW_D_EVENT = 1 };
enum { OW_USES_INITIAL = 1, OW_USES_SAMPLE = 2 };

typedef struct {
    const char* message;  /* text with {k} where argument k goes */
    int flag_vr;          /* > 0.5 when the assertion is violated */
    int first_argument_vr;
    int n_arguments;
    int is_warning;       /* AssertionLevel.warning: logged once, the simulation goes on */
    int at_end;           /* in 'when terminal()': checked once, when the simulation ends */
} ow_assertion;

typedef struct {
    const char* unknowns; /* the variables the Newton block solves for */
    int vr;
} ow_residual;

typedef struct {
    const char* model_name;
    const char* token;            /* instantiation token / GUID */
    int n_real;                   /* Float64 variables, vr 0 .. n_real-1 */
    int n_params;                 /* tunable parameters at vr 1 .. n_params */
    int input_offset;             /* vr of the first top-level input (they follow the parameters) */
    int n_inputs;
    int vr_tolerance;             /* solver settings, settable like parameters */
    int vr_max_step;
    int vr_seconds;               /* OW_N_CLOCKS Float64 outputs: the seconds of each OW_CLOCK_* */
    int state_offset;             /* vr of the first state */
    int n_states;
    int out_offset;               /* vr of y[0], y from ow_out */
    int n_out;
    int monitor_offset;           /* vr of the first monitor (what ow_check computes) */
    int n_monitors;
    int derivative_offset;        /* vr of der(x[0]) (the first outputs of ow_out) */
    int n_event_indicators;
    int n_discrete;               /* entries of d; the last one is __terminate */
    int discrete_offset;          /* vr of d[0] */
    int uses_flags;               /* OW_USES_INITIAL | OW_USES_SAMPLE: which of d's flags the model reads */
    int n_q;
    const double* start;          /* start value of every Float64 variable (0 where none) */
    const unsigned char* types;   /* OW_TYPE_* of every vr below n_real */
    const char* const* names;     /* name of every vr below n_real */
    const char* const* state_names;
    const double* state_nominals;  /* nominal of every state: its absolute tolerance is the relative one times it */
    int n_assertions;
    const ow_assertion* assertions;
    int n_residuals;
    const ow_residual* residuals;
    int n_terminates;
    const char* const* terminate_messages;  /* message of terminate() number k + 1 */
    double newton_residual_limit;
    double start_time, stop_time;  /* the default experiment */
} ow_model_info;

extern const ow_model_info OW_MODEL;

/* Integer statistics of the solver, vr n_real + k. */
enum {
    OW_STAT_STEPS, OW_STAT_RHS, OW_STAT_JACOBIANS, OW_STAT_ROOT_EVALS, OW_STAT_EVENTS,
    OW_STAT_NEWTON_FAILURES, OW_STAT_ERROR_TEST_FAILURES, OW_STAT_RESTARTS, OW_STAT_OUTPUTS,
    OW_STAT_NEWTON_ITERATIONS, OW_STAT_LINEAR_SETUPS, OW_N_STATS
};

/* Where a run's time goes, Float64 statistics vr_seconds + k: the right-hand sides (ow_ode), the
 * root function (ow_ind where no right-hand side has seen the point), the Jacobian (ow_jac), the
 * linear solver's set-ups and solves, and the outputs (ow_out); CVODE's own work is the rest. */
enum { OW_CLOCK_RHS, OW_CLOCK_ROOTS, OW_CLOCK_JACOBIAN, OW_CLOCK_LINEAR_SOLVER, OW_CLOCK_OUTPUTS, OW_N_CLOCKS };

#endif
