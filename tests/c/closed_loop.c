/* A co-simulation master in C: TetheredUAV and TetherController in closed loop, each loaded with
 * dlopen from its own shared library (both export the same fmi2* names, so neither is linked; each
 * function is looked up per library). The algorithm is the one of examples/closed_loop/coupling.rs:
 * the gust starts at gust_start, the connected inputs are set in initialization mode (the
 * controller's rotor speeds into the UAV, then the UAV's height and tension into the controller,
 * with the height setpoint = the UAV's height in initialization mode), then fixed-step Jacobi on the
 * grid t_k = k*h: read every connected output, set every connected input, step both.
 *
 * Usage: closed_loop UAV_SO UAV_GUID CONTROLLER_SO CONTROLLER_GUID STEP STEPS GUST_START
 *                    UAV_VRS(rotor_speed_1..4,uav_y,top_tension,gust_start)
 *                    CONTROLLER_VRS(uav_height,top_tension,height_setpoint,rotor_speed_1..4)
 * with the value references comma-separated. Prints one line per communication point:
 * "t uav_y top_tension rotor_speed_1" (%.17g, exact), where top_tension is read after the exchange.
 * Exit status: 0 on success, 2 on a usage or loading error, 3 when an FMI call does not return
 * fmi2OK (the call is named on stderr, after the FMU's own messages). */

#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "TetheredUAV.h"

typedef fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                     const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef void (*FreeInstance)(fmi2Component);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean,
                                      fmi2Real);
typedef fmi2Status (*Mode)(fmi2Component);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);

/* The functions of one FMU and its instance. */
typedef struct {
    const char *name;
    void *library;
    Instantiate instantiate;
    FreeInstance free_instance;
    SetupExperiment setup_experiment;
    Mode enter_initialization_mode, exit_initialization_mode, terminate;
    GetReal get_real;
    SetReal set_real;
    DoStep do_step;
    fmi2Component c;
} Fmu;

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    va_start(args, message);
    fprintf(stderr, "[%s %d %s] ", instance, (int)status, category);
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

static void *symbol(Fmu *f, const char *name) {
    void *p = dlsym(f->library, name);
    if (!p) {
        fprintf(stderr, "%s: no symbol %s\n", f->name, name);
        exit(2);
    }
    return p;
}

/* Loads the library with RTLD_LOCAL, so that the two libraries' equal names never mix. The
 * function pointers are converted through memcpy: ISO C has no cast from void* to a function
 * pointer, POSIX guarantees the representation. */
#define LOAD(f, field, name)                          \
    do {                                              \
        void *p_ = symbol(f, name);                   \
        memcpy(&(f)->field, &p_, sizeof(p_));         \
    } while (0)

static void load(Fmu *f, const char *path) {
    f->library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!f->library) {
        fprintf(stderr, "%s: %s\n", f->name, dlerror());
        exit(2);
    }
    LOAD(f, instantiate, "fmi2Instantiate");
    LOAD(f, free_instance, "fmi2FreeInstance");
    LOAD(f, setup_experiment, "fmi2SetupExperiment");
    LOAD(f, enter_initialization_mode, "fmi2EnterInitializationMode");
    LOAD(f, exit_initialization_mode, "fmi2ExitInitializationMode");
    LOAD(f, terminate, "fmi2Terminate");
    LOAD(f, get_real, "fmi2GetReal");
    LOAD(f, set_real, "fmi2SetReal");
    LOAD(f, do_step, "fmi2DoStep");
}

static void check(fmi2Status status, const Fmu *f, const char *call) {
    if (status != fmi2OK) {
        fprintf(stderr, "%s: %s returned status %d\n", f->name, call, (int)status);
        exit(3);
    }
}

/* Parses exactly n comma-separated value references. */
static void parse_vrs(const char *text, fmi2ValueReference *vrs, int n) {
    char *end = NULL;
    for (int i = 0; i < n; i++) {
        vrs[i] = (fmi2ValueReference)strtoul(text, &end, 10);
        if (end == text || (i < n - 1 && *end != ',') || (i == n - 1 && *end != '\0')) {
            fprintf(stderr, "expected %d comma-separated value references: %s\n", n, text);
            exit(2);
        }
        text = end + 1;
    }
}

