/*
 * A small FMI master in C, built for every platform the FMUs ship (Linux
 * x86-64, Windows x86-64, Linux aarch64) and run there natively, under wine
 * or under qemu by tests/importers/test_platforms.py. It knows FMI, not the
 * airship: the test reads each modelDescription.xml and passes value
 * references, tokens and start values as `key=value` arguments.
 *
 * The platform folder and the binary's suffix are the ones a master on this
 * platform looks for (chosen at compile time below), so a run also checks the
 * archive's layout.
 *
 *   master VERSION SCENARIO key=value...
 *
 *   VERSION   fmi2 | fmi3
 *   SCENARIO  alone     one co-simulation FMU stepped to the stop time
 *             pair      plant and controller, co-simulation, exchanging every step
 *             me        the plant's model exchange (RK4 in this master) and the
 *                       controller (co-simulation), exchanging every step
 *             ensemble  the FMI 3.0 ensemble: N vehicles, one row of every array
 *             bad-input wrong calls, each answered by its error status
 *
 * Rows are printed as "row T V1 V2 ..." with %.17g (exact round trip); the
 * last line is the plain "N passed, N failed" of the checks made. The
 * process exits 0 only if every check passed. After the run every instance
 * is freed and the library unloaded before the process exits, as FMPy does.
 */
#include <math.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#if defined(_WIN32)
#define WIN32_LEAN_AND_MEAN
#include <windows.h>
#define FMI2_PLATFORM "win64"
#define FMI3_PLATFORM "x86_64-windows"
#define SUFFIX ".dll"
typedef HMODULE Library;
static Library library_open(const char *path) { return LoadLibraryA(path); }
static void *library_symbol(Library library, const char *name) {
    return (void *)(uintptr_t)GetProcAddress(library, name);
}
static int library_close(Library library) { return FreeLibrary(library) ? 0 : 1; }
#else
#include <dlfcn.h>
#if defined(__aarch64__)
#define FMI2_PLATFORM NULL /* FMI 2.0 names no aarch64 platform */
#define FMI3_PLATFORM "aarch64-linux"
#elif defined(__x86_64__)
#define FMI2_PLATFORM "linux64"
#define FMI3_PLATFORM "x86_64-linux"
#else
#error "no FMI platform folder for this architecture"
#endif
#define SUFFIX ".so"
typedef void *Library;
static Library library_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *library_symbol(Library library, const char *name) { return dlsym(library, name); }
static int library_close(Library library) { return dlclose(library); }
#endif

enum { FMI_OK = 0, FMI_WARNING = 1, FMI_DISCARD = 2, FMI_ERROR = 3, FMI_FATAL = 4 };
#define MAX_VALUES 4096

/* ---------------------------------------------------------------- checks */

static int passed = 0, failed = 0;

/* Records one check; prints it when it fails. Returns the condition. */
static bool check(bool condition, const char *format, ...) {
    if (condition) {
        passed++;
        return true;
    }
    failed++;
    va_list args;
    va_start(args, format);
    fprintf(stderr, "FAILED: ");
    vfprintf(stderr, format, args);
    fputc('\n', stderr);
    va_end(args);
    return false;
}

/* Records that a call returned `wanted` (the call is evaluated once, by the caller). */
static bool expect(int status, int wanted, const char *what) {
    return check(status == wanted, "%s: status %d, expected %d", what, status, wanted);
}
#define EXPECT expect

/* ------------------------------------------------------------- arguments */

static int n_arguments;
static char **arguments;

/* The value of `key=...` among the arguments, or NULL. */
static const char *argument(const char *key) {
    size_t n = strlen(key);
    for (int i = 0; i < n_arguments; i++)
        if (strncmp(arguments[i], key, n) == 0 && arguments[i][n] == '=') return arguments[i] + n + 1;
    return NULL;
}

static const char *required(const char *key) {
    const char *value = argument(key);
    if (!value) {
        fprintf(stderr, "missing argument %s=\n", key);
        exit(2);
    }
    return value;
}

static double number(const char *key) { return strtod(required(key), NULL); }

/* A comma-separated list of value references; returns the count. */
static size_t references(const char *key, uint32_t *out) {
    const char *text = argument(key);
    size_t n = 0;
    while (text && *text && n < MAX_VALUES) {
        char *end;
        out[n++] = (uint32_t)strtoul(text, &end, 10);
        text = *end == ',' ? end + 1 : end;
        if (end == text && *end) break;
    }
    return n;
}

/* A comma-separated list of `vr:value` pairs; returns the count. */
static size_t assignments(const char *key, uint32_t *vrs, double *values) {
    const char *text = argument(key);
    size_t n = 0;
    while (text && *text && n < MAX_VALUES) {
        char *end;
        vrs[n] = (uint32_t)strtoul(text, &end, 10);
        if (*end != ':') break;
        values[n++] = strtod(end + 1, &end);
        text = *end == ',' ? end + 1 : end;
    }
    return n;
}

/* ---------------------------------------------------------------- logger */

