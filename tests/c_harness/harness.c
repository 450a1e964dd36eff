/*
 * A C master for the memory checkers: loads each FMU's shipped binary with
 * dlopen, as an FMI 2.0 master does, and for each model instantiates it,
 * sets parameters, initializes, runs 1000 steps of 1 ms with get/set of the
 * exchanged signals, gets/sets/serializes/deserializes an FMU state, frees
 * the states and the instance (one state is left for fmi2FreeInstance to
 * free), and unloads the binary. Every status is asserted.
 *
 * Usage: harness FMU_DIR...   (each an extracted .fmu: modelDescription.xml
 * and binaries/linux64/<modelIdentifier>.so). Exit status 0 if all is well.
 * `make c-harness-test` runs it under valgrind memcheck.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The FMI 2.0 types this master needs (fmi2TypesPlatform.h, fmi2FunctionTypes.h). */
typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated } fmi2StatusKind;
typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef struct {
    fmi2Component (*instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions *,
                                 fmi2Boolean, fmi2Boolean);
    void (*free_instance)(fmi2Component);
    fmi2Status (*setup)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
    fmi2Status (*enter)(fmi2Component);
    fmi2Status (*exit)(fmi2Component);
    fmi2Status (*terminate)(fmi2Component);
    fmi2Status (*get_real)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
    fmi2Status (*set_real)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
    fmi2Status (*get_string)(fmi2Component, const fmi2ValueReference *, size_t, fmi2String *);
    fmi2Status (*do_step)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
    fmi2Status (*get_state)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*set_state)(fmi2Component, fmi2FMUstate);
    fmi2Status (*free_state)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*state_size)(fmi2Component, fmi2FMUstate, size_t *);
    fmi2Status (*serialize)(fmi2Component, fmi2FMUstate, fmi2Byte *, size_t);
    fmi2Status (*deserialize)(fmi2Component, const fmi2Byte *, size_t, fmi2FMUstate *);
    fmi2Status (*get_real_status)(fmi2Component, fmi2StatusKind, fmi2Real *);
} Api;

static int failures = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)env;
    char text[2048];
    va_list args;
    va_start(args, message);
    vsnprintf(text, sizeof text, message, args);
    va_end(args);
    if (status != fmi2OK) fprintf(stderr, "  [%s] %s (%d): %s\n", name, category, (int)status, text);
}

#define CHECK(call)                                                                     \
    do {                                                                                \
        fmi2Status s_ = (call);                                                         \
        if (s_ != fmi2OK) {                                                             \
            fprintf(stderr, "%s:%d: %s returned %d\n", __FILE__, __LINE__, #call, s_); \
            failures++;                                                                 \
            return 1;                                                                   \
        }                                                                               \
    } while (0)

#define REQUIRE(condition, ...)                          \
    do {                                                 \
        if (!(condition)) {                              \
            fprintf(stderr, "%s:%d: ", __FILE__, __LINE__); \
            fprintf(stderr, __VA_ARGS__);                \
            fputc('\n', stderr);                         \
            failures++;                                  \
            return 1;                                    \
        }                                                \
    } while (0)

/* The whole file, NUL-terminated (the caller frees it). */
static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *text = malloc((size_t)n + 1);
    if (text && fread(text, 1, (size_t)n, f) != (size_t)n) {
        free(text);
        text = NULL;
    }
    if (text) text[n] = '\0';
    fclose(f);
    return text;
}

/* The value of attribute `key` (e.g. `guid="`) after `from`, copied into `out`. */
static int attribute(const char *from, const char *key, char *out, size_t size) {
    const char *at = strstr(from, key);
    if (!at) return 0;
    at += strlen(key);
    const char *end = strchr(at, '"');
    if (!end || (size_t)(end - at) >= size) return 0;
    memcpy(out, at, (size_t)(end - at));
    out[end - at] = '\0';
    return 1;
}

/* The value reference of the scalar variable `name`, or -1. */
static long value_reference(const char *xml, const char *name) {
    char key[128];
    snprintf(key, sizeof key, "<ScalarVariable name=\"%s\" valueReference=\"", name);
    const char *at = strstr(xml, key);
    return at ? strtol(at + strlen(key), NULL, 10) : -1;
}

/* The value references of `names` (count n), into `vrs`; 0 if one is missing. */
static int value_references(const char *xml, const char *const *names, size_t n, fmi2ValueReference *vrs) {
    for (size_t i = 0; i < n; i++) {
        long vr = value_reference(xml, names[i]);
        if (vr < 0) return 0;
        vrs[i] = (fmi2ValueReference)vr;
    }
    return 1;
}