int main(int argc, char **argv) {
    if (argc != 10) {
        fprintf(stderr, "usage: %s UAV_SO UAV_GUID CONTROLLER_SO CONTROLLER_GUID STEP STEPS "
                        "GUST_START UAV_VRS CONTROLLER_VRS\n", argv[0]);
        return 2;
    }
    const double h = atof(argv[5]);
    const long steps = atol(argv[6]);
    const double gust_start = atof(argv[7]);
    fmi2ValueReference u_vr[7], c_vr[7];
    parse_vrs(argv[8], u_vr, 7);
    parse_vrs(argv[9], c_vr, 7);
    const fmi2ValueReference *u_rotors = u_vr, *u_height = u_vr + 4, *u_tension = u_vr + 5;
    const fmi2ValueReference *u_gust_start = u_vr + 6;
    const fmi2ValueReference *c_measurements = c_vr, *c_setpoint = c_vr + 2, *c_rotors = c_vr + 3;

    Fmu uav = {"uav", NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL};
    Fmu ctrl = {"controller", NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL};
    load(&uav, argv[1]);
    load(&ctrl, argv[3]);
    fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
    uav.c = uav.instantiate("uav", fmi2CoSimulation, argv[2], NULL, &callbacks, fmi2False,
                            fmi2False);
    ctrl.c = ctrl.instantiate("controller", fmi2CoSimulation, argv[4], NULL, &callbacks,
                              fmi2False, fmi2False);
    if (!uav.c || !ctrl.c) {
        fprintf(stderr, "fmi2Instantiate refused\n");
        return 3;
    }
    Fmu *both[2] = {&uav, &ctrl};
    for (int i = 0; i < 2; i++) {
        check(both[i]->setup_experiment(both[i]->c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
              both[i], "fmi2SetupExperiment");
        check(both[i]->enter_initialization_mode(both[i]->c), both[i],
              "fmi2EnterInitializationMode");
    }
    check(uav.set_real(uav.c, u_gust_start, 1, &gust_start), &uav, "fmi2SetReal(gust_start)");
    /* Initialization-mode exchange, as the Ecos engine does it. */
    double rotors[4], y[2];
    check(ctrl.get_real(ctrl.c, c_rotors, 4, rotors), &ctrl, "fmi2GetReal(rotor speeds)");
    check(uav.set_real(uav.c, u_rotors, 4, rotors), &uav, "fmi2SetReal(rotor speeds)");
    check(uav.get_real(uav.c, u_height, 1, &y[0]), &uav, "fmi2GetReal(uav_y)");
    check(uav.get_real(uav.c, u_tension, 1, &y[1]), &uav, "fmi2GetReal(top_tension)");
    check(ctrl.set_real(ctrl.c, c_measurements, 2, y), &ctrl, "fmi2SetReal(measurements)");
    check(ctrl.set_real(ctrl.c, c_setpoint, 1, &y[0]), &ctrl, "fmi2SetReal(height_setpoint)");
    for (int i = 0; i < 2; i++) {
        check(both[i]->exit_initialization_mode(both[i]->c), both[i],
              "fmi2ExitInitializationMode");
    }
    for (long k = 0; k <= steps; k++) {
        const double t = (double)k * h;
        /* Read every connected output at t_k ... */
        check(uav.get_real(uav.c, u_height, 1, &y[0]), &uav, "fmi2GetReal(uav_y)");
        check(uav.get_real(uav.c, u_tension, 1, &y[1]), &uav, "fmi2GetReal(top_tension)");
        check(ctrl.get_real(ctrl.c, c_rotors, 4, rotors), &ctrl, "fmi2GetReal(rotor speeds)");
        /* ... set every connected input ... */
        check(uav.set_real(uav.c, u_rotors, 4, rotors), &uav, "fmi2SetReal(rotor speeds)");
        check(ctrl.set_real(ctrl.c, c_measurements, 2, y), &ctrl, "fmi2SetReal(measurements)");
        double tension_after;
        check(uav.get_real(uav.c, u_tension, 1, &tension_after), &uav, "fmi2GetReal(top_tension)");
        printf("%.17g %.17g %.17g %.17g\n", t, y[0], tension_after, rotors[0]);
        if (k == steps) break;
        /* ... and step both from t_k. */
        check(uav.do_step(uav.c, t, h, fmi2True), &uav, "fmi2DoStep");
        check(ctrl.do_step(ctrl.c, t, h, fmi2True), &ctrl, "fmi2DoStep");
    }
    for (int i = 0; i < 2; i++) {
        check(both[i]->terminate(both[i]->c), both[i], "fmi2Terminate");
        both[i]->free_instance(both[i]->c);
        dlclose(both[i]->library);
    }
    return 0;
}
