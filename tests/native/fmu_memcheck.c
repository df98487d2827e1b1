/* Memory check of the shipped FMU binary from C (run under valgrind memcheck by `make memcheck`):
 * dlopens the linux64 library and, for each modelDescription.xml given, runs the full lifecycle of
 * N instances: instantiate (and a refused wrong GUID), set up, set start values, initialise,
 * step with changing inputs, read every Real, get/set/serialize/deserialize FMU states (and a
 * corrupt buffer, refused), a NaN input (discarded), an illegal call (error) and fmi2Reset, a
 * second initialisation, terminate and free. Exits non-zero on any unexpected status; valgrind
 * reports invalid accesses and leaks.
 *
 * usage: fmu_memcheck <library> <instances> <steps> <modelDescription.xml>...
 */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Status;
typedef void (*fmi2CallbackLogger)(void *, const char *, fmi2Status, const char *, const char *, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

static struct {
    fmi2Component (*instantiate)(const char *, int, const char *, const char *,
                                 const fmi2CallbackFunctions *, int, int);
    fmi2Status (*setup)(fmi2Component, int, double, double, int, double);
    fmi2Status (*enter)(fmi2Component);
    fmi2Status (*exit)(fmi2Component);
    fmi2Status (*terminate)(fmi2Component);
    fmi2Status (*reset)(fmi2Component);
    void (*free_instance)(fmi2Component);
    fmi2Status (*get)(fmi2Component, const fmi2ValueReference *, size_t, double *);
    fmi2Status (*set)(fmi2Component, const fmi2ValueReference *, size_t, const double *);
    fmi2Status (*step)(fmi2Component, double, double, int);
    fmi2Status (*get_state)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*set_state)(fmi2Component, fmi2FMUstate);
    fmi2Status (*free_state)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*size)(fmi2Component, fmi2FMUstate, size_t *);
    fmi2Status (*serialize)(fmi2Component, fmi2FMUstate, char *, size_t);
    fmi2Status (*deserialize)(fmi2Component, const char *, size_t, fmi2FMUstate *);
} api;

static unsigned long messages;
static void logger(void *env, const char *inst, fmi2Status s, const char *cat, const char *fmt, ...) {
    char buf[1024];
    va_list ap;
    (void)env, (void)inst, (void)s, (void)cat;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    messages++;
}
static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

#define MAXV 512
struct Model {
    char guid[128];
    fmi2ValueReference reals[MAXV], inputs[MAXV];
    size_t n_reals, n_inputs;
};

/* The GUID, every Real's value reference and the Real inputs, from modelDescription.xml. */
static int parse(const char *path, struct Model *m) {
    FILE *f = fopen(path, "rb");
    if (!f) return 0;
    static char text[1 << 20];
    size_t n = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[n] = 0;
    memset(m, 0, sizeof *m);
    const char *g = strstr(text, "guid=\"");
    if (!g || sscanf(g + 6, "%127[^\"]", m->guid) != 1) return 0;
    for (const char *p = strstr(text, "<ScalarVariable"); p; p = strstr(p + 1, "<ScalarVariable")) {
        const char *end = strstr(p, "</ScalarVariable>");
        const char *vr = strstr(p, "valueReference=\"");
        const char *real = strstr(p, "<Real");
        if (!end || !vr || m->n_reals >= MAXV) return 0;
        if (!real || real > end) continue;
        unsigned v = (unsigned)strtoul(vr + 16, NULL, 10);
        m->reals[m->n_reals++] = v;
        const char *in = strstr(p, "causality=\"input\"");
        if (in && in < end) m->inputs[m->n_inputs++] = v;
    }
    return m->n_reals > 0;
}

#define CHECK(cond, what)                                                   \
    do {                                                                    \
        if (!(cond)) {                                                      \
            fprintf(stderr, "FAILED: %s (%s, instance %d)\n", what, m->guid, i); \
            return 1;                                                       \
        }                                                                   \
    } while (0)

static int initialise(fmi2Component c) {
    return api.setup(c, 0, 0.0, 0.0, 0, 0.0) || api.enter(c) || api.exit(c);
}