static void log_text(const char *instance, int status, const char *category, const char *text) {
    if (status != FMI_OK) fprintf(stderr, "  [%s] %s (%d): %s\n", instance ? instance : "?", category, status, text);
}

static void fmi2_logger(void *env, const char *instance, int status, const char *category, const char *message, ...) {
    (void)env;
    char text[4096];
    va_list args;
    va_start(args, message);
    vsnprintf(text, sizeof text, message, args);
    va_end(args);
    log_text(instance, status, category, text);
}

static void fmi3_logger(void *env, int status, const char *category, const char *message) {
    log_text((const char *)env, status, category, message);
}

/* -------------------------------------------------------------- the unit */

/* One FMU instance behind one interface, whichever the FMI version. Each
 * operation returns the FMI status. */
typedef struct Unit Unit;
struct Unit {
    const char *name;
    Library library;
    void *instance;
    bool model_exchange;
    size_t n_states;
    int (*set)(Unit *, const uint32_t *, size_t, const double *);
    int (*get)(Unit *, const uint32_t *, size_t, double *);
    int (*step)(Unit *, double t_s, double h_s);
    int (*set_time)(Unit *, double t_s);
    int (*set_states)(Unit *, const double *);
    int (*get_states)(Unit *, double *);
    int (*derivatives)(Unit *, double *);
    int (*completed_step)(Unit *);
    int (*save)(Unit *, char **bytes, size_t *size);
    int (*restore)(Unit *, const char *bytes, size_t size);
    void (*free_instance)(Unit *);
    void *api[64];
};

/* The binary of the extracted FMU in `dir` for this platform. */
static Library load(const char *dir, const char *identifier, const char *platform) {
    char path[4096];
    if (!check(platform != NULL, "FMI 2.0 has no platform folder here")) return NULL;
    snprintf(path, sizeof path, "%s/binaries/%s/%s%s", dir, platform, identifier, SUFFIX);
    Library library = library_open(path);
    check(library != NULL, "cannot load %s", path);
    return library;
}

/* Looks up `names` (NULL-terminated) into unit->api; false if one is missing. */
static bool bind_api(Unit *unit, const char *const *names) {
    bool complete = true;
    for (size_t i = 0; names[i]; i++) {
        unit->api[i] = library_symbol(unit->library, names[i]);
        complete &= check(unit->api[i] != NULL, "%s does not export %s", unit->name, names[i]);
    }
    return complete;
}

/* ----------------------------------------------------------------- FMI 2.0 */

typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *(*allocate)(size_t, size_t);
    void (*free)(void *);
    void (*step_finished)(void *, int);
    void *environment;
} Fmi2Callbacks;

typedef struct {
    int new_discrete_states_needed, terminate, nominals_changed, values_changed, next_event_time_defined;
    double next_event_time;
} Fmi2EventInfo;

enum {
    F2_INSTANTIATE, F2_FREE, F2_SETUP, F2_ENTER_INIT, F2_EXIT_INIT, F2_TERMINATE, F2_GET_REAL, F2_SET_REAL,
    F2_DO_STEP, F2_GET_STATE, F2_SET_STATE, F2_FREE_STATE, F2_STATE_SIZE, F2_SERIALIZE, F2_DESERIALIZE,
    F2_NEW_DISCRETE, F2_ENTER_CT, F2_SET_TIME, F2_SET_X, F2_GET_DX, F2_GET_X, F2_COMPLETED, F2_COUNT
};
static const char *const FMI2_NAMES[] = {
    "fmi2Instantiate", "fmi2FreeInstance", "fmi2SetupExperiment", "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2GetReal", "fmi2SetReal", "fmi2DoStep",
    "fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate", "fmi2NewDiscreteStates", "fmi2EnterContinuousTimeMode",
    "fmi2SetTime", "fmi2SetContinuousStates", "fmi2GetDerivatives", "fmi2GetContinuousStates",
    "fmi2CompletedIntegratorStep", NULL};

typedef void *(*F2Instantiate)(const char *, int, const char *, const char *, const Fmi2Callbacks *, int, int);
typedef void (*F2Free)(void *);
typedef int (*F2Setup)(void *, int, double, double, int, double);
typedef int (*F2Call)(void *);
typedef int (*F2Values)(void *, const uint32_t *, size_t, double *);
typedef int (*F2ConstValues)(void *, const uint32_t *, size_t, const double *);
typedef int (*F2DoStep)(void *, double, double, int);
typedef int (*F2State)(void *, void **);
typedef int (*F2SetState)(void *, void *);
typedef int (*F2StateSize)(void *, void *, size_t *);
typedef int (*F2Serialize)(void *, void *, char *, size_t);
typedef int (*F2Deserialize)(void *, const char *, size_t, void **);
typedef int (*F2NewDiscrete)(void *, Fmi2EventInfo *);
typedef int (*F2Real)(void *, double);
typedef int (*F2Vector)(void *, double *, size_t);
typedef int (*F2ConstVector)(void *, const double *, size_t);
typedef int (*F2Completed)(void *, int, int *, int *);

