/* FMI 3.0 Model Exchange and Co-Simulation on the runtime core. */
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"
#include "ow_core.h"

#define M OW_MODEL

typedef struct {
    fmi3InstanceEnvironment environment;
    fmi3LogMessageCallback log;
} importer3;

static void forward_log3(ow_instance* inst, ow_status status, const char* category, const char* message) {
    importer3* imp = inst->importer;
    if (!imp || !imp->log) return;
    int wanted = status >= OW_WARNING || inst->log_all || (inst->log_events && strcmp(category, "logEvents") == 0) ||
                 (inst->log_step_limits && strcmp(category, "logStepLimits") == 0);
    if (wanted) imp->log(imp->environment, (fmi3Status)status, category, message);
}

#define INST ((ow_instance*)instance)
#define GUARD(name)                                                                            \
    if (!instance) return fmi3Error;                                                           \
    if (INST->mode == OW_FAILED) {                                                             \
        ow_logf(INST, OW_ERROR, "logStatusError", "%s: " name " after an error", M.model_name); \
        return fmi3Error;                                                                      \
    }
#define UNSUPPORTED(call)                                                                                 \
    {                                                                                                     \
        if (instance) ow_logf(INST, OW_ERROR, "logStatusError", "%s: " call " is not supported", M.model_name); \
        return fmi3Error;                                                                                 \
    }

const char* fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t n, const fmi3String categories[]) {
    if (!instance) return fmi3Error;
    INST->log_all = 0;
    INST->log_events = 0;
    INST->log_step_limits = 0;
    if (!loggingOn) return fmi3OK;
    if (n == 0) INST->log_all = INST->log_events = 1;
    for (size_t i = 0; i < n; i++)
        if (strcmp(categories[i], "logEvents") == 0) INST->log_events = 1;
        else if (strcmp(categories[i], "logStepLimits") == 0) INST->log_step_limits = 1;
    return fmi3OK;
}

static fmi3Instance instantiate(fmi3String name, fmi3String token, int co_simulation, fmi3InstanceEnvironment env,
                                fmi3LogMessageCallback log, fmi3Boolean loggingOn) {
    if (!token || strcmp(token, M.token) != 0) {
        if (log) log(env, fmi3Error, "logStatusError", "the instantiation token does not match the binary's");
        return NULL;
    }
    importer3* imp = calloc(1, sizeof *imp);
    if (!imp) return NULL;
    imp->environment = env;
    imp->log = log;
    ow_instance* inst = ow_instantiate(name, co_simulation, forward_log3, imp);
    if (!inst) {
        free(imp);
        return NULL;
    }
    /* Errors and warnings are always logged; loggingOn turns on every category. */
    inst->log_all = inst->log_events = loggingOn ? 1 : 0;
    return inst;
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String name, fmi3String token, fmi3String resources, fmi3Boolean visible,
                                          fmi3Boolean loggingOn, fmi3InstanceEnvironment env,
                                          fmi3LogMessageCallback log) {
    (void)resources; (void)visible;
    return instantiate(name, token, 0, env, log, loggingOn);
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String name, fmi3String token, fmi3String resources, fmi3Boolean visible,
                                         fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
                                         fmi3Boolean earlyReturnAllowed, const fmi3ValueReference required[],
                                         size_t nRequired, fmi3InstanceEnvironment env, fmi3LogMessageCallback log,
                                         fmi3IntermediateUpdateCallback update) {
    (void)resources; (void)visible; (void)earlyReturnAllowed; (void)required; (void)nRequired;
    (void)update;
    if (eventModeUsed) {
        /* hasEventMode is false: events are handled inside doStep. */
        if (log) log(env, fmi3Error, "logStatusError", "event mode in Co-Simulation is not supported");
        return NULL;
    }
    return instantiate(name, token, 1, env, log, loggingOn);
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String name, fmi3String token, fmi3String resources,
                                               fmi3Boolean visible, fmi3Boolean loggingOn, fmi3InstanceEnvironment env,
                                               fmi3LogMessageCallback log, fmi3ClockUpdateCallback clock,
                                               fmi3LockPreemptionCallback lock, fmi3UnlockPreemptionCallback unlock) {
    (void)name; (void)token; (void)resources; (void)visible; (void)loggingOn; (void)clock; (void)lock; (void)unlock;
    if (log) log(env, fmi3Error, "logStatusError", "Scheduled Execution is not supported");
    return NULL;
}

void fmi3FreeInstance(fmi3Instance instance) {
    if (!instance) return;
    void* imp = INST->importer;
    ow_free(INST);
    free(imp);
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
    GUARD("fmi3EnterInitializationMode");
    ow_status s = ow_setup(INST, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime);
    if (s != OW_OK) return (fmi3Status)s;
    return (fmi3Status)ow_enter_initialization(INST);
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
    GUARD("fmi3ExitInitializationMode");
    return (fmi3Status)ow_exit_initialization(INST);
}

