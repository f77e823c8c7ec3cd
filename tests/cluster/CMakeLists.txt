# A real single-node Slurm cluster started by the test on this machine (tests/cluster/slurm_cluster.py;
# Debian's munge and slurm-wlm, root). Skipped, exit 77, with the reason where it cannot start.
# One cluster at a time: each job takes CPUs of this machine.
add_test(NAME cluster_slurm_harness
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_slurm_harness.py ${CMAKE_CURRENT_BINARY_DIR}/scratch/harness)
set_tests_properties(cluster_slurm_harness PROPERTIES
  LABELS cluster SKIP_RETURN_CODE 77 RESOURCE_LOCK slurm_cluster)
storesep_test_timeout(cluster_slurm_harness 240)
# The bundled smoke study as a 2-task job array plus the dependent merge (tools/slurm/submit_study.sh),
# compared value for value with a --threads 2 single-machine sweep.
add_test(NAME cluster_slurm_study
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_slurm_study.py $<TARGET_FILE:storesep>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch/study)
set_tests_properties(cluster_slurm_study PROPERTIES
  LABELS cluster SKIP_RETURN_CODE 77 RESOURCE_LOCK slurm_cluster)
storesep_test_timeout(cluster_slurm_study 600)
