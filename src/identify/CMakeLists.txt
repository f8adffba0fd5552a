# System identification (cartpole identify): log readers, the multiple-shooting fit with Ceres,
# its statistics, the Bullet replay and the outputs. Not part of the installed package (its
# headers stay in src/identify/), so Ceres is a dependency of the tool only.
find_package(Ceres REQUIRED)
add_library(cartpole_identify
  bullet_replay.cc csv_log.cc experiment_design.cc experiment_log.cc fit_statistics.cc holdout_check.cc identification.cc
  identification_outputs.cc identification_parameters.cc identification_report.cc plant_prediction.cc reduced_cart_pole.cc
  run_directory_log.cc shooting_problem.cc)
add_library(cartpole::identify ALIAS cartpole_identify)
target_link_libraries(cartpole_identify
  PUBLIC cartpole::run cartpole::plant cartpole::model Ceres::ceres nlohmann_json::nlohmann_json
  PRIVATE cartpole::report
  PRIVATE cartpole_warnings)
target_include_directories(cartpole_identify PUBLIC ${PROJECT_SOURCE_DIR})