fmi3Status fmi3EnterEventMode(fmi3Instance instance) {
    GUARD("fmi3EnterEventMode");
    INST->mode = OW_EVENT;
    if (INST->log_events) ow_logf(INST, OW_OK, "logEvents", "event at t = %.17g", INST->t);
    return fmi3OK;
}

fmi3Status fmi3Terminate(fmi3Instance instance) {
    if (!instance) return fmi3Error;
    ow_status s = ow_check_end(INST);  /* the assertions of 'when terminal()' */
    if (INST->mode != OW_FAILED) INST->mode = OW_TERMINATED;
    return (fmi3Status)s;
}

fmi3Status fmi3Reset(fmi3Instance instance) {
    if (!instance) return fmi3Error;
    return (fmi3Status)ow_reset(INST);
}

fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Float64 values[],
                          size_t nValues) {
    GUARD("fmi3GetFloat64");
    if (nValues != nvr) return (fmi3Status)ow_fail(INST, "%s: arrays are not supported", M.model_name);
    return (fmi3Status)ow_get_real(INST, vr, nvr, values);
}

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Float64 values[],
                          size_t nValues) {
    GUARD("fmi3SetFloat64");
    if (nValues != nvr) return (fmi3Status)ow_fail(INST, "%s: arrays are not supported", M.model_name);
    return (fmi3Status)ow_set_real(INST, vr, nvr, values);
}

fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Int32 values[],
                        size_t nValues) {
    GUARD("fmi3GetInt32");
    if (nValues != nvr) return (fmi3Status)ow_fail(INST, "%s: arrays are not supported", M.model_name);
    return (fmi3Status)ow_get_integer(INST, vr, nvr, values);
}

fmi3Status fmi3GetBoolean(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Boolean values[],
                          size_t nValues) {
    GUARD("fmi3GetBoolean");
    if (nValues != nvr) return (fmi3Status)ow_fail(INST, "%s: arrays are not supported", M.model_name);
    for (size_t i = 0; i < nvr; i++) {
        int b = 0;
        ow_status s = ow_get_boolean(INST, &vr[i], 1, &b);
        if (s != OW_OK) return (fmi3Status)s;
        values[i] = b ? fmi3True : fmi3False;
    }
    return fmi3OK;
}

fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Int32 values[],
                        size_t nValues) {
    GUARD("fmi3SetInt32");
    if (nValues != nvr) return (fmi3Status)ow_fail(INST, "%s: arrays are not supported", M.model_name);
    return (fmi3Status)ow_set_integer(INST, vr, nvr, values);
}

fmi3Status fmi3SetBoolean(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Boolean values[],
                          size_t nValues) {
    GUARD("fmi3SetBoolean");
    if (nValues != nvr) return (fmi3Status)ow_fail(INST, "%s: arrays are not supported", M.model_name);
    for (size_t i = 0; i < nvr; i++) {
        int b = values[i] ? 1 : 0;
        ow_status s = ow_set_boolean(INST, &vr[i], 1, &b);
        if (s != OW_OK) return (fmi3Status)s;
    }
    return fmi3OK;
}

