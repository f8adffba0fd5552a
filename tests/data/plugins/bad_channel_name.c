/* Defect: a channel name that is not snake_case ASCII (it would make a bad telemetry column). */
#define SKELETON_OWN_CHANNEL_NAME
#include "plugin_skeleton.h"

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_channel_name(const cartpole_plugin_instance* instance,
                                                                           size_t index, const char** name) {
  (void)instance;
  (void)index;
  *name = "Force (N)";
  return CARTPOLE_PLUGIN_OK;
}