static int run(const struct Model *m, int instances, int steps) {
    double *values = calloc(m->n_reals, sizeof(double));
    for (int i = 0; i < instances; i++) {
        CHECK(api.instantiate("bad", 1, "{00000000-0000-0000-0000-000000000000}", NULL, &callbacks,
                              0, 1) == NULL, "wrong GUID refused");
        fmi2Component c = api.instantiate("memcheck", 1, m->guid, NULL, &callbacks, 0, i % 2);
        CHECK(c != NULL, "instantiate");
        CHECK(initialise(c) == 0, "initialise");
        fmi2FMUstate s = NULL, s2 = NULL;
        const double h = 1e-3;
        int k = 0;
        for (; k < steps; k++) {
            if (k == steps / 2) CHECK(api.get_state(c, &s) == 0, "get FMU state");
            for (size_t j = 0; j < m->n_inputs; j++) {
                double v = 0.01 * sin(0.01 * k + (double)j);
                CHECK(api.set(c, &m->inputs[j], 1, &v) == 0, "set input");
            }
            CHECK(api.get(c, m->reals, m->n_reals, values) == 0, "get every Real");
            CHECK(api.step(c, k * h, h, 1) == 0, "step");
        }
        /* Back to the middle, through a serialized copy. */
        size_t size = 0;
        CHECK(api.set_state(c, s) == 0, "set FMU state");
        CHECK(api.get_state(c, &s) == 0, "get FMU state into the same pointer");
        CHECK(api.size(c, s, &size) == 0 && size > 0, "serialized size");
        char *buf = malloc(size);
        CHECK(api.serialize(c, s, buf, size) == 0, "serialize");
        CHECK(api.deserialize(c, buf, size, &s2) == 0, "deserialize");
        CHECK(api.set_state(c, s2) == 0, "set the deserialized state");
        CHECK(api.step(c, (steps / 2) * h, h, 1) == 0, "step after restore");
        buf[size / 2] ^= 0x20;
        fmi2FMUstate bad = NULL;
        CHECK(api.deserialize(c, buf, size, &bad) == 3 && bad == NULL, "corrupt buffer refused");
        free(buf);
        CHECK(api.reset(c) == 0, "reset");
        CHECK(initialise(c) == 0, "initialise again");
        double nan = NAN;
        if (m->n_inputs > 0) CHECK(api.set(c, &m->inputs[0], 1, &nan) == 2, "NaN discarded");
        CHECK(api.step(c, 5.0, h, 1) == 3, "wrong communication point refused");
        CHECK(api.set_state(c, s2) == 0, "restore after an error");
        CHECK(api.free_state(c, &s) == 0 && s == NULL, "free FMU state");
        CHECK(api.free_state(c, &s2) == 0 && s2 == NULL, "free FMU state");
        CHECK(api.terminate(c) == 0, "terminate");
        api.free_instance(c);
        (void)k;
    }
    free(values);
    return 0;
}

#define SYM(n, f) ((*(void **)&api.f = dlsym(h, n)) != NULL)

int main(int argc, char **argv) {
    if (argc < 5) {
        fprintf(stderr, "usage: fmu_memcheck <library> <instances> <steps> <modelDescription.xml>...\n");
        return 2;
    }
    void *h = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        fprintf(stderr, "cannot load %s: %s\n", argv[1], dlerror());
        return 2;
    }
    if (!(SYM("fmi2Instantiate", instantiate) && SYM("fmi2SetupExperiment", setup) &&
          SYM("fmi2EnterInitializationMode", enter) && SYM("fmi2ExitInitializationMode", exit) &&
          SYM("fmi2Terminate", terminate) && SYM("fmi2Reset", reset) &&
          SYM("fmi2FreeInstance", free_instance) && SYM("fmi2GetReal", get) &&
          SYM("fmi2SetReal", set) && SYM("fmi2DoStep", step) && SYM("fmi2GetFMUstate", get_state) &&
          SYM("fmi2SetFMUstate", set_state) && SYM("fmi2FreeFMUstate", free_state) &&
          SYM("fmi2SerializedFMUstateSize", size) && SYM("fmi2SerializeFMUstate", serialize) &&
          SYM("fmi2DeSerializeFMUstate", deserialize))) {
        fprintf(stderr, "missing FMI symbols in %s\n", argv[1]);
        return 2;
    }
    int instances = atoi(argv[2]), steps = atoi(argv[3]);
    for (int a = 4; a < argc; a++) {
        static struct Model model;
        if (!parse(argv[a], &model)) {
            fprintf(stderr, "cannot read %s\n", argv[a]);
            return 2;
        }
        if (run(&model, instances, steps)) return 1;
        printf("%s: %d instances x %d steps, full lifecycle with FMU state get/set/serialize: ok\n",
               argv[a], instances, steps);
    }
    printf("%lu log messages\n", messages);
    dlclose(h);
    return 0;
}