#define F2(unit, index, type) ((type)(unit)->api[index])

static const Fmi2Callbacks FMI2_CALLBACKS = {fmi2_logger, calloc, free, NULL, NULL};

static int f2_set(Unit *u, const uint32_t *vr, size_t n, const double *v) {
    return F2(u, F2_SET_REAL, F2ConstValues)(u->instance, vr, n, v);
}
static int f2_get(Unit *u, const uint32_t *vr, size_t n, double *v) {
    return F2(u, F2_GET_REAL, F2Values)(u->instance, vr, n, v);
}
static int f2_step(Unit *u, double t, double h) { return F2(u, F2_DO_STEP, F2DoStep)(u->instance, t, h, 1); }
static int f2_set_time(Unit *u, double t) { return F2(u, F2_SET_TIME, F2Real)(u->instance, t); }
static int f2_set_states(Unit *u, const double *x) {
    return F2(u, F2_SET_X, F2ConstVector)(u->instance, x, u->n_states);
}
static int f2_get_states(Unit *u, double *x) { return F2(u, F2_GET_X, F2Vector)(u->instance, x, u->n_states); }
static int f2_derivatives(Unit *u, double *dx) { return F2(u, F2_GET_DX, F2Vector)(u->instance, dx, u->n_states); }
static int f2_completed(Unit *u) {
    int enter_event = 0, terminate = 0;
    int status = F2(u, F2_COMPLETED, F2Completed)(u->instance, 1, &enter_event, &terminate);
    check(!enter_event && !terminate, "%s asks for an event after a step", u->name);
    return status;
}
static int f2_save(Unit *u, char **bytes, size_t *size) {
    void *state = NULL;
    int status = F2(u, F2_GET_STATE, F2State)(u->instance, &state);
    if (status == FMI_OK) status = F2(u, F2_STATE_SIZE, F2StateSize)(u->instance, state, size);
    if (status == FMI_OK && (*bytes = malloc(*size)) == NULL) status = FMI_FATAL;
    if (status == FMI_OK) status = F2(u, F2_SERIALIZE, F2Serialize)(u->instance, state, *bytes, *size);
    if (state) F2(u, F2_FREE_STATE, F2State)(u->instance, &state);
    return status;
}
static int f2_restore(Unit *u, const char *bytes, size_t size) {
    void *state = NULL;
    int status = F2(u, F2_DESERIALIZE, F2Deserialize)(u->instance, bytes, size, &state);
    if (status == FMI_OK) status = F2(u, F2_SET_STATE, F2SetState)(u->instance, state);
    if (state) F2(u, F2_FREE_STATE, F2State)(u->instance, &state);
    return status;
}
static void f2_free(Unit *u) {
    F2(u, F2_TERMINATE, F2Call)(u->instance);
    F2(u, F2_FREE, F2Free)(u->instance);
}

static bool f2_initialize(Unit *u, double stop);

/* Instantiates, sets the parameters and initializes; for model exchange also
 * leaves the event mode of the initialization for continuous time. */
static bool f2_start(Unit *u, const char *token, const uint32_t *vrs, const double *values, size_t n, double stop) {
    u->instance = F2(u, F2_INSTANTIATE, F2Instantiate)(u->name, u->model_exchange ? 0 : 1, token, "", &FMI2_CALLBACKS,
                                                       0, 0);
    if (!check(u->instance != NULL, "%s: fmi2Instantiate refused", u->name)) return false;
    u->set = f2_set, u->get = f2_get, u->step = f2_step, u->set_time = f2_set_time;
    u->set_states = f2_set_states, u->get_states = f2_get_states, u->derivatives = f2_derivatives;
    u->completed_step = f2_completed, u->save = f2_save, u->restore = f2_restore, u->free_instance = f2_free;
    bool ok = EXPECT(n ? u->set(u, vrs, n, values) : FMI_OK, FMI_OK, "fmi2SetReal (parameters)");
    return ok && f2_initialize(u, stop);
}

static bool f2_initialize(Unit *u, double stop) {
    bool ok = EXPECT(F2(u, F2_SETUP, F2Setup)(u->instance, 0, 0.0, 0.0, 1, stop), FMI_OK, "fmi2SetupExperiment");
    ok &= EXPECT(F2(u, F2_ENTER_INIT, F2Call)(u->instance), FMI_OK, "fmi2EnterInitializationMode");
    ok &= EXPECT(F2(u, F2_EXIT_INIT, F2Call)(u->instance), FMI_OK, "fmi2ExitInitializationMode");
    if (u->model_exchange && ok) {
        Fmi2EventInfo info = {1, 0, 0, 0, 0, 0.0};
        for (int i = 0; i < 100 && info.new_discrete_states_needed; i++)
            ok &= EXPECT(F2(u, F2_NEW_DISCRETE, F2NewDiscrete)(u->instance, &info), FMI_OK, "fmi2NewDiscreteStates");
        ok &= check(!info.terminate && !info.next_event_time_defined, "%s: unexpected event", u->name);
        ok &= EXPECT(F2(u, F2_ENTER_CT, F2Call)(u->instance), FMI_OK, "fmi2EnterContinuousTimeMode");
    }
    return ok;
}

