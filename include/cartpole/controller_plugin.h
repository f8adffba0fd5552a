/* The controller plugin interface: a controller compiled outside cartpole (C, C++ from another
 * compiler, Rust, ...) as a shared library that cartpole loads at run time. Pure C (C99 and C++),
 * no C++ types or exceptions cross it; modelled on FMI's co-simulation calls.
 *
 * A scenario selects a plugin with
 *   controller: {type: plugin, library: path/to/libmine.so, <the plugin's own parameters>...}
 * (`library` is relative to the scenario file; `type`, `rate_hz` and `library` are cartpole's,
 * every other key is passed to cartpole_plugin_create).
 *
 * Units and signs (as everywhere in cartpole): SI and radians. x is the cart position along +x,
 * theta the pole angle from upright, positive when the pole leans toward +x, and the returned
 * force F acts on the cart along +x (so F > 0 pushes the cart toward +x).
 *
 * Calling sequence, per instance: create, then for each run: reset, update (once per control
 * period, with channel_values after each update), and finally destroy. The host may hold several
 * instances of one library at once (one per run, plus one it makes while loading the scenario to
 * check the parameters), so a plugin keeps its state in the instance, never in globals. Calls on
 * one instance come from one thread at a time.
 *
 * Errors: every call but abi_version and destroy returns CARTPOLE_PLUGIN_OK or
 * CARTPOLE_PLUGIN_ERROR. Before returning an error, the plugin explains it through the host's
 * logger (one or more calls); the host shows that text with the error. Text logged by a call that
 * returns OK is discarded. A plugin must not let a C++ exception or a Rust panic escape a call.
 *
 * ABI versioning: CARTPOLE_PLUGIN_ABI_VERSION changes whenever a declaration below changes. The
 * host loads plugins of this version and of every earlier one it still supports: version 2 added
 * the optional run-state entry points (state_size, save_state, load_state), so a version 1 plugin
 * loads as before and is one that cannot save its state.
 *
 * Run states (`cartpole run --save-state-at` / `--from-state`, snapshots of a run): a plugin that
 * can save its state exports all three of state_size, save_state and load_state (one or two of
 * them is a load error); one that cannot exports none, and a run that needs its state says so.
 * The state is a fixed number of doubles per instance (integers up to 2^53 are exact in a double):
 * everything later updates and channel values depend on, so that an instance given load_state()
 * of it continues bit-identical to the one it was saved from.
 */
#ifndef CARTPOLE_CONTROLLER_PLUGIN_H
#define CARTPOLE_CONTROLLER_PLUGIN_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define CARTPOLE_PLUGIN_ABI_VERSION 2
/* The oldest plugin ABI version the host still loads. */
#define CARTPOLE_PLUGIN_OLDEST_ABI_VERSION 1

/* Status of a call. An int, not an enum, so its size is the same in every language. */
typedef int cartpole_plugin_status;
#define CARTPOLE_PLUGIN_OK 0
#define CARTPOLE_PLUGIN_ERROR 1

/* What create() stores in *rejected_parameter when no single parameter is to blame. */
#define CARTPOLE_PLUGIN_NO_PARAMETER SIZE_MAX

/* Defined by the plugin; the host only passes the pointer back. */
typedef struct cartpole_plugin_instance cartpole_plugin_instance;

/* Supplied by the host at create(): `message` is NUL-terminated UTF-8, copied by the host before
 * it returns. `host_context` is the value the host passed to create(). */
typedef void (*cartpole_plugin_logger)(void* host_context, const char* message);

/* The sensed state the controller is given (the sensors' output, not the true plant state). */
typedef struct cartpole_plugin_sensed_state {
  double t;          /* s, simulation time of the sample */
  double x;          /* m, cart position along +x */
  double x_dot;      /* m/s */
  double theta;      /* rad, pole angle from upright, positive leaning toward +x */
  double theta_dot;  /* rad/s */
} cartpole_plugin_sensed_state;

/* Symbols a plugin exports (the host looks them up by these names). */
#if defined(__GNUC__) || defined(__clang__)
#define CARTPOLE_PLUGIN_EXPORT __attribute__((visibility("default")))
#else
#define CARTPOLE_PLUGIN_EXPORT
#endif

/* Returns CARTPOLE_PLUGIN_ABI_VERSION as the plugin saw it when it was compiled. Called first. */
CARTPOLE_PLUGIN_EXPORT int32_t cartpole_plugin_abi_version(void);

