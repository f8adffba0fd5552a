/* Defect: update() returns a NaN force from t = 0.25 s on (and reports success). */
#define SKELETON_OWN_UPDATE
#include "plugin_skeleton.h"

#include <math.h>

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_update(cartpole_plugin_instance* instance,
                                                                     const cartpole_plugin_sensed_state* sensed,
                                                                     double* force) {
  instance->force = sensed->t >= 0.25 ? NAN : 0.0;
  *force = instance->force;
  return CARTPOLE_PLUGIN_OK;
}
