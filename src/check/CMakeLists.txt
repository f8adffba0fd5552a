# Golden-file regression checks of a run's metrics, their update, and JUnit XML.
cartpole_add_library(check
  SOURCES golden.cc golden_check.cc golden_update.cc junit_xml.cc check_record.cc
  PUBLIC cartpole::core nlohmann_json::nlohmann_json
  PRIVATE cartpole::io tinyxml2::tinyxml2)
