find_package(SQLite3 REQUIRED)  # the database tests change databases by hand
cartpole_add_test(NAME campaign_file_test SOURCES campaign_file_test.cc LIBS cartpole::campaign LABELS unit)
cartpole_add_test(NAME campaign_database_test SOURCES campaign_database_test.cc LIBS cartpole::campaign SQLite::SQLite3
  LABELS unit)
cartpole_add_test(NAME stored_axis_value_test SOURCES stored_axis_value_test.cc LIBS cartpole::campaign LABELS unit)
cartpole_add_test(NAME run_plan_test SOURCES run_plan_test.cc LIBS cartpole::campaign LABELS unit)
cartpole_add_test(NAME distribution_registry_test SOURCES distribution_registry_test.cc LIBS cartpole::campaign
  LABELS unit)
# Label `threads`: campaigns with 2 workers (the tsan preset runs these).
cartpole_add_test(NAME campaign_runner_test SOURCES campaign_runner_test.cc LIBS cartpole::campaign
  LABELS integration threads)
cartpole_add_test(NAME worker_protocol_test SOURCES worker_protocol_test.cc LIBS cartpole::campaign LABELS unit)
# Worker processes: the cartpole command serves them; the crashing plugin is a test fixture
# (tests/data/plugins/crashes_when_told.c, built in tests/controllers/plugin/).
cartpole_add_test(NAME worker_process_test SOURCES worker_process_test.cc LIBS cartpole::campaign
  LABELS integration threads)
target_compile_definitions(worker_process_test PRIVATE CARTPOLE_BINARY="$<TARGET_FILE:cartpole>"
  CARTPOLE_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/controllers/plugin/plugins")
add_dependencies(worker_process_test cartpole cartpole_test_plugin_crashes_when_told)
add_test(NAME campaign.isolation_process
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_isolation_test.sh $<TARGET_FILE:cartpole>
    ${PROJECT_BINARY_DIR}/tests/controllers/plugin/plugins ${CMAKE_CURRENT_BINARY_DIR}/campaign_isolation
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(campaign.isolation_process PROPERTIES LABELS "integration;threads" TIMEOUT 300)
cartpole_add_test(NAME campaign_merge_test SOURCES campaign_merge_test.cc LIBS cartpole::campaign
  LABELS integration threads)
cartpole_add_test(NAME search_axis_test SOURCES search_axis_test.cc LIBS cartpole::campaign LABELS unit)
# The acceptance of the search axis: the same boundaries as `cartpole margins`, resume, shards.
cartpole_add_test(NAME search_runner_test SOURCES search_runner_test.cc LIBS cartpole::campaign cartpole::margins
  SQLite::SQLite3 LABELS integration threads)
cartpole_add_test(NAME run_verdict_test SOURCES run_verdict_test.cc LIBS cartpole::campaign LABELS unit)
cartpole_add_test(NAME campaign_summary_test SOURCES campaign_summary_test.cc LIBS cartpole::campaign LABELS unit)
cartpole_add_test(NAME slurm_submission_test SOURCES slurm_submission_test.cc LIBS cartpole::campaign LABELS unit)
add_test(NAME campaign.slurm_scripts_by_hand
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_scripts_test.sh $<TARGET_FILE:cartpole>
    ${CMAKE_CURRENT_BINARY_DIR}/slurm_scripts_by_hand
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(campaign.slurm_scripts_by_hand PROPERTIES LABELS "integration;threads" TIMEOUT 300)
add_dependencies(threads_tests cartpole)
foreach(script campaign_commands read_only_campaign)
  add_test(NAME campaign.${script}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}_test.sh $<TARGET_FILE:cartpole>
      ${CMAKE_CURRENT_BINARY_DIR}/${script}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(campaign.${script} PROPERTIES LABELS "integration;threads" TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
# Hostile campaign names and paths through --slurm with a recording sbatch and a recording stand-in for cartpole (issue 23).
add_test(NAME campaign.slurm_hostile_names
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_hostile_names_test.sh $<TARGET_FILE:cartpole>
    ${CMAKE_CURRENT_BINARY_DIR}/slurm_hostile_names
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(campaign.slurm_hostile_names PROPERTIES LABELS integration TIMEOUT 300)
