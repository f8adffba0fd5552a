cartpole_add_test(NAME cart_pole_geometry_test SOURCES cart_pole_geometry_test.cc
  LIBS cartpole::model LABELS unit)
cartpole_add_test(NAME urdf_loader_test SOURCES urdf_loader_test.cc
  LIBS cartpole::model LABELS unit)
cartpole_add_test(NAME mesh_uri_test SOURCES mesh_uri_test.cc
  LIBS cartpole::model LABELS unit)
cartpole_add_test(NAME urdf_source_map_test SOURCES urdf_source_map_test.cc
  LIBS cartpole::model LABELS unit)
cartpole_add_test(NAME urdf_source_checks_test SOURCES urdf_source_checks_test.cc
  LIBS cartpole::model LABELS unit)
# Tests the private urdfdom wrapper directly, so it needs urdfdom's headers too.
cartpole_add_test(NAME urdfdom_parse_test SOURCES urdfdom_parse_test.cc
  LIBS cartpole::model urdfdom::urdfdom_model LABELS unit)
cartpole_add_test(NAME derive_cart_pole_test SOURCES derive_cart_pole_test.cc
  LIBS cartpole::model LABELS unit)
cartpole_add_test(NAME model_overrides_test SOURCES model_overrides_test.cc
  LIBS cartpole::model LABELS unit)
