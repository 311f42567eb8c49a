#!/usr/bin/python3
"""Validates every trial result under the given files or directories against docs/results.schema.json.

validate_results.py [--expect-invalid] PATH...: each PATH is a result.json, a results.jsonl or a
directory searched for both. Exit 0 when every result validates (and at least one was found),
1 when one does not (each failure named file:line and the JSON path), 2 when none was found.
With --expect-invalid the test is inverted: exit 0 only when every file fails (the schema can fail).
"""
import json
import pathlib
import sys

import jsonschema

SCHEMA = pathlib.Path(__file__).resolve().parents[2] / "docs" / "results.schema.json"


def result_files(paths):
    for p in map(pathlib.Path, paths):
        if p.is_dir():
            yield from sorted(p.rglob("result.json"))
            yield from sorted(p.rglob("results.jsonl"))
        elif p.exists():
            yield p


def results_in(path):
    if path.suffix == ".jsonl":
        for number, line in enumerate(path.read_text().splitlines(), 1):
            if line.strip():
                yield f"{path}:{number}", json.loads(line)
    else:
        yield str(path), json.loads(path.read_text())


def main(argv):
    expect_invalid = "--expect-invalid" in argv
    paths = [a for a in argv if a != "--expect-invalid"]
    validator = jsonschema.Draft202012Validator(json.loads(SCHEMA.read_text()))
    checked = failed = 0
    for path in result_files(paths):
        for where, result in results_in(path):
            checked += 1
            errors = sorted(validator.iter_errors(result), key=lambda e: list(e.path))
            if errors:
                failed += 1
                if not expect_invalid:
                    for e in errors:
                        print(f"{where}: {'/'.join(map(str, e.path)) or '(top)'}: {e.message}")
    if checked == 0:
        print("validate_results: no result.json or results.jsonl found under " + " ".join(paths))
        return 2
    if expect_invalid:
        print(f"validate_results: {failed} of {checked} results rejected (all expected to be)")
        return 0 if failed == checked else 1
    print(f"validate_results: {checked} results, {failed} invalid")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
