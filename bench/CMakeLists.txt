# Benchmarks print their numbers as ratios against a baseline measured in the same run.
add_executable(plant_step_bench plant_step_bench.cc)
target_link_libraries(plant_step_bench PRIVATE cartpole::plant benchmark::benchmark cartpole_warnings)
target_compile_definitions(plant_step_bench PRIVATE CARTPOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Not a timing benchmark: the accuracy table of the Bullet integrators against the closed form.
add_executable(plant_accuracy_table plant_accuracy_table.cc)
target_link_libraries(plant_accuracy_table PRIVATE cartpole::plant cartpole_warnings)
target_compile_definitions(plant_accuracy_table PRIVATE CARTPOLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
