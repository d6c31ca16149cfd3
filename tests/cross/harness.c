/* A portable C master for a cross-built TetheredUAV library (docs/platforms.md): loads it at run
 * time (LoadLibrary on Windows, dlopen elsewhere), runs the paper's base case (0-120 s, h = 0.05 s)
 * with the lumped and the Galerkin tether (and the lumped one with RK4) through the FMI 2.0 and the FMI 3.0 API (Galerkin with
 * allow_unphysical_statics = true, as the paper runs it: at Table 1's rotor speeds its cable hangs
 * below the anchor, which the FMU refuses otherwise), then the
 * hardening checks that need no debugger (NULL arguments, calls out of sequence).
 *
 * Usage: harness LIBRARY GUID INSTANTIATION_TOKEN [PROBE_LIBRARY PROBE_GUID PROBE_TOKEN]
 * With the boundary probe (crates/boundary-probe, a test-only library that panics on a step with
 * u = 13) it also checks that a panic is caught at the C boundary, through both APIs.
 * Prints "api model t top_tension uav_x uav_y" (%.17g) at every whole second, then one
 * "ok: ..." or "FAILED: ..." line per check. Exits 0 if everything ran and passed, 1 if a check
 * failed, 2 on bad arguments, 3 if the library or a run failed (the reason on stderr).
 * scripts/test-cross.sh builds it for Windows (mingw, run by wine) and aarch64 Linux (zig, run by
 * qemu) and compares the printed trajectories with the same harness on the x86-64 Linux build. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "TetheredUAV.h"
#include "TetheredUAV_fmi3.h"

#ifdef _WIN32
#include <windows.h>
static void *open_library(const char *path) { return (void *)LoadLibraryA(path); }
static void *symbol(void *lib, const char *name) {
    return (void *)GetProcAddress((HMODULE)lib, name);
}
#else
#include <dlfcn.h>
static void *open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(void *lib, const char *name) { return dlsym(lib, name); }
#endif

/* The value references of modelDescription.xml (the same in both standards). */
enum {
    VR_TOP_TENSION = 101,
    VR_UAV_X = 105,
    VR_UAV_Y = 106,
    VR_TETHER_MODEL = 218,
    VR_ALLOW_UNPHYSICAL_STATICS = 229,
    VR_INTEGRATOR = 239
};
/* The runs: each tether with its automatic integrator (adaptive: BDF2 for the lumped tether,
 * ESDIRK4(3) for Galerkin), and the lumped tether once more with the fixed-step RK4 (integrator =
 * 1), whose trajectory depends continuously on the last bits of libm (docs/platforms.md). */
typedef struct {
    const char *label;
    int tether_model, integrator;
} Case;
static const Case CASES[3] = {{"lumped", 1, 0}, {"lumped-rk4", 1, 1}, {"galerkin", 2, 0}};
static const double STEP = 0.05, STOP = 120.0;

/* One pointer per function used, of the type the generated headers declare. */
#define FN(name) static __typeof__(&name) p_##name;
#define FMI_FUNCTIONS(X)                                                                         \
    X(fmi2GetVersion) X(fmi2Instantiate) X(fmi2SetupExperiment) X(fmi2EnterInitializationMode)  \
    X(fmi2ExitInitializationMode) X(fmi2DoStep) X(fmi2GetReal) X(fmi2SetInteger) X(fmi2SetBoolean) \
    X(fmi2Terminate) X(fmi2FreeInstance) X(fmi3GetVersion) X(fmi3InstantiateCoSimulation)        \
    X(fmi3EnterInitializationMode) X(fmi3ExitInitializationMode) X(fmi3DoStep)                   \
    X(fmi3GetFloat64) X(fmi3SetInt32) X(fmi3SetBoolean) X(fmi3Terminate) X(fmi3FreeInstance)
FMI_FUNCTIONS(FN)

static int failures = 0;
static char last_message[2048];

static void logger2(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                    fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    (void)instance;
    (void)status;
    (void)category;
    va_start(args, message);
    vsnprintf(last_message, sizeof last_message, message, args);
    va_end(args);
}

