# The sweep layer: study specs, designs, Monte Carlo, executor, HDF5 results.
storesep_add_test(NAME sweep_spec_test
  SOURCES study_spec_test.cpp
  LIBS storesep::sweep
  LABELS unit)

storesep_add_test(NAME sweep_result_fields_test
  SOURCES result_fields_test.cpp
  LIBS storesep::sweep
  LABELS unit)

# PlanStudy against the straightforward path (full parse and checks per run), runs of every kind.
storesep_add_test(NAME sweep_planner_test
  SOURCES planner_test.cpp
  LIBS storesep::sweep
  LABELS unit)

# Issue 18: the shard partition (exact cover for N = 1..7, determinism, split rule, Graham's bound).
storesep_add_test(NAME sweep_shard_partition_test
  SOURCES shard_partition_test.cpp
  LIBS storesep::sweep
  LABELS unit)

storesep_add_test(NAME sweep_shard_environment_test
  SOURCES shard_environment_test.cpp
  LIBS storesep::sweep
  LABELS unit)

# Issue 18: shards merged equal a single machine's sweep byte for byte (N = 1..5, split groups);
# an interrupted shard resumes; merge refuses another spec, duplicated and missing runs.
storesep_add_test(NAME sweep_shard_merge_test
  SOURCES shard_merge_test.cpp free_fall_run.cpp
  LIBS storesep::sweep
  LABELS unit)

# Issue 17: "auto" field evaluation per flow, and the modes a refinement round continues.
storesep_add_test(NAME sweep_field_evaluation_policy_test
  SOURCES field_evaluation_policy_test.cpp
  LIBS storesep::sweep
  LABELS unit)

storesep_add_test(NAME sweep_designs_test
  SOURCES designs_test.cpp
  LIBS storesep::sweep
  LABELS unit)

storesep_add_test(NAME sweep_monte_carlo_test
  SOURCES monte_carlo_test.cpp
  LIBS storesep::sweep
  LABELS verification)

# Pinned Philox words, stream keys, uniform draws and mapped dispersions (exact values).
storesep_add_test(NAME sweep_random_streams_test
  SOURCES random_streams_test.cpp
  LIBS storesep::sweep storesep::random123
  LABELS unit)

storesep_add_test(NAME sweep_executor_test
  SOURCES executor_test.cpp free_fall_run.cpp
  LIBS storesep::sweep
  LABELS end_to_end)

storesep_add_test(NAME sweep_study_estimate_test
  SOURCES study_estimate_test.cpp free_fall_run.cpp
  LIBS storesep::sweep
  LABELS unit)

# The study JSON Schema accepts the bundled study specs and agrees with the C++ reader.
add_test(NAME sweep_study_schema_python
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/sweep/check_study_schema.py)
set_tests_properties(sweep_study_schema_python PROPERTIES LABELS unit)

# The CLI on a bundled study, its HDF5 file read back by h5py against hdf5_layout.md, and
# `storesep rerun` of one of its runs.
set(sweep_e2e_dir ${CMAKE_CURRENT_BINARY_DIR}/scratch/cli)
add_test(NAME sweep_cli_results_h5py
  COMMAND /bin/sh -c "rm -rf '${sweep_e2e_dir}' && mkdir -p '${sweep_e2e_dir}' && \
$<TARGET_FILE:storesep> plan '${PROJECT_SOURCE_DIR}/configs/studies/smoke_study.json' > '${sweep_e2e_dir}/plan.txt' && \
$<TARGET_FILE:storesep> sweep '${PROJECT_SOURCE_DIR}/configs/studies/smoke_study.json' -o '${sweep_e2e_dir}/out.h5' --threads 2 && \
/usr/bin/python3 '${PROJECT_SOURCE_DIR}/results_schema/check_results_file.py' '${sweep_e2e_dir}/out.h5' \
  '${PROJECT_SOURCE_DIR}/configs/studies/smoke_study.json' --storesep $<TARGET_FILE:storesep> && \
/usr/bin/python3 '${PROJECT_SOURCE_DIR}/tests/sweep/check_rerun.py' $<TARGET_FILE:storesep> '${sweep_e2e_dir}/out.h5' \
  '${sweep_e2e_dir}'")
set_tests_properties(sweep_cli_results_h5py PROPERTIES LABELS end_to_end)

# Monte Carlo sampling "sobol_indices": the CLI writes pick-freeze rows (A, B, AB_i) the results
# checker accepts and /inputs records.
add_test(NAME sweep_cli_sobol_sampling
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/sweep/check_sobol_sampling.py $<TARGET_FILE:storesep>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch/sobol_sampling)
set_tests_properties(sweep_cli_sobol_sampling PROPERTIES LABELS end_to_end)
storesep_test_timeout(sweep_cli_sobol_sampling 300)

# One sweep per output (OUT.lock): a second is refused at once with the holder's pid, the first
# finishes; a completion log removed under a running sweep is exit 1, not a signal.
set(sweep_lock_dir ${CMAKE_CURRENT_BINARY_DIR}/scratch/lock)
add_test(NAME sweep_cli_output_lock
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/sweep/check_output_lock.py $<TARGET_FILE:storesep>
          ${PROJECT_SOURCE_DIR}/configs/studies/smoke_study.json ${sweep_lock_dir})
set_tests_properties(sweep_cli_output_lock PROPERTIES LABELS end_to_end)
storesep_test_timeout(sweep_cli_output_lock 300)

storesep_add_test(NAME sweep_output_lock_test
  SOURCES output_lock_test.cpp
  LIBS storesep::sweep
  LABELS unit)

