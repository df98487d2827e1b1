/* Native smoke test of the packaged FMU binaries from C, independent of fmpy and Rust: loads
 * binaries/linux64/<id>.so with dlopen (or, built with mingw-w64, binaries/win64/<id>.dll with
 * LoadLibrary), passes a real variadic C logger, runs a closed loop (plant -> controller ->
 * plant, a step reference, constant disturbances) and a few status checks, and prints the final
 * plant state with %a (exact). Driven by tests/python/test_native_smoke.py.
 *
 * With `trace` it prints instead, for the comparison of the win64 binary under Wine with the
 * linux64 one (tests/native/wine-compare.sh, `make wine-test`): every step's controller command
 * and plant state as the bits of each double (16 hex digits, exact whatever the C runtime's
 * printf), then the host's ISE of x, y, z and the final state with %.17g for people. Given a
 * sensor library after `trace`, QuadrotorSensor sits between the plant and the controller with
 * pose noise (sigma 1 mm / 1 mrad on the pose, 0.01 on the rates, seed 7) and each row also
 * holds its twelve measured values: the noise stream is compared bit for bit too.
 *
 * usage: fmu_smoke <controller library> <plant library> [steps] [law] [trace [sensor library]]
 *   law: the controller's `controller` parameter (1..4), 0 or absent: the FMU's default
 *
 * `fmu_smoke scenario <scenario library> <steps> <seed>` instead steps QuadrotorScenario alone on
 * its `random` scenario (6) with that seed and prints its reference outputs x_ref y_ref z_ref
 * psi_ref at every communication point as bits: the random draw compared bit for bit.
 *
 * `fmu_smoke fmi3 <controller lib> ...` runs the same, with the same arguments, through the FMI 3.0
 * API of the libraries (fmi3InstantiateCoSimulation, fmi3Get/SetFloat64, fmi3SetInt32, fmi3DoStep;
 * the value references are FMI 2.0's, docs/interface.md) and its non-variadic logger: its trace
 * is the FMI 2.0 one bit for bit (compare_fmi3 in tests/native/compare-lib.sh, for the win64 and
 * aarch64 binaries).
 */
#include <inttypes.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _WIN32
#include <windows.h>
#define LOAD(p) ((void *)LoadLibraryA(p))
#define SYM(h, n) ((void *)GetProcAddress((HMODULE)(h), n))
#else
#include <dlfcn.h>
#define LOAD(p) dlopen(p, RTLD_NOW | RTLD_LOCAL)
#define SYM(h, n) dlsym(h, n)
#endif

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Status; /* 0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal */
typedef void (*fmi2CallbackLogger)(void *, const char *, fmi2Status, const char *, const char *, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*Instantiate)(const char *, int, const char *, const char *,
                                     const fmi2CallbackFunctions *, int, int);
typedef fmi2Status (*Setup)(fmi2Component, int, double, double, int, double);
typedef fmi2Status (*Simple)(fmi2Component);
typedef void (*Free)(fmi2Component);
typedef fmi2Status (*RealIO)(fmi2Component, const fmi2ValueReference *, size_t, double *);
typedef fmi2Status (*DoStep)(fmi2Component, double, double, int);
typedef fmi2Status (*IntIn)(fmi2Component, const fmi2ValueReference *, size_t, const int *);

/* FMI 3.0 (fmi3PlatformTypes.h, fmi3FunctionTypes.h): the same status codes, instances and value
 * references; fmi3Boolean is C's bool, fmi3Int32 int32_t. */
typedef bool fmi3Boolean;
typedef void (*fmi3LogMessage)(void *, fmi2Status, const char *, const char *);
typedef void *(*Instantiate3)(const char *, const char *, const char *, fmi3Boolean, fmi3Boolean,
                              fmi3Boolean, fmi3Boolean, const fmi2ValueReference *, size_t, void *,
                              fmi3LogMessage, void *);
