# The controllers library. It links only the signal types and Eigen: no plant, no engine, so a
# controller can only see the sensed state it is given. tests/controllers/ checks the #include
# lines of every file here against the same boundary (controller_include_boundary test).
cartpole_add_library(controllers
  SOURCES controller.cc config_field.cc
          pct_rbfn/rbf_network.cc pct_rbfn/pct_rbfn_config.cc pct_rbfn/pct_rbfn_controller.cc
          baselines/cart_pole_linear_model.cc baselines/riccati.cc baselines/lqr_controller.cc baselines/excited_lqr_controller.cc
          baselines/pd_controller.cc baselines/zero_force_controller.cc
          plugin/plugin_library.cc plugin/plugin_controller.cc plugin/plugin_output.cc
          builtin_controllers.cc controller_registry.cc
  PUBLIC cartpole::core Eigen3::Eigen
  # dlopen/dlsym for runtime-loaded controller plugins (plugin/plugin_library.cc).
  PRIVATE ${CMAKE_DL_LIBS})
