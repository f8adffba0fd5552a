# A real one-node Slurm cluster (scripts/slurm_test_cluster.sh: munged, slurmctld, slurmd, all in
# a temporary directory) running a job array and a dependent merge job (label `slurm`). It needs
# root and Debian's slurm-wlm and munge (scripts/setup.sh installs them); without them the test
# prints "SKIPPED: <reason>" and exits 77, which CTest reports as skipped. It needs no build.
add_test(NAME slurm.test_cluster COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test_cluster_test.sh)
set_tests_properties(slurm.test_cluster PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 240)

# A campaign on that cluster: `cartpole campaign --slurm --array 4` submits four shards and the
# merge job; the merged summary must equal a one-process run.
add_test(NAME slurm.campaign
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/with_test_cluster.sh bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_on_slurm_test.sh
    $<TARGET_FILE:cartpole> ${CMAKE_CURRENT_BINARY_DIR}/campaign_on_slurm
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm.campaign PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 360)