/* ----------------------------------------------------------------- FMI 3.0 */

enum {
    F3_INSTANTIATE_CS, F3_INSTANTIATE_ME, F3_FREE, F3_ENTER_INIT, F3_EXIT_INIT, F3_TERMINATE, F3_GET_F64,
    F3_SET_F64, F3_SET_U64, F3_GET_BOOL, F3_DO_STEP, F3_ENTER_CONFIG, F3_EXIT_CONFIG, F3_GET_STATE, F3_SET_STATE,
    F3_FREE_STATE, F3_STATE_SIZE, F3_SERIALIZE, F3_DESERIALIZE, F3_UPDATE_DISCRETE, F3_ENTER_CT, F3_SET_TIME,
    F3_SET_X, F3_GET_DX, F3_GET_X, F3_COMPLETED, F3_COUNT
};
static const char *const FMI3_NAMES[] = {
    "fmi3InstantiateCoSimulation", "fmi3InstantiateModelExchange", "fmi3FreeInstance",
    "fmi3EnterInitializationMode", "fmi3ExitInitializationMode", "fmi3Terminate", "fmi3GetFloat64",
    "fmi3SetFloat64", "fmi3SetUInt64", "fmi3GetBoolean", "fmi3DoStep", "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode", "fmi3GetFMUState", "fmi3SetFMUState", "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize", "fmi3SerializeFMUState", "fmi3DeserializeFMUState", "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode", "fmi3SetTime", "fmi3SetContinuousStates", "fmi3GetContinuousStateDerivatives",
    "fmi3GetContinuousStates", "fmi3CompletedIntegratorStep", NULL};

typedef void (*F3Logger)(void *, int, const char *, const char *);
typedef void *(*F3InstantiateCs)(const char *, const char *, const char *, bool, bool, bool, bool, const uint32_t *,
                                 size_t, void *, F3Logger, void *);
typedef void *(*F3InstantiateMe)(const char *, const char *, const char *, bool, bool, void *, F3Logger);
typedef void (*F3Free)(void *);
typedef int (*F3EnterInit)(void *, bool, double, double, bool, double);
typedef int (*F3Call)(void *);
typedef int (*F3Values)(void *, const uint32_t *, size_t, double *, size_t);
typedef int (*F3ConstValues)(void *, const uint32_t *, size_t, const double *, size_t);
typedef int (*F3SetU64)(void *, const uint32_t *, size_t, const uint64_t *, size_t);
typedef int (*F3GetBool)(void *, const uint32_t *, size_t, bool *, size_t);
typedef int (*F3DoStep)(void *, double, double, bool, bool *, bool *, bool *, double *);
typedef int (*F3State)(void *, void **);
typedef int (*F3SetState)(void *, void *);
typedef int (*F3StateSize)(void *, void *, size_t *);
typedef int (*F3Serialize)(void *, void *, char *, size_t);
typedef int (*F3Deserialize)(void *, const char *, size_t, void **);
typedef int (*F3UpdateDiscrete)(void *, bool *, bool *, bool *, bool *, bool *, double *);
typedef int (*F3Real)(void *, double);
typedef int (*F3Vector)(void *, double *, size_t);
typedef int (*F3ConstVector)(void *, const double *, size_t);
typedef int (*F3Completed)(void *, bool, bool *, bool *);

#define F3(unit, index, type) ((type)(unit)->api[index])

/* FMI 3.0's loggingOn: with it off an FMU logs nothing at all, errors included. */
static bool fmi3_logging_on = false;

