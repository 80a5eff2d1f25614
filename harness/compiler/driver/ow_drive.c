/* The cs route's output loop in C: one doStep per output interval and one
 * read of the outputs after each, into a table the harness passes in.
 *
 * It calls an FMU's own fmi3DoStep/fmi3GetFloat64 (or fmi2DoStep/fmi2GetReal)
 * through the function pointers of the library the harness has loaded, so the
 * FMU stays a standard one and any Co-Simulation FMU can be driven; what it
 * saves is the Python round trip per output point (a few tens of
 * microseconds, against ten milliseconds for a whole run of a small model). */
#include <stddef.h>

#include "fmi2FunctionTypes.h"
#include "fmi3FunctionTypes.h"

/* Rows 0..n_steps of out (n_vr values each): the outputs at t0 (already
 * initialised) and after each step; time k is min(t0 + k*interval, t1).
 * Returns the first status above Warning (and *done, the rows written), or 0. */
int ow_drive_fmi3(fmi3Instance instance, fmi3DoStepTYPE* do_step, fmi3GetFloat64TYPE* get, double t0, double t1,
                  double interval, long n_steps, const fmi3ValueReference* vrs, size_t n_vr, double* out,
                  long* done) {
    double t = t0;
    *done = 0;
    if (n_vr && get(instance, vrs, n_vr, out, n_vr) > fmi3Warning) return fmi3Error;
    *done = 1;
    for (long k = 1; k <= n_steps; k++) {
        double t_next = t0 + (double)k * interval;
        if (t_next > t1) t_next = t1;
        fmi3Boolean event = fmi3False, terminate = fmi3False, early = fmi3False;
        fmi3Float64 last = t;
        fmi3Status s = do_step(instance, t, t_next - t, fmi3True, &event, &terminate, &early, &last);
        if (s > fmi3Warning) return (int)s;
        t = t_next;
        if (n_vr && (s = get(instance, vrs, n_vr, out + (size_t)k * n_vr, n_vr)) > fmi3Warning) return (int)s;
        *done = k + 1;
    }
    return 0;
}

int ow_drive_fmi2(fmi2Component c, fmi2DoStepTYPE* do_step, fmi2GetRealTYPE* get, double t0, double t1,
                  double interval, long n_steps, const fmi2ValueReference* vrs, size_t n_vr, double* out,
                  long* done) {
    double t = t0;
    *done = 0;
    if (n_vr && get(c, vrs, n_vr, out) > fmi2Warning) return fmi2Error;
    *done = 1;
    for (long k = 1; k <= n_steps; k++) {
        double t_next = t0 + (double)k * interval;
        if (t_next > t1) t_next = t1;
        fmi2Status s = do_step(c, t, t_next - t, fmi2True);
        if (s > fmi2Warning) return (int)s;
        t = t_next;
        if (n_vr && (s = get(c, vrs, n_vr, out + (size_t)k * n_vr)) > fmi2Warning) return (int)s;
        *done = k + 1;
    }
    return 0;
}