/* Types the model has no variables of: any access names the missing type. */
#define NO_GETTER(fn, type)                                                                                  \
    fmi3Status fn(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, type values[], size_t nv) { \
        (void)vr; (void)values; (void)nv;                                                                    \
        GUARD(#fn);                                                                                          \
        return nvr ? (fmi3Status)ow_fail(INST, "%s: " #fn ": no such variables", M.model_name) : fmi3OK;     \
    }
#define NO_SETTER(fn, type)                                                                                        \
    fmi3Status fn(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const type values[], size_t nv) { \
        (void)vr; (void)values; (void)nv;                                                                          \
        GUARD(#fn);                                                                                                \
        return nvr ? (fmi3Status)ow_fail(INST, "%s: " #fn ": no such variables", M.model_name) : fmi3OK;           \
    }
NO_GETTER(fmi3GetFloat32, fmi3Float32)
NO_GETTER(fmi3GetInt8, fmi3Int8)
NO_GETTER(fmi3GetUInt8, fmi3UInt8)
NO_GETTER(fmi3GetInt16, fmi3Int16)
NO_GETTER(fmi3GetUInt16, fmi3UInt16)
NO_GETTER(fmi3GetUInt32, fmi3UInt32)
NO_GETTER(fmi3GetInt64, fmi3Int64)
NO_GETTER(fmi3GetUInt64, fmi3UInt64)
NO_GETTER(fmi3GetString, fmi3String)
NO_SETTER(fmi3SetFloat32, fmi3Float32)
NO_SETTER(fmi3SetInt8, fmi3Int8)
NO_SETTER(fmi3SetUInt8, fmi3UInt8)
NO_SETTER(fmi3SetInt16, fmi3Int16)
NO_SETTER(fmi3SetUInt16, fmi3UInt16)
NO_SETTER(fmi3SetUInt32, fmi3UInt32)
NO_SETTER(fmi3SetInt64, fmi3Int64)
NO_SETTER(fmi3SetUInt64, fmi3UInt64)
NO_SETTER(fmi3SetString, fmi3String)

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, size_t sizes[],
                         fmi3Binary values[], size_t nv) {
    (void)vr; (void)nvr; (void)sizes; (void)values; (void)nv; UNSUPPORTED("fmi3GetBinary")
}
fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const size_t sizes[],
                         const fmi3Binary values[], size_t nv) {
    (void)vr; (void)nvr; (void)sizes; (void)values; (void)nv; UNSUPPORTED("fmi3SetBinary")
}
fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, fmi3Clock values[]) {
    (void)vr; (void)nvr; (void)values; UNSUPPORTED("fmi3GetClock")
}
fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const fmi3Clock values[]) {
    (void)vr; (void)nvr; (void)values; UNSUPPORTED("fmi3SetClock")
}
fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference vr, size_t* n) {
    (void)vr; (void)n; UNSUPPORTED("fmi3GetNumberOfVariableDependencies")
}
fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference dependent, size_t e[],
                                       fmi3ValueReference independents[], size_t ei[], fmi3DependencyKind kinds[],
                                       size_t n) {
    (void)dependent; (void)e; (void)independents; (void)ei; (void)kinds; (void)n;
    UNSUPPORTED("fmi3GetVariableDependencies")
}
/* FMU state (ow_core.c): one flat buffer, its serialization a copy. */
fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState* state) {
    GUARD("fmi3GetFMUState");
    return (fmi3Status)ow_save_state(INST, state);
}
fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState state) {
    if (!instance) return fmi3Error;
    return (fmi3Status)ow_restore_state(INST, state);
}
fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState* state) {
    if (!instance) return fmi3Error;
    ow_free_state(state);
    return fmi3OK;
}
fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState state, size_t* size) {
    (void)state;
    if (!instance) return fmi3Error;
    *size = ow_state_size();
    return fmi3OK;
}
fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState state, fmi3Byte bytes[], size_t size) {
    if (!instance) return fmi3Error;
    return (fmi3Status)ow_serialize_state(INST, state, (unsigned char*)bytes, size);
}
fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte bytes[], size_t size, fmi3FMUState* state) {
    if (!instance) return fmi3Error;
    return (fmi3Status)ow_deserialize_state(INST, (const unsigned char*)bytes, size, state);
}
fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference u[], size_t nu,
                                        const fmi3ValueReference k[], size_t nk, const fmi3Float64 seed[],
                                        size_t ns, fmi3Float64 sens[], size_t nsens) {
    (void)u; (void)nu; (void)k; (void)nk; (void)seed; (void)ns; (void)sens; (void)nsens;
    UNSUPPORTED("fmi3GetDirectionalDerivative")
}
fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference u[], size_t nu,
                                    const fmi3ValueReference k[], size_t nk, const fmi3Float64 seed[], size_t ns,
                                    fmi3Float64 sens[], size_t nsens) {
    (void)u; (void)nu; (void)k; (void)nk; (void)seed; (void)ns; (void)sens; (void)nsens;
    UNSUPPORTED("fmi3GetAdjointDerivative")
}
fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) { UNSUPPORTED("fmi3EnterConfigurationMode") }
fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) { UNSUPPORTED("fmi3ExitConfigurationMode") }
fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t n, fmi3Float64 iv[],
                                  fmi3IntervalQualifier q[]) {
    (void)vr; (void)n; (void)iv; (void)q; UNSUPPORTED("fmi3GetIntervalDecimal")
}
fmi3Status fmi3GetIntervalFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t n, fmi3UInt64 c[],
                                   fmi3UInt64 r[], fmi3IntervalQualifier q[]) {
    (void)vr; (void)n; (void)c; (void)r; (void)q; UNSUPPORTED("fmi3GetIntervalFraction")
}
fmi3Status fmi3GetShiftDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t n, fmi3Float64 s[]) {
    (void)vr; (void)n; (void)s; UNSUPPORTED("fmi3GetShiftDecimal")
}
fmi3Status fmi3GetShiftFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t n, fmi3UInt64 c[],
                                fmi3UInt64 r[]) {
    (void)vr; (void)n; (void)c; (void)r; UNSUPPORTED("fmi3GetShiftFraction")
}
fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t n,
                                  const fmi3Float64 iv[]) {
    (void)vr; (void)n; (void)iv; UNSUPPORTED("fmi3SetIntervalDecimal")
}
fmi3Status fmi3SetIntervalFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t n,
                                   const fmi3UInt64 c[], const fmi3UInt64 r[]) {
    (void)vr; (void)n; (void)c; (void)r; UNSUPPORTED("fmi3SetIntervalFraction")
}
fmi3Status fmi3SetShiftDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t n, const fmi3Float64 s[]) {
    (void)vr; (void)n; (void)s; UNSUPPORTED("fmi3SetShiftDecimal")
}
fmi3Status fmi3SetShiftFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t n, const fmi3UInt64 c[],
                                const fmi3UInt64 r[]) {
    (void)vr; (void)n; (void)c; (void)r; UNSUPPORTED("fmi3SetShiftFraction")
}
fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) { UNSUPPORTED("fmi3EvaluateDiscreteStates") }
fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference clock, fmi3Float64 t) {
    (void)clock; (void)t; UNSUPPORTED("fmi3ActivateModelPartition")
}

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean* again, fmi3Boolean* terminate,
                                    fmi3Boolean* nominalsChanged, fmi3Boolean* valuesChanged,
                                    fmi3Boolean* nextEventTimeDefined, fmi3Float64* nextEventTime) {
    GUARD("fmi3UpdateDiscreteStates");
    int more = 0, changed = 0, stop = 0, defined = 0;
    double next = 0.0;
    ow_status s = ow_update_discrete(INST, &more, &changed, &stop, &defined, &next);
    *again = more;
    *terminate = stop;
    *nominalsChanged = fmi3False;
    *valuesChanged = changed;
    *nextEventTimeDefined = defined;
    *nextEventTime = next;
    return (fmi3Status)s;
}

