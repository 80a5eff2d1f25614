/* FMI 2.0 Model Exchange and Co-Simulation on the runtime core. */
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "ow_core.h"

#define M OW_MODEL

typedef struct {
    fmi2CallbackFunctions callbacks;
} importer2;

static void forward_log2(ow_instance* inst, ow_status status, const char* category, const char* message) {
    importer2* imp = inst->importer;
    if (!imp || !imp->callbacks.logger) return;
    int wanted = status >= OW_WARNING || inst->log_all || (inst->log_events && strcmp(category, "logEvents") == 0) ||
                 (inst->log_step_limits && strcmp(category, "logStepLimits") == 0);
    if (!wanted) return;
    /* The logger takes a printf format, and loggers written in other languages
     * often do not format it: pass the text itself, with % doubled. */
    char text[4096];
    size_t n = 0;
    for (const char* s = message; *s && n + 2 < sizeof text; s++) {
        if (*s == '%') text[n++] = '%';
        text[n++] = *s;
    }
    text[n] = 0;
    imp->callbacks.logger(imp->callbacks.componentEnvironment, inst->name, (fmi2Status)status, category, text);
}

#define INST ((ow_instance*)c)
#define GUARD(name)                                                          \
    if (!c) return fmi2Error;                                                \
    if (INST->mode == OW_FAILED) {                                           \
        ow_logf(INST, OW_ERROR, "logStatusError", "%s: " name " after an error", M.model_name); \
        return fmi2Error;                                                    \
    }

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t n, const fmi2String categories[]) {
    if (!c) return fmi2Error;
    INST->log_all = 0;
    INST->log_events = 0;
    INST->log_step_limits = 0;
    if (!loggingOn) return fmi2OK;
    if (n == 0) {
        INST->log_all = 1;
        INST->log_events = 1;
    }
    for (size_t i = 0; i < n; i++)
        if (strcmp(categories[i], "logEvents") == 0) INST->log_events = 1;
        else if (strcmp(categories[i], "logStepLimits") == 0) INST->log_step_limits = 1;
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String name, fmi2Type type, fmi2String guid, fmi2String resources,
                              const fmi2CallbackFunctions* functions, fmi2Boolean visible, fmi2Boolean loggingOn) {
    (void)resources;
    (void)visible;
    if (!functions) return NULL;
    if (!guid || strcmp(guid, M.token) != 0) {
        if (functions->logger)
            functions->logger(functions->componentEnvironment, name, fmi2Error, "logStatusError",
                              "%s: the GUID %s does not match the binary's %s", M.model_name, guid ? guid : "(null)",
                              M.token);
        return NULL;
    }
    importer2* imp = calloc(1, sizeof *imp);
    if (!imp) return NULL;
    imp->callbacks = *functions;
    ow_instance* inst = ow_instantiate(name, type == fmi2CoSimulation, forward_log2, imp);
    if (!inst) {
        free(imp);
        return NULL;
    }
    /* Errors and warnings are always logged; loggingOn turns on every category (fmi2SetDebugLogging
     * chooses them one by one). */
    inst->log_all = inst->log_events = loggingOn ? 1 : 0;
    return inst;
}

void fmi2FreeInstance(fmi2Component c) {
    if (!c) return;
    void* imp = INST->importer;
    ow_free(INST);
    free(imp);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    GUARD("fmi2SetupExperiment");
    return (fmi2Status)ow_setup(INST, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime);
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    GUARD("fmi2EnterInitializationMode");
    return (fmi2Status)ow_enter_initialization(INST);
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    GUARD("fmi2ExitInitializationMode");
    return (fmi2Status)ow_exit_initialization(INST);
}

fmi2Status fmi2Terminate(fmi2Component c) {
    if (!c) return fmi2Error;
    ow_status s = ow_check_end(INST);  /* the assertions of 'when terminal()' */
    if (INST->mode != OW_FAILED) INST->mode = OW_TERMINATED;
    return (fmi2Status)s;
}

fmi2Status fmi2Reset(fmi2Component c) {
    if (!c) return fmi2Error;
    return (fmi2Status)ow_reset(INST);
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    GUARD("fmi2GetReal");
    return (fmi2Status)ow_get_real(INST, vr, nvr, value);
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    GUARD("fmi2GetInteger");
    return (fmi2Status)ow_get_integer(INST, vr, nvr, value);
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    GUARD("fmi2GetBoolean");
    return (fmi2Status)ow_get_boolean(INST, vr, nvr, value);
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    (void)vr;
    (void)value;
    GUARD("fmi2GetString");
    return nvr ? (fmi2Status)ow_fail(INST, "%s: the model has no String variables", M.model_name) : fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    GUARD("fmi2SetReal");
    return (fmi2Status)ow_set_real(INST, vr, nvr, value);
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    GUARD("fmi2SetInteger");
    return (fmi2Status)ow_set_integer(INST, vr, nvr, value);
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
    GUARD("fmi2SetBoolean");
    return (fmi2Status)ow_set_boolean(INST, vr, nvr, value);
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    (void)vr;
    (void)value;
    GUARD("fmi2SetString");
    return nvr ? (fmi2Status)ow_fail(INST, "%s: the model has no String variables", M.model_name) : fmi2OK;
}

