#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""compare.py A B [--tolerance T]

Compares two bit-check trees written by scripts/bitcheck/run.sh (one per build): every file of A
must exist in B and the other way round. Per file it prints "identical", or the largest relative
difference of the numbers it holds and the first differing field. Numbers are read as floats
(hex floats '%a' included); REPORT.json files are compared without their "seconds*" keys and
with each tree's own path (in output file names) replaced by <ROOT>; other
lines must be equal as text. With --tolerance 0 (the default) any difference fails; with T > 0 a
file whose numbers differ by at most T relative (and whose text is otherwise equal) passes as
"within T". Exit code 0 iff every file passed."""
import json
import math
import os
import re
import sys

NUMBER = re.compile(r"^[-+]?(0x[0-9a-fA-F.]+p[-+]?\d+|inf|nan|\d+(\.\d*)?([eE][-+]?\d+)?|\.\d+([eE][-+]?\d+)?)$", re.I)


def as_number(t):
    if not NUMBER.match(t):
        return None
    try:
        return float.fromhex(t) if "0x" in t.lower() else float(t)
    except ValueError:
        return None


def rel(a, b):
    if a == b or (math.isnan(a) and math.isnan(b)):
        return 0.0
    if math.isinf(a) or math.isinf(b) or math.isnan(a) or math.isnan(b):
        return math.inf
    return abs(a - b) / max(abs(a), abs(b))


def strip_seconds(x, root=None):
    """without the "seconds*" keys, and with the tree's own path (output file names) as <ROOT>"""
    if isinstance(x, dict):
        return {k: strip_seconds(v, root) for k, v in x.items() if not k.startswith("seconds")}
    if isinstance(x, list):
        return [strip_seconds(v, root) for v in x]
    if isinstance(x, str) and root:
        return x.replace(root, "<ROOT>")
    return x


def flatten(x, prefix=""):
    if isinstance(x, dict):
        for k, v in x.items():
            yield from flatten(v, prefix + "." + k)
    elif isinstance(x, list):
        for i, v in enumerate(x):
            yield from flatten(v, "%s[%d]" % (prefix, i))
    else:
        yield prefix, x


def compare_json(pa, pb, ra=None, rb=None):
    with open(pa) as f:
        a = strip_seconds(json.load(f), ra)
    with open(pb) as f:
        b = strip_seconds(json.load(f), rb)
    fa, fb = list(flatten(a)), list(flatten(b))
    worst, first = 0.0, None
    if [k for k, _ in fa] != [k for k, _ in fb]:
        ka, kb = [k for k, _ in fa], [k for k, _ in fb]
        i = next((i for i in range(min(len(ka), len(kb))) if ka[i] != kb[i]), min(len(ka), len(kb)))
        return math.inf, "keys differ at %s / %s" % (ka[i] if i < len(ka) else "-", kb[i] if i < len(kb) else "-")
    for (k, va), (_, vb) in zip(fa, fb):
        if va == vb:
            continue
        if isinstance(va, (int, float)) and isinstance(vb, (int, float)) and not isinstance(va, bool):
            d = rel(float(va), float(vb))
        else:
            d = math.inf
        if d > worst:
            worst = d
        if first is None:
            first = "%s: %r vs %r" % (k, va, vb)
    return worst, first


def compare_text(pa, pb):
    with open(pa, "rb") as f:
        ta = f.read()
    with open(pb, "rb") as f:
        tb = f.read()
    if ta == tb:
        return 0.0, None
    la, lb = ta.decode(errors="replace").split("\n"), tb.decode(errors="replace").split("\n")
    if len(la) != len(lb):
        return math.inf, "line count %d vs %d" % (len(la), len(lb))
    worst, first = 0.0, None
    for n, (x, y) in enumerate(zip(la, lb)):
        if x == y:
            continue
        wx, wy = x.split(), y.split()
        if len(wx) != len(wy):
            return math.inf, "line %d: %r vs %r" % (n + 1, x[:80], y[:80])
        for i, (s, t) in enumerate(zip(wx, wy)):
            if s == t:
                continue
            a, b = as_number(s), as_number(t)
            d = rel(a, b) if a is not None and b is not None else math.inf
            worst = max(worst, d)
            if first is None:
                first = "line %d (%s) field %d: %s vs %s" % (n + 1, wx[0], i, s, t)
    return worst, first


def main():
    args = sys.argv[1:]
    tol = 0.0
    if "--tolerance" in args:
        i = args.index("--tolerance")
        tol = float(args[i + 1])
        del args[i:i + 2]
    if len(args) != 2:
        print(__doc__)
        return 2
    A, B = args

    def files(root):
        out = set()
        for d, _, fs in os.walk(root):
            for f in fs:
                out.add(os.path.relpath(os.path.join(d, f), root))
        return out

    fa, fb = files(A), files(B)
    ok = True
    for f in sorted(fa - fb):
        print("%s: only in %s" % (f, A)); ok = False
    for f in sorted(fb - fa):
        print("%s: only in %s" % (f, B)); ok = False
    identical = 0
    for f in sorted(fa & fb):
        pa, pb = os.path.join(A, f), os.path.join(B, f)
        worst, first = (compare_json(pa, pb, os.path.abspath(A), os.path.abspath(B)) if f.endswith(".json")
                        else compare_text(pa, pb))
        if worst == 0.0 and first is None:
            identical += 1
            print("%s: identical" % f)
        elif worst <= tol:
            print("%s: within %g (largest relative difference %.3g; first: %s)" % (f, tol, worst, first))
        else:
            ok = False
            print("%s: DIFFERS (largest relative difference %.3g; first: %s)" % (f, worst, first))
    print("%d files, %d identical, %s" % (len(fa | fb), identical, "PASS" if ok else "FAIL"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
