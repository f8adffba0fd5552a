# The explicit regeneration path: a golden whose recorded theta_rms is wrong fails `cartpole check`
# (exit 2, FAIL row, JUnit XML with one failure); `cartpole check --update` rewrites it from the
# run, shows old -> new and keeps the tolerance and "why"; the check then passes.
# Invoked by ctest with -DCARTPOLE=<binary> -DOUT=<scratch dir>.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(golden ${OUT}/golden.json)
file(WRITE ${golden} [=[{"scenario": "paper_case1_analytic", "status": "completed", "metrics": {
  "theta_rms": {"expected": 0.02, "rel_tol": 0.03, "why": "recorded (deliberately wrong here)"},
  "theta_peak_abs": {"expected": 0.2, "rel_tol": 0.03, "why": "theta0", "reference": true}}}]=])

execute_process(COMMAND ${CARTPOLE} run scenarios/paper_case1_analytic.yaml --out ${OUT}/run --quiet
  RESULT_VARIABLE exit_code)
if(NOT exit_code EQUAL 0)
  message(FATAL_ERROR "cartpole run failed: ${exit_code}")
endif()

execute_process(COMMAND ${CARTPOLE} check ${OUT}/run --golden ${golden} --junit ${OUT}/junit.xml
  RESULT_VARIABLE exit_code OUTPUT_VARIABLE output)
message(STATUS "${output}")
if(NOT exit_code EQUAL 2 OR NOT output MATCHES "\ntheta_rms +[0-9.]+ +0\\.02 +±3 % +FAIL")
  message(FATAL_ERROR "the wrong golden must fail with a theta_rms FAIL row (exit ${exit_code})")
endif()
file(READ ${OUT}/junit.xml junit)
if(NOT junit MATCHES "tests=\"4\" failures=\"1\"" OR NOT junit MATCHES "<failure message=\"off by")
  message(FATAL_ERROR "JUnit XML must report 4 tests, 1 failure:\n${junit}")
endif()

execute_process(COMMAND ${CARTPOLE} check ${OUT}/run --golden ${golden} --update
  RESULT_VARIABLE exit_code OUTPUT_VARIABLE output)
message(STATUS "${output}")
if(NOT exit_code EQUAL 0 OR NOT output MATCHES "theta_rms: 0\\.02 -> 0\\.0129" OR
   NOT output MATCHES "theta_peak_abs: 0\\.2 kept \\(reference value")
  message(FATAL_ERROR "--update must show old -> new and keep the reference value (exit ${exit_code})")
endif()
file(READ ${golden} updated)
if(NOT updated MATCHES "\"rel_tol\": 0\\.03" OR NOT updated MATCHES "deliberately wrong here")
  message(FATAL_ERROR "--update must keep tolerances and why:\n${updated}")
endif()

execute_process(COMMAND ${CARTPOLE} check ${OUT}/run --golden ${golden} RESULT_VARIABLE exit_code)
if(NOT exit_code EQUAL 0)
  message(FATAL_ERROR "the updated golden must pass against the run it came from (exit ${exit_code})")
endif()
