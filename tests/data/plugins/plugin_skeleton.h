/* A minimal, correct controller plugin (F = 0, no parameters, one channel "force") from which the
 * bad-plugin fixtures are made: a fixture defines SKELETON_OWN_<ENTRY POINT> for the entry point it
 * breaks, includes this header and writes its own version (or none), so the file shows only its
 * defect. Not a header to reuse: it defines functions. */
#ifndef CARTPOLE_TEST_PLUGIN_SKELETON_H
#define CARTPOLE_TEST_PLUGIN_SKELETON_H

#include <cartpole/controller_plugin.h>

#include <stdlib.h>

/* What a fixture adds to a correct entry point without replacing it (e.g. printing). */
#ifndef SKELETON_ON_CREATE
#define SKELETON_ON_CREATE(control_period) ((void)(control_period))
#endif
#ifndef SKELETON_ON_UPDATE
#define SKELETON_ON_UPDATE(sensed) ((void)(sensed))
#endif
#ifndef SKELETON_ON_DESTROY
#define SKELETON_ON_DESTROY() ((void)0)
#endif

/* Fields a fixture's own entry points keep in the instance (e.g. "int crash;"). */
#ifndef SKELETON_INSTANCE_FIELDS
#define SKELETON_INSTANCE_FIELDS
#endif

struct cartpole_plugin_instance {
  cartpole_plugin_logger logger;
  void* host_context;
  double force; /* N, of the most recent update */
  SKELETON_INSTANCE_FIELDS
};

#ifndef SKELETON_OWN_ABI_VERSION
CARTPOLE_PLUGIN_EXPORT int32_t cartpole_plugin_abi_version(void) { return CARTPOLE_PLUGIN_ABI_VERSION; }
#endif

#ifndef SKELETON_OWN_CREATE
CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_create(
    const char* const* keys, const char* const* values, size_t parameter_count, double control_period,
    cartpole_plugin_logger logger, void* host_context, cartpole_plugin_instance** instance,
    size_t* rejected_parameter) {
  (void)keys;
  (void)values;
  SKELETON_ON_CREATE(control_period);
  if (parameter_count > 0) {
    logger(host_context, "unknown parameter: this plugin takes none");
    *rejected_parameter = 0;
    return CARTPOLE_PLUGIN_ERROR;
  }
  *instance = calloc(1, sizeof **instance);
  if (*instance == NULL) return CARTPOLE_PLUGIN_ERROR;
  (*instance)->logger = logger;
  (*instance)->host_context = host_context;
  return CARTPOLE_PLUGIN_OK;
}
#endif

#ifndef SKELETON_OWN_RESET
CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_reset(cartpole_plugin_instance* instance) {
  instance->force = 0.0;
  return CARTPOLE_PLUGIN_OK;
}
#endif

#ifndef SKELETON_OWN_UPDATE
CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_update(cartpole_plugin_instance* instance,
                                                                     const cartpole_plugin_sensed_state* sensed,
                                                                     double* force) {
  SKELETON_ON_UPDATE(sensed);
  instance->force = 0.0;
  *force = instance->force;
  return CARTPOLE_PLUGIN_OK;
}
#endif

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_channel_count(const cartpole_plugin_instance* instance,
                                                                            size_t* count) {
  (void)instance;
  *count = 1;
  return CARTPOLE_PLUGIN_OK;
}

#ifndef SKELETON_OWN_CHANNEL_NAME
CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_channel_name(const cartpole_plugin_instance* instance,
                                                                           size_t index, const char** name) {
  (void)instance;
  (void)index;
  *name = "force";
  return CARTPOLE_PLUGIN_OK;
}
#endif

CARTPOLE_PLUGIN_EXPORT cartpole_plugin_status cartpole_plugin_channel_values(const cartpole_plugin_instance* instance,
                                                                             double* values, size_t count) {
  if (count > 0) values[0] = instance->force;
  return CARTPOLE_PLUGIN_OK;
}

#ifndef SKELETON_OWN_DESTROY
CARTPOLE_PLUGIN_EXPORT void cartpole_plugin_destroy(cartpole_plugin_instance* instance) {
  SKELETON_ON_DESTROY();
  free(instance);
}
#endif

#endif /* CARTPOLE_TEST_PLUGIN_SKELETON_H */
