/* A C master for the tethered-UAV FMU: includes the generated header, links the shared library and
 * simulates 10 s of the default case with communication step 0.01 s.
 *
 * Usage: simulate_default GUID VR_TOP_TENSION VR_UAV_X
 * Prints "t top_tension uav_x" (%.17g) at every whole second on stdout; exits 0 on success,
 * 2 on bad arguments, 3 if the FMU refused a call (its messages are on stderr). */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "TetheredUAV.h"

static int logged_errors = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    if (status >= fmi2Error) logged_errors++;
    fprintf(stderr, "[%s] %s (%d): ", category, instance, (int)status);
    va_start(args, message);
    vfprintf(stderr, message, args);
    va_end(args);
    fputc('\n', stderr);
}

#define CHECK(call)                                                       \
    do {                                                                  \
        fmi2Status s_ = (call);                                           \
        if (s_ != fmi2OK) {                                               \
            fprintf(stderr, "%s returned %d\n", #call, (int)s_);          \
            fmi2FreeInstance(c);                                          \
            return 3;                                                     \
        }                                                                 \
    } while (0)

int main(int argc, char **argv) {
    fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
    fmi2ValueReference vr[2];
    fmi2Real values[2];
    fmi2Component c;
    int step;
    const double h = 0.01;
    if (argc != 4) return 2;
    vr[0] = (fmi2ValueReference)strtoul(argv[2], NULL, 10);
    vr[1] = (fmi2ValueReference)strtoul(argv[3], NULL, 10);
    if (fmi2GetVersion()[0] != '2') return 2;
    c = fmi2Instantiate("c-caller", fmi2CoSimulation, argv[1], NULL, &callbacks, fmi2False,
                        fmi2False);
    if (c == NULL) return 3;
    CHECK(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 10.0));
    CHECK(fmi2EnterInitializationMode(c));
    CHECK(fmi2ExitInitializationMode(c));
    for (step = 0; step < 1000; step++) {
        CHECK(fmi2DoStep(c, step * h, h, fmi2True));
        if ((step + 1) % 100 == 0) {
            CHECK(fmi2GetReal(c, vr, 2, values));
            if (!isfinite(values[0]) || !isfinite(values[1])) return 3;
            printf("%.17g %.17g %.17g\n", (step + 1) * h, values[0], values[1]);
        }
    }
    CHECK(fmi2Terminate(c));
    fmi2FreeInstance(c);
    return logged_errors == 0 ? 0 : 3;
}
