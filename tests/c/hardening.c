/* A hostile C master for the tethered-UAV FMU: a logger that really interprets the format with
 * vsnprintf (so a message passed as the format would turn %s%n into reads and writes through
 * garbage pointers), refused instantiations of every kind, then a correct instance that runs.
 *
 * Usage: hardening GUID
 * Prints one line per check; exits 0 if every check passed, 1 otherwise, 2 on bad arguments. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "TetheredUAV.h"

static char last_message[4096];
static char last_instance[256];
static int messages = 0;
static int failures = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    (void)status;
    (void)category;
    va_start(args, message);
    vsnprintf(last_message, sizeof last_message, message, args);
    va_end(args);
    snprintf(last_instance, sizeof last_instance, "%s", instance ? instance : "(null)");
    messages++;
}

static void check(int ok, const char *what) {
    printf("%s: %s\n", ok ? "ok" : "FAILED", what);
    if (!ok) {
        printf("  last message: %s\n  last instance: %s\n", last_message, last_instance);
        failures++;
    }
}

static int logged(const char *text) { return strstr(last_message, text) != NULL; }

int main(int argc, char **argv) {
    fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
    fmi2CallbackFunctions no_logger = {NULL, NULL, NULL, NULL, NULL};
    fmi2String categories[1] = {"%s%s%s%n%n"};
    fmi2Component c;
    fmi2Real t = 0.0;
    int step;
    if (argc != 2) return 2;

    c = fmi2Instantiate("%s%n", fmi2CoSimulation, "%s%n%s%n-not-the-guid", NULL, &callbacks,
                        fmi2False, fmi2False);
    check(c == NULL, "a wrong GUID is refused");
    check(logged("GUID '%s%n%s%n-not-the-guid'"), "the GUID reaches the logger as text");
    check(strcmp(last_instance, "%s%n") == 0, "the instance name reaches the logger as text");

    c = fmi2Instantiate("me", fmi2ModelExchange, argv[1], NULL, &callbacks, fmi2False, fmi2False);
    check(c == NULL && logged("fmuType 0"), "fmuType ModelExchange is refused");
    c = fmi2Instantiate("me", (fmi2Type)77, argv[1], NULL, &callbacks, fmi2False, fmi2False);
    check(c == NULL && logged("fmuType 77"), "an unknown fmuType is refused");
    c = fmi2Instantiate("", fmi2CoSimulation, argv[1], NULL, &callbacks, fmi2False, fmi2False);
    check(c == NULL && logged("instance name"), "an empty instance name is refused");
    c = fmi2Instantiate(NULL, fmi2CoSimulation, argv[1], NULL, &callbacks, fmi2False, fmi2False);
    check(c == NULL && logged("instance name"), "a NULL instance name is refused");
    messages = 0;
    c = fmi2Instantiate("x", fmi2CoSimulation, argv[1], NULL, &no_logger, fmi2False, fmi2False);
    check(c == NULL && messages == 0, "a NULL logger is refused");
    c = fmi2Instantiate("x", fmi2CoSimulation, argv[1], NULL, NULL, fmi2False, fmi2False);
    check(c == NULL, "NULL callback functions are refused");
    c = fmi2Instantiate("x", fmi2CoSimulation, NULL, NULL, &callbacks, fmi2False, fmi2False);
    check(c == NULL && logged("GUID"), "a NULL GUID is refused");

    c = fmi2Instantiate("%n%n%n", fmi2CoSimulation, argv[1], "file:///tmp/%25s%25n/resources",
                        &callbacks, fmi2False, fmi2True);
    check(c != NULL, "a correct fmi2Instantiate afterwards works");
    if (c == NULL) return 1;
    check(fmi2SetDebugLogging(c, fmi2True, 1, categories) == fmi2Error &&
              logged("'%s%s%s%n%n'"),
          "an unknown category named %s%s%s%n%n is refused and logged as text");
    check(strcmp(last_instance, "%n%n%n") == 0, "the instance's name is passed as text");
    check(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) == fmi2OK, "setup");
    check(fmi2EnterInitializationMode(c) == fmi2OK, "enter initialization mode");
    check(fmi2ExitInitializationMode(c) == fmi2OK, "exit initialization mode");
    for (step = 0; step < 20; step++) {
        if (fmi2DoStep(c, t, 0.05, fmi2True) != fmi2OK) break;
        t += 0.05;
    }
    check(step == 20, "20 steps");
    check(fmi2DoStep(c, t + 7.0, 0.05, fmi2True) == fmi2Error && logged("does not match"),
          "a wrong communication point is refused");
    check(fmi2DoStep(c, t, 0.05, fmi2True) == fmi2OK, "and the instance goes on");
    check(fmi2Terminate(c) == fmi2OK, "terminate");
    fmi2FreeInstance(c);
    fmi2FreeInstance(NULL);
    printf("%d failed\n", failures);
    return failures == 0 ? 0 : 1;
}
