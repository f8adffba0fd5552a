/* Defect: the plugin prints to stdout (printf at create, puts at the update at t = 0, fputs and
 * fflush at destroy), as a user's debugging plugin does; cartpole must keep it out of a command's
 * data output (campaign show prints a scenario that has to load again). */
#include <stdio.h>

#define SKELETON_ON_CREATE(control_period) printf("PLUGIN-STDOUT create, control period %g s\n", control_period)
#define SKELETON_ON_UPDATE(sensed) \
  if ((sensed)->t == 0.0) puts("PLUGIN-STDOUT first update")
#define SKELETON_ON_DESTROY() \
  do {                         \
    fputs("PLUGIN-STDOUT destroy\n", stdout); \
    fflush(stdout);            \
  } while (0)
#include "plugin_skeleton.h"