static void logger3(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                    fmi3String message) {
    (void)env;
    (void)status;
    (void)category;
    snprintf(last_message, sizeof last_message, "%s", message ? message : "(null)");
}

static void check(int ok, const char *what) {
    printf("%s: %s\n", ok ? "ok" : "FAILED", what);
    if (!ok) {
        printf("  last message: %s\n", last_message);
        failures++;
    }
}

static int run_fmi2(const char *guid, const Case *run) {
    fmi2CallbackFunctions callbacks = {logger2, NULL, NULL, NULL, NULL};
    const fmi2ValueReference out[3] = {VR_TOP_TENSION, VR_UAV_X, VR_UAV_Y};
    const fmi2ValueReference model_vr = VR_TETHER_MODEL;
    const fmi2Integer model = run->tether_model;
    const fmi2ValueReference integrator_vr = VR_INTEGRATOR;
    const fmi2Integer integrator = run->integrator;
    const fmi2ValueReference allow_vr = VR_ALLOW_UNPHYSICAL_STATICS;
    const fmi2Boolean allow = run->tether_model == 2;
    fmi2Real y[3];
    int steps = (int)(STOP / STEP + 0.5), k;
    fmi2Component c = p_fmi2Instantiate("harness", fmi2CoSimulation, guid, NULL, &callbacks,
                                        fmi2False, fmi2False);
    if (c == NULL) return fprintf(stderr, "fmi2Instantiate: %s\n", last_message), 3;
    if (p_fmi2SetInteger(c, &model_vr, 1, &model) != fmi2OK ||
        p_fmi2SetInteger(c, &integrator_vr, 1, &integrator) != fmi2OK ||
        p_fmi2SetBoolean(c, &allow_vr, 1, &allow) != fmi2OK ||
        p_fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, STOP) != fmi2OK ||
        p_fmi2EnterInitializationMode(c) != fmi2OK || p_fmi2ExitInitializationMode(c) != fmi2OK)
        return fprintf(stderr, "fmi2 initialization: %s\n", last_message), 3;
    for (k = 0; k < steps; k++) {
        if (p_fmi2DoStep(c, k * STEP, STEP, fmi2True) != fmi2OK)
            return fprintf(stderr, "fmi2DoStep at %g: %s\n", k * STEP, last_message), 3;
        if ((k + 1) % 20 == 0) {
            if (p_fmi2GetReal(c, out, 3, y) != fmi2OK) return 3;
            printf("fmi2 %s %.17g %.17g %.17g %.17g\n", run->label,
                   (k + 1) * STEP, y[0], y[1], y[2]);
        }
    }
    p_fmi2Terminate(c);
    p_fmi2FreeInstance(c);
    return 0;
}

static int run_fmi3(const char *token, const Case *run) {
    const fmi3ValueReference out[3] = {VR_TOP_TENSION, VR_UAV_X, VR_UAV_Y};
    const fmi3ValueReference model_vr = VR_TETHER_MODEL;
    const fmi3Int32 model = run->tether_model;
    const fmi3ValueReference integrator_vr = VR_INTEGRATOR;
    const fmi3Int32 integrator = run->integrator;
    const fmi3ValueReference allow_vr = VR_ALLOW_UNPHYSICAL_STATICS;
    const fmi3Boolean allow = run->tether_model == 2;
    fmi3Float64 y[3], last_time;
    fmi3Boolean event, terminate, early;
    int steps = (int)(STOP / STEP + 0.5), k;
    fmi3Instance c = p_fmi3InstantiateCoSimulation("harness", token, NULL, 0, 0, 0, 0, NULL, 0,
                                                   NULL, logger3, NULL);
    if (c == NULL) return fprintf(stderr, "fmi3InstantiateCoSimulation: %s\n", last_message), 3;
    if (p_fmi3SetInt32(c, &model_vr, 1, &model, 1) != fmi3OK ||
        p_fmi3SetInt32(c, &integrator_vr, 1, &integrator, 1) != fmi3OK ||
        p_fmi3SetBoolean(c, &allow_vr, 1, &allow, 1) != fmi3OK ||
        p_fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 1, STOP) != fmi3OK ||
        p_fmi3ExitInitializationMode(c) != fmi3OK)
        return fprintf(stderr, "fmi3 initialization: %s\n", last_message), 3;
    for (k = 0; k < steps; k++) {
        if (p_fmi3DoStep(c, k * STEP, STEP, 1, &event, &terminate, &early, &last_time) != fmi3OK)
            return fprintf(stderr, "fmi3DoStep at %g: %s\n", k * STEP, last_message), 3;
        if ((k + 1) % 20 == 0) {
            if (p_fmi3GetFloat64(c, out, 3, y, 3) != fmi3OK) return 3;
            printf("fmi3 %s %.17g %.17g %.17g %.17g\n", run->label,
                   (k + 1) * STEP, y[0], y[1], y[2]);
        }
    }
    p_fmi3Terminate(c);
    p_fmi3FreeInstance(c);
    return 0;
}