static int f3_set(Unit *u, const uint32_t *vr, size_t n, const double *v) {
    return F3(u, F3_SET_F64, F3ConstValues)(u->instance, vr, n, v, n);
}
static int f3_get(Unit *u, const uint32_t *vr, size_t n, double *v) {
    return F3(u, F3_GET_F64, F3Values)(u->instance, vr, n, v, n);
}
static int f3_step(Unit *u, double t, double h) {
    bool event = false, terminate = false, early = false;
    double last = NAN;
    int status = F3(u, F3_DO_STEP, F3DoStep)(u->instance, t, h, true, &event, &terminate, &early, &last);
    if (status <= FMI_WARNING)
        check(!event && !terminate && !early && last == t + h, "%s: fmi3DoStep's flags (last %.17g s)", u->name, last);
    return status;
}
static int f3_set_time(Unit *u, double t) { return F3(u, F3_SET_TIME, F3Real)(u->instance, t); }
static int f3_set_states(Unit *u, const double *x) {
    return F3(u, F3_SET_X, F3ConstVector)(u->instance, x, u->n_states);
}
static int f3_get_states(Unit *u, double *x) { return F3(u, F3_GET_X, F3Vector)(u->instance, x, u->n_states); }
static int f3_derivatives(Unit *u, double *dx) { return F3(u, F3_GET_DX, F3Vector)(u->instance, dx, u->n_states); }
static int f3_completed(Unit *u) {
    bool enter_event = false, terminate = false;
    int status = F3(u, F3_COMPLETED, F3Completed)(u->instance, true, &enter_event, &terminate);
    check(!enter_event && !terminate, "%s asks for an event after a step", u->name);
    return status;
}
static int f3_save(Unit *u, char **bytes, size_t *size) {
    void *state = NULL;
    int status = F3(u, F3_GET_STATE, F3State)(u->instance, &state);
    if (status == FMI_OK) status = F3(u, F3_STATE_SIZE, F3StateSize)(u->instance, state, size);
    if (status == FMI_OK && (*bytes = malloc(*size)) == NULL) status = FMI_FATAL;
    if (status == FMI_OK) status = F3(u, F3_SERIALIZE, F3Serialize)(u->instance, state, *bytes, *size);
    if (state) F3(u, F3_FREE_STATE, F3State)(u->instance, &state);
    return status;
}
static int f3_restore(Unit *u, const char *bytes, size_t size) {
    void *state = NULL;
    int status = F3(u, F3_DESERIALIZE, F3Deserialize)(u->instance, bytes, size, &state);
    if (status == FMI_OK) status = F3(u, F3_SET_STATE, F3SetState)(u->instance, state);
    if (state) F3(u, F3_FREE_STATE, F3State)(u->instance, &state);
    return status;
}
static void f3_free(Unit *u) {
    F3(u, F3_TERMINATE, F3Call)(u->instance);
    F3(u, F3_FREE, F3Free)(u->instance);
}

static void f3_instantiate(Unit *u, const char *token) {
    if (u->model_exchange)
        u->instance = F3(u, F3_INSTANTIATE_ME, F3InstantiateMe)(u->name, token, NULL, false, fmi3_logging_on,
                                                                (void *)u->name, fmi3_logger);
    else
        u->instance = F3(u, F3_INSTANTIATE_CS, F3InstantiateCs)(u->name, token, NULL, false, fmi3_logging_on, false,
                                                                false, NULL, 0, (void *)u->name, fmi3_logger, NULL);
    u->set = f3_set, u->get = f3_get, u->step = f3_step, u->set_time = f3_set_time;
    u->set_states = f3_set_states, u->get_states = f3_get_states, u->derivatives = f3_derivatives;
    u->completed_step = f3_completed, u->save = f3_save, u->restore = f3_restore, u->free_instance = f3_free;
}

static bool f3_initialize(Unit *u, double stop) {
    bool ok = EXPECT(F3(u, F3_ENTER_INIT, F3EnterInit)(u->instance, false, 0.0, 0.0, true, stop), FMI_OK,
                     "fmi3EnterInitializationMode");
    ok &= EXPECT(F3(u, F3_EXIT_INIT, F3Call)(u->instance), FMI_OK, "fmi3ExitInitializationMode");
    if (u->model_exchange && ok) {
        bool update = true, terminate = false, nominals = false, values = false, defined = false;
        double next = 0.0;
        for (int i = 0; i < 100 && update; i++)
            ok &= EXPECT(F3(u, F3_UPDATE_DISCRETE, F3UpdateDiscrete)(u->instance, &update, &terminate, &nominals,
                                                                    &values, &defined, &next),
                         FMI_OK, "fmi3UpdateDiscreteStates");
        ok &= check(!terminate && !defined, "%s: unexpected event", u->name);
        ok &= EXPECT(F3(u, F3_ENTER_CT, F3Call)(u->instance), FMI_OK, "fmi3EnterContinuousTimeMode");
    }
    return ok;
}

static bool f3_start(Unit *u, const char *token, const uint32_t *vrs, const double *values, size_t n, double stop) {
    f3_instantiate(u, token);
    if (!check(u->instance != NULL, "%s: fmi3Instantiate refused", u->name)) return false;
    bool ok = EXPECT(n ? u->set(u, vrs, n, values) : FMI_OK, FMI_OK, "fmi3SetFloat64 (parameters)");
    return ok && f3_initialize(u, stop);
}

/* ------------------------------------------------------- opening a unit */

static int version = 2;

/* The FMU `prefix.dir` (extracted), model `prefix.id`, token `prefix.token`,
 * parameters `prefix.set` (vr:value,...), states `prefix.states` (ME). */
