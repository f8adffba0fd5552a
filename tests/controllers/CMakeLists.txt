# Tests of the controllers library. The closed-loop helper links the closed-form plant: tests may,
# the library may not (the include-boundary checks below enforce that for controllers/).
add_library(cartpole_controllers_closed_loop STATIC closed_loop.cc)
target_include_directories(cartpole_controllers_closed_loop PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cartpole_controllers_closed_loop
  PUBLIC cartpole::controllers cartpole::plant
  PRIVATE cartpole_warnings)

cartpole_add_test(NAME config_field_test SOURCES config_field_test.cc
  LIBS cartpole::controllers LABELS unit)
cartpole_add_test(NAME rbf_network_test SOURCES pct_rbfn/rbf_network_test.cc
  LIBS cartpole::controllers LABELS unit)
cartpole_add_test(NAME pct_rbfn_config_test SOURCES pct_rbfn/pct_rbfn_config_test.cc
  LIBS cartpole::controllers LABELS unit)
cartpole_add_test(NAME pct_rbfn_controller_test SOURCES pct_rbfn/pct_rbfn_controller_test.cc
  LIBS cartpole_controllers_closed_loop LABELS unit)
cartpole_add_test(NAME pct_rbfn_extensions_test SOURCES pct_rbfn/pct_rbfn_extensions_test.cc
  LIBS cartpole_controllers_closed_loop LABELS unit)
cartpole_add_test(NAME pct_rbfn_closed_loop_test SOURCES pct_rbfn/pct_rbfn_closed_loop_test.cc
  LIBS cartpole_controllers_closed_loop LABELS integration)
cartpole_add_test(NAME cart_pole_linear_model_test SOURCES baselines/cart_pole_linear_model_test.cc
  LIBS cartpole_controllers_closed_loop LABELS unit)
cartpole_add_test(NAME riccati_test SOURCES baselines/riccati_test.cc
  LIBS cartpole::controllers LABELS unit)
cartpole_add_test(NAME lqr_controller_test SOURCES baselines/lqr_controller_test.cc
  LIBS cartpole_controllers_closed_loop LABELS unit)
cartpole_add_test(NAME excited_lqr_controller_test SOURCES baselines/excited_lqr_controller_test.cc
  LIBS cartpole_controllers_closed_loop LABELS unit)
cartpole_add_test(NAME pd_controller_test SOURCES baselines/pd_controller_test.cc
  LIBS cartpole_controllers_closed_loop LABELS unit)
# Controllers loaded from shared libraries: the example plugin and the bad plugins.
add_subdirectory(plugin)

# The controller boundary: every #include under controllers/ must be Eigen, the standard library,
# controllers/... or the signal types. The fixtures prove the scanner can fail.
set(boundary_script ${CMAKE_CURRENT_SOURCE_DIR}/check_include_boundary.cmake)
set(boundary_fixtures ${CMAKE_CURRENT_SOURCE_DIR}/data/include_boundary)
add_test(NAME controller_include_boundary
  COMMAND ${CMAKE_COMMAND} -DSCAN_DIR=${PROJECT_SOURCE_DIR}/controllers -P ${boundary_script})
add_test(NAME controller_include_boundary_public_headers
  COMMAND ${CMAKE_COMMAND} -DSCAN_DIR=${PROJECT_SOURCE_DIR}/include/cartpole/controllers -P ${boundary_script})
add_test(NAME controller_include_boundary_accepts_allowed_fixture
  COMMAND ${CMAKE_COMMAND} -DSCAN_DIR=${boundary_fixtures}/allowed -P ${boundary_script})
add_test(NAME controller_include_boundary_rejects_forbidden_fixture
  COMMAND ${CMAKE_COMMAND} -DSCAN_DIR=${boundary_fixtures}/forbidden -P ${boundary_script})
# Must fail, and for the right reasons: both forbidden lines named with file and line.
set_tests_properties(controller_include_boundary_rejects_forbidden_fixture PROPERTIES
  PASS_REGULAR_EXPRESSION
  "uses_plant_and_bullet.cc:6: forbidden #include \"cartpole/plant/plant.h\".*uses_plant_and_bullet.cc:7: forbidden #include <btBulletDynamicsCommon.h>.*2 forbidden #include line")
set_tests_properties(controller_include_boundary controller_include_boundary_public_headers
  controller_include_boundary_accepts_allowed_fixture
  controller_include_boundary_rejects_forbidden_fixture PROPERTIES LABELS unit)
