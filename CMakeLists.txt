cmake_minimum_required(VERSION 3.25)
project(cartpole VERSION 0.1.0 DESCRIPTION "Physics-engine-in-the-loop cart-pole simulator" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
include(cmake/CartpoleLibrary.cmake)

option(CARTPOLE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI)" OFF)
# A project that adds cartpole as a subdirectory (or FetchContent) gets the libraries only.
option(CARTPOLE_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(CARTPOLE_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
# A consumer that only simulates needs neither OSMesa, libav, FreeType, libpng (render/) nor
# PLplot (src/plot/); the CLI then refuses --video, render, --plots and plot with a message.
option(CARTPOLE_WITH_RENDER "Build render/ (videos of runs)" ON)
option(CARTPOLE_WITH_PLOTS "Build src/plot/ (the paper's figures)" ON)

# Warnings apply to our targets only (not to the dependencies' headers, which are SYSTEM).
add_library(cartpole_warnings INTERFACE)
target_compile_options(cartpole_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)
if(CARTPOLE_WARNINGS_AS_ERRORS)
  target_compile_options(cartpole_warnings INTERFACE -Werror)
endif()

# --- Dependencies (all from Debian 12; scripts/setup.sh installs them) ---
find_package(PkgConfig REQUIRED)
# The double-precision Bullet. find_package(Bullet) would silently give the float build.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

# libFuzzer targets of the input readers (tests/fuzz/, run by scripts/fuzz.sh). The asan preset
# turns them on, so one instrumented build serves both the sanitized suite and the fuzzers: every
# cartpole library is then also instrumented for coverage (fuzzer-no-link: counters only, no
# libFuzzer runtime in the test executables); the Debian dependencies are not (their bugs are not
# ours to find here).
option(CARTPOLE_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(CARTPOLE_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CARTPOLE_BUILD_FUZZERS needs clang (configure with CC=clang CXX=clang++), "
      "got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The Python module `cartpole` and controller type python (python/, docs/python.md), when Python 3
# and pybind11 are found; src/app links the embedded interpreter then.
option(CARTPOLE_WITH_PYTHON "Build the Python module (python/) when python3-dev and pybind11-dev are found" ON)
# OFF builds controller type python (the embedded interpreter) without the extension module: the
# asan preset, whose ctest cannot load an instrumented module into an uninstrumented python3
# anyway (label python_module), saves compiling it.
option(CARTPOLE_BUILD_PYTHON_MODULE "With CARTPOLE_WITH_PYTHON: also build the extension module" ON)
set(CARTPOLE_PYTHON_BUILT OFF)
if(CARTPOLE_WITH_PYTHON)
  include(cmake/CartpolePython.cmake)
endif()

add_subdirectory(controllers)
add_subdirectory(src)
if(CARTPOLE_WITH_RENDER)
  add_subdirectory(render)
endif()
if(CARTPOLE_PYTHON_BUILT)
  add_subdirectory(python)
endif()
include(cmake/CartpoleInstall.cmake)

if(CARTPOLE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(CARTPOLE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

if(CARTPOLE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
