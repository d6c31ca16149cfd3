/* The closed-loop height hold (docs/closed-loop.md) as a portable C master for the cross-built
 * libraries (docs/platforms.md): TetheredUAV and TetherController, each loaded at run time from its
 * own library (LoadLibrary on Windows, dlopen elsewhere: both export the same names, so each
 * function is looked up per library), through the FMI 2.0 and then the FMI 3.0 API. The algorithm
 * is tests/c/closed_loop.c's (the one of examples/closed_loop/coupling.rs): the gust starts at
 * GUST_START, the connected inputs are set in initialization mode (the controller's rotor speeds
 * into the UAV, then the UAV's height and tension into the controller, with the height setpoint =
 * the UAV's height in initialization mode), then fixed-step Jacobi on t_k = k*h.
 *
 * Usage: closed_loop UAV_LIB UAV_GUID UAV_TOKEN CONTROLLER_LIB CONTROLLER_GUID CONTROLLER_TOKEN
 *                    STEP STEPS GUST_START
 *                    UAV_VRS(rotor_speed_1..4,uav_y,top_tension,gust_start)
 *                    CONTROLLER_VRS(uav_height,top_tension,height_setpoint,rotor_speed_1..4)
 * (value references comma-separated, the same in both standards' model descriptions). Prints
 * "api closed t uav_y top_tension rotor_speed_1" (%.17g) at every whole second, the format of
 * harness.c that compare_trajectories.py reads. Exit status: 0 on success, 2 on a usage or loading
 * error, 3 when an FMI call does not return OK (named on stderr). */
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

/* The functions of one FMU (both APIs) and its instance. */
#define FUNCTIONS(X)                                                                             \
    X(fmi2Instantiate) X(fmi2SetupExperiment) X(fmi2EnterInitializationMode)                     \
    X(fmi2ExitInitializationMode) X(fmi2DoStep) X(fmi2GetReal) X(fmi2SetReal) X(fmi2Terminate)   \
    X(fmi2FreeInstance) X(fmi3InstantiateCoSimulation) X(fmi3EnterInitializationMode)            \
    X(fmi3ExitInitializationMode) X(fmi3DoStep) X(fmi3GetFloat64) X(fmi3SetFloat64)              \
    X(fmi3Terminate) X(fmi3FreeInstance)
#define FIELD(name) __typeof__(&name) name;
typedef struct {
    const char *label, *guid, *token;
    FUNCTIONS(FIELD)
    void *c;
} Fmu;

