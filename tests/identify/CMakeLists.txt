# cartpole identify: the log readers and their bad-log catalogue (tests/data/identify/bad_logs/),
# the parameters, the fit's plant, the statistics, and end-to-end fits of simulated rigs.
foreach(name csv_log_test experiment_log_test identification_parameters_test plant_prediction_test fit_statistics_test
    shooting_problem_test)
  cartpole_add_test(NAME ${name} SOURCES ${name}.cc LIBS cartpole::identify LABELS unit)
endforeach()
# Records a simulated rig with the cartpole binary, then identifies it (a few seconds each).
cartpole_add_test(NAME identify_acceptance_test SOURCES identify_acceptance_test.cc LIBS cartpole::identify nlohmann_json::nlohmann_json
  LABELS integration)
target_compile_definitions(identify_acceptance_test PRIVATE CARTPOLE_BINARY="$<TARGET_FILE:cartpole>")
add_dependencies(identify_acceptance_test cartpole)
