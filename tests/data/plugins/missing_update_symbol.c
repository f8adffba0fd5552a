/* Defect: exports every entry point but cartpole_plugin_update. */
#define SKELETON_OWN_UPDATE
#include "plugin_skeleton.h"