/* Makes an instance in its initial state from `parameter_count` key/value pairs (NUL-terminated
 * strings; numbers as decimal text; valid only during the call). `control_period` is the time in s
 * between updates. On success stores the instance in *instance. On error, logs why and stores in
 * *rejected_parameter the index of the offending pair (an unknown key or a bad value), or
 * CARTPOLE_PLUGIN_NO_PARAMETER; the host names that key's line of the scenario. The logger and
 * host_context stay valid until destroy() and may be used by every later call on the instance. */
CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_create(
    const char* const* keys, const char* const* values, size_t parameter_count, double control_period,
    cartpole_plugin_logger logger, void* host_context, cartpole_plugin_instance** instance,
    size_t* rejected_parameter);

/* Restores the state create() left (integrators, filters, adaptive terms). Called before each run. */
CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_reset(cartpole_plugin_instance* instance);

/* One control period: from the sensed state, stores the cart force in N along +x in *force. The
 * host holds it until the next update. A non-finite force ends the run as `diverged`. */
CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_update(
    cartpole_plugin_instance* instance, const cartpole_plugin_sensed_state* sensed, double* force);

/* Telemetry: the number of internal channels, fixed for the instance's lifetime. */
CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_channel_count(
    const cartpole_plugin_instance* instance, size_t* count);

/* The name of channel `index` (< count): snake_case ASCII (a-z, 0-9, _, starting with a letter),
 * unique; the telemetry column is ctrl_<name>. The string stays valid until destroy(). */
CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_channel_name(
    const cartpole_plugin_instance* instance, size_t index, const char** name);

/* Writes the channels' values after the most recent update (any value before the first) into
 * values[0 .. count-1], in channel order. */
CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_channel_values(
    const cartpole_plugin_instance* instance, double* values, size_t count);

/* Frees the instance. No status: the host calls it while tearing down and could not act on one. */
CARTPOLE_PLUGIN_EXPORT void cartpole_plugin_destroy(cartpole_plugin_instance* instance);

/* Version 2, optional (all three or none): the run state. state_size stores in *count the number
 * of doubles the state takes, fixed for the instance's lifetime. save_state writes the state after
 * the most recent update (or reset) into values[0 .. count-1]; load_state replaces the instance's
 * state with one save_state wrote (on an instance made with the same parameters), and reports an
 * error for values it cannot take (a NaN where none can be, say). */
CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_state_size(const cartpole_plugin_instance* instance,
                                                                         size_t* count);
CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_save_state(const cartpole_plugin_instance* instance,
                                                                         double* values, size_t count);
CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_load_state(cartpole_plugin_instance* instance,
                                                                         const double* values, size_t count);

/* The same entry points as pointer types, for hosts that resolve them with dlsym. */
typedef int32_t (*cartpole_plugin_abi_version_fn)(void);
typedef cartpole_plugin_status (*cartpole_plugin_create_fn)(const char* const*, const char* const*, size_t, double,
                                                            cartpole_plugin_logger, void*,
                                                            cartpole_plugin_instance**, size_t*);
typedef cartpole_plugin_status (*cartpole_plugin_reset_fn)(cartpole_plugin_instance*);
typedef cartpole_plugin_status (*cartpole_plugin_update_fn)(cartpole_plugin_instance*,
                                                            const cartpole_plugin_sensed_state*, double*);
typedef cartpole_plugin_status (*cartpole_plugin_channel_count_fn)(const cartpole_plugin_instance*, size_t*);
typedef cartpole_plugin_status (*cartpole_plugin_channel_name_fn)(const cartpole_plugin_instance*, size_t,
                                                                  const char**);
typedef cartpole_plugin_status (*cartpole_plugin_channel_values_fn)(const cartpole_plugin_instance*, double*,
                                                                    size_t);
typedef void (*cartpole_plugin_destroy_fn)(cartpole_plugin_instance*);
typedef cartpole_plugin_status (*cartpole_plugin_state_size_fn)(const cartpole_plugin_instance*, size_t*);
typedef cartpole_plugin_status (*cartpole_plugin_save_state_fn)(const cartpole_plugin_instance*, double*, size_t);
typedef cartpole_plugin_status (*cartpole_plugin_load_state_fn)(cartpole_plugin_instance*, const double*, size_t);

#ifdef __cplusplus
}
#endif

#endif /* CARTPOLE_CONTROLLER_PLUGIN_H */
