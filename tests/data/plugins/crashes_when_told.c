/* Defect on demand: with the parameter `crash: 1` the first update raises SIGSEGV, as a plugin
 * with a wild pointer does; with `crash: 0` it is the skeleton (F = 0). A campaign that varies
 * controller.crash has crashed runs among finished ones (--isolation process must survive them). */
#include <signal.h>
#include <string.h>

#define SKELETON_OWN_CREATE
#define SKELETON_OWN_UPDATE
#define SKELETON_INSTANCE_FIELDS int crash;
#include "plugin_skeleton.h"

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_create(
    const char* const* keys, const char* const* values, size_t parameter_count, double control_period,
    cartpole_plugin_logger logger, void* host_context, cartpole_plugin_instance** instance,
    size_t* rejected_parameter) {
  size_t i;
  int crash = 0;
  (void)control_period;
  for (i = 0; i < parameter_count; ++i) {
    if (strcmp(keys[i], "crash") != 0 || (strcmp(values[i], "0") != 0 && strcmp(values[i], "1") != 0)) {
      logger(host_context, "expected the one parameter crash: 0 or 1");
      *rejected_parameter = i;
      return CARTPOLE_PLUGIN_ERROR;
    }
    crash = strcmp(values[i], "1") == 0;
  }
  *instance = calloc(1, sizeof **instance);
  if (*instance == NULL) return CARTPOLE_PLUGIN_ERROR;
  (*instance)->logger = logger;
  (*instance)->host_context = host_context;
  (*instance)->crash = crash;
  return CARTPOLE_PLUGIN_OK;
}

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_update(cartpole_plugin_instance* instance,
                                                                     const cartpole_plugin_sensed_state* sensed,
                                                                     double* force) {
  (void)sensed;
  if (instance->crash) raise(SIGSEGV);
  instance->force = 0.0;
  *force = instance->force;
  return CARTPOLE_PLUGIN_OK;
}
