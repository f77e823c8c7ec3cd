#!/usr/bin/python3
"""Every result field is declared once, in sweep/result_fields.cpp: the files that write, read or
check results iterate that table and never spell a field's name themselves.
  check_field_declarations.py PROGRAM
Fails if a quoted field name (from `storesep schema results --json`) appears in one of them."""
import json
import os
import subprocess
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
# The completion-log codec, both HDF5 writers, the rerun reader and the Python checker.
CONSUMERS = ["sweep/completion_log.cpp", "sweep/results_file.cpp", "sweep/stored_run.cpp", "sweep/study_runner.cpp",
             "tools/storesep/trajectory_h5.cpp", "results_schema/check_results_file.py"]
# The checker states rules about particular fields (a verdict for each status, ...): it may name
# them to use them, never to declare a type or unit; the declaration patterns below catch that.


def main():
    schema = json.loads(subprocess.run([sys.argv[1], "schema", "results", "--json"], check=True, capture_output=True,
                                       text=True).stdout)
    # Root attributes may share a /flows column's name (run_count, config_json): only the per-run
    # fields are checked in the C++ writers, and every table's declarations in the checker.
    run_fields = [row["name"] for row in schema["runs"]]
    all_fields = run_fields + [row["name"] for row in schema["flows"]]
    problems = []
    for consumer in CONSUMERS:
        text = open(os.path.join(ROOT, consumer)).read()
        for name in (all_fields if consumer.endswith(".py") else run_fields):
            quoted = f'"{name}"'
            if consumer.endswith(".py"):
                # A declaration: "name": ("float64", ...) or "name": ("f", "m")
                if f'{quoted}: (' in text:
                    problems.append(f"{consumer} declares {name} (it must come from storesep schema results)")
            elif quoted in text:
                problems.append(f"{consumer} spells the field {name} (use sweep/result_fields.hpp)")
    for line in problems:
        print("FAIL:", line)
    print(f"{len(all_fields)} fields, {len(CONSUMERS)} consumers, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
