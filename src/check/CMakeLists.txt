# Golden-file regression checks of a run's metrics, their update, and JUnit XML.
add_library(cartpole_check golden.cc golden_check.cc golden_update.cc junit_xml.cc)
add_library(cartpole::check ALIAS cartpole_check)
target_link_libraries(cartpole_check
  PUBLIC cartpole::core nlohmann_json::nlohmann_json
  PRIVATE cartpole::io tinyxml2::tinyxml2 cartpole_warnings)
