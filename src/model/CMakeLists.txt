cartpole_add_library(model
  SOURCES cart_pole_geometry.cc derive_cart_pole.cc mesh_uri.cc model_description.cc urdf_loader.cc
          model_overrides.cc urdf_source_checks.cc
          urdf_source_map.cc urdfdom_parse.cc
  PUBLIC cartpole::core Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2)
