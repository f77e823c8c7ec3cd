"""`storesep run --json` reports "timing_s" (issue 17) and honours --field-evaluation: the four wall
times are present and non-negative, the table's build is 0 for a direct field and positive for a
tabulated one, the run records the mode it used ("auto" is direct for one run), and a mode outside
the three is a command-line error (exit 2).

  check_run_timing.py STORESEP CONFIG SCRATCH_DIR
"""
import json
import os
import subprocess
import sys


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


program, config, scratch = sys.argv[1:4]
os.makedirs(scratch, exist_ok=True)
with open(config) as handle:
    document = json.load(handle)
document["trajectory"]["end_time_s"] = 0.2  # a short trajectory keeps the test quick
short = os.path.join(scratch, "short.json")
with open(short, "w") as handle:
    json.dump(document, handle)

for mode, recorded in (("direct", "direct"), ("tabulated", "tabulated"), ("auto", "direct"), (None, "direct")):
    command = [program, "run", short, "--json"] + (["--field-evaluation", mode] if mode else [])
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        fail(f"{command}: exit {done.returncode}\n{done.stderr}")
    summary = json.loads(done.stdout)
    timing = summary.get("timing_s")
    if not isinstance(timing, dict) or set(timing) != {"flow_build", "field_table_build", "clearance_build", "trajectory"}:
        fail(f"{mode}: timing_s is {timing}")
    if any(not (value >= 0.0) for value in timing.values()):
        fail(f"{mode}: a negative time in {timing}")
    if not (timing["flow_build"] > 0.0 and timing["trajectory"] > 0.0):
        fail(f"{mode}: flow_build and trajectory must be > 0: {timing}")
    if (timing["field_table_build"] > 0.0) != (recorded == "tabulated"):
        fail(f"{mode}: field_table_build {timing['field_table_build']} for a {recorded} field")
    if summary.get("field_evaluation") != recorded:
        fail(f"{mode}: field_evaluation {summary.get('field_evaluation')}, expected {recorded}")

done = subprocess.run([program, "run", short, "--field-evaluation", "fast"], capture_output=True, text=True)
if done.returncode != 2 or "--field-evaluation" not in done.stderr:
    fail(f"--field-evaluation fast: exit {done.returncode}, expected 2\n{done.stderr}")
print("ok")