static const char *const PLANT_STATE[] = {"r[1]", "r[2]", "r[3]", "v[1]", "v[2]", "v[3]", "q[1]",
                                          "q[2]", "q[3]", "q[4]", "Omega[1]", "Omega[2]", "Omega[3]"};
static const char *const ROTOR_COMMANDS[] = {"omega_cmd[1]", "omega_cmd[2]", "omega_cmd[3]",
                                             "omega_cmd[4]", "omega_cmd[5]", "omega_cmd[6]"};
#define N_STATE (sizeof PLANT_STATE / sizeof *PLANT_STATE)
#define N_ROTORS 6

/* Saves, serializes, deserializes and restores the FMU state, frees both. */
static int round_trip_state(const Api *api, fmi2Component c, double time_s) {
    fmi2FMUstate saved = NULL, restored = NULL;
    size_t size = 0;
    CHECK(api->get_state(c, &saved));
    CHECK(api->state_size(c, saved, &size));
    REQUIRE(size > 0, "empty serialized state");
    fmi2Byte *bytes = malloc(size);
    REQUIRE(bytes, "out of memory");
    fmi2Status status = api->serialize(c, saved, bytes, size);
    if (status == fmi2OK) status = api->deserialize(c, bytes, size, &restored);
    free(bytes);
    CHECK(status);
    CHECK(api->set_state(c, restored));
    double last = -1.0;
    CHECK(api->get_real_status(c, fmi2LastSuccessfulTime, &last));
    REQUIRE(last == time_s, "restored time %.17g s, saved at %.17g s", last, time_s);
    CHECK(api->free_state(c, &saved));
    CHECK(api->free_state(c, &restored));
    REQUIRE(saved == NULL && restored == NULL, "fmi2FreeFMUstate left a handle");
    return 0;
}

/* One model: parameters, initialization, 1000 steps of 1 ms exchanging its signals. */
static int fly(const Api *api, const char *xml, const char *identifier) {
    char guid[128];
    REQUIRE(attribute(xml, "guid=\"", guid, sizeof guid), "%s: no GUID", identifier);
    fmi2CallbackFunctions functions = {logger, NULL, NULL, NULL, NULL};
    fmi2Component c = api->instantiate("c-harness", fmi2CoSimulation, guid, NULL, &functions, 0, 0);
    REQUIRE(c, "%s: fmi2Instantiate refused", identifier);

    int plant = strcmp(identifier, "HexaAirshipPlant") == 0;
    int controller = strcmp(identifier, "HexaAirshipController") == 0;
    fmi2ValueReference state_vrs[N_STATE], rotor_vrs[N_ROTORS], vr;
    REQUIRE(value_references(xml, PLANT_STATE, N_STATE, state_vrs), "%s: state variables", identifier);
    REQUIRE(value_references(xml, ROTOR_COMMANDS, N_ROTORS, rotor_vrs), "%s: rotor commands", identifier);

    /* Parameters: a warm day; the controller assumes the same. */
    const char *parameter = controller ? "T_nom" : "T_amb";
    vr = (fmi2ValueReference)value_reference(xml, parameter);
    const double warm_k = 303.15;
    CHECK(api->set_real(c, &vr, 1, &warm_k));
    CHECK(api->setup(c, 0, 0.0, 0.0, 0, 0.0));
    CHECK(api->enter(c));
    CHECK(api->exit(c));

    double state[N_STATE], rotors[N_ROTORS];
    const double h = 1e-3;
    double t = 0.0;
    /* A state left for fmi2FreeInstance to free. */
    fmi2FMUstate left = NULL;
    CHECK(api->get_state(c, &left));
    for (int i = 0; i < 1000; i++) {
        if (controller) {
            /* The plant at rest, level, 10 cm below the mission's start. */
            for (size_t k = 0; k < N_STATE; k++) state[k] = 0.0;
            state[2] = -0.1;
            state[9] = 1.0;
            CHECK(api->set_real(c, state_vrs, N_STATE, state));
            CHECK(api->get_real(c, rotor_vrs, N_ROTORS, rotors));
            for (int k = 0; k < N_ROTORS; k++) REQUIRE(rotors[k] >= 0.0, "rotor command %g", rotors[k]);
        } else {
            CHECK(api->get_real(c, state_vrs, N_STATE, state));
            if (plant) {
                /* Hover commands from the plant's own hover speed. */
                vr = (fmi2ValueReference)value_reference(xml, "omega_hover");
                double hover = 0.0;
                CHECK(api->get_real(c, &vr, 1, &hover));
                for (int k = 0; k < N_ROTORS; k++) rotors[k] = hover;
                CHECK(api->set_real(c, rotor_vrs, N_ROTORS, rotors));
            } else {
                CHECK(api->get_real(c, rotor_vrs, N_ROTORS, rotors));
            }
        }
        if (i == 500) {
            if (round_trip_state(api, c, t)) return 1;
        }
        CHECK(api->do_step(c, t, h, 1));
        t += h;
    }
    if (!plant) {
        fmi2String mission = NULL;
        vr = (fmi2ValueReference)value_reference(xml, "mission");
        CHECK(api->get_string(c, &vr, 1, &mission));
        REQUIRE(mission != NULL, "%s: no mission string", identifier);
    } else {
        /* Hovering for a second: still within a millimetre of the start. */
        CHECK(api->get_real(c, state_vrs, N_STATE, state));
        REQUIRE(state[2] > -1e-3 && state[2] < 1e-3, "plant drifted to z = %g m", state[2]);
    }
    CHECK(api->terminate(c));
    api->free_instance(c);
    return 0;
}

