/* Defect: the plugin prints to stdout (printf at create, puts at the update at t = 0, fputs and
 * fflush at destroy), as a user's debugging plugin does; cartpole must keep it out of a command's
 * data output (campaign show prints a scenario that has to load again). */
#define SKELETON_OWN_CREATE
#define SKELETON_OWN_UPDATE
#define SKELETON_OWN_DESTROY
#include "plugin_skeleton.h"

#include <stdio.h>

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_create(
    const char* const* keys, const char* const* values, size_t parameter_count, double control_period,
    cartpole_plugin_logger logger, void* host_context, cartpole_plugin_instance** instance,
    size_t* rejected_parameter) {
  (void)keys;
  (void)values;
  (void)parameter_count;
  (void)rejected_parameter;
  printf("PLUGIN-STDOUT create, control period %g s\n", control_period);
  *instance = calloc(1, sizeof **instance);
  if (*instance == NULL) return CARTPOLE_PLUGIN_ERROR;
  (*instance)->logger = logger;
  (*instance)->host_context = host_context;
  return CARTPOLE_PLUGIN_OK;
}

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_update(cartpole_plugin_instance* instance,
                                                                     const cartpole_plugin_sensed_state* sensed,
                                                                     double* force) {
  if (sensed->t == 0.0) puts("PLUGIN-STDOUT first update");
  instance->force = 0.0;
  *force = instance->force;
  return CARTPOLE_PLUGIN_OK;
}

CARTPOLE_PLUGIN_EXPORT void cartpole_plugin_destroy(cartpole_plugin_instance* instance) {
  fputs("PLUGIN-STDOUT destroy\n", stdout);
  fflush(stdout);
  free(instance);
}