static bool open_unit(Unit *u, const char *prefix, bool model_exchange, double stop) {
    char key[64];
    memset(u, 0, sizeof *u);
    u->model_exchange = model_exchange;
    snprintf(key, sizeof key, "%s.id", prefix);
    u->name = required(key);
    snprintf(key, sizeof key, "%s.dir", prefix);
    u->library = load(required(key), u->name, version == 2 ? FMI2_PLATFORM : FMI3_PLATFORM);
    if (!u->library || !bind_api(u, version == 2 ? FMI2_NAMES : FMI3_NAMES)) return false;
    snprintf(key, sizeof key, "%s.states", prefix);
    u->n_states = argument(key) ? (size_t)atoi(argument(key)) : 0;
    static uint32_t vrs[MAX_VALUES];
    static double values[MAX_VALUES];
    snprintf(key, sizeof key, "%s.set", prefix);
    size_t n = assignments(key, vrs, values);
    snprintf(key, sizeof key, "%s.token", prefix);
    const char *token = required(key);
    return version == 2 ? f2_start(u, token, vrs, values, n, stop) : f3_start(u, token, vrs, values, n, stop);
}

static void close_unit(Unit *u) {
    if (u->instance) u->free_instance(u);
    u->instance = NULL;
    if (u->library) check(library_close(u->library) == 0, "%s: the library did not unload", u->name);
    u->library = NULL;
}

/* ------------------------------------------------------------- recording */

/* "row T V..." of the values `vrs` of `u` at time t_s. */
static bool record(Unit *u, double t_s, const uint32_t *vrs, size_t n) {
    static double values[MAX_VALUES];
    if (!EXPECT(u->get(u, vrs, n, values), FMI_OK, "reading the recorded values")) return false;
    printf("row %.17g", t_s);
    for (size_t i = 0; i < n; i++) printf(" %.17g", values[i]);
    printf("\n");
    return true;
}

/* The communication grid: point k of `rate` points a second (k / rate, the
 * double nearest to the exact instant, as a master with an integer clock has). */
static double grid_s(long k, long rate) { return (double)k / (double)rate; }

/* ------------------------------------------------------------- scenarios */

/* One co-simulation FMU to the stop time; halfway its state is saved, and at
 * the end restored and flown again: the replayed end must be the same bits. */
static void alone(void) {
    double stop = number("stop");
    long rate = (long)number("rate"), every = (long)number("every"), steps = (long)llround(stop * (double)rate);
    static uint32_t out[MAX_VALUES];
    size_t n_out = references("record", out);
    Unit u;
    if (!open_unit(&u, "fmu", false, stop)) return;
    char *saved = NULL;
    size_t saved_size = 0;
    long saved_at = steps / 2;
    static double end[MAX_VALUES], replayed[MAX_VALUES];
    for (long k = 0; k <= steps; k++) {
        if (k % every == 0 && !record(&u, grid_s(k, rate), out, n_out)) break;
        if (k == saved_at && !EXPECT(u.save(&u, &saved, &saved_size), FMI_OK, "saving the FMU state")) break;
        if (k == steps) break;
        int status = u.step(&u, grid_s(k, rate), grid_s(k + 1, rate) - grid_s(k, rate));
        if (!EXPECT(status, FMI_OK, "a step of the mission")) break;
    }
    if (saved && EXPECT(u.get(&u, out, n_out, end), FMI_OK, "the end")) {
        bool ok = EXPECT(u.restore(&u, saved, saved_size), FMI_OK, "restoring the saved state");
        for (long k = saved_at; ok && k < steps; k++)
            ok = EXPECT(u.step(&u, grid_s(k, rate), grid_s(k + 1, rate) - grid_s(k, rate)), FMI_OK, "a replayed step");
        if (ok && EXPECT(u.get(&u, out, n_out, replayed), FMI_OK, "the replayed end"))
            check(memcmp(end, replayed, n_out * sizeof *end) == 0, "the replay from the saved state differs");
    }
    free(saved);
    close_unit(&u);
}

/* The plant (co-simulation or model exchange) and the controller, outputs to
 * inputs in sequence (the plant's first) at every point of the grid. */
