/* Defect: create() fails for a reason of its own (no parameter to blame) and says why. */
#define SKELETON_OWN_CREATE
#include "plugin_skeleton.h"

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_create(
    const char* const* keys, const char* const* values, size_t parameter_count, double control_period,
    cartpole_plugin_logger logger, void* host_context, cartpole_plugin_instance** instance,
    size_t* rejected_parameter) {
  (void)keys;
  (void)values;
  (void)parameter_count;
  (void)control_period;
  (void)instance;
  logger(host_context, "cannot read the calibration table");
  logger(host_context, "no instance made");
  *rejected_parameter = CARTPOLE_PLUGIN_NO_PARAMETER;
  return CARTPOLE_PLUGIN_ERROR;
}
