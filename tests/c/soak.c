/* Instantiate/step/free cycles of the tethered-UAV FMU from C (issue 30, README "Reliability"):
 * each cycle instantiates, initializes the default case, takes one 0.01 s step and frees the
 * instance. Prints the resident memory after 1000 cycles and at the end.
 *
 * Usage: soak GUID CYCLES
 * Prints "rss_kib_after_1000 N" and "rss_kib_end N"; exits 0 on success, 2 on bad arguments, 3 if
 * the FMU refused a call. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "TetheredUAV.h"

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    (void)env;
    (void)instance;
    (void)status;
    (void)category;
    (void)message;
}

/* The resident set of this process in KiB (Linux: /proc/self/statm, in pages). */
static long rss_kib(void) {
    long size = 0, resident = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (f == NULL) return -1;
    if (fscanf(f, "%ld %ld", &size, &resident) != 2) resident = -1;
    fclose(f);
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

int main(int argc, char **argv) {
    fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
    long cycles, i;
    if (argc != 3) return 2;
    cycles = atol(argv[2]);
    for (i = 1; i <= cycles; i++) {
        fmi2Component c = fmi2Instantiate("soak", fmi2CoSimulation, argv[1], NULL, &callbacks,
                                          fmi2False, fmi2False);
        if (c == NULL) return 3;
        if (fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK ||
            fmi2EnterInitializationMode(c) != fmi2OK || fmi2ExitInitializationMode(c) != fmi2OK ||
            fmi2DoStep(c, 0.0, 0.01, fmi2True) != fmi2OK) {
            fmi2FreeInstance(c);
            return 3;
        }
        fmi2FreeInstance(c);
        if (i == 1000) printf("rss_kib_after_1000 %ld\n", rss_kib());
    }
    printf("rss_kib_end %ld\n", rss_kib());
    return 0;
}
