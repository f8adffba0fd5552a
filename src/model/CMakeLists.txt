add_library(cartpole_model
  cart_pole_geometry.cc
  model_description.cc
  urdf_loader.cc
  urdf_source_checks.cc
  urdf_source_map.cc
  urdfdom_parse.cc
)
add_library(cartpole::model ALIAS cartpole_model)
target_link_libraries(cartpole_model
  PUBLIC cartpole::core Eigen3::Eigen
  PRIVATE cartpole_warnings urdfdom::urdfdom_model tinyxml2::tinyxml2)
