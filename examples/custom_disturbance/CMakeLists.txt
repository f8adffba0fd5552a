# A disturbance kind of your own, from a project outside the repository: configure it with
#   cmake -S examples/custom_disturbance -B build/custom_disturbance -DCMAKE_PREFIX_PATH=<cartpole prefix>
# tests/package/ builds and runs it against a temporary install (package.custom_disturbance).
cmake_minimum_required(VERSION 3.25)
project(custom_disturbance LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(cartpole 0.1 REQUIRED)

add_executable(custom_disturbance main.cc)
target_link_libraries(custom_disturbance PRIVATE cartpole::run)
target_compile_options(custom_disturbance PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion)
target_compile_definitions(custom_disturbance PRIVATE
  CUSTOM_DISTURBANCE_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/pivot_torque_push.yaml")
