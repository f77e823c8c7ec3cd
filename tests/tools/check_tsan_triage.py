#!/usr/bin/python3
"""tools/tsan_triage.py keeps storesep's races and sets apart only TBB's unseen bookkeeping.

The reports are abridged from the first TSan run of the sweep tests (2026-12-18): a race between two
TBB header accesses, TBB's last write to a loop's wait node on the caller's stack followed by the
caller's reuse of that stack, and the std::lgamma `signgam` race between two flow builds, a real race
that run found and that must stay a finding.
"""
import pathlib
import subprocess
import sys
import tempfile

TRIAGE = pathlib.Path(sys.argv[1])

TBB_PAIR = """==================
WARNING: ThreadSanitizer: data race (pid=27331)
  Atomic read of size 4 at 0x7fb21fddbc08 by main thread:
    #0 std::__atomic_base<int>::load(std::memory_order) const /usr/include/c++/12/bits/atomic_base.h:488 (t+0x5c288)
    #1 check_being_stolen<tbb::detail::d1::start_for<X> > /usr/include/oneapi/tbb/partitioner.h:210 (t+0x5c288)
    #2 execute /usr/include/oneapi/tbb/parallel_for.h:171 (t+0x5c288)
    #3 <null> <null> (libtbb.so.12+0x27c32)
    #4 TestBody ../../../tests/sweep/planner_test.cpp:35 (t+0x28cb9)

  Previous write of size 4 at 0x7fb21fddbc08 by thread T1:
    #0 std::atomic<int>::atomic(int) /usr/include/c++/12/atomic:835 (t+0x5ba6c)
    #1 tbb::detail::d1::node::node(tbb::detail::d1::node*, int) /usr/include/oneapi/tbb/partitioner.h:122 (t+0x5ba6c)
    #2 <null> <null> (libtbb.so.12+0x1ffb2)

SUMMARY: ThreadSanitizer: data race /usr/include/c++/12/bits/atomic_base.h:488 in load
==================
"""

STACK_REUSE = """==================
WARNING: ThreadSanitizer: data race (pid=31849)
  Write of size 8 at 0x7ffeecc0fab0 by main thread:
    #0 std::thread::id::id() /usr/include/c++/12/bits/std_thread.h:85 (t+0x7760c)
    #1 storesep::sweep::ExecuteRuns(storesep::sweep::StudyPlan const&) ../../sweep/executor.cpp:238 (t+0x7760c)
    #2 RunLoggedStudy ../../sweep/study_runner.cpp:82 (t+0xa8028)

  Previous read of size 8 at 0x7ffeecc0fab0 by thread T1:
    #0 void tbb::detail::d1::fold_tree<tbb::detail::d1::tree_node>(tbb::detail::d1::node*, tbb::detail::d1::execution_data const&) /usr/include/oneapi/tbb/partitioner.h:165 (t+0x9d012)
    #1 finalize /usr/include/oneapi/tbb/parallel_for.h:160 (t+0x9d012)
    #2 <null> <null> (libtbb.so.12+0x1ffb2)

  Location is stack of main thread.

SUMMARY: ThreadSanitizer: data race /usr/include/c++/12/bits/std_thread.h:85 in id
==================
"""

STORESEP_RACE = """==================
WARNING: ThreadSanitizer: data race (pid=29552)
  Write of size 4 at 0x7f8e2c5a40d0 by thread T2:
    #0 lgamma ../../../../src/libsanitizer/sanitizer_common/sanitizer_common_interceptors.inc:5166 (libtsan.so.2+0x3f978)
    #1 LogDerivativeFactor ../../../engine/flow/source_strip_far_field.cpp:51 (t+0x220358)
    #2 storesep::flow::MakeSourceStripFarFieldRules(storesep::flow::SourceStrip const&, int) ../../../engine/flow/source_strip_far_field.cpp:167 (t+0x220358)
    #3 operator() /usr/include/oneapi/tbb/collaborative_call_once.h:218 (t+0x804d5)
    #4 <null> <null> (libtbb.so.12+0x27c32)

  Previous write of size 4 at 0x7f8e2c5a40d0 by thread T1:
    #0 lgamma ../../../../src/libsanitizer/sanitizer_common/sanitizer_common_interceptors.inc:5166 (libtsan.so.2+0x3f978)
    #1 LogDerivativeFactor ../../../engine/flow/source_strip_far_field.cpp:51 (t+0x220358)
    #2 <null> <null> (libtbb.so.12+0x27c32)

  Location is global 'signgam' of size 4 at 0x7f8e2c5a40d0 (libc.so.6+0x1d80d0)

SUMMARY: ThreadSanitizer: data race source_strip_far_field.cpp:51 in LogDerivativeFactor
==================
"""

# A storesep race on the heap that happens to have a TBB frame below it (every task body does):
# still a finding, since neither access's own frame is TBB's and the memory is not a stack.
BODY_RACE = """==================
WARNING: ThreadSanitizer: data race (pid=1)
  Write of size 8 at 0x7b0400001000 by thread T1:
    #0 operator() ../../sweep/executor.cpp:194 (t+0x1)
    #1 operator() ../../sweep/parallel_loop.hpp:71 (t+0x2)
    #2 run_body /usr/include/oneapi/tbb/parallel_for.h:119 (t+0x3)
    #3 <null> <null> (libtbb.so.12+0x27c32)

  Previous write of size 8 at 0x7b0400001000 by thread T2:
    #0 operator() ../../sweep/executor.cpp:194 (t+0x1)
    #1 run_body /usr/include/oneapi/tbb/parallel_for.h:119 (t+0x3)

  Location is heap block of size 64 at 0x7b0400001000 allocated by main thread:
    #0 malloc ../../../../src/libsanitizer/tsan/tsan_interceptors_posix.cpp:647 (libtsan.so.2+0x1)

SUMMARY: ThreadSanitizer: data race ../../sweep/executor.cpp:194 in operator()
==================
"""


def triage(*reports):
    with tempfile.TemporaryDirectory() as folder:
        paths = []
        for i, report in enumerate(reports):
            path = pathlib.Path(folder) / f"log.{i}"
            path.write_text(report)
            paths.append(str(path))
        done = subprocess.run([sys.executable, str(TRIAGE), *paths], capture_output=True, text=True, timeout=60)
    return done.returncode, done.stdout


def expect(condition, message):
    if not condition:
        print("FAIL:", message)
        sys.exit(1)


code, out = triage(TBB_PAIR, STACK_REUSE)
expect(code == 0, f"TBB's own accesses and the stack reuse are bookkeeping, got exit {code}:\n{out}")
expect("0 finding(s), 2 report(s)" in out, f"counts: {out}")

code, out = triage(TBB_PAIR, STORESEP_RACE, STACK_REUSE)
expect(code == 1, f"the signgam race must be a finding, got exit {code}:\n{out}")
expect("1 finding(s), 2 report(s)" in out and "LogDerivativeFactor" in out, f"finding printed: {out}")

code, out = triage(BODY_RACE)
expect(code == 1 and "1 finding(s), 0 report(s)" in out, f"a race in a task body is a finding: {out}")

code, out = triage("ThreadSanitizer: no report here\n")
expect(code == 0 and "0 finding(s), 0 report(s)" in out, f"a clean log: {out}")
print("tsan_triage: classification checks passed")
