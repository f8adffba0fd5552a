/* Defect: built for a later plugin ABI than the host's. */
#define SKELETON_OWN_ABI_VERSION
#include "plugin_skeleton.h"

CARTPOLE_PLUGIN_EXPORT int32_t cartpole_plugin_abi_version(void) { return CARTPOLE_PLUGIN_ABI_VERSION + 1; }
