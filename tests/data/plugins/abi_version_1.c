/* Not a defect: a plugin built against ABI version 1 (no run-state entry points) still loads and
 * runs; it is a controller that cannot save its state. */
#define SKELETON_OWN_ABI_VERSION
#include "plugin_skeleton.h"

CARTPOLE_PLUGIN_EXPORT int32_t cartpole_plugin_abi_version(void) { return 1; }
