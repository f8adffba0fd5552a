# The controllers library. It links only the signal types and Eigen: no plant, no engine, so a
# controller can only see the sensed state it is given. tests/controllers/ checks the #include
# lines of every file here against the same boundary (controller_include_boundary test).
add_library(cartpole_controllers
  config_field.cc
  pct_rbfn/rbf_network.cc
  pct_rbfn/pct_rbfn_config.cc
  pct_rbfn/pct_rbfn_controller.cc
  baselines/cart_pole_linear_model.cc
  baselines/riccati.cc
  baselines/lqr_controller.cc
  baselines/pd_controller.cc
)
add_library(cartpole::controllers ALIAS cartpole_controllers)
target_link_libraries(cartpole_controllers
  PUBLIC cartpole::signals Eigen3::Eigen
  PRIVATE cartpole_warnings)
