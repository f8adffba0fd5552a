# In-process tests of the audit text, plus end-to-end runs of the cartpole binary (exit codes and
# stderr), which needs the binary built first.
cartpole_add_test(NAME check_model_command_test SOURCES check_model_command_test.cc
  LIBS cartpole::commands LABELS unit)
target_compile_definitions(check_model_command_test PRIVATE
  CARTPOLE_BINARY="$<TARGET_FILE:cartpole>")
add_dependencies(check_model_command_test cartpole)

cartpole_add_test(NAME usage_errors_test SOURCES usage_errors_test.cc LIBS cartpole::commands LABELS unit)
cartpole_add_test(NAME override_files_test SOURCES override_files_test.cc LIBS cartpole::commands LABELS unit)

cartpole_add_test(NAME error_output_test SOURCES error_output_test.cc LIBS cartpole::commands LABELS unit)
target_compile_definitions(error_output_test PRIVATE CARTPOLE_BINARY="$<TARGET_FILE:cartpole>")
add_dependencies(error_output_test cartpole)

# Built without render/ or src/plot/, the commands and flags that need them exit 1 with a message.
function(cartpole_add_refusal name message arguments)
  add_test(NAME app.${name}
    COMMAND ${CMAKE_COMMAND} -DCARTPOLE=$<TARGET_FILE:cartpole> "-DARGS=${arguments}" "-DMESSAGE=${message}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_refusal.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(app.${name} PROPERTIES LABELS unit)
endfunction()
set(refused_run ${CMAKE_CURRENT_BINARY_DIR}/refused_run)
if(NOT CARTPOLE_WITH_RENDER)
  set(without_render "this cartpole was built without rendering (CARTPOLE_WITH_RENDER=OFF)")
  cartpole_add_refusal(without_render.run_video "--video: ${without_render}"
    "run scenarios/lqr_balance.yaml --out ${refused_run} --video")
  cartpole_add_refusal(without_render.render "render: ${without_render}" "render ${refused_run}")
endif()
if(NOT CARTPOLE_WITH_PLOTS)
  set(without_plots "this cartpole was built without plots (CARTPOLE_WITH_PLOTS=OFF)")
  cartpole_add_refusal(without_plots.run_plots "--plots: ${without_plots}"
    "run scenarios/lqr_balance.yaml --out ${refused_run} --plots")
  cartpole_add_refusal(without_plots.plot "plot: ${without_plots}" "plot ${refused_run}")
endif()

# A streamed run never holds its whole tape: --plots and --video are refused before simulating.
set(streaming_why "the run streams its tape to disk (in memory it would take")
if(CARTPOLE_WITH_PLOTS)
  cartpole_add_refusal(streamed_run_plots "--plots: ${streaming_why}"
    "run scenarios/lqr_balance.yaml --out ${refused_run} --plots --set outputs.streaming=always")
endif()
if(CARTPOLE_WITH_RENDER)
  cartpole_add_refusal(streamed_run_video "--video: ${streaming_why}"
    "run scenarios/lqr_balance.yaml --out ${refused_run} --video --set outputs.streaming=always")
endif()

# `cartpole list`, and the generated docs kept equal to it.
add_test(NAME app.registry_docs
  COMMAND ${CMAKE_COMMAND} -DCARTPOLE=$<TARGET_FILE:cartpole> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/registry_docs.cmake)
set_tests_properties(app.registry_docs PROPERTIES LABELS unit)
add_test(NAME app.list_unknown_kind COMMAND $<TARGET_FILE:cartpole> list controlers)
set_tests_properties(app.list_unknown_kind PROPERTIES LABELS unit WILL_FAIL TRUE)
# The campaign distributions, each with the example of how an axis writes it.
add_test(NAME app.list_distributions COMMAND $<TARGET_FILE:cartpole> list distributions)
set_tests_properties(app.list_distributions PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "uniform \\(uniform: {low: 0.9, high: 1.1}\\): every value between low and high[^\n]*\n  low \\[as key\\] = \\(required\\)")

# Mesh visuals: the run never reads meshes, its video draws them, and a package:// mesh needs a
# package path.
if(CARTPOLE_WITH_RENDER)
  set(mesh_scenario tests/data/scenarios/mesh_visuals_in_a_package.yaml)
  add_test(NAME app.mesh_video_with_package_path
    COMMAND $<TARGET_FILE:cartpole> run ${mesh_scenario} --out ${CMAKE_CURRENT_BINARY_DIR}/mesh_run --quiet
      --video --package-path tests/data/meshes/packages
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(app.mesh_video_with_package_path PROPERTIES LABELS unit)
  # Refused before simulating: nothing is written.
  cartpole_add_refusal(mesh_video_without_package_path
    "link 'pole' (line 27), visual 1: mesh 'package://demo_description/meshes/pole.stl'"
    "run ${mesh_scenario} --out ${CMAKE_CURRENT_BINARY_DIR}/mesh_run_refused --quiet --video")
  add_test(NAME app.mesh_video_with_scenario_package_paths
    COMMAND $<TARGET_FILE:cartpole> run tests/data/scenarios/mesh_visuals_with_package_paths.yaml
      --out ${CMAKE_CURRENT_BINARY_DIR}/mesh_run_scenario_paths --quiet --video
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(app.mesh_video_with_scenario_package_paths PROPERTIES LABELS unit)
endif()

if(CARTPOLE_WITH_RENDER AND CARTPOLE_WITH_PLOTS)
  cartpole_add_test(NAME run_command_test SOURCES run_command_test.cc LIBS cartpole::commands LABELS integration)
  target_compile_definitions(run_command_test PRIVATE CARTPOLE_BINARY="$<TARGET_FILE:cartpole>")
  add_dependencies(run_command_test cartpole)
endif()

# Signals during a run and a second writer into the same directory (issue 13).
add_test(NAME app.interrupted_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interrupted_run_test.sh $<TARGET_FILE:cartpole> ${CMAKE_CURRENT_BINARY_DIR}/interrupted_run
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(app.interrupted_run PROPERTIES LABELS integration TIMEOUT 120)
add_test(NAME app.run_state_round_trip
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_state_round_trip_test.sh $<TARGET_FILE:cartpole> ${CMAKE_CURRENT_BINARY_DIR}/run_state_round_trip
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(app.run_state_round_trip PROPERTIES LABELS integration TIMEOUT 120)

# The catalogues of bad command lines and damaged run directories (tests/data/run_directories/),
# each with its completeness test.
# `cartpole margins` end to end (runs on two threads).
cartpole_add_test(NAME margins_command_test SOURCES margins_command_test.cc LIBS nlohmann_json::nlohmann_json
  LABELS integration threads)
target_compile_definitions(margins_command_test PRIVATE CARTPOLE_BINARY="$<TARGET_FILE:cartpole>")
add_dependencies(margins_command_test cartpole)

foreach(catalogue bad_command_lines_test bad_run_directories_test)
  cartpole_add_test(NAME ${catalogue} SOURCES ${catalogue}.cc LIBS cartpole::commands LABELS integration)
  target_compile_definitions(${catalogue} PRIVATE CARTPOLE_BINARY="$<TARGET_FILE:cartpole>")
  add_dependencies(${catalogue} cartpole)
endforeach()
