/* A minimal portable C master for one cross-built FMU library (docs/platforms.md): loads it at run
 * time (LoadLibrary on Windows, dlopen elsewhere), sets Real/Float64 variables to fixed values
 * after instantiation (start values and constant inputs), initializes, and steps it with a fixed
 * step through the FMI 2.0 and then the FMI 3.0 API. scripts/test-cross.sh runs FlightController
 * with it on every platform: a hover measured off its setpoint, so that its cascade (attitude from
 * the quaternion, the rate loops, the mixer) and its integrators act.
 *
 * Usage: step_fmu LIBRARY GUID TOKEN LABEL STEP STEPS SETS OUTPUTS
 *   SETS: vr=value,vr=value,... (%lg values); OUTPUTS: exactly three value references, vr,vr,vr.
 * Prints "api LABEL t y1 y2 y3" (%.17g) at every whole second (the format compare_trajectories.py
 * reads). Exit status: 0 on success, 2 on a usage or loading error, 3 when an FMI call fails. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "TetheredUAV.h"
#include "TetheredUAV_fmi3.h"

#ifdef _WIN32
#include <windows.h>
static void *open_library(const char *path) { return (void *)LoadLibraryA(path); }
static void *lookup(void *lib, const char *name) {
    return (void *)GetProcAddress((HMODULE)lib, name);
}
#else
#include <dlfcn.h>
static void *open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *lookup(void *lib, const char *name) { return dlsym(lib, name); }
#endif

#define FUNCTIONS(X)                                                                             \
    X(fmi2Instantiate) X(fmi2SetupExperiment) X(fmi2EnterInitializationMode)                     \
    X(fmi2ExitInitializationMode) X(fmi2DoStep) X(fmi2GetReal) X(fmi2SetReal) X(fmi2Terminate)   \
    X(fmi2FreeInstance) X(fmi3InstantiateCoSimulation) X(fmi3EnterInitializationMode)            \
    X(fmi3ExitInitializationMode) X(fmi3DoStep) X(fmi3GetFloat64) X(fmi3SetFloat64)              \
    X(fmi3Terminate) X(fmi3FreeInstance)
#define POINTER(name) static __typeof__(&name) p_##name;
FUNCTIONS(POINTER)

enum { MAX_SETS = 64 };
static unsigned int set_vr[MAX_SETS], out_vr[3];
static double set_value[MAX_SETS];
static int n_sets;

static void logger2(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                    fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    (void)instance;
    va_start(args, message);
    fprintf(stderr, "[%d %s] ", (int)status, category);
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

static void logger3(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                    fmi3String message) {
    (void)env;
    fprintf(stderr, "[%d %s] %s\n", (int)status, category, message ? message : "(null)");
}

static void ok(int status, const char *call) {
    if (status != 0) { /* fmi2OK and fmi3OK are both 0 */
        fprintf(stderr, "%s returned status %d\n", call, status);
        exit(3);
    }
}

static void parse(const char *sets, const char *outputs) {
    char *end = NULL;
    int i;
    while (*sets != '\0') {
        if (n_sets == MAX_SETS) exit(2);
        set_vr[n_sets] = (unsigned int)strtoul(sets, &end, 10);
        if (end == sets || *end != '=') {
            fprintf(stderr, "SETS: expected vr=value at %s\n", sets);
            exit(2);
        }
        sets = end + 1;
        set_value[n_sets++] = strtod(sets, &end);
        if (end == sets || (*end != ',' && *end != '\0')) {
            fprintf(stderr, "SETS: expected a number at %s\n", sets);
            exit(2);
        }
        sets = *end == ',' ? end + 1 : end;
    }
    for (i = 0; i < 3; i++) {
        out_vr[i] = (unsigned int)strtoul(outputs, &end, 10);
        if (end == outputs || (i < 2 && *end != ',') || (i == 2 && *end != '\0')) {
            fprintf(stderr, "OUTPUTS: expected three comma-separated value references\n");
            exit(2);
        }
        outputs = end + 1;
    }
}

static void run(int api, const char *guid, const char *token, const char *label, double h,
                long steps) {
    fmi2CallbackFunctions callbacks = {logger2, NULL, NULL, NULL, NULL};
    double y[3], last_time;
    fmi3Boolean event, terminate, early;
    void *c;
    long k;
    int i;
    if (api == 2) {
        c = p_fmi2Instantiate("step", fmi2CoSimulation, guid, NULL, &callbacks, 0, 0);
    } else {
        c = p_fmi3InstantiateCoSimulation("step", token, NULL, 0, 0, 0, 0, NULL, 0, NULL, logger3,
                                          NULL);
    }
    if (c == NULL) {
        fprintf(stderr, "instantiation through FMI %d.0 refused\n", api);
        exit(3);
    }
    for (i = 0; i < n_sets; i++) {
        if (api == 2) ok(p_fmi2SetReal(c, &set_vr[i], 1, &set_value[i]), "fmi2SetReal");
        else ok(p_fmi3SetFloat64(c, &set_vr[i], 1, &set_value[i], 1), "fmi3SetFloat64");
    }
    if (api == 2) {
        ok(p_fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), "fmi2SetupExperiment");
        ok(p_fmi2EnterInitializationMode(c), "fmi2EnterInitializationMode");
        ok(p_fmi2ExitInitializationMode(c), "fmi2ExitInitializationMode");
    } else {
        ok(p_fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), "fmi3EnterInitializationMode");
        ok(p_fmi3ExitInitializationMode(c), "fmi3ExitInitializationMode");
    }
    for (k = 0; k < steps; k++) {
        if (api == 2) {
            ok(p_fmi2DoStep(c, k * h, h, 1), "fmi2DoStep");
        } else {
            ok(p_fmi3DoStep(c, k * h, h, 1, &event, &terminate, &early, &last_time), "fmi3DoStep");
        }
        if ((k + 1) % (long)(1.0 / h + 0.5) == 0) {
            if (api == 2) ok(p_fmi2GetReal(c, out_vr, 3, y), "fmi2GetReal");
            else ok(p_fmi3GetFloat64(c, out_vr, 3, y, 3), "fmi3GetFloat64");
            printf("fmi%d %s %.17g %.17g %.17g %.17g\n", api, label, (k + 1) * h, y[0], y[1],
                   y[2]);
        }
    }
    if (api == 2) {
        ok(p_fmi2Terminate(c), "fmi2Terminate");
        p_fmi2FreeInstance(c);
    } else {
        ok(p_fmi3Terminate(c), "fmi3Terminate");
        p_fmi3FreeInstance(c);
    }
}

int main(int argc, char **argv) {
    void *lib;
    if (argc != 9) {
        fprintf(stderr, "usage: %s LIBRARY GUID TOKEN LABEL STEP STEPS SETS OUTPUTS\n", argv[0]);
        return 2;
    }
    parse(argv[7], argv[8]);
    lib = open_library(argv[1]);
    if (lib == NULL) return fprintf(stderr, "cannot load %s\n", argv[1]), 2;
#define LOAD(name)                                                                   \
    p_##name = (__typeof__(p_##name))lookup(lib, #name);                             \
    if (p_##name == NULL) return fprintf(stderr, "%s does not export " #name "\n", argv[1]), 2;
    FUNCTIONS(LOAD)
    run(2, argv[2], argv[3], argv[4], atof(argv[5]), atol(argv[6]));
    run(3, argv[2], argv[3], argv[4], atof(argv[5]), atol(argv[6]));
    return 0;
}