typedef fmi2Status (*Enter3)(void *, fmi3Boolean, double, double, fmi3Boolean, double);
typedef fmi2Status (*Float64IO)(void *, const fmi2ValueReference *, size_t, double *, size_t);
typedef fmi2Status (*Int32In)(void *, const fmi2ValueReference *, size_t, const int32_t *, size_t);
typedef fmi2Status (*DoStep3)(void *, double, double, fmi3Boolean, fmi3Boolean *, fmi3Boolean *,
                              fmi3Boolean *, double *);

static int messages = 0;
static void logger(void *env, const char *inst, fmi2Status s, const char *cat, const char *fmt, ...) {
    va_list ap;
    (void)env;
    (void)cat;
    va_start(ap, fmt);
    fprintf(stderr, "[%s %d] ", inst, s);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    messages++;
}

struct Api {
    int v3; /* the FMI 3.0 functions below, else the FMI 2.0 ones */
    Instantiate instantiate;
    Setup setup;
    Simple enter, exit, terminate;
    Free free_instance;
    RealIO get, set;
    DoStep step;
    IntIn set_int;
    Instantiate3 instantiate3;
    Enter3 enter3;
    Float64IO get3, set3;
    Int32In set_int3;
    DoStep3 step3;
};

static int use_fmi3 = 0; /* `fmu_smoke fmi3 ...` */

static int load(const char *path, struct Api *a) {
    void *h = LOAD(path);
    if (!h) {
        fprintf(stderr, "cannot load %s\n", path);
        return 0;
    }
    a->v3 = use_fmi3;
    if (a->v3) {
        a->instantiate3 = (Instantiate3)SYM(h, "fmi3InstantiateCoSimulation");
        a->enter3 = (Enter3)SYM(h, "fmi3EnterInitializationMode");
        a->exit = (Simple)SYM(h, "fmi3ExitInitializationMode");
        a->terminate = (Simple)SYM(h, "fmi3Terminate");
        a->free_instance = (Free)SYM(h, "fmi3FreeInstance");
        a->get3 = (Float64IO)SYM(h, "fmi3GetFloat64");
        a->set3 = (Float64IO)SYM(h, "fmi3SetFloat64");
        a->set_int3 = (Int32In)SYM(h, "fmi3SetInt32");
        a->step3 = (DoStep3)SYM(h, "fmi3DoStep");
        return a->instantiate3 && a->enter3 && a->exit && a->terminate && a->free_instance &&
               a->get3 && a->set3 && a->set_int3 && a->step3;
    }
    a->instantiate = (Instantiate)SYM(h, "fmi2Instantiate");
    a->setup = (Setup)SYM(h, "fmi2SetupExperiment");
    a->enter = (Simple)SYM(h, "fmi2EnterInitializationMode");
    a->exit = (Simple)SYM(h, "fmi2ExitInitializationMode");
    a->terminate = (Simple)SYM(h, "fmi2Terminate");
    a->free_instance = (Free)SYM(h, "fmi2FreeInstance");
    a->get = (RealIO)SYM(h, "fmi2GetReal");
    a->set = (RealIO)SYM(h, "fmi2SetReal");
    a->step = (DoStep)SYM(h, "fmi2DoStep");
    a->set_int = (IntIn)SYM(h, "fmi2SetInteger");
    return a->instantiate && a->setup && a->enter && a->exit && a->terminate && a->free_instance &&
           a->get && a->set && a->step && a->set_int;
}

#define CHECK(cond, what)                                   \
    do {                                                    \
        if (!(cond)) {                                      \
            fprintf(stderr, "FAILED: %s\n", what);          \
            return 1;                                       \
        }                                                   \
    } while (0)

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

/* The FMI 3.0 logger, printing as the FMI 2.0 one does; the instance name is its environment. */
static void logger3(void *env, fmi2Status s, const char *cat, const char *message) {
    (void)cat;
    fprintf(stderr, "[%s %d] %s\n", (const char *)env, s, message);
    messages++;
}