/* What a careless master does: NULL where a pointer belongs, calls before their mode. */
static void hardening(const char *guid, const char *token) {
    fmi2CallbackFunctions callbacks = {logger2, NULL, NULL, NULL, NULL};
    const fmi2ValueReference vr2 = VR_UAV_X;
    const fmi3ValueReference vr3 = VR_UAV_X;
    fmi2Real y2;
    fmi3Float64 y3, last_time;
    fmi3Boolean event, terminate, early;
    fmi2Component c2;
    fmi3Instance c3;

    check(p_fmi2Instantiate(NULL, fmi2CoSimulation, guid, NULL, &callbacks, 0, 0) == NULL,
          "C182: fmi2Instantiate with a NULL instance name is refused");
    check(p_fmi2Instantiate("x", fmi2CoSimulation, NULL, NULL, &callbacks, 0, 0) == NULL,
          "C182: fmi2Instantiate with a NULL GUID is refused");
    check(p_fmi2Instantiate("x", fmi2CoSimulation, guid, NULL, NULL, 0, 0) == NULL,
          "C182: fmi2Instantiate with NULL callbacks is refused");
    check(p_fmi2Instantiate("x", fmi2CoSimulation, "{not-the-guid}", NULL, &callbacks, 0, 0) ==
              NULL,
          "C182: fmi2Instantiate with a wrong GUID is refused");
    c2 = p_fmi2Instantiate("x", fmi2CoSimulation, guid, NULL, &callbacks, 0, 0);
    check(c2 != NULL, "C182: a correct fmi2Instantiate works afterwards");
    if (c2 != NULL) {
        check(p_fmi2DoStep(c2, 0.0, STEP, fmi2True) == fmi2Error,
              "C182: fmi2DoStep before initialization is an error");
        check(p_fmi2GetReal(c2, NULL, 1, &y2) == fmi2Error,
              "C182: fmi2GetReal with a NULL value-reference array is an error");
        check(p_fmi2GetReal(c2, &vr2, 1, NULL) == fmi2Error,
              "C182: fmi2GetReal with a NULL value array is an error");
        check(p_fmi2EnterInitializationMode(c2) == fmi2OK &&
                  p_fmi2ExitInitializationMode(c2) == fmi2OK &&
                  p_fmi2DoStep(c2, 0.0, STEP, fmi2True) == fmi2OK,
              "C182: and the instance still runs");
        p_fmi2FreeInstance(c2);
    }
    p_fmi2FreeInstance(NULL);
    check(p_fmi2DoStep(NULL, 0.0, STEP, fmi2True) == fmi2Error,
          "C182: fmi2DoStep on a NULL instance is an error");

    check(p_fmi3InstantiateCoSimulation(NULL, token, NULL, 0, 0, 0, 0, NULL, 0, NULL, logger3,
                                        NULL) == NULL,
          "C182: fmi3InstantiateCoSimulation with a NULL instance name is refused");
    check(p_fmi3InstantiateCoSimulation("x", NULL, NULL, 0, 0, 0, 0, NULL, 0, NULL, logger3,
                                        NULL) == NULL,
          "C182: fmi3InstantiateCoSimulation with a NULL token is refused");
    c3 = p_fmi3InstantiateCoSimulation("x", token, NULL, 0, 0, 0, 0, NULL, 0, NULL, logger3,
                                       NULL);
    check(c3 != NULL, "C182: a correct fmi3InstantiateCoSimulation works afterwards");
    if (c3 != NULL) {
        check(p_fmi3DoStep(c3, 0.0, STEP, 1, &event, &terminate, &early, &last_time) == fmi3Error,
              "C182: fmi3DoStep before initialization is an error");
        check(p_fmi3GetFloat64(c3, &vr3, 1, NULL, 1) == fmi3Error,
              "C182: fmi3GetFloat64 with a NULL value array is an error");
        check(p_fmi3EnterInitializationMode(c3, 0, 0.0, 0.0, 0, 0.0) == fmi3OK &&
                  p_fmi3ExitInitializationMode(c3) == fmi3OK &&
                  p_fmi3DoStep(c3, 0.0, STEP, 1, &event, &terminate, &early, &last_time) ==
                      fmi3OK &&
                  p_fmi3GetFloat64(c3, &vr3, 1, &y3, 1) == fmi3OK,
              "C182: and the instance still runs");
        p_fmi3FreeInstance(c3);
    }
    p_fmi3FreeInstance(NULL);
    check(p_fmi3DoStep(NULL, 0.0, STEP, 1, &event, &terminate, &early, &last_time) == fmi3Error,
          "C182: fmi3DoStep on a NULL instance is an error");
}

