#!/usr/bin/python3
"""Validates psp's JSON output against docs/schemas/ (Debian's python3-jsonschema).

  validate_json.py SCHEMA FILE|-            FILE is exactly one JSON document
  validate_json.py --lines SCHEMA FILE|-    FILE is JSON Lines, each line valid
  validate_json.py --check-schemas DIR      every *.schema.json is a valid schema

Exit 0 when valid; 1, naming the first problem, when not. Nothing but JSON
may be in FILE: a text line before the document is an error (the contract
of docs/json-output.md).
"""
import glob
import json
import sys

from jsonschema import Draft202012Validator


def load(path):
    return sys.stdin.read() if path == "-" else open(path, encoding="utf-8").read()


def fail(what):
    print(f"validate_json: {what}", file=sys.stderr)
    sys.exit(1)


def validate(validator, document, where):
    errors = sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))
    if errors:
        e = errors[0]
        fail(f"{where}: at /{'/'.join(str(p) for p in e.absolute_path)}: {e.message}")


def main(argv):
    if len(argv) == 2 and argv[0] == "--check-schemas":
        files = sorted(glob.glob(f"{argv[1]}/*.schema.json"))
        if not files:
            fail(f"no schemas in {argv[1]}")
        for f in files:
            Draft202012Validator.check_schema(json.load(open(f, encoding="utf-8")))
        print(f"validate_json: {len(files)} schemas are valid")
        return 0
    lines = argv[:1] == ["--lines"]
    if lines:
        argv = argv[1:]
    if len(argv) != 2:
        fail("usage: validate_json.py [--lines] SCHEMA FILE|-  |  --check-schemas DIR")
    schema = json.load(open(argv[0], encoding="utf-8"))
    validator = Draft202012Validator(schema)
    text = load(argv[1])
    if lines:
        rows = text.splitlines()
        if not rows:
            fail(f"{argv[1]}: no lines")
        for n, row in enumerate(rows, 1):
            try:
                document = json.loads(row)
            except ValueError as e:
                fail(f"{argv[1]}:{n}: not JSON: {e}")
            validate(validator, document, f"{argv[1]}:{n}")
    else:
        try:
            document = json.loads(text)
        except ValueError as e:
            fail(f"{argv[1]}: not exactly one JSON document: {e}")
        validate(validator, document, argv[1])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
