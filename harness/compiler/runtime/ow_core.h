/* The FMI-version-independent part of the FMU runtime: one instance of a
 * model, its values, the event iteration and the CVODE solver that the
 * Co-Simulation interface steps with.  ow_fmi2.c and ow_fmi3.c map the two
 * APIs onto these functions. */
#ifndef OW_CORE_H
#define OW_CORE_H

#include <stddef.h>

#include "ow_model.h"

typedef enum { OW_OK = 0, OW_WARNING = 1, OW_DISCARD = 2, OW_ERROR = 3, OW_FATAL = 4 } ow_status;

typedef enum {
    OW_INSTANTIATED, OW_INITIALIZATION, OW_EVENT, OW_CONTINUOUS, OW_STEP, OW_TERMINATED, OW_FAILED
} ow_mode;

struct ow_instance;
/* Forwards one message to the importer's logger (the API layer knows its signature). */
typedef void (*ow_log_fn)(struct ow_instance* inst, ow_status status, const char* category, const char* message);

typedef struct ow_instance {
    const char* name;
    int co_simulation;
    ow_mode mode;
    ow_log_fn log;
    void* importer;            /* the API layer's callbacks and environment */
    int log_events;            /* the logEvents category is on */
    int log_step_limits;       /* the logStepLimits category is on when CVODE starts: each of its steps counted */
    int log_all;

    double t;
    double* v;                 /* every Float64 value, index = value reference */
    unsigned char* set_by_user;/* per Float64: the importer set it (a state start overrides ow_start) */
    unsigned char* warned;     /* per assertion: a warning-level one has been logged already */
    double* q;                 /* parametric subexpressions, valid from initialisation on */
    double* xdot;
    double* z;
    signed char* z_sides;      /* Model Exchange: the side of zero of each event indicator at the last event */
    double* d_new;             /* the discrete memory after one pass of ow_update (d itself is in v) */
    double* x_new;
    double* start_buf;         /* ow_start's (x0, d0) */
    double next_event_time;    /* next sample() instant (+inf: none) */
    int init_pending;          /* Model Exchange: the initial event iteration is still to be run */
    int terminated;            /* a terminate() fired */
    int end_checked;           /* the assertions of 'when terminal()' have been checked */
    int inputs_changed;        /* an input changed since the solver last started: an event at the next step */
    double* jac_nz;
    double* cache_x;
    double cache_t;
    int cache_valid;           /* xdot and z belong to (cache_t, cache_x) */
    int out_valid;             /* v[out_offset...] belong to the current t and states */
    long long stats[OW_N_STATS];
    double seconds[OW_N_CLOCKS];  /* OW_CLOCK_* */

    double start_time, stop_time;
    int stop_time_defined;
    double tolerance;          /* relative tolerance of CVODE (absolute: the same, states nominal 1) */

    /* CasADi work vectors, sized for the largest of the six functions. */
    const double** arg;
    double** res;
    ow_int* iw;
    double* w;

    /* CVODE (allocated in the Co-Simulation interface only). */
    void* sunctx;
    void* cvode;
    void* y;
    void* abstol;
    void* matrix;
    void* linsol;
    int sparse;                /* CVODE's matrix is sparse (CSC, ow_sparse.c's solver), else dense */
    long long* sparse_pattern; /* CSC pattern of I - gamma*J: colptr[n+1] then rowind[nnz] */
    int sparse_nnz;
    int* jac_entry;            /* CasADi's Jacobian nonzero k -> entry of the CSC matrix */
    char solver_message[512];
    long long* step_limits;    /* per state: the steps whose largest weighted local error was its (logStepLimits) */
    long counted_steps;        /* CVODE's steps since its last (re)start that step_limits holds */
    void* local_errors;        /* logStepLimits: CVODE's estimated local errors and error weights of the last step */
    void* error_weights;
} ow_instance;

ow_instance* ow_instantiate(const char* name, int co_simulation, ow_log_fn log, void* importer);
void ow_free(ow_instance* inst);
ow_status ow_reset(ow_instance* inst);

void ow_logf(ow_instance* inst, ow_status status, const char* category, const char* fmt, ...);
ow_status ow_fail(ow_instance* inst, const char* fmt, ...);  /* logs an error and marks the instance failed */

ow_status ow_setup(ow_instance* inst, int tolerance_defined, double tolerance, double start_time,
                   int stop_time_defined, double stop_time);
ow_status ow_enter_initialization(ow_instance* inst);
ow_status ow_exit_initialization(ow_instance* inst);

ow_status ow_get_real(ow_instance* inst, const unsigned int vr[], size_t n, double values[]);
ow_status ow_set_real(ow_instance* inst, const unsigned int vr[], size_t n, const double values[]);
ow_status ow_get_integer(ow_instance* inst, const unsigned int vr[], size_t n, int values[]);
ow_status ow_set_integer(ow_instance* inst, const unsigned int vr[], size_t n, const int values[]);
ow_status ow_set_boolean(ow_instance* inst, const unsigned int vr[], size_t n, const int values[]);

/* Model Exchange */
ow_status ow_set_time(ow_instance* inst, double t);
ow_status ow_set_states(ow_instance* inst, const double x[], size_t n);
ow_status ow_get_states(ow_instance* inst, double x[], size_t n);
ow_status ow_get_derivatives(ow_instance* inst, double dx[], size_t n);
ow_status ow_get_event_indicators(ow_instance* inst, double z[], size_t n);
ow_status ow_get_nominals(ow_instance* inst, double nominals[], size_t n);
ow_status ow_completed_step(ow_instance* inst, int* enter_event_mode, int* terminate);
/* The event iteration at the current time, until the discrete values settle (FMI's
 * updateDiscreteStates does it all in one call: *again is always 0). */
ow_status ow_update_discrete(ow_instance* inst, int* again, int* states_changed, int* terminate,
                             int* next_time_defined, double* next_time);
ow_status ow_get_boolean(ow_instance* inst, const unsigned int vr[], size_t n, int values[]);

/* The assertions of 'when terminal()', once, when the simulation ends (stop time, terminate(), Terminate). */
ow_status ow_check_end(ow_instance* inst);

/* Co-Simulation: integrate from the current time by h with CVODE, events included. */
ow_status ow_do_step(ow_instance* inst, double t_current, double h);

/* FMU state: a flat buffer of ow_state_size() bytes (see ow_core.c for what it holds). */
size_t ow_state_size(void);
ow_status ow_get_state(ow_instance* inst, unsigned char* out);
ow_status ow_check_state(ow_instance* inst, const unsigned char* bytes, size_t n);  /* a buffer of this model? */
ow_status ow_set_state(ow_instance* inst, const unsigned char* bytes);
ow_status ow_save_state(ow_instance* inst, void** state);  /* *state reused when set, allocated when NULL */
ow_status ow_restore_state(ow_instance* inst, const void* state);
void ow_free_state(void** state);
ow_status ow_serialize_state(ow_instance* inst, const void* state, unsigned char* bytes, size_t size);
ow_status ow_deserialize_state(ow_instance* inst, const unsigned char* bytes, size_t size, void** state);

#endif
