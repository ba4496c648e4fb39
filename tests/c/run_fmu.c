/*
 * A minimal FMI 2.0 co-simulation importer in C, as a C host would be: it dlopen()s the FMU's
 * binary, looks the fmi2 functions up by name, runs RPSystem for 1 s in 1000 steps of 1 ms and
 * prints the final rotor speed and tip deflection. It then makes a few bad calls that must fail
 * cleanly. Built and run by tests/python/test_c_importer.py against the official FMI 2.0 headers
 * shipped in the fmpy wheel.
 *
 *   run_fmu BINARY.so GUID RESOURCE_URI VR_SUPPLY_F VR_SPEED VR_W_TIP FREQUENCY
 *
 * Prints "RESULT speed=<rad/s> w_tip=<m>" and "BADCALLS ok"; exits 0 only if every call that
 * must succeed succeeded and every bad call failed the way it must.
 */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

static int log_count = 0;
static int log_error_count = 0;

static const char *status_name(fmi2Status s) {
    switch (s) {
    case fmi2OK: return "OK";
    case fmi2Warning: return "Warning";
    case fmi2Discard: return "Discard";
    case fmi2Error: return "Error";
    case fmi2Fatal: return "Fatal";
    case fmi2Pending: return "Pending";
    }
    return "?";
}

/* The FMI logger: message is a printf format for the variadic arguments. */
static void logger(fmi2ComponentEnvironment env, fmi2String instance_name, fmi2Status status,
                   fmi2String category, fmi2String message, ...) {
    va_list args;
    (void)env;
    log_count++;
    if (status >= fmi2Error) log_error_count++;
    printf("[LOG %s] %s (%s): ", status_name(status), instance_name ? instance_name : "(null)",
           category ? category : "(null)");
    va_start(args, message);
    vprintf(message, args);
    va_end(args);
    printf("\n");
    fflush(stdout);
}

typedef struct {
    fmi2GetVersionTYPE *GetVersion;
    fmi2GetTypesPlatformTYPE *GetTypesPlatform;
    fmi2InstantiateTYPE *Instantiate;
    fmi2FreeInstanceTYPE *FreeInstance;
    fmi2SetupExperimentTYPE *SetupExperiment;
    fmi2EnterInitializationModeTYPE *EnterInitializationMode;
    fmi2ExitInitializationModeTYPE *ExitInitializationMode;
    fmi2TerminateTYPE *Terminate;
    fmi2SetRealTYPE *SetReal;
    fmi2GetRealTYPE *GetReal;
    fmi2DoStepTYPE *DoStep;
} Api;

static void *sym(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "FAIL: symbol %s not found: %s\n", name, dlerror());
        exit(2);
    }
    return p;
}

static int failures = 0;