static void pair(bool model_exchange) {
    double stop = number("stop");
    long rate = (long)number("rate"), every = (long)number("every"), steps = (long)llround(stop * (double)rate);
    static uint32_t plant_out[MAX_VALUES], controller_in[MAX_VALUES], controller_out[MAX_VALUES],
        plant_in[MAX_VALUES], out[MAX_VALUES];
    static double values[MAX_VALUES];
    size_t n_sense = references("plant.out", plant_out), n_command = references("controller.out", controller_out);
    size_t n_out = references("record", out);
    if (!check(n_sense == references("controller.in", controller_in) &&
                   n_command == references("plant.in", plant_in),
               "connections of unequal length"))
        return;
    Unit plant, controller;
    memset(&controller, 0, sizeof controller); /* closed below even if the plant did not open */
    bool ok = open_unit(&plant, "plant", model_exchange, stop) && open_unit(&controller, "controller", false, stop);
    size_t nx = plant.n_states;
    double x[64], k1[64], k2[64], k3[64], k4[64], stage[64];
    ok = ok && check(!model_exchange || (nx > 0 && nx <= 64), "number of states %zu", nx);
    if (ok && model_exchange) ok = EXPECT(plant.get_states(&plant, x), FMI_OK, "the initial states");
    for (long k = 0; ok && k <= steps; k++) {
        double t = grid_s(k, rate), h = grid_s(k + 1, rate) - t;
        ok = EXPECT(plant.get(&plant, plant_out, n_sense, values), FMI_OK, "the plant's outputs") &&
             EXPECT(controller.set(&controller, controller_in, n_sense, values), FMI_OK, "the controller's inputs") &&
             EXPECT(controller.get(&controller, controller_out, n_command, values), FMI_OK, "the commands") &&
             EXPECT(plant.set(&plant, plant_in, n_command, values), FMI_OK, "the plant's inputs");
        if (ok && k % every == 0) ok = record(&plant, t, out, n_out);
        if (!ok || k == steps) break;
        ok = EXPECT(controller.step(&controller, t, h), FMI_OK, "a controller step");
        if (ok && !model_exchange) ok = EXPECT(plant.step(&plant, t, h), FMI_OK, "a plant step");
        if (ok && model_exchange) {
            /* The classical RK4 step of the states over [t, t + h], commands held. */
            double *slopes[4] = {k1, k2, k3, k4};
            const double offset[4] = {0.0, 0.5, 0.5, 1.0};
            for (int s = 0; ok && s < 4; s++) {
                for (size_t i = 0; i < nx; i++) stage[i] = s == 0 ? x[i] : x[i] + offset[s] * h * slopes[s - 1][i];
                ok = EXPECT(plant.set_time(&plant, t + offset[s] * h), FMI_OK, "fmiSetTime") &&
                     EXPECT(plant.set_states(&plant, stage), FMI_OK, "setting the states") &&
                     EXPECT(plant.derivatives(&plant, slopes[s]), FMI_OK, "the derivatives");
            }
            for (size_t i = 0; i < nx; i++) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            ok = ok && EXPECT(plant.set_time(&plant, grid_s(k + 1, rate)), FMI_OK, "fmiSetTime") &&
                 EXPECT(plant.set_states(&plant, x), FMI_OK, "setting the states") &&
                 EXPECT(plant.completed_step(&plant), FMI_OK, "the completed step");
        }
    }
    close_unit(&controller);
    close_unit(&plant);
}

/* The FMI 3.0 ensemble: `n` vehicles (structural parameter `n.vr`), the
 * ambient arrays `T.vr` and `p.vr` filled from the ranges `T.low`..`T.high`
 * and `p.high`..`p.low` (a grid over the vehicles), every array of `record`
 * read whole (`record.width` values a vehicle in all). */
static void ensemble(void) {
    double stop = number("stop");
    long rate = (long)number("rate"), every = (long)number("every"), steps = (long)llround(stop * (double)rate);
    uint64_t n = (uint64_t)number("n");
    uint32_t n_vr = (uint32_t)number("n.vr"), t_vr = (uint32_t)number("T.vr"), p_vr = (uint32_t)number("p.vr");
    uint32_t diverged_vr = (uint32_t)number("diverged.vr");
    static uint32_t out[MAX_VALUES];
    size_t n_out = references("record", out), per_vehicle = (size_t)number("record.width");
    Unit u;
    memset(&u, 0, sizeof u);
    u.name = required("fmu.id");
    u.library = load(required("fmu.dir"), u.name, FMI3_PLATFORM);
    if (!u.library || !bind_api(&u, FMI3_NAMES)) return;
    f3_instantiate(&u, required("fmu.token"));
    if (!check(u.instance != NULL, "fmi3InstantiateCoSimulation refused")) return;
    if (!check(per_vehicle * n <= MAX_VALUES, "%zu values a row: more than %d", per_vehicle * n, MAX_VALUES)) return;
    static double temperature_k[MAX_VALUES], pressure_pa[MAX_VALUES], values[MAX_VALUES];
    double t_low = number("T.low"), t_high = number("T.high"), p_low = number("p.low"), p_high = number("p.high");
    for (uint64_t i = 0; i < n; i++) {
        double s = n > 1 ? (double)i / (double)(n - 1) : 0.5;
        temperature_k[i] = t_low + s * (t_high - t_low);
        pressure_pa[i] = p_high - s * (p_high - p_low);
    }
    bool ok = EXPECT(F3(&u, F3_ENTER_CONFIG, F3Call)(u.instance), FMI_OK, "fmi3EnterConfigurationMode") &&
              EXPECT(F3(&u, F3_SET_U64, F3SetU64)(u.instance, &n_vr, 1, &n, 1), FMI_OK, "setting N") &&
              EXPECT(F3(&u, F3_EXIT_CONFIG, F3Call)(u.instance), FMI_OK, "fmi3ExitConfigurationMode") &&
              EXPECT(F3(&u, F3_SET_F64, F3ConstValues)(u.instance, &t_vr, 1, temperature_k, n), FMI_OK, "T_amb[N]") &&
              EXPECT(F3(&u, F3_SET_F64, F3ConstValues)(u.instance, &p_vr, 1, pressure_pa, n), FMI_OK, "p_amb[N]") &&
              f3_initialize(&u, stop);
    size_t width = per_vehicle * n; /* every value of the recorded arrays */
    for (long k = 0; ok && k <= steps; k++) {
        if (k % every == 0) {
            ok = EXPECT(F3(&u, F3_GET_F64, F3Values)(u.instance, out, n_out, values, width), FMI_OK, "the arrays");
            printf("row %.17g", grid_s(k, rate));
            for (size_t i = 0; ok && i < width; i++) printf(" %.17g", values[i]);
            printf("\n");
        }
        if (!ok || k == steps) break;
        ok = EXPECT(u.step(&u, grid_s(k, rate), grid_s(k + 1, rate) - grid_s(k, rate)), FMI_OK, "an ensemble step");
    }
    static bool diverged[MAX_VALUES];
    if (ok && EXPECT(F3(&u, F3_GET_BOOL, F3GetBool)(u.instance, &diverged_vr, 1, diverged, n), FMI_OK, "diverged[N]"))
        for (uint64_t i = 0; i < n; i++) check(!diverged[i], "vehicle %llu diverged", (unsigned long long)i + 1);
    close_unit(&u);
}