/* ------------------------------------------------------------ Model Exchange */

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance) {
    GUARD("fmi3EnterContinuousTimeMode");
    INST->mode = OW_CONTINUOUS;
    return fmi3OK;
}

fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean noSetPrior, fmi3Boolean* enterEventMode,
                                       fmi3Boolean* terminate) {
    (void)noSetPrior;
    GUARD("fmi3CompletedIntegratorStep");
    int event = 0, stop = 0;
    ow_status s = ow_completed_step(INST, &event, &stop);
    *enterEventMode = event;
    *terminate = stop;
    return (fmi3Status)s;
}

fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64 time) {
    GUARD("fmi3SetTime");
    return (fmi3Status)ow_set_time(INST, time);
}

fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64 x[], size_t nx) {
    GUARD("fmi3SetContinuousStates");
    return (fmi3Status)ow_set_states(INST, x, nx);
}

fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64 dx[], size_t nx) {
    GUARD("fmi3GetContinuousStateDerivatives");
    return (fmi3Status)ow_get_derivatives(INST, dx, nx);
}

fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64 z[], size_t nz) {
    GUARD("fmi3GetEventIndicators");
    return (fmi3Status)ow_get_event_indicators(INST, z, nz);
}

fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64 x[], size_t nx) {
    GUARD("fmi3GetContinuousStates");
    return (fmi3Status)ow_get_states(INST, x, nx);
}

fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64 nominals[], size_t nx) {
    GUARD("fmi3GetNominalsOfContinuousStates");
    return (fmi3Status)ow_get_nominals(INST, nominals, nx);
}

fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t* n) {
    GUARD("fmi3GetNumberOfEventIndicators");
    *n = (size_t)M.n_event_indicators;
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t* n) {
    GUARD("fmi3GetNumberOfContinuousStates");
    *n = (size_t)M.n_states;
    return fmi3OK;
}

/* -------------------------------------------------------------- Co-Simulation */

fmi3Status fmi3EnterStepMode(fmi3Instance instance) {
    GUARD("fmi3EnterStepMode");
    INST->mode = OW_STEP;
    return fmi3OK;
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                    const fmi3Int32 orders[], fmi3Float64 values[], size_t nValues) {
    (void)vr; (void)nvr; (void)orders; (void)values; (void)nValues; UNSUPPORTED("fmi3GetOutputDerivatives")
}

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 t, fmi3Float64 h, fmi3Boolean noSetPrior,
                      fmi3Boolean* eventHandlingNeeded, fmi3Boolean* terminate, fmi3Boolean* earlyReturn,
                      fmi3Float64* lastSuccessfulTime) {
    (void)noSetPrior;
    GUARD("fmi3DoStep");
    ow_status s = ow_do_step(INST, t, h);
    *eventHandlingNeeded = fmi3False;
    *terminate = INST->terminated ? fmi3True : fmi3False;
    *earlyReturn = fmi3False;
    *lastSuccessfulTime = INST->t;
    return (fmi3Status)s;
}
