#!/usr/bin/python3
"""The JSON Schema of configs is the documented contract: it must be a valid schema, accept every
bundled config and reject each structural mistake of tests/config/schema_mutations.json at the
JSON pointer the C++ reader reports (tests/config/schema_agreement_test.cpp checks the C++ side)."""
import copy
import glob
import json
import os
import sys

import jsonschema

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def pointer_of(path):
    return "".join("/" + str(p).replace("~", "~0").replace("/", "~1") for p in path)


def apply(document, pointer, value=None, delete=False):
    tokens = [t.replace("~1", "/").replace("~0", "~") for t in pointer.split("/")[1:]]
    node = document
    for token in tokens[:-1]:
        node = node[int(token)] if isinstance(node, list) else node[token]
    last = tokens[-1]
    if delete:
        del node[last]
    elif isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value


def main():
    with open(os.path.join(ROOT, "results_schema", "config.schema.json")) as f:
        schema = json.load(f)
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    failures = []
    configs = sorted(glob.glob(os.path.join(ROOT, "configs", "*.json")))
    if len(configs) < 7:
        failures.append(f"expected at least 7 bundled configs, found {len(configs)}")
    for path in configs:
        with open(path) as f:
            for error in validator.iter_errors(json.load(f)):
                failures.append(f"{os.path.relpath(path, ROOT)}: {pointer_of(error.absolute_path)}: {error.message}")
    with open(os.path.join(ROOT, "tests", "config", "schema_mutations.json")) as f:
        cases = json.load(f)["cases"]
    for case in cases:
        with open(os.path.join(ROOT, "configs", case["config"])) as f:
            document = json.load(f)
        apply(document, case["pointer"], case.get("value"), case.get("delete", False))
        pointers = {pointer_of(e.absolute_path) for e in validator.iter_errors(document)}
        expected = case.get("schema_expect", case["expect"])
        if expected not in pointers:
            failures.append(f"{case['config']} with {case['pointer']}: expected an error at {expected}, schema gave {sorted(pointers)}")
    for failure in failures:
        print("FAIL:", failure)
    print(f"{len(configs)} configs and {len(cases)} mutations checked against the schema; {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
