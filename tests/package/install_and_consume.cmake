# cmake -DSTEP=install|custom_controller|installed_cli|installed_python -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=...
#       -DBINDIR=... -DLIBDIR=... -DINCLUDEDIR=... -DDATADIR=... -DGENERATOR=... -DCXX_COMPILER=...
#       [-DCXX_COMPILER_LAUNCHER=...] [-DBUILD_TYPE=...] [-DPYTHON=... -DPYTHON_SITE=...] -P install_and_consume.cmake
# One step of the package test (tests/package/CMakeLists.txt); every step works in WORK_DIR, with the
# installed tree in WORK_DIR/prefix.
cmake_minimum_required(VERSION 3.25)
set(prefix ${WORK_DIR}/prefix)

function(fail)
  string(JOIN "" text ${ARGN})
  message(FATAL_ERROR "package.${STEP}: ${text}")
endfunction()

# Runs a command in WORK_DIR (outside the source and build trees); fails unless it exits with
# `expected_exit`. Sets <prefix>_output in the caller to its stdout and stderr.
function(run_command name expected_exit)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK_DIR}
    RESULT_VARIABLE exit OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "$ ${ARGN}\n${out}${err}")
  if(NOT exit STREQUAL expected_exit)
    string(JOIN " " command ${ARGN})
    fail("${name}: expected exit code ${expected_exit}, got ${exit} from: ${command}\n${out}${err}")
  endif()
  set(${name}_output "${out}${err}" PARENT_SCOPE)
endfunction()

function(require_match name regex text)
  if(NOT text MATCHES "${regex}")
    fail("${name}: expected output matching '${regex}', got:\n${text}")
  endif()
endfunction()

function(require_file path)
  if(NOT EXISTS ${path})
    fail("expected ${path} to exist")
  endif()
endfunction()

# Configures examples/<name> in `build` afresh, with the same compiler, finding cartpole only
# through the prefix (and failing if it found another installed cartpole).
function(configure_example name build)
  file(REMOVE_RECURSE ${build})
  set(configure ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/${name} -B ${build} -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_COMPILE_WARNING_AS_ERROR=ON)
  if(BUILD_TYPE)
    list(APPEND configure -DCMAKE_BUILD_TYPE=${BUILD_TYPE})
  endif()
  if(CXX_COMPILER_LAUNCHER)
    list(APPEND configure -DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_COMPILER_LAUNCHER})
  endif()
  run_command(configure 0 ${configure})
  file(STRINGS ${build}/CMakeCache.txt found_dir REGEX "^cartpole_DIR:")
  if(NOT found_dir STREQUAL "cartpole_DIR:PATH=${prefix}/${LIBDIR}/cmake/cartpole")
    fail("configured against ${found_dir}, expected the package in ${prefix}")
  endif()
endfunction()

