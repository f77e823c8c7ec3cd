#!/usr/bin/env bash
# The whole test suite: set up and build, then CTest (GoogleTest and Python checks).
#   tools/test.sh             all tests
#   tools/test.sh -L unit     CTest arguments pass through (labels: unit, verification, regression, end_to_end, fuzz, cluster)
#   tools/test.sh --sanitize  the step before a release (not CI): the whole suite under ASan+UBSan in
#                             build-asan, then the sweep executor tests under TSan in build-tsan
#                             (README "Before a release"); STORESEP_JOBS=N sets build and test jobs (2)
set -euo pipefail
cd "$(dirname "$0")/.."

if [ "${1:-}" = --sanitize ]; then
  shift
  jobs=${STORESEP_JOBS:-2}
  asan_dir=${ASAN_BUILD_DIR:-build-asan}
  tsan_dir=${TSAN_BUILD_DIR:-build-tsan}
  common=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTORESEP_BUILD_BENCH=OFF)
  if command -v ccache >/dev/null; then
    common+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi

  # ASan+UBSan: any report ends the process (UBSan with -fno-sanitize-recover=undefined, from
  # cmake/StoresepOptions.cmake), so the test that triggered it fails. The Python drivers run the
  # instrumented storesep and see its exit status and report.
  # Instrumented code runs several times slower: CTest timeouts (cmake/StoresepTesting.cmake) and
  # the fuzz test's per-case limit are scaled alike.
  cmake -S . -B "$asan_dir" "${common[@]}" -DSTORESEP_SANITIZE_ADDRESS=ON -DSTORESEP_TEST_TIMEOUT_SCALE=6
  cmake --build "$asan_dir" -j"$jobs"
  asan_status=0
  # No detect_stack_use_after_return: with it, GCC 12's instrumented frames lost the 64-byte
  # alignment of an AVX-512 local, and an aligned vmovdqa64 faulted in correct code (gdb on
  # Spearman.TiesUseAverageRanks, copying an initializer list; the same class as LLVM issue 91565).
  ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:strict_string_checks=1 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  STORESEP_TEST_TIMEOUT_SCALE=6 \
    ctest --test-dir "$asan_dir" --output-on-failure -j"$jobs" "$@" || asan_status=$?

  # TSan on what runs threads: the TBB executor (sweep_executor_test: 1 vs 2 threads, resume,
  # failures), the study estimate and the planner's parallel checks. Debian's libtbb is not
  # instrumented: the loops annotate the edges storesep relies on (sweep/parallel_loop.hpp), and
  # tools/tsan_triage.py sets apart the reports inside TBB's own bookkeeping; any other is a finding.
  tsan_tests=(sweep_executor_test sweep_study_estimate_test sweep_planner_test)
  cmake -S . -B "$tsan_dir" "${common[@]}" -DSTORESEP_SANITIZE_THREAD=ON
  cmake --build "$tsan_dir" -j"$jobs" --target "${tsan_tests[@]}"
  tsan_status=0
  tsan_logs="$tsan_dir/tsan-logs"
  rm -rf "$tsan_logs" && mkdir -p "$tsan_logs"
  for test in "${tsan_tests[@]}"; do
    TSAN_OPTIONS="halt_on_error=0 exitcode=0 second_deadlock_stack=1 log_path=$PWD/$tsan_logs/$test" \
      "$tsan_dir/tests/sweep/$test" || tsan_status=1
  done
  shopt -s nullglob
  tsan_reports=("$tsan_logs"/*)
  if ((${#tsan_reports[@]})); then
    /usr/bin/python3 tools/tsan_triage.py "${tsan_reports[@]}" || tsan_status=1
  else
    echo "tsan_triage: no report"
  fi
  echo "sanitize: ASan+UBSan suite $([ $asan_status = 0 ] && echo passed || echo FAILED)," \
       "TSan executor and planner tests $([ $tsan_status = 0 ] && echo passed || echo FAILED)"
  [ $asan_status = 0 ] && [ $tsan_status = 0 ]
  exit
fi

tools/setup.sh
build_dir=${BUILD_DIR:-build}
ctest --test-dir "$build_dir" --output-on-failure -j2 "$@"