static void logger2(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                    fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    va_start(args, message);
    fprintf(stderr, "[%s %d %s] ", instance, (int)status, category);
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

static void logger3(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                    fmi3String message) {
    (void)env;
    fprintf(stderr, "[%d %s] %s\n", (int)status, category, message ? message : "(null)");
}

static void load(Fmu *f, const char *path) {
    void *lib = open_library(path);
    if (lib == NULL) {
        fprintf(stderr, "%s: cannot load %s\n", f->label, path);
        exit(2);
    }
#define LOAD(name)                                                     \
    f->name = (__typeof__(f->name))lookup(lib, #name);                 \
    if (f->name == NULL) {                                             \
        fprintf(stderr, "%s does not export " #name "\n", path);      \
        exit(2);                                                       \
    }
    FUNCTIONS(LOAD)
}

static void ok(int status, const Fmu *f, const char *call) {
    if (status != 0) { /* fmi2OK and fmi3OK are both 0 */
        fprintf(stderr, "%s: %s returned status %d\n", f->label, call, status);
        exit(3);
    }
}

/* Parses exactly n comma-separated value references. */
static void parse_vrs(const char *text, unsigned int *vrs, int n) {
    char *end = NULL;
    int i;
    for (i = 0; i < n; i++) {
        vrs[i] = (unsigned int)strtoul(text, &end, 10);
        if (end == text || (i < n - 1 && *end != ',') || (i == n - 1 && *end != '\0')) {
            fprintf(stderr, "expected %d comma-separated value references: %s\n", n, text);
            exit(2);
        }
        text = end + 1;
    }
}

static unsigned int u_vr[7], c_vr[7];

/* get/set of Float64 values through the API `api` (2 or 3). */
static void get(int api, Fmu *f, const unsigned int *vr, size_t n, double *v) {
    if (api == 2) ok(f->fmi2GetReal(f->c, vr, n, v), f, "fmi2GetReal");
    else ok(f->fmi3GetFloat64(f->c, vr, n, v, n), f, "fmi3GetFloat64");
}
static void set(int api, Fmu *f, const unsigned int *vr, size_t n, const double *v) {
    if (api == 2) ok(f->fmi2SetReal(f->c, vr, n, v), f, "fmi2SetReal");
    else ok(f->fmi3SetFloat64(f->c, vr, n, v, n), f, "fmi3SetFloat64");
}

static void run(int api, Fmu *uav, Fmu *ctrl, double h, long steps, double gust_start) {
    const unsigned int *u_rotors = u_vr, *u_height = u_vr + 4, *u_tension = u_vr + 5;
    const unsigned int *u_gust_start = u_vr + 6;
    const unsigned int *c_measurements = c_vr, *c_setpoint = c_vr + 2, *c_rotors = c_vr + 3;
    fmi2CallbackFunctions callbacks = {logger2, NULL, NULL, NULL, NULL};
    Fmu *both[2];
    double rotors[4], y[2], tension_after, last_time;
    fmi3Boolean event, terminate, early;
    long k;
    int i;
    both[0] = uav;
    both[1] = ctrl;
    for (i = 0; i < 2; i++) {
        Fmu *f = both[i];
        if (api == 2) {
            f->c = f->fmi2Instantiate(f->label, fmi2CoSimulation, f->guid, NULL, &callbacks,
                                      fmi2False, fmi2False);
        } else {
            f->c = f->fmi3InstantiateCoSimulation(f->label, f->token, NULL, 0, 0, 0, 0, NULL, 0,
                                                  NULL, logger3, NULL);
        }
        if (f->c == NULL) {
            fprintf(stderr, "%s: instantiation through FMI %d.0 refused\n", f->label, api);
            exit(3);
        }
        if (api == 2) {
            ok(f->fmi2SetupExperiment(f->c, fmi2False, 0.0, 0.0, fmi2False, 0.0), f,
               "fmi2SetupExperiment");
            ok(f->fmi2EnterInitializationMode(f->c), f, "fmi2EnterInitializationMode");
        } else {
            ok(f->fmi3EnterInitializationMode(f->c, 0, 0.0, 0.0, 0, 0.0), f,
               "fmi3EnterInitializationMode");
        }
    }
    set(api, uav, u_gust_start, 1, &gust_start);
    /* Initialization-mode exchange, as the Ecos engine does it. */
    get(api, ctrl, c_rotors, 4, rotors);
    set(api, uav, u_rotors, 4, rotors);
    get(api, uav, u_height, 1, &y[0]);
    get(api, uav, u_tension, 1, &y[1]);
    set(api, ctrl, c_measurements, 2, y);
    set(api, ctrl, c_setpoint, 1, &y[0]);
    for (i = 0; i < 2; i++) {
        if (api == 2) ok(both[i]->fmi2ExitInitializationMode(both[i]->c), both[i], "exit");
        else ok(both[i]->fmi3ExitInitializationMode(both[i]->c), both[i], "exit");
    }
    for (k = 0; k <= steps; k++) {
        const double t = (double)k * h;
        get(api, uav, u_height, 1, &y[0]);
        get(api, uav, u_tension, 1, &y[1]);
        get(api, ctrl, c_rotors, 4, rotors);
        set(api, uav, u_rotors, 4, rotors);
        set(api, ctrl, c_measurements, 2, y);
        get(api, uav, u_tension, 1, &tension_after);
        if (k % (long)(1.0 / h + 0.5) == 0) {
            printf("fmi%d closed %.17g %.17g %.17g %.17g\n", api, t, y[0], tension_after,
                   rotors[0]);
        }
        if (k == steps) break;
        for (i = 0; i < 2; i++) {
            if (api == 2) {
                ok(both[i]->fmi2DoStep(both[i]->c, t, h, fmi2True), both[i], "fmi2DoStep");
            } else {
                ok(both[i]->fmi3DoStep(both[i]->c, t, h, 1, &event, &terminate, &early,
                                       &last_time),
                   both[i], "fmi3DoStep");
            }
        }
    }
    for (i = 0; i < 2; i++) {
        if (api == 2) {
            ok(both[i]->fmi2Terminate(both[i]->c), both[i], "fmi2Terminate");
            both[i]->fmi2FreeInstance(both[i]->c);
        } else {
            ok(both[i]->fmi3Terminate(both[i]->c), both[i], "fmi3Terminate");
            both[i]->fmi3FreeInstance(both[i]->c);
        }
    }
}

int main(int argc, char **argv) {
    Fmu uav, ctrl;
    double h, gust_start;
    long steps;
    if (argc != 12) {
        fprintf(stderr, "usage: %s UAV_LIB UAV_GUID UAV_TOKEN CONTROLLER_LIB CONTROLLER_GUID "
                        "CONTROLLER_TOKEN STEP STEPS GUST_START UAV_VRS CONTROLLER_VRS\n",
                argv[0]);
        return 2;
    }
    memset(&uav, 0, sizeof uav);
    memset(&ctrl, 0, sizeof ctrl);
    uav.label = "uav";
    uav.guid = argv[2];
    uav.token = argv[3];
    ctrl.label = "controller";
    ctrl.guid = argv[5];
    ctrl.token = argv[6];
    h = atof(argv[7]);
    steps = atol(argv[8]);
    gust_start = atof(argv[9]);
    parse_vrs(argv[10], u_vr, 7);
    parse_vrs(argv[11], c_vr, 7);
    load(&uav, argv[1]);
    load(&ctrl, argv[4]);
    run(2, &uav, &ctrl, h, steps, gust_start);
    run(3, &uav, &ctrl, h, steps, gust_start);
    return 0;
}
