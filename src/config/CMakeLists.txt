# Reading YAML configuration field by field, with file:line:key errors and a resolved copy: shared
# by the scenario, the disturbance kinds and anything else a scenario configures.
cartpole_add_library(config SOURCES yaml_override.cc yaml_reader.cc PUBLIC cartpole::core yaml-cpp Eigen3::Eigen)
