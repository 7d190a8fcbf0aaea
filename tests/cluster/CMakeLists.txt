# A sweep on a real single-node Slurm cluster (4-task job array) and through GNU
# parallel (2 jobs), each merged and compared with a local sweep of the same seeds.
# Label "cluster"; skipped (exit 77) without root or the slurm-wlm and munge packages.
add_test(NAME "cluster: Slurm array and GNU parallel sweeps match a local sweep"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_cluster.sh $<TARGET_FILE:sticky> ${PROJECT_SOURCE_DIR})
set_tests_properties("cluster: Slurm array and GNU parallel sweeps match a local sweep" PROPERTIES
                     LABELS cluster TIMEOUT 300 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
