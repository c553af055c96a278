#!/usr/bin/env python3
# Copyright (c) 2026 Ricci_flow contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Validates reports of `ricci_flow` against the JSON Schemas of doc/Ricci_flow/schema/.

  scripts/validate_reports.py COMMAND REPORT.json...     (COMMAND: disk, cap, deform, uniformize, batch)
  scripts/validate_reports.py --list FILE                FILE: one 'COMMAND PATH' per line

Prints one line per report, `valid PATH` or `INVALID PATH: reason`, and exits with 0 when every
report is valid, 1 otherwise, and 77 when the Python package jsonschema (Debian:
python3-jsonschema, draft 2020-12 from version 4) is not installed. The report must also be
strict JSON: NaN and Infinity, which Python's parser would accept, are refused.
"""
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCHEMAS = os.path.join(ROOT, "doc", "Ricci_flow", "schema")


def refuse_constant(name):
    raise ValueError("not JSON: " + name)


def main(argv):
    try:
        import jsonschema
        validator_class = jsonschema.Draft202012Validator
    except (ImportError, AttributeError):
        print("jsonschema with draft 2020-12 is not installed (Debian: python3-jsonschema)")
        return 77
    pairs = []
    if len(argv) >= 2 and argv[0] == "--list":
        with open(argv[1], encoding="utf-8") as f:
            for line in f:
                line = line.strip()
                if line:
                    command, path = line.split(" ", 1)
                    pairs.append((command, path))
    elif len(argv) >= 2:
        pairs = [(argv[0], p) for p in argv[1:]]
    else:
        print(__doc__)
        return 2
    validators = {}
    bad = 0
    for command, path in pairs:
        if command not in validators:
            with open(os.path.join(SCHEMAS, command + ".schema.json"), encoding="utf-8") as f:
                schema = json.load(f)
            validator_class.check_schema(schema)
            validators[command] = validator_class(schema)
        try:
            with open(path, encoding="utf-8") as f:
                report = json.load(f, parse_constant=refuse_constant)
        except (OSError, ValueError) as e:
            print("INVALID %s: %s" % (path, e))
            bad += 1
            continue
        errors = sorted(validators[command].iter_errors(report), key=lambda e: list(e.path))
        if errors:
            bad += 1
            print("INVALID %s: %s" % (path, "; ".join(
                "%s: %s" % ("/".join(str(p) for p in e.path) or "(top)", e.message) for e in errors[:5])))
        else:
            print("valid %s" % path)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
