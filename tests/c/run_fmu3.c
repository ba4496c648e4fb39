/* A plain C host for the FMI 3.0 RPSystem FMU, built against FMPy's copy of the official
   fmi3Functions.h: dlopen, every function resolved by name (all 75 must exist), a logger,
   co-simulation with Event Mode over 1 s at 1 ms, model exchange with explicit Euler over
   0.1 s, FMU state, and bad calls that must fail cleanly.
   Usage: run_fmu3 <RPSystem.so> <token> <vr supply.f> <vr motor.speed> <vr arm.w_tip> <f> */
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"

static void *lib;

static void *sym(const char *name) {
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "missing symbol %s\n", name);
        exit(3);
    }
    return p;
}

#define LOAD(name) name##TYPE *name = (name##TYPE *)sym(#name)

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                   fmi3String message) {
    (void)env;
    printf("[LOG %d %s] %s\n", (int)status, category ? category : "", message);
}

#define CHECK(call)                                                        \
    do {                                                                   \
        fmi3Status s_ = (call);                                            \
        if (s_ != fmi3OK) {                                                \
            fprintf(stderr, "%s failed with %d at line %d\n", #call, s_, __LINE__); \
            return 1;                                                      \
        }                                                                  \
    } while (0)

static const char *ALL[] = {
    "fmi3GetVersion", "fmi3SetDebugLogging", "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation", "fmi3InstantiateScheduledExecution", "fmi3FreeInstance",
    "fmi3EnterInitializationMode", "fmi3ExitInitializationMode", "fmi3EnterEventMode",
    "fmi3Terminate", "fmi3Reset", "fmi3GetFloat32", "fmi3GetFloat64", "fmi3GetInt8",
    "fmi3GetUInt8", "fmi3GetInt16", "fmi3GetUInt16", "fmi3GetInt32", "fmi3GetUInt32",
    "fmi3GetInt64", "fmi3GetUInt64", "fmi3GetBoolean", "fmi3GetString", "fmi3GetBinary",
    "fmi3GetClock", "fmi3SetFloat32", "fmi3SetFloat64", "fmi3SetInt8", "fmi3SetUInt8",
    "fmi3SetInt16", "fmi3SetUInt16", "fmi3SetInt32", "fmi3SetUInt32", "fmi3SetInt64",
    "fmi3SetUInt64", "fmi3SetBoolean", "fmi3SetString", "fmi3SetBinary", "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies", "fmi3GetVariableDependencies", "fmi3GetFMUState",
    "fmi3SetFMUState", "fmi3FreeFMUState", "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState", "fmi3DeserializeFMUState", "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative", "fmi3EnterConfigurationMode", "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal", "fmi3GetIntervalFraction", "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction", "fmi3SetIntervalDecimal", "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal", "fmi3SetShiftFraction", "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates", "fmi3EnterContinuousTimeMode", "fmi3CompletedIntegratorStep",
    "fmi3SetTime", "fmi3SetContinuousStates", "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators", "fmi3GetContinuousStates", "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators", "fmi3GetNumberOfContinuousStates", "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives", "fmi3DoStep", "fmi3ActivateModelPartition"};

int main(int argc, char **argv) {
    if (argc != 7) {
        fprintf(stderr, "usage: run_fmu3 so token vr_f vr_speed vr_tip f\n");
        return 2;
    }
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 2;
    }
    size_t n_all = sizeof ALL / sizeof ALL[0];
    for (size_t i = 0; i < n_all; i++) sym(ALL[i]);
    printf("SYMBOLS %zu\n", n_all);
    const char *token = argv[2];
    fmi3ValueReference vr_f = (fmi3ValueReference)atoi(argv[3]);
    fmi3ValueReference vr_out[2] = {(fmi3ValueReference)atoi(argv[4]),
                                    (fmi3ValueReference)atoi(argv[5])};
    fmi3Float64 f = atof(argv[6]);

    LOAD(fmi3GetVersion);
    LOAD(fmi3InstantiateCoSimulation);
    LOAD(fmi3InstantiateModelExchange);
    LOAD(fmi3FreeInstance);
    LOAD(fmi3EnterInitializationMode);
    LOAD(fmi3ExitInitializationMode);
    LOAD(fmi3UpdateDiscreteStates);
    LOAD(fmi3EnterStepMode);
    LOAD(fmi3EnterEventMode);
    LOAD(fmi3EnterContinuousTimeMode);
    LOAD(fmi3SetFloat64);
    LOAD(fmi3GetFloat64);
    LOAD(fmi3DoStep);
    LOAD(fmi3Terminate);
    LOAD(fmi3GetFMUState);
    LOAD(fmi3SetFMUState);
    LOAD(fmi3FreeFMUState);
    LOAD(fmi3GetNumberOfContinuousStates);
    LOAD(fmi3GetContinuousStates);
    LOAD(fmi3SetContinuousStates);
    LOAD(fmi3GetContinuousStateDerivatives);
    LOAD(fmi3SetTime);
    LOAD(fmi3ActivateModelPartition);
    printf("VERSION %s\n", fmi3GetVersion());

    /* Co-simulation with Event Mode. */
    fmi3Instance cs = fmi3InstantiateCoSimulation("cs", token, NULL, fmi3False, fmi3True,
                                                  fmi3True, fmi3False, NULL, 0, NULL, logger, NULL);
    if (!cs) return 4;
    CHECK(fmi3SetFloat64(cs, &vr_f, 1, &f, 1));
    CHECK(fmi3EnterInitializationMode(cs, fmi3False, 0.0, 0.0, fmi3True, 1.0));
    CHECK(fmi3ExitInitializationMode(cs));
    fmi3Boolean need, term, nom, vals, defined;
    fmi3Float64 next;
    CHECK(fmi3UpdateDiscreteStates(cs, &need, &term, &nom, &vals, &defined, &next));
    CHECK(fmi3EnterStepMode(cs));
    fmi3Float64 t = 0.0, out[2] = {0, 0};
    fmi3FMUState saved = NULL;
    for (int k = 0; k < 1000; k++) {
        fmi3Boolean event, stop, early;
        fmi3Float64 last;
        if (k == 500) CHECK(fmi3GetFMUState(cs, &saved));
        CHECK(fmi3DoStep(cs, t, 1e-3, fmi3True, &event, &stop, &early, &last));
        t = (k + 1) * 1e-3;
        if (event) {
            CHECK(fmi3EnterEventMode(cs));
            CHECK(fmi3UpdateDiscreteStates(cs, &need, &term, &nom, &vals, &defined, &next));
            CHECK(fmi3EnterStepMode(cs));
        }
    }
    CHECK(fmi3GetFloat64(cs, vr_out, 2, out, 2));
    printf("RESULT speed=%.17g w_tip=%.17g\n", out[0], out[1]);
    /* Back to 0.5 s and forward again: the same end. */
    CHECK(fmi3SetFMUState(cs, saved));
    for (int k = 500; k < 1000; k++) {
        fmi3Boolean event, stop, early;
        fmi3Float64 last;
        CHECK(fmi3DoStep(cs, k * 1e-3, 1e-3, fmi3True, &event, &stop, &early, &last));
    }
    fmi3Float64 again[2];
    CHECK(fmi3GetFloat64(cs, vr_out, 2, again, 2));
    printf("RESTORED %s\n", memcmp(again, out, sizeof out) == 0 ? "identical" : "DIFFERENT");
    CHECK(fmi3FreeFMUState(cs, &saved));

    /* Bad calls: each must fail with fmi3Error and a message, and never crash. */
    fmi3ValueReference bad = 99999;
    fmi3Float64 v;
    int ok = fmi3GetFloat64(cs, &bad, 1, &v, 1) == fmi3Error;
    ok &= fmi3ActivateModelPartition(cs, 0, 0.0) == fmi3Error;
    ok &= fmi3DoStep(NULL, 0, 1e-3, fmi3True, NULL, NULL, NULL, NULL) == fmi3Error;
    ok &= fmi3InstantiateCoSimulation("x", "{wrong}", NULL, fmi3False, fmi3True, fmi3False,
                                      fmi3False, NULL, 0, NULL, logger, NULL) == NULL;
    printf("BADCALLS %s\n", ok ? "ok" : "FAILED");
    fmi3FreeInstance(cs);

    /* Model exchange, explicit Euler at 1e-6 s for 0.01 s. */
    fmi3Instance me = fmi3InstantiateModelExchange("me", token, NULL, fmi3False, fmi3False, NULL, logger);
    if (!me) return 5;
    CHECK(fmi3SetFloat64(me, &vr_f, 1, &f, 1));
    CHECK(fmi3EnterInitializationMode(me, fmi3False, 0.0, 0.0, fmi3False, 0.0));
    CHECK(fmi3ExitInitializationMode(me));
    CHECK(fmi3UpdateDiscreteStates(me, &need, &term, &nom, &vals, &defined, &next));
    CHECK(fmi3EnterContinuousTimeMode(me));
    size_t nx = 0;
    CHECK(fmi3GetNumberOfContinuousStates(me, &nx));
    double *x = calloc(nx, sizeof *x), *dx = calloc(nx, sizeof *dx);
    CHECK(fmi3GetContinuousStates(me, x, nx));
    for (int k = 0; k < 10000; k++) {
        CHECK(fmi3SetTime(me, k * 1e-6));
        CHECK(fmi3SetContinuousStates(me, x, nx));
        CHECK(fmi3GetContinuousStateDerivatives(me, dx, nx));
        for (size_t i = 0; i < nx; i++) x[i] += 1e-6 * dx[i];
    }
    CHECK(fmi3SetContinuousStates(me, x, nx));
    CHECK(fmi3GetFloat64(me, vr_out, 2, out, 2));
    printf("ME nx=%zu speed=%.17g\n", nx, out[0]);
    CHECK(fmi3Terminate(me));
    fmi3FreeInstance(me);
    free(x);
    free(dx);
    dlclose(lib);
    return 0;
}
