#!/usr/bin/env python3
# Copyright (c) 2026 Ricci_flow contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The README's tables of report keys, generated from the JSON Schemas (doc/Ricci_flow/schema/).

  scripts/report_key_tables.py --write README.md   rewrites every table between
                                                   <!-- report-keys: NAME --> and <!-- /report-keys -->
  scripts/report_key_tables.py --check README.md   fails when a table differs from its schema
                                                   (or a schema has no table)

NAME is a schema (disk, cap, deform, batch) or `deform-frame` (an element of frame_reports).
Standard-library Python only.
"""
import json
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCHEMAS = os.path.join(ROOT, "doc", "Ricci_flow", "schema")
BLOCK = re.compile(r"(<!-- report-keys: ([a-z-]+) -->\n)(.*?)(<!-- /report-keys -->)", re.S)


def type_text(p):
    if "const" in p:
        return json.dumps(p["const"])
    if "enum" in p:
        vals = [v for v in p["enum"] if v is not None]
        t = "string" if len(vals) > 6 else " \\| ".join(json.dumps(v) for v in vals)
        return t + (" or null" if None in p["enum"] else "")
    t = p.get("type", "")
    ts = t if isinstance(t, list) else [t]
    return " or ".join(ts)


def table(properties):
    rows = ["| key | type | meaning |", "|---|---|---|"]
    for k, p in properties.items():
        rows.append("| `%s` | %s | %s |" % (k, type_text(p), p.get("description", "").replace("\n", " ")))
    return "\n".join(rows) + "\n"


def tables():
    out = {}
    for f in sorted(os.listdir(SCHEMAS)):
        if f.endswith(".schema.json"):
            name = f[: -len(".schema.json")]
            with open(os.path.join(SCHEMAS, f), encoding="utf-8") as h:
                s = json.load(h)
            out[name] = table(s["properties"])
            if name == "deform":
                out["deform-frame"] = table(s["properties"]["frame_reports"]["items"]["properties"])
    return out


def main(argv):
    if len(argv) != 2 or argv[0] not in ("--write", "--check"):
        print(__doc__)
        return 2
    path = argv[1]
    text = open(path, encoding="utf-8").read()
    want = tables()
    seen = set()
    bad = []

    def replace(m):
        name = m.group(2)
        seen.add(name)
        if name not in want:
            bad.append("no schema for the table '%s'" % name)
            return m.group(0)
        if m.group(3) != want[name]:
            bad.append("the table '%s' differs from its schema" % name)
        return m.group(1) + want[name] + m.group(4)

    new = BLOCK.sub(replace, text)
    for name in want:
        if name not in seen:
            bad.append("no table for the schema '%s' (add <!-- report-keys: %s --> ... <!-- /report-keys -->)" % (name, name))
    if argv[0] == "--write":
        with open(path, "w", encoding="utf-8") as f:
            f.write(new)
        missing = [b for b in bad if b.startswith("no ")]
        for b in missing:
            print(b)
        return 1 if missing else 0
    for b in bad:
        print("%s: %s (run scripts/report_key_tables.py --write %s)" % (path, b, path))
    if not bad:
        print("%s: %d report key tables agree with their schemas" % (path, len(seen)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