/* The calls of the loop below, through whichever API `a` holds. */
static fmi2Component api_instantiate(struct Api *a, const char *name, const char *guid) {
    if (a->v3)
        return a->instantiate3(name, guid, NULL, false, true, false, false, NULL, 0, (void *)name,
                               logger3, NULL);
    return a->instantiate(name, 1 /* fmi2CoSimulation */, guid, NULL, &callbacks, 0, 1);
}
static fmi2Status api_initialise(struct Api *a, fmi2Component c) {
    if (a->v3) return a->enter3(c, false, 0.0, 0.0, false, 0.0) ? 3 : a->exit(c);
    return a->setup(c, 0, 0.0, 0.0, 0, 0.0) || a->enter(c) ? 3 : a->exit(c);
}
static fmi2Status api_get(struct Api *a, fmi2Component c, const fmi2ValueReference *vr, size_t n, double *v) {
    return a->v3 ? a->get3(c, vr, n, v, n) : a->get(c, vr, n, v);
}
static fmi2Status api_set(struct Api *a, fmi2Component c, const fmi2ValueReference *vr, size_t n, const double *v) {
    return a->v3 ? a->set3(c, vr, n, (double *)v, n) : a->set(c, vr, n, (double *)v);
}
static fmi2Status api_set_int(struct Api *a, fmi2Component c, const fmi2ValueReference *vr, const int *v) {
    int32_t v3 = (int32_t)*v;
    return a->v3 ? a->set_int3(c, vr, 1, &v3, 1) : a->set_int(c, vr, 1, v);
}
static fmi2Status api_step(struct Api *a, fmi2Component c, double t, double h) {
    if (a->v3) {
        fmi3Boolean event = false, stop = false, early = false;
        double last = 0.0;
        fmi2Status s = a->step3(c, t, h, true, &event, &stop, &early, &last);
        return s == 0 && (event || stop || early || last != t + h) ? 3 : s;
    }
    return a->step(c, t, h, 1);
}

/* law > 0: set the parameter with value reference 53 (the controller's `controller`) first. */
static fmi2Component start(struct Api *a, const char *name, const char *guid, int law) {
    const fmi2ValueReference vr_law = 53;
    fmi2Component c = api_instantiate(a, name, guid);
    if (!c) return NULL;
    if (law > 0 && api_set_int(a, c, &vr_law, &law)) return NULL;
    if (api_initialise(a, c)) return NULL;
    return c;
}

/* QuadrotorSensor with pose noise: sigma.x..sigma.psi (vr 24..29) 1e-3, sigma.vx..sigma.psi_dot
 * (vr 30..35) 1e-2, seed (vr 48) 7 (docs/interface.md). */
static fmi2Component start_sensor(struct Api *a) {
    const fmi2ValueReference vr_seed = 48;
    const int seed = 7;
    fmi2ValueReference vr_sigma[12];
    double sigma[12];
    for (int i = 0; i < 12; i++) {
        vr_sigma[i] = (fmi2ValueReference)(24 + i);
        sigma[i] = i < 6 ? 1e-3 : 1e-2;
    }
    fmi2Component c = api_instantiate(a, "sensor", "{6e0c2a94-51d7-4b8e-93f2-7a1d4c5b8e06}");
    if (!c) return NULL;
    if (api_set(a, c, vr_sigma, 12, sigma) || api_set_int(a, c, &vr_seed, &seed)) return NULL;
    if (api_initialise(a, c)) return NULL;
    return c;
}

