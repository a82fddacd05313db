#!/usr/bin/env python3
"""Validates scenario files against scenarios/schema/scenario.schema.json (JSON Schema draft-07).

Each file must begin with the yaml-language-server modeline naming the schema by its path relative to
the file (what editors follow), and must validate. With --expect-invalid each file must fail the schema
instead (tests/data/bad: what an editor would flag). One line per problem; exit 1 if any.
Usage: validate_scenarios.py [--expect-invalid] SCHEMA FILE...
"""
import json
import os
import sys

import jsonschema
import yaml

MODELINE = "# yaml-language-server: $schema="


def main(argv):
    expect_invalid = "--expect-invalid" in argv
    args = [a for a in argv if a != "--expect-invalid"]
    schema_path, files = args[0], args[1:]
    with open(schema_path) as f:
        validator = jsonschema.Draft7Validator(json.load(f))
    problems = 0
    for path in files:
        with open(path) as f:
            text = f.read()
        if not expect_invalid:
            first = text.split("\n", 1)[0]
            wanted = MODELINE + os.path.relpath(schema_path, os.path.dirname(os.path.abspath(path)))
            if first != wanted:
                print(f"{path}:1: expected the modeline '{wanted}' as the first line, found '{first}'")
                problems += 1
        errors = sorted(validator.iter_errors(yaml.safe_load(text)), key=lambda e: list(map(str, e.absolute_path)))
        if expect_invalid and not errors:
            print(f"{path}: expected the schema to refuse it, found it valid")
            problems += 1
        if not expect_invalid:
            for e in errors:
                print(f"{path}: {'.'.join(map(str, e.absolute_path)) or '(top)'}: {e.message}")
                problems += 1
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
