# A project of its own that uses an installed cartpole: configure it with
#   cmake -S examples/custom_controller -B build/custom_controller -DCMAKE_PREFIX_PATH=<cartpole prefix>
# (no CMAKE_PREFIX_PATH needed when cartpole is installed under /usr/local). tests/package/ builds
# and runs it against a temporary install.
cmake_minimum_required(VERSION 3.25)
project(custom_controller LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(cartpole 0.1 REQUIRED)

add_executable(custom_controller main.cc)
# cartpole::run brings the scenario loader, the plants, the simulator, the metrics and the outputs.
target_link_libraries(custom_controller PRIVATE cartpole::run)
target_compile_options(custom_controller PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
target_compile_definitions(custom_controller PRIVATE
  CUSTOM_CONTROLLER_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/sliding_mode_balance.yaml")