/* Calls a master must not make, each on a fresh instance of a co-simulation
 * FMU: every one answered by its error status (or NULL), none a crash. The
 * instance is then freed as it is (an instance in error is not terminated). */
static void bad_input(void) {
    const char *dir = required("fmu.dir"), *token = required("fmu.token");
    uint32_t ambient = (uint32_t)number("ambient.vr"), position = (uint32_t)number("position.vr");
    const double nan = NAN, too_hot = 1e6;
    double value = 0.0;
    Unit u;
    memset(&u, 0, sizeof u);
    u.name = required("fmu.id");
    u.library = load(dir, u.name, version == 2 ? FMI2_PLATFORM : FMI3_PLATFORM);
    if (!u.library || !bind_api(&u, version == 2 ? FMI2_NAMES : FMI3_NAMES)) return;
    const uint32_t unknown = 999999;
    fmi3_logging_on = true; /* the refusals' messages are part of what is checked */
    for (int kind = 0; kind < 7; kind++) {
        const char *given = kind == 0 ? "{00000000-0000-0000-0000-000000000000}" : token;
        if (version == 2) {
            u.instance = F2(&u, F2_INSTANTIATE, F2Instantiate)(u.name, 1, given, "", &FMI2_CALLBACKS, 0, 0);
            u.set = f2_set, u.get = f2_get, u.step = f2_step;
        } else {
            f3_instantiate(&u, given);
        }
        if (kind == 0) {
            check(u.instance == NULL, "a wrong token was accepted");
            continue;
        }
        if (!check(u.instance != NULL, "instantiation refused")) break;
        /* Kinds 3, 5 and 6 are calls an initialized instance must refuse. */
        bool initialized = kind == 3 || kind == 5 || kind == 6;
        if (initialized && !(version == 2 ? f2_initialize(&u, 1.0) : f3_initialize(&u, 1.0))) break;
        switch (kind) {
        case 1: EXPECT(u.set(&u, &ambient, 1, &nan), FMI_ERROR, "a NaN ambient"); break;
        case 2: EXPECT(u.set(&u, &ambient, 1, &too_hot), FMI_ERROR, "an ambient out of its range"); break;
        case 3: EXPECT(u.get(&u, &unknown, 1, &value), FMI_ERROR, "an unknown value reference"); break;
        case 4: EXPECT(u.step(&u, 0.0, 0.01), FMI_ERROR, "a step before initialization"); break;
        case 5: EXPECT(u.get(&u, &position, 1, NULL), FMI_ERROR, "a null value array"); break;
        case 6: EXPECT(u.step(&u, 0.0, nan), FMI_ERROR, "a NaN step size"); break;
        }
        if (version == 2) F2(&u, F2_FREE, F2Free)(u.instance);
        else F3(&u, F3_FREE, F3Free)(u.instance);
        u.instance = NULL;
    }
    check(library_close(u.library) == 0, "%s: the library did not unload", u.name);
}

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: %s fmi2|fmi3 alone|pair|me|ensemble|bad-input key=value...\n", argv[0]);
        return 2;
    }
    version = strcmp(argv[1], "fmi3") == 0 ? 3 : 2;
    n_arguments = argc - 3;
    arguments = argv + 3;
    const char *scenario = argv[2];
    if (strcmp(scenario, "alone") == 0) alone();
    else if (strcmp(scenario, "pair") == 0) pair(false);
    else if (strcmp(scenario, "me") == 0) pair(true);
    else if (strcmp(scenario, "ensemble") == 0 && version == 3) ensemble();
    else if (strcmp(scenario, "bad-input") == 0) bad_input();
    else {
        fprintf(stderr, "unknown scenario %s\n", scenario);
        return 2;
    }
    printf("%d passed, %d failed\n", passed, failed);
    fflush(stdout);
    return failed == 0 && passed > 0 ? 0 : 1;
}
