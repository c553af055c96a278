#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""boundary_files.py MESH CORNERS.txt SCALE.txt

Writes the two side files of the bit-check's `ricci_flow disk --boundary polygon|mixed` runs for a
disk MESH (ASCII OFF or OBJ, optionally .gz): CORNERS.txt puts four corners of 90 degrees at four
boundary vertices equally spaced along the (first) boundary loop; SCALE.txt prescribes
u = 0.1 sin(2 pi t) at every third boundary vertex, t its position along the loop in [0, 1).
Deterministic, so two builds see the same files."""
import gzip
import math
import sys


def faces_of(path):
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        text = f.read()
    lower = path.lower()
    faces = []
    if lower.endswith(".obj") or lower.endswith(".obj.gz"):
        for line in text.splitlines():
            if line.startswith("f "):
                faces.append([int(t.split("/")[0]) - 1 for t in line.split()[1:]])
        return faces
    tokens = []
    for line in text.splitlines():
        line = line.split("#")[0].strip()
        if line:
            tokens.extend(line.split())
    k = 1 if tokens[0].upper().endswith("OFF") else 0
    nv, nf = int(tokens[k]), int(tokens[k + 1])
    k += 3 + 3 * nv
    for _ in range(nf):
        n = int(tokens[k])
        faces.append([int(t) for t in tokens[k + 1:k + 1 + n]])
        k += 1 + n
    return faces


def boundary_loop(faces):
    directed = set()
    for f in faces:
        for a, b in zip(f, f[1:] + f[:1]):
            directed.add((a, b))
    nxt = {}
    for a, b in directed:
        if (b, a) not in directed:
            nxt[b] = a  # the boundary walked against the faces' orientation; order only matters for spacing
    start = min(nxt)
    loop, v = [start], nxt[start]
    while v != start:
        loop.append(v)
        v = nxt[v]
    return loop


def main():
    mesh, corners, scale = sys.argv[1:4]
    loop = boundary_loop(faces_of(mesh))
    n = len(loop)
    with open(corners, "w") as f:
        f.write("# four 90-degree corners, equally spaced along the boundary\n")
        for k in range(4):
            f.write("%d 90\n" % loop[(k * n) // 4])
    with open(scale, "w") as f:
        f.write("# u = 0.1 sin(2 pi t) at every third boundary vertex\n")
        for k in range(0, n, 3):
            f.write("%d %.17g\n" % (loop[k], 0.1 * math.sin(2 * math.pi * k / n)))


if __name__ == "__main__":
    main()
