# Golden regression checks (label `regression`): run each scenario with the cartpole binary and
# check its metrics against tests/golden/<scenario>_<plant>.json in the same step.
set(regression_runs ${CMAKE_CURRENT_BINARY_DIR}/runs)

function(cartpole_add_regression scenario golden)
  add_test(NAME regression.${golden}
    COMMAND $<TARGET_FILE:cartpole> run scenarios/${scenario}.yaml --out ${regression_runs}/${golden} --quiet
      --check tests/golden/${golden}.json
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(regression.${golden} PROPERTIES LABELS regression TIMEOUT 120)
endfunction()

cartpole_add_regression(paper_case1_analytic paper_case1_analytic)
cartpole_add_regression(paper_case2_analytic paper_case2_analytic)
cartpole_add_regression(paper_case1 paper_case1_bullet)
cartpole_add_regression(paper_case2 paper_case2_bullet)
# Baselines without an external reference: physical expectations plus a recorded transient.
cartpole_add_regression(lqr_balance lqr_balance)
cartpole_add_regression(lab lab)
# The rig on a finite track (docs/controller-extensions.md): PCT-RBFN with its real-rig options and
# the LQR baseline; the paper's law on the lab track ends at the end stop, and its golden says so.
cartpole_add_regression(track_case2 track_case2)
cartpole_add_regression(track_case2_lqr track_case2_lqr)
cartpole_add_regression(lab_track lab_track)
cartpole_add_regression(lab_track_lqr lab_track_lqr)
cartpole_add_regression(lab_track_paper lab_track_paper)

# The projection of eta_hat with a bound above the peak the paper's law reaches (4.08 in case 2)
# leaves the nominal case untouched: case 2's golden passes with eta_max = 6.
add_test(NAME regression.paper_case2_bullet_with_eta_projection
  COMMAND $<TARGET_FILE:cartpole> run scenarios/paper_case2.yaml --out ${regression_runs}/paper_case2_eta_max
    --quiet --set controller.eta_max=6 --check tests/golden/paper_case2_bullet.json
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(regression.paper_case2_bullet_with_eta_projection PROPERTIES LABELS regression TIMEOUT 120)

# The check can fail: a perturbed controller gain (k3 = 3 instead of 6) must fail the case-1
# golden with exit code 2 and a readable FAIL row.
add_test(NAME regression.perturbed_gain_fails
  COMMAND ${CMAKE_COMMAND} -DCARTPOLE=$<TARGET_FILE:cartpole> -DOUT=${regression_runs}/perturbed_k3
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_check_failure.cmake
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(regression.perturbed_gain_fails PROPERTIES LABELS regression TIMEOUT 120)

# Regenerating a golden is explicit and keeps tolerances; JUnit XML reports the failure.
add_test(NAME regression.update_golden
  COMMAND ${CMAKE_COMMAND} -DCARTPOLE=$<TARGET_FILE:cartpole> -DOUT=${regression_runs}/update_golden
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_update_golden.cmake
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(regression.update_golden PROPERTIES LABELS regression TIMEOUT 120)

# Restructurings must not move a byte of what a run writes: telemetry.csv and metrics.json of every
# shipped scenario against the SHA-256 digests in tests/golden/output_digests.txt.
foreach(scenario paper_case1 paper_case1_analytic paper_case2 paper_case2_analytic lqr_balance lab
    track_case2 track_case2_lqr lab_track lab_track_lqr lab_track_paper)
  add_test(NAME regression.output_digests.${scenario}
    COMMAND ${CMAKE_COMMAND} -DCARTPOLE=$<TARGET_FILE:cartpole> -DSCENARIO=${scenario}
      -DOUT=${regression_runs}/digests_${scenario} -DDIGESTS=${PROJECT_SOURCE_DIR}/tests/golden/output_digests.txt
      -P ${CMAKE_CURRENT_SOURCE_DIR}/output_digests.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(regression.output_digests.${scenario} PROPERTIES LABELS regression TIMEOUT 120)
endforeach()
