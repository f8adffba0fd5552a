# Python 3 (python3-dev) and pybind11 (pybind11-dev) for the Python module (python/) and the
# embedded interpreter of controller type python. Sets CARTPOLE_PYTHON_BUILT; without them the
# rest of cartpole builds as before, and says so.
#
# Debian's interpreter unless told otherwise (-DPython3_EXECUTABLE=...): its dist-packages hold
# python3-numpy and python3-pytest, which an interpreter earlier on PATH (a pyenv shim, a
# virtualenv) may lack.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module Development.Embed)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
if(Python3_FOUND AND pybind11_FOUND)
  set(CARTPOLE_PYTHON_BUILT ON)
  set(CARTPOLE_PYTHON_PATH ${PROJECT_BINARY_DIR}/python)  # the build tree's package's parent
else()
  set(CARTPOLE_PYTHON_BUILT OFF)
  message(STATUS "cartpole: the Python module is not built (it needs python3-dev and pybind11-dev)")
endif()