/* Not offered (canGetAndSetFMUstate, providesDirectionalDerivative are false). */
#define UNSUPPORTED(call)                                                                     \
    {                                                                                         \
        if (c) ow_logf(INST, OW_ERROR, "logStatusError", "%s: " call " is not supported", M.model_name); \
        return fmi2Error;                                                                     \
    }
/* FMU state (ow_core.c): one flat buffer, its serialization a copy. */
fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
    GUARD("fmi2GetFMUstate");
    return (fmi2Status)ow_save_state(INST, state);
}
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
    if (!c) return fmi2Error;
    return (fmi2Status)ow_restore_state(INST, state);
}
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
    if (!c) return fmi2Error;
    ow_free_state(state);
    return fmi2OK;
}
fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t* size) {
    (void)state;
    if (!c) return fmi2Error;
    *size = ow_state_size();
    return fmi2OK;
}
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[], size_t size) {
    if (!c) return fmi2Error;
    return (fmi2Status)ow_serialize_state(INST, state, (unsigned char*)bytes, size);
}
fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate* state) {
    if (!c) return fmi2Error;
    return (fmi2Status)ow_deserialize_state(INST, (const unsigned char*)bytes, size, state);
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz, const fmi2Real dv[], fmi2Real dz[]) {
    (void)u; (void)nu; (void)z; (void)nz; (void)dv; (void)dz;
    UNSUPPORTED("fmi2GetDirectionalDerivative")
}

/* ------------------------------------------------------------ Model Exchange */

fmi2Status fmi2EnterEventMode(fmi2Component c) {
    GUARD("fmi2EnterEventMode");
    INST->mode = OW_EVENT;
    if (INST->log_events) ow_logf(INST, OW_OK, "logEvents", "event at t = %.17g", INST->t);
    return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo* info) {
    GUARD("fmi2NewDiscreteStates");
    int again = 0, changed = 0, stop = 0, defined = 0;
    double next = 0.0;
    ow_status s = ow_update_discrete(INST, &again, &changed, &stop, &defined, &next);
    info->newDiscreteStatesNeeded = again;
    info->terminateSimulation = stop;
    info->nominalsOfContinuousStatesChanged = fmi2False;
    info->valuesOfContinuousStatesChanged = changed;
    info->nextEventTimeDefined = defined;
    info->nextEventTime = next;
    return (fmi2Status)s;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
    GUARD("fmi2EnterContinuousTimeMode");
    INST->mode = OW_CONTINUOUS;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetPrior, fmi2Boolean* enterEventMode,
                                       fmi2Boolean* terminate) {
    (void)noSetPrior;
    GUARD("fmi2CompletedIntegratorStep");
    int event = 0, stop = 0;
    ow_status s = ow_completed_step(INST, &event, &stop);
    *enterEventMode = event;
    *terminate = stop;
    return (fmi2Status)s;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time) {
    GUARD("fmi2SetTime");
    return (fmi2Status)ow_set_time(INST, time);
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx) {
    GUARD("fmi2SetContinuousStates");
    return (fmi2Status)ow_set_states(INST, x, nx);
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx) {
    GUARD("fmi2GetDerivatives");
    return (fmi2Status)ow_get_derivatives(INST, derivatives, nx);
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real z[], size_t ni) {
    GUARD("fmi2GetEventIndicators");
    return (fmi2Status)ow_get_event_indicators(INST, z, ni);
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx) {
    GUARD("fmi2GetContinuousStates");
    return (fmi2Status)ow_get_states(INST, x, nx);
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real nominals[], size_t nx) {
    GUARD("fmi2GetNominalsOfContinuousStates");
    return (fmi2Status)ow_get_nominals(INST, nominals, nx);
}

/* -------------------------------------------------------------- Co-Simulation */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
    (void)vr; (void)order; (void)value;
    GUARD("fmi2SetRealInputDerivatives");
    /* canInterpolateInputs is false: inputs are held constant over a communication step */
    return nvr ? (fmi2Status)ow_fail(INST, "%s: input derivatives are not used (canInterpolateInputs=false)",
                                     M.model_name) : fmi2OK;
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[]) {
    (void)vr; (void)order; (void)value;
    GUARD("fmi2GetRealOutputDerivatives");
    return nvr ? (fmi2Status)ow_fail(INST, "%s: output derivatives are not provided", M.model_name) : fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetPrior) {
    (void)noSetPrior;
    GUARD("fmi2DoStep");
    ow_status s = ow_do_step(INST, t, h);
    /* terminate() ended the simulation inside the step: fmi2Discard, and fmi2Terminated says why */
    return s == OW_OK && INST->terminated ? fmi2Discard : (fmi2Status)s;
}

fmi2Status fmi2CancelStep(fmi2Component c) { UNSUPPORTED("fmi2CancelStep") }

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* value) {
    (void)s; (void)value; UNSUPPORTED("fmi2GetStatus")
}
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
    if (c && s == fmi2LastSuccessfulTime) {
        *value = INST->t;
        return fmi2OK;
    }
    (void)value; UNSUPPORTED("fmi2GetRealStatus")
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer* value) {
    (void)s; (void)value; UNSUPPORTED("fmi2GetIntegerStatus")
}
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
    if (c && s == fmi2Terminated) {
        *value = INST->terminated ? fmi2True : fmi2False;
        return fmi2OK;
    }
    (void)value; UNSUPPORTED("fmi2GetBooleanStatus")
}
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String* value) {
    (void)s; (void)value; UNSUPPORTED("fmi2GetStringStatus")
}