/* A panic inside the model (the probe's step with u = 13) is fatal for that instance only: the
 * call returns fmi2Fatal / fmi3Fatal with the panic's message logged, never unwinds into this
 * program, the instance refuses further steps and can be freed, and a second instance goes on. */
static void panic_checks(const char *path, const char *guid, const char *token) {
    fmi2CallbackFunctions callbacks = {logger2, NULL, NULL, NULL, NULL};
    const fmi2ValueReference u = 1, y = 2;
    const double panic_input = 13.0, one = 1.0;
    double value = 0.0, last_time;
    fmi3Boolean event, terminate, early;
    void *lib = open_library(path);
    fmi2Component a2, b2;
    fmi3Instance a3, b3;
#define PROBE(name)                                                   \
    __typeof__(&name) q_##name = (__typeof__(&name))symbol(lib, #name); \
    (void)q_##name;
    if (lib == NULL) {
        check(0, "C183: the boundary probe loads");
        return;
    }
    FMI_FUNCTIONS(PROBE)
    PROBE(fmi2SetReal)
    PROBE(fmi3SetFloat64)
    if (!q_fmi2Instantiate || !q_fmi2SetReal || !q_fmi3InstantiateCoSimulation ||
        !q_fmi3SetFloat64) {
        check(0, "C183: the boundary probe exports the FMI functions");
        return;
    }
    a2 = q_fmi2Instantiate("a", fmi2CoSimulation, guid, NULL, &callbacks, 0, 0);
    b2 = q_fmi2Instantiate("b", fmi2CoSimulation, guid, NULL, &callbacks, 0, 0);
    check(a2 != NULL && b2 != NULL, "C183: fmi2: two probe instances");
    if (a2 != NULL && b2 != NULL) {
        q_fmi2EnterInitializationMode(a2);
        q_fmi2ExitInitializationMode(a2);
        q_fmi2EnterInitializationMode(b2);
        q_fmi2ExitInitializationMode(b2);
        last_message[0] = '\0';
        check(q_fmi2SetReal(a2, &u, 1, &panic_input) == fmi2OK &&
                  q_fmi2DoStep(a2, 0.0, 0.5, fmi2True) == fmi2Fatal &&
                  strstr(last_message, "panicked on purpose") != NULL,
              "C183: fmi2: a panic in fmi2DoStep is caught: fmi2Fatal, its message logged");
        check(q_fmi2DoStep(a2, 0.5, 0.5, fmi2True) != fmi2OK,
              "C183: fmi2: the panicked instance refuses further steps");
        check(q_fmi2SetReal(b2, &u, 1, &one) == fmi2OK &&
                  q_fmi2DoStep(b2, 0.0, 0.5, fmi2True) == fmi2OK &&
                  q_fmi2GetReal(b2, &y, 1, &value) == fmi2OK && value == 0.5,
              "C183: fmi2: the other instance goes on (y = 0.5 after 0.5 s of u = 1)");
    }
    q_fmi2FreeInstance(a2);
    q_fmi2FreeInstance(b2);
    a3 = q_fmi3InstantiateCoSimulation("a", token, NULL, 0, 0, 0, 0, NULL, 0, NULL, logger3, NULL);
    b3 = q_fmi3InstantiateCoSimulation("b", token, NULL, 0, 0, 0, 0, NULL, 0, NULL, logger3, NULL);
    check(a3 != NULL && b3 != NULL, "C183: fmi3: two probe instances");
    if (a3 != NULL && b3 != NULL) {
        q_fmi3EnterInitializationMode(a3, 0, 0.0, 0.0, 0, 0.0);
        q_fmi3ExitInitializationMode(a3);
        q_fmi3EnterInitializationMode(b3, 0, 0.0, 0.0, 0, 0.0);
        q_fmi3ExitInitializationMode(b3);
        last_message[0] = '\0';
        check(q_fmi3SetFloat64(a3, &u, 1, &panic_input, 1) == fmi3OK &&
                  q_fmi3DoStep(a3, 0.0, 0.5, 1, &event, &terminate, &early, &last_time) ==
                      fmi3Fatal &&
                  strstr(last_message, "panicked on purpose") != NULL,
              "C183: fmi3: a panic in fmi3DoStep is caught: fmi3Fatal, its message logged");
        check(q_fmi3DoStep(a3, 0.5, 0.5, 1, &event, &terminate, &early, &last_time) != fmi3OK,
              "C183: fmi3: the panicked instance refuses further steps");
        check(q_fmi3SetFloat64(b3, &u, 1, &one, 1) == fmi3OK &&
                  q_fmi3DoStep(b3, 0.0, 0.5, 1, &event, &terminate, &early, &last_time) ==
                      fmi3OK &&
                  q_fmi3GetFloat64(b3, &y, 1, &value, 1) == fmi3OK && value == 0.5,
              "C183: fmi3: the other instance goes on (y = 0.5 after 0.5 s of u = 1)");
    }
    q_fmi3FreeInstance(a3);
    q_fmi3FreeInstance(b3);
}

