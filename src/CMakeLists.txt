# Include paths are rooted at the repository top ("src/plant/plant.h"), as Drake roots at drake/.

# The signal types, errors and number text: the only simulator headers the controllers may see.
add_library(cartpole_signals INTERFACE)
add_library(cartpole::signals ALIAS cartpole_signals)
target_include_directories(cartpole_signals INTERFACE ${PROJECT_SOURCE_DIR})
target_sources(cartpole_signals INTERFACE FILE_SET HEADERS BASE_DIRS ${PROJECT_SOURCE_DIR}
  FILES core/signals.h core/error.h core/number_format.h)

add_library(cartpole_core INTERFACE)
add_library(cartpole::core ALIAS cartpole_core)
target_include_directories(cartpole_core INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(cartpole_core INTERFACE cartpole::signals)

add_subdirectory(model)
add_subdirectory(plant)
add_subdirectory(sim)
add_subdirectory(scenario)
add_subdirectory(metrics)
add_subdirectory(io)
add_subdirectory(run)
add_subdirectory(check)
add_subdirectory(plot)
add_subdirectory(app)
