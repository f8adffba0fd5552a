# The Python module `cartpole` (docs/python.md): a package directory holding the pybind11
# extension _cartpole (python/src/), the pure-Python parts (python/cartpole/) and the type stubs.
# The top CMakeLists.txt adds this directory when cmake/CartpolePython.cmake found Python 3 and
# pybind11.


# The package as Python imports it, in the build tree (tests put this directory on PYTHONPATH).
set(CARTPOLE_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/cartpole)
set(CARTPOLE_PYTHON_PATH ${PROJECT_BINARY_DIR}/python PARENT_SCOPE)

# A Controller holding a Python object: shared by the extension and by the embedded interpreter of
# the `cartpole` command (controller type python).
add_library(cartpole_python_controller STATIC src/python_controller.cc src/python_controller_type.cc)
target_link_libraries(cartpole_python_controller PUBLIC cartpole::controllers pybind11::pybind11 PRIVATE cartpole_warnings)
target_include_directories(cartpole_python_controller PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(cartpole_python_controller PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden)

# The interpreter the `cartpole` command embeds for controller type python, started on first use.
add_library(cartpole_python_embed STATIC src/embedded_interpreter.cc)
target_link_libraries(cartpole_python_embed PUBLIC cartpole_python_controller pybind11::embed PRIVATE cartpole_warnings)
# Hidden, as pybind11 makes its own types (objects held in members must not be more visible).
set_target_properties(cartpole_python_embed PROPERTIES CXX_VISIBILITY_PRESET hidden)

if(CARTPOLE_BUILD_PYTHON_MODULE)
  pybind11_add_module(cartpole_python_module MODULE NO_EXTRAS
    src/module.cc
    src/scenario_core.cc
    src/scenario_binding.cc
    src/run_binding.cc
    src/tape_arrays.cc
    src/stepwise_simulation.cc
    src/simulation_binding.cc
    src/vector_simulation.cc
    src/vector_binding.cc
    src/frame_binding.cc
    src/video_writer_binding.cc
    src/campaign_binding.cc)
  if(CARTPOLE_WITH_RENDER)
    target_link_libraries(cartpole_python_module PRIVATE cartpole::render)
  endif()
  target_compile_definitions(cartpole_python_module PRIVATE CARTPOLE_WITH_RENDER=$<BOOL:${CARTPOLE_WITH_RENDER}>)
  target_link_libraries(cartpole_python_module PRIVATE cartpole_python_controller cartpole::run cartpole::campaign cartpole_warnings)
  set_target_properties(cartpole_python_module PROPERTIES OUTPUT_NAME _cartpole
    LIBRARY_OUTPUT_DIRECTORY ${CARTPOLE_PYTHON_PACKAGE_DIR} CXX_VISIBILITY_PRESET hidden)
endif()

# The pure-Python parts and the stubs, beside the extension (configure_file re-copies on change).
set(cartpole_python_files __init__.py campaign.py gym.py vector_env.py spaces.py _cartpole.pyi vector_env.pyi py.typed)
foreach(file IN LISTS cartpole_python_files)
  configure_file(cartpole/${file} ${CARTPOLE_PYTHON_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

# Installed into the interpreter's own site directory under the prefix (Debian's python3 with
# prefix /usr/local: lib/python3.X/dist-packages, on its default sys.path), as a path relative to
# the prefix so that `cmake --install --prefix` moves it too. CARTPOLE_PYTHON_INSTALL_DIR overrides.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c [=[
import os, sys, sysconfig
prefix = os.path.abspath(sys.argv[1])
own = sysconfig.get_path("platlib")
if os.path.commonpath([own, prefix]) != prefix:
    own = sysconfig.get_path("platlib", "posix_prefix", vars={"base": prefix, "platbase": prefix})
print(os.path.relpath(own, prefix), end="")
]=] ${CMAKE_INSTALL_PREFIX}
  OUTPUT_VARIABLE cartpole_python_site RESULT_VARIABLE cartpole_python_site_result)
if(NOT cartpole_python_site_result EQUAL 0)
  message(FATAL_ERROR "cartpole: ${Python3_EXECUTABLE} could not name its site directory under ${CMAKE_INSTALL_PREFIX}")
endif()
set(CARTPOLE_PYTHON_INSTALL_DIR ${cartpole_python_site} CACHE STRING
  "Where the Python package cartpole is installed, relative to the prefix")
if(CARTPOLE_BUILD_PYTHON_MODULE)
  install(TARGETS cartpole_python_module LIBRARY DESTINATION ${CARTPOLE_PYTHON_INSTALL_DIR}/cartpole)
endif()
foreach(file IN LISTS cartpole_python_files)
  install(FILES cartpole/${file} DESTINATION ${CARTPOLE_PYTHON_INSTALL_DIR}/cartpole)
endforeach()
