# An example controller plugin, built on its own: it needs only cartpole's C header
# cartpole/controller_plugin.h, from an installed cartpole (CMAKE_PREFIX_PATH) or a source tree
# (-DCARTPOLE_PLUGIN_INCLUDE_DIR=<cartpole>/include):
#   cmake -S examples/plugin_controller -B examples/plugin_controller/build -DCMAKE_PREFIX_PATH=<cartpole prefix>
#   cmake --build examples/plugin_controller/build
#   cartpole run examples/plugin_controller/plugin_balance.yaml --out out/plugin_balance
cmake_minimum_required(VERSION 3.18)
project(cartpole_linear_feedback_plugin LANGUAGES C)

find_path(CARTPOLE_PLUGIN_INCLUDE_DIR cartpole/controller_plugin.h REQUIRED
  DOC "include directory that holds cartpole/controller_plugin.h")

# MODULE: a library to dlopen, not to link against.
add_library(linear_feedback_plugin MODULE linear_feedback_plugin.c)
target_include_directories(linear_feedback_plugin PRIVATE ${CARTPOLE_PLUGIN_INCLUDE_DIR})
# Only the entry points of the header are exported (CARTPOLE_PLUGIN_EXPORT).
set_target_properties(linear_feedback_plugin PROPERTIES
  C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF C_VISIBILITY_PRESET hidden)
