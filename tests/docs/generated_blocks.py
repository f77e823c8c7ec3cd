#!/usr/bin/python3
"""The documentation blocks generated from storesep's own tables, between the markers
  <!-- BEGIN generated: storesep schema TABLE --markdown -->
  <!-- END generated -->
  generated_blocks.py check  PROGRAM   exit 1 if any block differs from the program's output
  generated_blocks.py update PROGRAM   rewrite the blocks (tools/update_generated_docs.sh)"""
import os
import re
import subprocess
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
DOCUMENTS = ["README.md", "results_schema/hdf5_layout.md"]
BLOCK = re.compile(r"(<!-- BEGIN generated: storesep schema ([a-z-]+) --markdown -->\n)(.*?)(<!-- END generated -->)",
                   re.S)


def main():
    mode, program = sys.argv[1], sys.argv[2]
    differing, blocks = [], 0
    for document in DOCUMENTS:
        path = os.path.join(ROOT, document)
        text = open(path).read()

        def replace(match):
            nonlocal blocks
            blocks += 1
            table = subprocess.run([program, "schema", match.group(2), "--markdown"], check=True, capture_output=True,
                                   text=True).stdout
            if match.group(3) != table:
                differing.append(f"{document}: the table of `storesep schema {match.group(2)}` is out of date")
            return match.group(1) + table + match.group(4)

        updated = BLOCK.sub(replace, text)
        if mode == "update" and updated != text:
            open(path, "w").write(updated)
    if blocks == 0:
        print("no generated blocks found")
        return 1
    if mode == "check":
        for line in differing:
            print("FAIL:", line, "(run tools/update_generated_docs.sh)")
        print(f"{blocks} generated blocks, {len(differing)} out of date")
        return 1 if differing else 0
    print(f"{blocks} generated blocks, {len(differing)} rewritten")
    return 0


if __name__ == "__main__":
    sys.exit(main())
