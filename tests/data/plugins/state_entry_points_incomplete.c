/* Defect: exports one of the three run-state entry points (state_size) but not save_state and
 * load_state: a plugin that saves its state exports all three. */
#include "plugin_skeleton.h"

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_state_size(const cartpole_plugin_instance* instance,
                                                                         size_t* count) {
  (void)instance;
  *count = 1;
  return CARTPOLE_PLUGIN_OK;
}