# A results file that cannot be written: one message of storesep's own with HDF5's reason, no
# HDF5 diagnostic stack; the study's log is kept and a second sweep writes the file from it.
add_test(NAME sweep_cli_write_failure
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/sweep/check_write_failure.py $<TARGET_FILE:storesep>
          ${PROJECT_SOURCE_DIR}/configs/studies/smoke_study.json ${PROJECT_SOURCE_DIR}/configs/single_sc_finned.json
          ${CMAKE_CURRENT_BINARY_DIR}/scratch/write_failure)
set_tests_properties(sweep_cli_write_failure PROPERTIES LABELS end_to_end)
storesep_test_timeout(sweep_cli_write_failure 300)

# Issue 14's bounds on a study's size (range counts, points x samples, output samples).
storesep_add_test(NAME sweep_study_bounds_test
  SOURCES study_bounds_test.cpp
  LIBS storesep::sweep
  LABELS unit)

# Completion-log faults (issue 14), tests/sweep/check_log_faults.py: a full disk at the final HDF5
# write (a small tmpfs; skipped with exit 77 when it cannot be mounted), the log's writes failing
# during the runs (RLIMIT_FSIZE: the workers stop at once), and a record whose size field claims
# 15 GiB (resumed under a 4 GiB address-space limit); each resume must equal an uninterrupted study.
foreach(mode final-write during-runs record-size)
  add_test(NAME sweep_cli_log_fault_${mode}
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/sweep/check_log_faults.py ${mode} $<TARGET_FILE:storesep>
            ${PROJECT_SOURCE_DIR}/configs/single_sc_finned.json ${CMAKE_CURRENT_BINARY_DIR}/scratch/log_fault_${mode})
  set_tests_properties(sweep_cli_log_fault_${mode} PROPERTIES LABELS end_to_end SKIP_RETURN_CODE 77)
  storesep_test_timeout(sweep_cli_log_fault_${mode} 600)
endforeach()

# `plan --json` streams its flow and run tables (issue 14: a huge plan is never one JSON document in
# memory); the text is still one JSON document and agrees with the text plan.
add_test(NAME sweep_cli_plan_json
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/sweep/check_plan_json.py $<TARGET_FILE:storesep>
          ${PROJECT_SOURCE_DIR}/configs/studies/smoke_study.json)
set_tests_properties(sweep_cli_plan_json PROPERTIES LABELS end_to_end)

# `storesep refine` (issue 15): repeated rounds converge within the tolerance inside the coarse
# interval and bracket where the runs' pitch rate crosses the limit; a refined run reruns bit for bit;
# threads 1 and 2 give identical files; a round killed with SIGKILL and resumed equals an
# uninterrupted one; bad axes and designs are exit 2. A 2 x 4 study of 0.2 s runs (a few seconds).
add_test(NAME sweep_cli_refine
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/sweep/check_refine.py $<TARGET_FILE:storesep>
          ${PROJECT_SOURCE_DIR}/tests/sweep/fixtures/refine_alpha_study.json
          ${PROJECT_SOURCE_DIR}/results_schema/check_results_file.py ${CMAKE_CURRENT_BINARY_DIR}/scratch/refine)
set_tests_properties(sweep_cli_refine PROPERTIES LABELS end_to_end TIMEOUT 300)

# A study continued by a refinement round (issue 15) holds exactly the datasets of the same points
# planned as one zip study (run ids, draws, histories, flows); an interrupted round leaves the file
# untouched and resumes.
storesep_add_test(NAME sweep_refinement_round_test
  SOURCES refinement_round_test.cpp free_fall_run.cpp
  LIBS storesep::sweep
  LABELS end_to_end)

# Issue 18: a study as shards, merged, equals a --threads 2 sweep value for value (tests/sweep/
# check_shard_merge.py). mpirun: `mpirun --oversubscribe --allow-run-as-root -np 2 storesep sweep`
# (the ranks take their shard from OMPI_COMM_WORLD_RANK/SIZE), skipped (77) without Debian's
# openmpi-bin. local: three shards from a job array's variables (min 3, step 2), merge's refusals.
foreach(mode mpirun local)
  set(shard_mode ${mode})
  if(mode STREQUAL "mpirun")
    set(shard_mode mpi)
  endif()
  add_test(NAME sweep_cli_shards_${mode}
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/sweep/check_shard_merge.py ${shard_mode} $<TARGET_FILE:storesep>
            ${PROJECT_SOURCE_DIR}/configs/studies/smoke_study.json ${CMAKE_CURRENT_BINARY_DIR}/scratch/shards_${mode})
  set_tests_properties(sweep_cli_shards_${mode} PROPERTIES LABELS end_to_end SKIP_RETURN_CODE 77)
  storesep_test_timeout(sweep_cli_shards_${mode} 600)
endforeach()
# Field evaluation modes on the smoke study (issue 17): tabulated is bit-identical across thread
# counts and under rerun, within 1 mm and 0.05 deg of direct; auto stays direct for small flows.
add_test(NAME sweep_cli_field_evaluation
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/sweep/check_field_evaluation.py $<TARGET_FILE:storesep>
          ${PROJECT_SOURCE_DIR}/configs/studies/smoke_study.json ${CMAKE_CURRENT_BINARY_DIR}/scratch/field_evaluation)
set_tests_properties(sweep_cli_field_evaluation PROPERTIES LABELS end_to_end)
storesep_test_timeout(sweep_cli_field_evaluation 600)
