#!/usr/bin/python3
"""Sorts ThreadSanitizer reports into TBB's unseen bookkeeping and findings (tools/test.sh --sanitize).

Debian's libtbb.so is not instrumented and draws task memory from libtbbmalloc's pools, so TSan sees
neither the scheduler's synchronisation nor its reuse of task memory between threads (README, "Before
a release"). The accesses it then reports are TBB's own, in TBB's header code inlined into storesep:
task objects, ranges, partition trees and wait contexts. TSan's suppression language matches one
frame (the top, or any); these accesses are usually reached through a libstdc++ helper (an atomic
load, a memcpy interceptor), so the rule is stated here instead:

  A report is TBB's bookkeeping when, for each of its two accesses, the first frame outside
  libstdc++ and the sanitizer runtime lies in a TBB header or libtbb.so, or in sweep/parallel_loop.hpp (the
  wrapper's closure, read by a thief before the annotation that orders it), or the stack was not
  recorded; or when one access is TBB's, on a thread's stack (a loop's root task and wait context
  live on the caller's stack; the last task updates them after the join, then the caller's later
  frames reuse that memory). Everything else is a finding: storesep code racing with storesep code.

Usage: tsan_triage.py LOG... ; prints each finding in full and a count of each class; exits 1 on a
finding. Any report that is not a data race (a leak, a use after free, a lock inversion) is a finding.
"""
import re
import sys

REPORT_START = "WARNING: ThreadSanitizer:"
ACCESS_HEADER = re.compile(r"^  (?:(?:Atomic )?(?:Read|Write)|Previous (?:atomic )?(?:read|write)) of size")
# "    #3 function file:line (module+0xoffset)"; the function may hold spaces, the file does not.
FRAME = re.compile(r"^\s+#\d+ (?P<function>.*) (?P<file>\S+) \((?P<module>[^()+]+)\+0x[0-9a-f]+\)$")
RUNTIME_FILES = ("/usr/include/c++/", "sanitizer_common", "libsanitizer", "/tsan/")
TBB_FILES = ("/oneapi/tbb/",)
WRAPPER_FILES = ("sweep/parallel_loop.hpp",)


def access_stacks(report):
    """The frames (function, file) of each access of one report, in report order."""
    stacks, current = [], None
    for line in report.splitlines():
        if ACCESS_HEADER.match(line):
            current = []
            stacks.append(current)
        elif current is not None:
            match = FRAME.match(line)
            if match:
                current.append((match["function"], match["file"], match["module"]))
            elif not line.startswith("    "):
                current = None
    return stacks


def first_own_frame(stack):
    for frame in stack:
        if not any(part in frame[1] for part in RUNTIME_FILES):
            return frame
    return None


def access_is_tbb(stack):
    """True when the access is TBB's own (or not recorded), None when it is storesep's."""
    frame = first_own_frame(stack)
    if frame is None:
        return True  # "[failed to restore the stack]" or runtime only
    _, file, module = frame
    return any(part in file for part in TBB_FILES + WRAPPER_FILES) or module.startswith("libtbb")


def is_tbb_bookkeeping(report):
    if not report.lstrip().startswith("data race"):
        return False
    stacks = access_stacks(report)
    if not stacks:
        return False
    tbb_accesses = [access_is_tbb(stack) for stack in stacks]
    if all(tbb_accesses):
        return True
    # A loop's root task and wait context live on the stack of the thread that called parallel_for;
    # the last task to finish updates them after the join the annotation orders, and that thread's
    # later frames reuse the memory. Such a report is one TBB access and one reuse of that stack.
    return any(tbb_accesses) and "Location is stack of" in report


def main(paths):
    findings, bookkeeping = [], 0
    for path in paths:
        with open(path, errors="replace") as log:
            text = log.read()
        for report in text.split(REPORT_START)[1:]:
            report = report.split("SUMMARY: ThreadSanitizer")[0]
            if is_tbb_bookkeeping(report):
                bookkeeping += 1
            else:
                findings.append((path, report))
    for path, report in findings:
        print(f"--- finding in {path}:\n{REPORT_START}{report}")
    print(f"tsan_triage: {len(findings)} finding(s), {bookkeeping} report(s) inside TBB's unseen bookkeeping")
    return 1 if findings else 0


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1:]))