/* The random scenario's reference, steps + 1 communication points of h = 1 ms, as bits. */
static int scenario_trace(const char *path, int steps, int seed) {
    struct Api a;
    /* docs/interface.md: x_ref..psi_ref 14..17, scenario 36, seed 42. */
    const fmi2ValueReference vr_ref[4] = {14, 15, 16, 17}, vr_scenario = 36, vr_seed = 42;
    const int random = 6;
    double r[4];
    CHECK(load(path, &a), "load scenario library");
    fmi2Component c = a.instantiate("scenario", 1, "{b5d2e8f1-7c4a-4e39-a6b0-2f1d9c3e8a57}", NULL,
                                    &callbacks, 0, 1);
    CHECK(c, "instantiate the scenario");
    CHECK(a.set_int(c, &vr_scenario, 1, &random) == 0 && a.set_int(c, &vr_seed, 1, &seed) == 0,
          "set scenario and seed");
    CHECK(a.setup(c, 0, 0.0, 0.0, 0, 0.0) == 0 && a.enter(c) == 0 && a.exit(c) == 0,
          "initialise the scenario");
    const double h = 1e-3;
    for (int k = 0; k <= steps; k++) {
        CHECK(a.get(c, vr_ref, 4, r) == 0, "scenario getReal");
        printf("%d", k);
        for (int i = 0; i < 4; i++) {
            uint64_t bits;
            memcpy(&bits, &r[i], sizeof bits);
            printf(" %016" PRIx64, bits);
        }
        printf("\n");
        CHECK(k == steps || a.step(c, k * h, h, 1) == 0, "scenario doStep");
    }
    a.terminate(c);
    a.free_instance(c);
    return 0;
}

