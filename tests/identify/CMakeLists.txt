# cartpole identify: the log readers and their bad-log catalogue (tests/data/identify/bad_logs/),
# the parameters, the fit's plant, the statistics, and end-to-end fits of simulated rigs.
foreach(name csv_log_test experiment_log_test identification_parameters_test plant_prediction_test fit_statistics_test
    shooting_problem_test identification_outputs_test identification_report_test bullet_replay_test reduced_cart_pole_test
    holdout_check_test)
  cartpole_add_test(NAME ${name} SOURCES ${name}.cc LIBS cartpole::identify LABELS unit)
endforeach()
# Record a simulated rig with the cartpole binary; the acceptance test then identifies it (a few
# seconds each). Its whole fits carry the label fits as well, which the asan preset leaves out:
# (with numeric derivatives they took 350 s under ASan on 2 cores), while the same code runs
# instrumented in the unit tests above (shooting_problem_test, fit_statistics_test).
foreach(name run_directory_log_test identify_acceptance_test experiment_design_test)
  set(labels integration)
  if(name MATCHES "identify_acceptance_test|experiment_design_test")
    set(labels integration fits)
  endif()
  cartpole_add_test(NAME ${name} SOURCES ${name}.cc LIBS cartpole::identify nlohmann_json::nlohmann_json LABELS ${labels})
  target_compile_definitions(${name} PRIVATE CARTPOLE_BINARY="$<TARGET_FILE:cartpole>")
  add_dependencies(${name} cartpole)
endforeach()
add_test(NAME identify.interrupted
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interrupted_identify_test.sh $<TARGET_FILE:cartpole> ${CMAKE_CURRENT_BINARY_DIR}/interrupted_identify
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(identify.interrupted PROPERTIES LABELS integration TIMEOUT 120)
