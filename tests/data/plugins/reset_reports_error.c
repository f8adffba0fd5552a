/* Defect: reset() fails, and says why; the run it precedes cannot start. */
#define SKELETON_OWN_RESET
#include "plugin_skeleton.h"

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_reset(cartpole_plugin_instance* instance) {
  instance->logger(instance->host_context, "actuator handshake refused");
  return CARTPOLE_PLUGIN_ERROR;
}