int main(int argc, char **argv) {
    struct Api ca, pa, sa;
    if (argc > 1 && strcmp(argv[1], "fmi3") == 0) {
        use_fmi3 = 1;
        argv++;
        argc--;
    }
    if (argc > 1 && strcmp(argv[1], "scenario") == 0) {
        CHECK(!use_fmi3, "fmu_smoke fmi3 runs the closed loop only");
        CHECK(argc == 5, "usage: fmu_smoke scenario <scenario lib> <steps> <seed>");
        return scenario_trace(argv[2], atoi(argv[3]), atoi(argv[4]));
    }
    int steps = argc > 3 ? atoi(argv[3]) : 2000;
    int law = argc > 4 ? atoi(argv[4]) : 0;
    int trace = argc > 5 && strcmp(argv[5], "trace") == 0;
    int with_sensor = trace && argc > 6;
    CHECK(argc > 2 && argc < 8 && (argc < 6 || trace) && law >= 0 && law <= 4,
          "usage: fmu_smoke <controller lib> <plant lib> [steps] [law] [trace [sensor lib]]");
    CHECK(load(argv[1], &ca), "load controller library");
    CHECK(load(argv[2], &pa), "load plant library");
    CHECK(!with_sensor || load(argv[6], &sa), "load sensor library");
    /* A wrong GUID gives NULL and a log line. */
    CHECK(api_instantiate(&ca, "bad", "{00000000-0000-0000-0000-000000000000}") == NULL,
          "wrong GUID refused");
    CHECK(messages > 0, "wrong GUID logged");
    fmi2Component ctrl = start(&ca, "controller", "{8c4e1d2a-6b3f-4a5e-9c7d-1f2e3a4b5c6d}", law);
    fmi2Component plant = start(&pa, "plant", "{3f9a7b1c-2d4e-4f60-8a1b-9c8d7e6f5a4b}", 0);
    CHECK(ctrl && plant, "instantiate and initialise both FMUs");
    fmi2Component sensor = with_sensor ? start_sensor(&sa) : NULL;
    CHECK(!with_sensor || sensor, "instantiate and initialise the sensor");
    /* Sensor inputs x..psi_dot 0..11, outputs measured.x..measured.psi_dot 12..23. */
    fmi2ValueReference s_in[12], s_out[12];
    for (int i = 0; i < 12; i++) {
        s_in[i] = (fmi2ValueReference)i;
        s_out[i] = (fmi2ValueReference)(12 + i);
    }

    /* Value references: controller inputs 0..15 (refs, pose, rates), outputs thrust..tau_z 16..19;
     * plant inputs thrust..tau_z 0..3, d_x..d_psi 8..13, outputs x..psi_dot 14..25
     * (docs/interface.md). */
    fmi2ValueReference c_in[16], c_out[4] = {16, 17, 18, 19}, p_u[4] = {0, 1, 2, 3};
    fmi2ValueReference p_d[6] = {8, 9, 10, 11, 12, 13}, p_y[12];
    for (int i = 0; i < 16; i++) c_in[i] = (fmi2ValueReference)i;
    for (int i = 0; i < 12; i++) p_y[i] = (fmi2ValueReference)(14 + i);
    double d[6] = {0.5, -0.5, -2.0, 0.2, 0.2, 0.2};
    CHECK(api_set(&pa, plant, p_d, 6, d) == 0, "set disturbances");

    double in[16], u[4], y[12], m[12], ise[3] = {0.0, 0.0, 0.0};
    const double h = 1e-3;
    for (int k = 0; k < steps; k++) {
        double t = k * h;
        CHECK(api_get(&pa, plant, p_y, 12, y) == 0, "plant getReal");
        in[0] = 1.0; in[1] = 0.5; in[2] = 2.0; in[3] = 1.0; /* step reference, psi 1 rad */
        if (with_sensor) {
            CHECK(api_set(&sa, sensor, s_in, 12, y) == 0, "sensor setReal");
            CHECK(api_get(&sa, sensor, s_out, 12, m) == 0, "sensor getReal");
            memcpy(in + 4, m, sizeof m);
        } else {
            memcpy(in + 4, y, sizeof y);
        }
        CHECK(api_set(&ca, ctrl, c_in, 16, in) == 0, "controller setReal");
        CHECK(api_get(&ca, ctrl, c_out, 4, u) == 0, "controller getReal");
        CHECK(api_set(&pa, plant, p_u, 4, u) == 0, "plant setReal");
        for (int i = 0; i < 3; i++) ise[i] += (y[i] - in[i]) * (y[i] - in[i]) * h;
        if (trace) {
            printf("%d", k);
            for (int i = 0; i < (with_sensor ? 28 : 16); i++) {
                uint64_t bits;
                memcpy(&bits, i < 4 ? &u[i] : i < 16 ? &y[i - 4] : &m[i - 16], sizeof bits);
                printf(" %016" PRIx64, bits);
            }
            printf("\n");
        }
        CHECK(api_step(&pa, plant, t, h) == 0, "plant doStep");
        CHECK(api_step(&ca, ctrl, t, h) == 0, "controller doStep");
        CHECK(!with_sensor || api_step(&sa, sensor, t, h) == 0, "sensor doStep");
    }
    CHECK(api_get(&pa, plant, p_y, 12, y) == 0, "final plant getReal");

    /* A NaN input is discarded (2); an output cannot be set (3); a bad step is an error (3). */
    double nan = strtod("nan", NULL);
    fmi2ValueReference vr_x = 4, vr_thrust = 16;
    CHECK(api_set(&ca, ctrl, &vr_x, 1, &nan) == 2, "NaN input -> fmi2Discard");
    CHECK(api_set(&ca, ctrl, &vr_thrust, 1, u) == 3, "setting an output -> fmi2Error");
    CHECK(api_step(&pa, plant, 123.0, h) == 3, "mismatched communication point -> fmi2Error");

    ca.terminate(ctrl);
    ca.free_instance(ctrl);
    pa.free_instance(plant);
    if (with_sensor) {
        sa.terminate(sensor);
        sa.free_instance(sensor);
    }
    if (trace) {
        printf("ise %.17g %.17g %.17g\nfinal", ise[0], ise[1], ise[2]);
        for (int i = 0; i < 12; i++) printf(" %.17g", y[i]);
        printf("\n");
    } else {
        for (int i = 0; i < 12; i++) printf("%a\n", y[i]);
    }
    return 0;
}
