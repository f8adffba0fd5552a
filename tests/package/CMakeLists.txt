# The installed package as a consumer sees it (label `package`). package.install installs this
# build tree into a temporary prefix and checks the installed CMake files; the others use that
# prefix: examples/custom_controller and examples/custom_disturbance configured, built (same
# compiler) and run against it on the installed model, and the installed `cartpole` run on an installed scenario from outside the
# source tree. It installs what the build produced, so it needs a complete build (ctest runs after
# one). fmt's and Box2D's find-package tests work the same way. The asan preset leaves this label
# out: the consumer is built with its own flags, not -fsanitize, so it cannot link the instrumented
# libraries; apart from the example's own controller, what these tests run is library code that
# the rest of the suite runs under ASan already.
set(package_script ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set(package_arguments
  -DBUILD_DIR=${PROJECT_BINARY_DIR}
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
  -DBINDIR=${CMAKE_INSTALL_BINDIR}
  -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
  -DINCLUDEDIR=${CMAKE_INSTALL_INCLUDEDIR}
  -DDATADIR=${CMAKE_INSTALL_DATADIR}
  -DGENERATOR=${CMAKE_GENERATOR}
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DCXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
  -DBUILD_TYPE=$<CONFIG>
  "-DEIGEN_INCLUDE_DIR=$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>")

foreach(step install custom_controller custom_disturbance installed_cli installed_headers)
  add_test(NAME package.${step} COMMAND ${CMAKE_COMMAND} ${package_arguments} -DSTEP=${step} -P ${package_script})
  set_tests_properties(package.${step} PROPERTIES LABELS package TIMEOUT 600)
endforeach()
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP cartpole_installed)
set_tests_properties(package.custom_controller package.custom_disturbance package.installed_cli package.installed_headers PROPERTIES FIXTURES_REQUIRED cartpole_installed)
# The installed Python package (python/), imported by the interpreter it was built for.
if(CARTPOLE_PYTHON_BUILT AND CARTPOLE_BUILD_PYTHON_MODULE)
  add_test(NAME package.installed_python COMMAND ${CMAKE_COMMAND} ${package_arguments} -DSTEP=installed_python
    -DPYTHON=${Python3_EXECUTABLE} -DPYTHON_SITE=${CARTPOLE_PYTHON_INSTALL_DIR} -P ${package_script})
  set_tests_properties(package.installed_python PROPERTIES LABELS "package;python" TIMEOUT 600
    FIXTURES_REQUIRED cartpole_installed)
endif()
