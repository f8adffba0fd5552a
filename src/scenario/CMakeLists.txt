cartpole_add_library(scenario
  SOURCES compiled_scenario.cc controller_nominal.cc controller_section.cc disturbance_section.cc
    model_overrides_section.cc outputs_section.cc run_layout.cc scenario.cc scenario_input_files.cc
    scenario_source.cc section_fields.cc section_numbers.cc sensor_section.cc start_state_checks.cc tape_budget.cc
  PUBLIC cartpole::sim cartpole::config yaml-cpp Eigen3::Eigen)
