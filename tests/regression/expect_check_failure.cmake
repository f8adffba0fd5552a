# Runs paper_case1_analytic with k3 = 3 (the paper's gain is 6) and --check against its golden:
# the check must fail (exit 2), print a FAIL row for theta_rms with actual, expected and tolerance,
# and end with the FAILED verdict. Invoked by ctest with -DCARTPOLE=<binary> -DOUT=<run dir>.
execute_process(
  COMMAND ${CARTPOLE} run scenarios/paper_case1_analytic.yaml --out ${OUT} --quiet --set controller.k3=3
    --check tests/golden/paper_case1_analytic.json
  RESULT_VARIABLE exit_code OUTPUT_VARIABLE output ERROR_VARIABLE errors)
message(STATUS "cartpole output:\n${output}${errors}")
if(NOT exit_code EQUAL 2)
  message(FATAL_ERROR "expected exit code 2 (check failed), got '${exit_code}'")
endif()
if(NOT output MATCHES "\ntheta_rms +[0-9.e-]+ +0\\.01293 +±3 % +FAIL  off by")
  message(FATAL_ERROR "expected a FAIL row for theta_rms (actual, expected 0.01293, ±3 %)")
endif()
if(NOT output MATCHES "\nFAILED: [0-9]+ of [0-9]+ checks\n")
  message(FATAL_ERROR "expected the FAILED verdict line")
endif()
