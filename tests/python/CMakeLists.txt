# The Python module's tests (pytest, Debian's python3-pytest), one ctest per file, run from the
# repository top with the build tree's package first on the path (label python).
#
# Label python_module as well: these load the extension into python3. The asan preset excludes
# that label, since an uninstrumented python3 cannot load a module built with -fsanitize=address
# (the ASan runtime must come first in the process); the module's C++ code is the library code the
# rest of the suite runs under ASan, and the embedded-interpreter tests (label python only) run
# the instrumented `cartpole` command with Python inside it.
file(GLOB python_test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file IN LISTS python_test_files)
  get_filename_component(name ${test_file} NAME_WE)
  # Without the extension module (CARTPOLE_BUILD_PYTHON_MODULE=OFF, the asan preset) only the
  # embedded-interpreter tests can run.
  if(NOT CARTPOLE_BUILD_PYTHON_MODULE AND NOT name MATCHES "^test_embedded_")
    continue()
  endif()
  add_test(NAME python.${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # test_embedded_*: the `cartpole` command's own interpreter only (no extension loaded).
  set(labels python python_module)
  if(name MATCHES "^test_embedded_")
    set(labels python)
  endif()
  set_tests_properties(python.${name} PROPERTIES LABELS "${labels}" TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CARTPOLE_PYTHON_PATH};CARTPOLE_EXE=$<TARGET_FILE:cartpole>;PYTHONDONTWRITEBYTECODE=1")
endforeach()