int main(int argc, char **argv) {
    void *lib;
    int k;
    if (argc != 4 && argc != 7) {
        fprintf(stderr, "usage: harness LIBRARY GUID INSTANTIATION_TOKEN "
                        "[PROBE_LIBRARY PROBE_GUID PROBE_TOKEN]\n");
        return 2;
    }
    lib = open_library(argv[1]);
    if (lib == NULL) return fprintf(stderr, "cannot load %s\n", argv[1]), 3;
#define LOAD(name)                                                                   \
    p_##name = (__typeof__(p_##name))symbol(lib, #name);                             \
    if (p_##name == NULL) return fprintf(stderr, "%s does not export " #name "\n", argv[1]), 3;
    FMI_FUNCTIONS(LOAD)
    if (strcmp(p_fmi2GetVersion(), "2.0") != 0 || strncmp(p_fmi3GetVersion(), "3.", 2) != 0)
        return fprintf(stderr, "unexpected versions %s, %s\n", p_fmi2GetVersion(),
                       p_fmi3GetVersion()),
               3;
    for (k = 0; k < 3; k++) {
        if (run_fmi2(argv[2], &CASES[k]) != 0 || run_fmi3(argv[3], &CASES[k]) != 0) return 3;
    }
    hardening(argv[2], argv[3]);
    if (argc == 7) panic_checks(argv[4], argv[5], argv[6]);
    printf("%d failed\n", failures);
    return failures == 0 ? 0 : 1;
}
