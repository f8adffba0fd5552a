/* Defect: update() fails from t = 0.25 s on, and says why. */
#define SKELETON_OWN_UPDATE
#include "plugin_skeleton.h"

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_update(cartpole_plugin_instance* instance,
                                                                     const cartpole_plugin_sensed_state* sensed,
                                                                     double* force) {
  if (sensed->t >= 0.25) {
    instance->logger(instance->host_context, "state estimator lost track");
    return CARTPOLE_PLUGIN_ERROR;
  }
  *force = 0.0;
  return CARTPOLE_PLUGIN_OK;
}