#define CHECK(cond, ...)                                                                       \
    do {                                                                                       \
        if (!(cond)) {                                                                         \
            fprintf(stderr, "FAIL (line %d): %s: ", __LINE__, #cond);                         \
            fprintf(stderr, __VA_ARGS__);                                                      \
            fprintf(stderr, "\n");                                                             \
            failures++;                                                                        \
        }                                                                                      \
    } while (0)

#define CALL_OK(call)                                                                          \
    do {                                                                                       \
        fmi2Status s_ = (call);                                                                \
        if (s_ != fmi2OK) {                                                                    \
            fprintf(stderr, "FAIL (line %d): %s returned %s\n", __LINE__, #call,              \
                    status_name(s_));                                                          \
            exit(3);                                                                           \
        }                                                                                      \
    } while (0)

int main(int argc, char **argv) {
    if (argc != 8) {
        fprintf(stderr,
                "usage: %s BINARY.so GUID RESOURCE_URI VR_SUPPLY_F VR_SPEED VR_W_TIP FREQUENCY\n",
                argv[0]);
        return 64;
    }
    const char *so_path = argv[1];
    const char *guid = argv[2];
    const char *resources = argv[3];
    const fmi2ValueReference vr_f = (fmi2ValueReference)strtoul(argv[4], NULL, 10);
    const fmi2ValueReference vr_speed = (fmi2ValueReference)strtoul(argv[5], NULL, 10);
    const fmi2ValueReference vr_w_tip = (fmi2ValueReference)strtoul(argv[6], NULL, 10);
    const fmi2Real frequency = strtod(argv[7], NULL);

    void *lib = dlopen(so_path, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "FAIL: dlopen(%s): %s\n", so_path, dlerror());
        return 2;
    }
    Api fmi;
    fmi.GetVersion = (fmi2GetVersionTYPE *)sym(lib, "fmi2GetVersion");
    fmi.GetTypesPlatform = (fmi2GetTypesPlatformTYPE *)sym(lib, "fmi2GetTypesPlatform");
    fmi.Instantiate = (fmi2InstantiateTYPE *)sym(lib, "fmi2Instantiate");
    fmi.FreeInstance = (fmi2FreeInstanceTYPE *)sym(lib, "fmi2FreeInstance");
    fmi.SetupExperiment = (fmi2SetupExperimentTYPE *)sym(lib, "fmi2SetupExperiment");
    fmi.EnterInitializationMode =
        (fmi2EnterInitializationModeTYPE *)sym(lib, "fmi2EnterInitializationMode");
    fmi.ExitInitializationMode =
        (fmi2ExitInitializationModeTYPE *)sym(lib, "fmi2ExitInitializationMode");
    fmi.Terminate = (fmi2TerminateTYPE *)sym(lib, "fmi2Terminate");
    fmi.SetReal = (fmi2SetRealTYPE *)sym(lib, "fmi2SetReal");
    fmi.GetReal = (fmi2GetRealTYPE *)sym(lib, "fmi2GetReal");
    fmi.DoStep = (fmi2DoStepTYPE *)sym(lib, "fmi2DoStep");

    CHECK(strcmp(fmi.GetVersion(), fmi2Version) == 0, "fmi2GetVersion() = %s", fmi.GetVersion());
    CHECK(strcmp(fmi.GetTypesPlatform(), fmi2TypesPlatform) == 0, "fmi2GetTypesPlatform() = %s",
          fmi.GetTypesPlatform());

    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

    /* ---- the run ------------------------------------------------------------------------- */
    {
        /* The FMU must copy the instance name: hand it a buffer that is overwritten after. */
        char name[32];
        snprintf(name, sizeof name, "%s", "rp");
        fmi2Component c = fmi.Instantiate(name, fmi2CoSimulation, guid, resources, &callbacks,
                                          fmi2False, fmi2False);
        memset(name, 'X', sizeof name - 1);
        if (!c) {
            fprintf(stderr, "FAIL: fmi2Instantiate returned NULL\n");
            return 3;
        }
        CALL_OK(fmi.SetReal(c, &vr_f, 1, &frequency));
        CALL_OK(fmi.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 1.0));
        CALL_OK(fmi.EnterInitializationMode(c));
        CALL_OK(fmi.ExitInitializationMode(c));
        const int n = 1000;
        const fmi2Real h = 1e-3;
        fmi2Real t = 0.0;
        for (int k = 0; k < n; k++) {
            CALL_OK(fmi.DoStep(c, t, h, fmi2True));
            t = (k + 1) * h; /* no accumulated rounding: the last point is exactly 1.0 */
        }
        const fmi2ValueReference vrs[2] = {vr_speed, vr_w_tip};
        fmi2Real values[2] = {NAN, NAN};
        CALL_OK(fmi.GetReal(c, vrs, 2, values));
        printf("RESULT speed=%.12g w_tip=%.12g\n", values[0], values[1]);
        CHECK(isfinite(values[0]) && isfinite(values[1]), "non-finite outputs");
        CALL_OK(fmi.Terminate(c));
        fmi.FreeInstance(c);
    }

    /* ---- bad calls ----------------------------------------------------------------------- */
    {
        /* A NULL instance: an error, not a crash. */
        fmi2Status s = fmi.DoStep(NULL, 0.0, 1e-3, fmi2True);
        CHECK(s == fmi2Error, "fmi2DoStep(NULL, ...) returned %s, expected Error", status_name(s));

        /* A wrong GUID: no instance. */
        int before = log_count;
        fmi2Component bad = fmi.Instantiate("wrong_guid", fmi2CoSimulation,
                                            "{00000000-0000-0000-0000-000000000000}", resources,
                                            &callbacks, fmi2False, fmi2True);
        CHECK(bad == NULL, "fmi2Instantiate with a wrong GUID returned an instance");
        CHECK(log_count > before, "fmi2Instantiate with a wrong GUID logged nothing");
        if (bad) fmi.FreeInstance(bad);

        /* An unknown value reference: fmi2Error and a message. */
        fmi2Component c = fmi.Instantiate("bad_vr", fmi2CoSimulation, guid, resources, &callbacks,
                                          fmi2False, fmi2True);
        CHECK(c != NULL, "fmi2Instantiate returned NULL for the second instance");
        if (c) {
            CALL_OK(fmi.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0));
            CALL_OK(fmi.EnterInitializationMode(c));
            CALL_OK(fmi.ExitInitializationMode(c));
            const fmi2ValueReference unknown = 99999;
            fmi2Real v = 0.0;
            before = log_count;
            int errors_before = log_error_count;
            s = fmi.GetReal(c, &unknown, 1, &v);
            CHECK(s == fmi2Error, "fmi2GetReal(vr 99999) returned %s, expected Error",
                  status_name(s));
            CHECK(log_count > before, "fmi2GetReal(vr 99999) logged nothing");
            CHECK(log_error_count > errors_before,
                  "fmi2GetReal(vr 99999) logged no message with status Error");
            fmi.FreeInstance(c);
        }
    }

    dlclose(lib);
    if (failures) {
        fprintf(stderr, "%d check(s) failed\n", failures);
        return 1;
    }
    printf("BADCALLS ok\n");
    return 0;
}
