/* An example controller plugin in plain C99: linear state feedback
 *   F = k_x x + k_x_dot x_dot + k_theta theta + k_theta_dot theta_dot   (N, along +x)
 * on the sensed state, with the four gains as required parameters. With theta positive leaning
 * toward +x, a pole leaning toward +x is caught by pushing the cart toward +x, so k_theta > 0; the
 * gains of plugin_balance.yaml place the closed-loop poles of the linearized Table 1 cart-pole at
 * -2, -2.5, -3 and -3.5 rad/s (Ackermann's formula), which also brings the cart back to x = 0.
 *
 * It needs nothing of cartpole but the header cartpole/controller_plugin.h. Telemetry: the force
 * contributed by each term (ctrl_force_x, ...). Its run state (ABI version 2: state_size,
 * save_state, load_state) is those four contributions: a static gain has no other memory.
 */
#include <cartpole/controller_plugin.h>

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { GAIN_COUNT = 4 };

static const char* const gain_names[GAIN_COUNT] = {"k_x", "k_x_dot", "k_theta", "k_theta_dot"};
static const char* const channel_names[GAIN_COUNT] = {"force_x", "force_x_dot", "force_theta", "force_theta_dot"};

struct cartpole_plugin_instance {
  double gain[GAIN_COUNT];         /* N/m, N s/m, N/rad, N s/rad */
  double contribution[GAIN_COUNT]; /* N, of the most recent update */
  cartpole_plugin_logger logger;
  void* host_context;
};

/* Formats a message (printf style) and hands it to the host's logger. */
static void report(cartpole_plugin_logger logger, void* host_context, const char* format, ...) {
  char message[256];
  va_list arguments;
  va_start(arguments, format);
  vsnprintf(message, sizeof message, format, arguments);
  va_end(arguments);
  logger(host_context, message);
}

static int find_gain(const char* key) {
  int i;
  for (i = 0; i < GAIN_COUNT; ++i) {
    if (strcmp(key, gain_names[i]) == 0) return i;
  }
  return -1;
}

/* Parses the whole of `text` as a finite decimal number. */
static int parse_real(const char* text, double* value) {
  char* end = NULL;
  errno = 0;
  *value = strtod(text, &end);
  return end != text && *end == '\0' && errno == 0 && isfinite(*value);
}

CARTPOLE_PLUGIN_EXPORT int32_t cartpole_plugin_abi_version(void) { return CARTPOLE_PLUGIN_ABI_VERSION; }

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_create(
    const char* const* keys, const char* const* values, size_t parameter_count, double control_period,
    cartpole_plugin_logger logger, void* host_context, cartpole_plugin_instance** instance,
    size_t* rejected_parameter) {
  double gain[GAIN_COUNT] = {0.0, 0.0, 0.0, 0.0};
  int given[GAIN_COUNT] = {0, 0, 0, 0};
  size_t p;
  int i;
  (void)control_period; /* a static gain needs no time step */
  for (p = 0; p < parameter_count; ++p) {
    i = find_gain(keys[p]);
    if (i < 0) {
      report(logger, host_context, "unknown parameter '%s'; known: k_x, k_x_dot, k_theta, k_theta_dot", keys[p]);
      *rejected_parameter = p;
      return CARTPOLE_PLUGIN_ERROR;
    }
    if (!parse_real(values[p], &gain[i])) {
      report(logger, host_context, "%s: expected a finite number, got '%s'", keys[p], values[p]);
      *rejected_parameter = p;
      return CARTPOLE_PLUGIN_ERROR;
    }
    given[i] = 1;
  }
  for (i = 0; i < GAIN_COUNT; ++i) {
    if (!given[i]) {
      report(logger, host_context,
             "missing parameter '%s' (every gain is required: k_x N/m, k_x_dot N s/m, k_theta N/rad, "
             "k_theta_dot N s/rad)",
             gain_names[i]);
      *rejected_parameter = CARTPOLE_PLUGIN_NO_PARAMETER;
      return CARTPOLE_PLUGIN_ERROR;
    }
  }
  *instance = calloc(1, sizeof **instance);
  if (*instance == NULL) {
    report(logger, host_context, "out of memory");
    *rejected_parameter = CARTPOLE_PLUGIN_NO_PARAMETER;
    return CARTPOLE_PLUGIN_ERROR;
  }
  memcpy((*instance)->gain, gain, sizeof gain);
  (*instance)->logger = logger;
  (*instance)->host_context = host_context;
  return CARTPOLE_PLUGIN_OK;
}

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_reset(cartpole_plugin_instance* instance) {
  memset(instance->contribution, 0, sizeof instance->contribution);
  return CARTPOLE_PLUGIN_OK;
}

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_update(cartpole_plugin_instance* instance,
                                                                     const cartpole_plugin_sensed_state* sensed,
                                                                     double* force) {
  const double state[GAIN_COUNT] = {sensed->x, sensed->x_dot, sensed->theta, sensed->theta_dot};
  int i;
  *force = 0.0;
  for (i = 0; i < GAIN_COUNT; ++i) {
    instance->contribution[i] = instance->gain[i] * state[i];
    *force += instance->contribution[i];
  }
  return CARTPOLE_PLUGIN_OK;
}

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_channel_count(const cartpole_plugin_instance* instance,
                                                                            size_t* count) {
  (void)instance;
  *count = GAIN_COUNT;
  return CARTPOLE_PLUGIN_OK;
}

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_channel_name(const cartpole_plugin_instance* instance,
                                                                           size_t index, const char** name) {
  if (index >= GAIN_COUNT) {
    report(instance->logger, instance->host_context, "channel index %lu out of range (%d channels)",
           (unsigned long)index, GAIN_COUNT);
    return CARTPOLE_PLUGIN_ERROR;
  }
  *name = channel_names[index];
  return CARTPOLE_PLUGIN_OK;
}

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_channel_values(const cartpole_plugin_instance* instance,
                                                                             double* values, size_t count) {
  size_t i;
  for (i = 0; i < count && i < GAIN_COUNT; ++i) values[i] = instance->contribution[i];
  return CARTPOLE_PLUGIN_OK;
}

CARTPOLE_PLUGIN_EXPORT void cartpole_plugin_destroy(cartpole_plugin_instance* instance) { free(instance); }

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_state_size(const cartpole_plugin_instance* instance,
                                                                         size_t* count) {
  (void)instance;
  *count = GAIN_COUNT;
  return CARTPOLE_PLUGIN_OK;
}

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_save_state(const cartpole_plugin_instance* instance,
                                                                         double* values, size_t count) {
  if (count != GAIN_COUNT) return CARTPOLE_PLUGIN_ERROR;
  memcpy(values, instance->contribution, sizeof instance->contribution);
  return CARTPOLE_PLUGIN_OK;
}

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_load_state(cartpole_plugin_instance* instance,
                                                                         const double* values, size_t count) {
  if (count != GAIN_COUNT) {
    report(instance->logger, instance->host_context, "a state of %lu values; this plugin keeps %d",
           (unsigned long)count, GAIN_COUNT);
    return CARTPOLE_PLUGIN_ERROR;
  }
  memcpy(instance->contribution, values, sizeof instance->contribution);
  return CARTPOLE_PLUGIN_OK;
}