if(STEP STREQUAL "install")
  file(REMOVE_RECURSE ${WORK_DIR})
  file(MAKE_DIRECTORY ${WORK_DIR})
  # Fails with "file INSTALL cannot find ..." if the build tree is incomplete.
  set(install ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
  if(BUILD_TYPE)
    list(APPEND install --config ${BUILD_TYPE})
  endif()
  run_command(install 0 ${install})

  set(cmake_dir ${prefix}/${LIBDIR}/cmake/cartpole)
  foreach(file ${BINDIR}/cartpole ${LIBDIR}/libcartpole_core.a ${LIBDIR}/libcartpole_run.a
               ${LIBDIR}/cmake/cartpole/cartpoleConfig.cmake ${LIBDIR}/cmake/cartpole/cartpoleConfigVersion.cmake
               ${LIBDIR}/cmake/cartpole/cartpoleTargets.cmake ${INCLUDEDIR}/cartpole/run/scenario_run.h
               ${INCLUDEDIR}/cartpole/controllers/table_controller_type.h
               ${DATADIR}/cartpole/models/cartpole.urdf ${DATADIR}/cartpole/scenarios/lqr_balance.yaml)
    require_file(${prefix}/${file})
  endforeach()

  # The installed package must not lean on the trees it was built from, nor on where it was
  # installed (it is relocatable), and the private warning flags must not reach consumers.
  file(GLOB_RECURSE installed_text ${cmake_dir}/*.cmake ${prefix}/${INCLUDEDIR}/*.h)
  foreach(file ${installed_text})
    file(READ ${file} text)
    foreach(path ${BUILD_DIR} ${SOURCE_DIR} ${prefix})
      string(FIND "${text}" "${path}" at)
      if(NOT at EQUAL -1)
        fail("${file} names the path ${path}")
      endif()
    endforeach()
  endforeach()
  file(GLOB target_files ${cmake_dir}/cartpoleTargets*.cmake)
  foreach(file ${target_files})
    file(READ ${file} text)
    if(text MATCHES "cartpole_warnings")
      fail("${file} exports the private target cartpole_warnings (link it through $<BUILD_INTERFACE:...>)")
    endif()
  endforeach()
  message(STATUS "installed into ${prefix}: ${BINDIR}/cartpole, libraries, headers, CMake package, models, scenarios")

elseif(STEP STREQUAL "custom_controller")
  # A fresh consumer build with the same compiler, finding cartpole only through the prefix.
  set(example_build ${WORK_DIR}/custom_controller_build)
  configure_example(custom_controller ${example_build})
  run_command(build 0 ${CMAKE_COMMAND} --build ${example_build})

  set(example ${example_build}/custom_controller)
  set(scenario ${SOURCE_DIR}/examples/custom_controller/sliding_mode_balance.yaml)
  set(model ${prefix}/${DATADIR}/cartpole/models/cartpole.urdf)
  set(out ${WORK_DIR}/custom_controller_run)
  run_command(balance 0 ${example} ${scenario} --model ${model} --out ${out})
  require_match(balance "registered controller types: [^\n]*sliding_mode" "${balance_output}")
  require_match(balance "controller 'sliding_mode' from the registry:\n  status     completed" "${balance_output}")
  require_match(balance "run_scenario\\(scenario, &controller\\)[^\n]*\n  status     completed" "${balance_output}")
  foreach(file telemetry.csv metrics.json run.json scenario.yaml)
    require_file(${out}/${file})
  endforeach()
  file(READ ${out}/scenario.yaml resolved)
  require_match(resolved "type: sliding_mode" "${resolved}")
  # The run directory carries its model; scenario.yaml names that copy, relative to it.
  require_match(resolved "\nmodel: model/cartpole.urdf\n" "${resolved}")
  require_file(${out}/model/cartpole.urdf)
  # telemetry.csv carries the example's own channels.
  file(STRINGS ${out}/telemetry.csv header LIMIT_COUNT 1)
  require_match(telemetry "ctrl_surface" "${header}")

  # The verdict can say no: without the reaching law nothing drives s to 0, the pole falls, and
  # the example exits 3.
  run_command(unbalanced 3 ${example} ${scenario} --model ${model} --out ${WORK_DIR}/custom_controller_unbalanced
    --set controller.reaching_gain=0 --set controller.switching_gain=0)
  require_match(unbalanced "from the registry:\n[^\n]*\n[^\n]*settling time never[^v]*verdict    did not balance"
    "${unbalanced_output}")

elseif(STEP STREQUAL "custom_disturbance")
  # A disturbance kind of the consumer's own (examples/custom_disturbance): one header and one
  # registration line, built against the installed headers only, run in a scenario that names it.
  set(example_build ${WORK_DIR}/custom_disturbance_build)
  configure_example(custom_disturbance ${example_build})
  run_command(build 0 ${CMAKE_COMMAND} --build ${example_build})
  set(example ${example_build}/custom_disturbance)
  set(model ${prefix}/${DATADIR}/cartpole/models/cartpole.urdf)
  run_command(push 0 ${example} --model ${model})
  require_match(push "pivot_torque_push: status completed, dist_push \\[N\\*m\\] = 0.5 while it acted" "${push_output}")
  # The kind's field table refuses a bad value like a built-in kind's, naming the key.
  run_command(bad_torque 1 ${example} --model ${model} --set "disturbances[0].torque=.inf")
  require_match(bad_torque "--set disturbances\\[0\\]\\.torque: expected a finite number \\[N\\*m\\]" "${bad_torque_output}")
  run_command(text_torque 1 ${example} --model ${model} --set "disturbances[0].torque=strong")
  require_match(text_torque "--set disturbances\\[0\\]\\.torque: expected a number \\[N\\*m\\], got 'strong'" "${text_torque_output}")

elseif(STEP STREQUAL "installed_cli")
  # The README's command line, as an installed program: scenarios and models from the prefix.
  set(out ${WORK_DIR}/installed_cli_run)
  file(REMOVE_RECURSE ${out})
  run_command(run 0 ${prefix}/${BINDIR}/cartpole run ${prefix}/${DATADIR}/cartpole/scenarios/lqr_balance.yaml
    --out ${out} --quiet)
  require_file(${out}/metrics.json)
  # The same numbers as the build tree's binary: the regression golden of this scenario.
  run_command(check 0 ${prefix}/${BINDIR}/cartpole check ${out} --golden ${SOURCE_DIR}/tests/golden/lqr_balance.json)

elseif(STEP STREQUAL "installed_python")
  # `import cartpole` from outside the trees, through the prefix's site directory only (a prefix
  # of /usr/local puts it on python3's default path; this temporary one needs PYTHONPATH).
  require_file(${prefix}/${PYTHON_SITE}/cartpole/_cartpole.pyi)
  set(script "import cartpole, cartpole.gym, sys
assert cartpole.__file__.startswith(sys.argv[1]), cartpole.__file__
s = cartpole.compile(sys.argv[2], overrides={'duration': 0.5})
r = cartpole.run(s, out='installed_python_run')
print(r.status, len(r.tape['t']))")
  run_command(python 0 ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${PYTHON_SITE} PYTHONDONTWRITEBYTECODE=1
    ${PYTHON} -c "${script}" ${prefix}/${PYTHON_SITE} ${prefix}/${DATADIR}/cartpole/scenarios/lqr_balance.yaml)
  require_match(python "^completed 501" "${python_output}")
  require_file(${WORK_DIR}/installed_python_run/telemetry.csv)

elseif(STEP STREQUAL "installed_headers")
  # The installed API is a small facade: at most 30 headers, each including only the standard
  # library, Eigen and other installed headers (no yaml-cpp, nlohmann, Bullet, OSMesa or SQLite
  # type reaches a user), and each compiling alone with only the prefix and Eigen on the path.
  include(${SOURCE_DIR}/tests/support/standard_headers.cmake)
  set(root ${prefix}/${INCLUDEDIR})
  file(GLOB_RECURSE headers RELATIVE ${root} ${root}/cartpole/*.h)
  list(LENGTH headers count)
  if(count EQUAL 0 OR count GREATER 30)
    fail("expected 1 to 30 installed headers, found ${count}: ${headers}")
  endif()
  set(scratch ${WORK_DIR}/installed_headers)
  file(REMOVE_RECURSE ${scratch})
  file(MAKE_DIRECTORY ${scratch})
  foreach(header IN LISTS headers)
    file(STRINGS ${root}/${header} lines REGEX "^[ \t]*#[ \t]*include")
    foreach(line IN LISTS lines)
      if(line MATCHES "#[ \t]*include[ \t]*<([^>]+)>")
        set(name ${CMAKE_MATCH_1})
        # The plugin ABI is C: stddef.h and stdint.h are its standard headers.
        if(NOT (name IN_LIST standard_headers OR name MATCHES "^Eigen/[A-Za-z]+$" OR
                (header STREQUAL "cartpole/controller_plugin.h" AND name MATCHES "^std(def|int)\\.h$")))
          fail("${header} includes <${name}>: an installed header may include only the standard library and Eigen")
        endif()
      elseif(line MATCHES "#[ \t]*include[ \t]*\"([^\"]+)\"")
        if(NOT EXISTS ${root}/${CMAKE_MATCH_1})
          fail("${header} includes \"${CMAKE_MATCH_1}\", which is not installed")
        endif()
      endif()
    endforeach()
    string(MAKE_C_IDENTIFIER ${header} stem)
    file(WRITE ${scratch}/${stem}.cc "#include <${header}>\n")
    run_command(compile_${stem} 0 ${CXX_COMPILER} -std=c++20 -fsyntax-only -Wall -Werror
      -I${root} -I${EIGEN_INCLUDE_DIR} ${scratch}/${stem}.cc)
  endforeach()
  message(STATUS "${count} installed headers, each compiling alone with the standard library and Eigen")

else()
  fail("unknown STEP '${STEP}' (expected install, custom_controller, installed_cli, installed_headers or installed_python)")
endif()