static void *symbol(void *library, const char *name) {
    void *p = dlsym(library, name);
    if (!p) fprintf(stderr, "missing %s\n", name);
    return p;
}

static int run(const char *dir) {
    char path[4096];
    snprintf(path, sizeof path, "%s/modelDescription.xml", dir);
    char *xml = read_file(path);
    if (!xml) {
        fprintf(stderr, "cannot read %s\n", path);
        return 1;
    }
    char identifier[128];
    if (!attribute(xml, "modelIdentifier=\"", identifier, sizeof identifier)) {
        free(xml);
        return 1;
    }
    snprintf(path, sizeof path, "%s/binaries/linux64/%s.so", dir, identifier);
    void *library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!library) {
        fprintf(stderr, "dlopen %s: %s\n", path, dlerror());
        free(xml);
        return 1;
    }
    Api api;
    *(void **)&api.instantiate = symbol(library, "fmi2Instantiate");
    *(void **)&api.free_instance = symbol(library, "fmi2FreeInstance");
    *(void **)&api.setup = symbol(library, "fmi2SetupExperiment");
    *(void **)&api.enter = symbol(library, "fmi2EnterInitializationMode");
    *(void **)&api.exit = symbol(library, "fmi2ExitInitializationMode");
    *(void **)&api.terminate = symbol(library, "fmi2Terminate");
    *(void **)&api.get_real = symbol(library, "fmi2GetReal");
    *(void **)&api.set_real = symbol(library, "fmi2SetReal");
    *(void **)&api.get_string = symbol(library, "fmi2GetString");
    *(void **)&api.do_step = symbol(library, "fmi2DoStep");
    *(void **)&api.get_state = symbol(library, "fmi2GetFMUstate");
    *(void **)&api.set_state = symbol(library, "fmi2SetFMUstate");
    *(void **)&api.free_state = symbol(library, "fmi2FreeFMUstate");
    *(void **)&api.state_size = symbol(library, "fmi2SerializedFMUstateSize");
    *(void **)&api.serialize = symbol(library, "fmi2SerializeFMUstate");
    *(void **)&api.deserialize = symbol(library, "fmi2DeSerializeFMUstate");
    *(void **)&api.get_real_status = symbol(library, "fmi2GetRealStatus");
    int result = 1;
    void **entries = (void **)&api;
    int complete = 1;
    for (size_t i = 0; i < sizeof api / sizeof(void *); i++) complete &= entries[i] != NULL;
    if (complete) result = fly(&api, xml, identifier);
    printf("%s: %s\n", identifier, result == 0 ? "ok" : "FAILED");
    dlclose(library);
    free(xml);
    return result;
}

int main(int argc, char **argv) {
    if (argc < 2) {
        fprintf(stderr, "usage: %s FMU_DIR...\n", argv[0]);
        return 2;
    }
    int failed = 0;
    for (int i = 1; i < argc; i++) failed += run(argv[i]);
    printf("%d passed, %d failed\n", argc - 1 - failed, failed);
    return failed == 0 && failures == 0 ? 0 : 1;
}
