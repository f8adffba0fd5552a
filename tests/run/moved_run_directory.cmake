# A run directory is self-contained: run a scenario on a model in a temporary place, delete that
# model, move the run directory and copy it elsewhere; `cartpole render`, `plot`, `check` and a
# re-run of its scenario.yaml then work on both, and a changed model copy is refused by render and
# plot with the file and both digests.
# cmake -DCARTPOLE=<binary> -DOUT=<scratch dir> -DWITH_RENDER=0|1 -DWITH_PLOTS=0|1 -P moved_run_directory.cmake
# (run from the repository top).
cmake_minimum_required(VERSION 3.25)

# Runs cartpole with ARGN and fails unless it exits with `expected`; its stdout and stderr are left
# in <name>_output and <name>_errors.
function(run_cartpole name expected)
  execute_process(COMMAND ${CARTPOLE} ${ARGN} RESULT_VARIABLE exit_code OUTPUT_VARIABLE output ERROR_VARIABLE errors)
  message(STATUS "cartpole ${ARGN}: exit ${exit_code}\n${output}${errors}")
  if(NOT exit_code STREQUAL "${expected}")
    message(FATAL_ERROR "${name}: expected exit code ${expected} from cartpole ${ARGN}, got '${exit_code}':\n${errors}")
  endif()
  set(${name}_output "${output}" PARENT_SCOPE)
  set(${name}_errors "${errors}" PARENT_SCOPE)
endfunction()

function(require_same_file a b)
  file(SHA256 ${a} digest_a)
  file(SHA256 ${b} digest_b)
  if(NOT digest_a STREQUAL digest_b)
    message(FATAL_ERROR "${b} differs from ${a}")
  endif()
endfunction()

file(REMOVE_RECURSE ${OUT})
set(temporary_model ${OUT}/elsewhere/cartpole.urdf)
file(COPY models/cartpole.urdf DESTINATION ${OUT}/elsewhere)
run_cartpole(run 0 run scenarios/lqr_balance.yaml --out ${OUT}/run --quiet
  --set model=${temporary_model} --set duration=1)

# The copy, its digest in run.json, and scenario.yaml naming it relative to the directory.
file(SHA256 models/cartpole.urdf original_digest)
file(SHA256 ${OUT}/run/model/cartpole.urdf copy_digest)
file(READ ${OUT}/run/run.json run_json)
string(JSON recorded_file GET "${run_json}" model file)
string(JSON recorded_digest GET "${run_json}" model sha256)
if(NOT recorded_file STREQUAL "model/cartpole.urdf" OR NOT recorded_digest STREQUAL copy_digest OR
   NOT copy_digest STREQUAL original_digest)
  message(FATAL_ERROR "run.json records ${recorded_file} ${recorded_digest}; the copy's SHA-256 is ${copy_digest}, "
    "the original's ${original_digest}")
endif()
file(READ ${OUT}/run/scenario.yaml resolved)
if(NOT resolved MATCHES "\nmodel: model/cartpole.urdf\n")
  message(FATAL_ERROR "scenario.yaml must name the model copy relative to the run directory:\n${resolved}")
endif()

# Nothing outside the run directory is left, and the directory is elsewhere under two names.
file(REMOVE_RECURSE ${OUT}/elsewhere)
file(RENAME ${OUT}/run ${OUT}/moved)
file(COPY ${OUT}/moved/ DESTINATION ${OUT}/far/away/copied)
set(golden ${OUT}/golden.json)
file(WRITE ${golden} [=[{"scenario": "lqr_balance", "status": "completed", "metrics": {
  "theta_peak_abs": {"expected": 0.2, "rel_tol": 0.001, "why": "theta0 of lqr_balance"}}}]=])

foreach(dir ${OUT}/moved ${OUT}/far/away/copied)
  if(WITH_RENDER)
    run_cartpole(render 0 render ${dir} --width 64 --height 48 --fps 5)
    if(NOT EXISTS ${dir}/video.mp4)
      message(FATAL_ERROR "render wrote no ${dir}/video.mp4")
    endif()
  endif()
  if(WITH_PLOTS)
    run_cartpole(plot 0 plot ${dir} --size 320x240 --format png)
    if(NOT EXISTS ${dir}/plots/pole_angle.png)
      message(FATAL_ERROR "plot wrote no ${dir}/plots/pole_angle.png")
    endif()
  endif()
  run_cartpole(check 0 check ${dir} --golden ${golden})
  # The scenario.yaml of the moved directory reproduces the run bit for bit.
  run_cartpole(rerun 0 run ${dir}/scenario.yaml --out ${dir}_rerun --quiet)
  foreach(file telemetry.csv metrics.json scenario.yaml model/cartpole.urdf)
    require_same_file(${dir}/${file} ${dir}_rerun/${file})
  endforeach()
endforeach()

# A changed model copy: render and plot refuse it, naming the file and both digests.
set(tampered ${OUT}/far/away/copied)
file(APPEND ${tampered}/model/cartpole.urdf "<!-- changed -->\n")
file(SHA256 ${tampered}/model/cartpole.urdf tampered_digest)
set(expected_message "error: ${tampered}/model/cartpole.urdf: SHA-256 differs from the one recorded in "
  "${tampered}/run.json (recorded ${original_digest}, actual ${tampered_digest})")
string(JOIN "" expected_message ${expected_message})
set(refusing)
if(WITH_RENDER)
  list(APPEND refusing render)
endif()
if(WITH_PLOTS)
  list(APPEND refusing plot)
endif()
foreach(command ${refusing})
  run_cartpole(${command} 1 ${command} ${tampered})
  string(FIND "${${command}_errors}" "${expected_message}" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "${command} of a changed model copy must say\n  ${expected_message}\ngot\n  ${${command}_errors}")
  endif()
endforeach()
