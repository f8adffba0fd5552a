cartpole_add_test(NAME scenario_run_test SOURCES scenario_run_test.cc LIBS cartpole::run LABELS integration)
cartpole_add_test(NAME run_directory_test SOURCES run_directory_test.cc LIBS cartpole::run LABELS unit)
cartpole_add_test(NAME saved_run_test SOURCES saved_run_test.cc LIBS cartpole::run LABELS unit)

# End to end with the binary: a run directory moved and copied, its model deleted, is still
# rendered, plotted, checked and re-run; a changed model copy is refused.
add_test(NAME run.moved_run_directory
  COMMAND ${CMAKE_COMMAND} -DCARTPOLE=$<TARGET_FILE:cartpole> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/moved_run_directory
    -DWITH_RENDER=$<BOOL:${CARTPOLE_WITH_RENDER}> -DWITH_PLOTS=$<BOOL:${CARTPOLE_WITH_PLOTS}>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/moved_run_directory.cmake
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(run.moved_run_directory PROPERTIES LABELS integration TIMEOUT 120)
cartpole_add_test(NAME model_collection_test SOURCES model_collection_test.cc LIBS cartpole::run LABELS integration)
cartpole_add_test(NAME streamed_run_test SOURCES streamed_run_test.cc LIBS cartpole::run LABELS integration)
cartpole_add_test(NAME run_state_test SOURCES run_state_test.cc LIBS cartpole::run LABELS integration)
cartpole_add_test(NAME run_state_file_test SOURCES run_state_file_test.cc LIBS cartpole::run LABELS unit)
