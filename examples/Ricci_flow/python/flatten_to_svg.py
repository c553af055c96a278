#!/usr/bin/env python3
# Copyright (c) 2026 Ricci_flow contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Flattens a disk with the Python module and draws the layout as an SVG (standard library + numpy).

  PYTHONPATH=build/python python3 examples/Ricci_flow/python/flatten_to_svg.py [MESH] [-o OUT.svg]
          [--boundary free|circle] [--cones FILE]

MESH defaults to the corpus disk ../shared/meshes/disk/cgal_mushroom.off when the corpus is there
(from the repository root), else to the bundled examples/Ricci_flow/data/nefertiti.off. Each
triangle of the map is filled by its area distortion, log(area in the map / area on the
surface): blue where the map shrinks, red where it grows (a conformal map keeps angles, not
areas: this is 2u, the conformal factor). The report's main figures are printed.
"""
import argparse
import math
import os
import sys

import numpy as np

import ricci_flow

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))


def default_mesh():
    corpus = os.path.join(ROOT, "..", "shared", "meshes", "disk", "cgal_mushroom.off")
    if os.path.exists(corpus):
        return os.path.normpath(corpus)
    return os.path.join(ROOT, "examples", "Ricci_flow", "data", "nefertiti.off")


def colour(t):
    """t in [-1, 1]: blue, white, red"""
    t = max(-1.0, min(1.0, t))
    if t < 0:
        return "#%02x%02xff" % (int(255 * (1 + t)), int(255 * (1 + t)))
    return "#ff%02x%02x" % (int(255 * (1 - t)), int(255 * (1 - t)))


def triangle_areas(P, F):
    a, b, c = P[F[:, 0]], P[F[:, 1]], P[F[:, 2]]
    if P.shape[1] == 2:
        return 0.5 * ((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


def write_svg(path, corners, distortion, title, circle):
    """corners: (m, 3, 2) triangle corners in the map"""
    lo, hi = corners.reshape(-1, 2).min(axis=0), corners.reshape(-1, 2).max(axis=0)
    size = 800.0
    s = size / max(hi[0] - lo[0], hi[1] - lo[1])
    spread = max(1e-12, float(np.percentile(np.abs(distortion), 98)))

    def xy(p):
        return "%.3f,%.3f" % ((p[0] - lo[0]) * s + 10, (hi[1] - p[1]) * s + 10)
    w, h = (hi[0] - lo[0]) * s + 20, (hi[1] - lo[1]) * s + 20
    with open(path, "w", encoding="utf-8") as f:
        f.write('<svg xmlns="http://www.w3.org/2000/svg" width="%.0f" height="%.0f" viewBox="0 0 %.1f %.1f">\n' % (w, h, w, h))
        f.write("<title>%s</title>\n" % title.replace("&", "&amp;").replace("<", "&lt;"))
        f.write('<g stroke="#333" stroke-width="0.3" stroke-linejoin="round">\n')
        for t, d in zip(corners, distortion):
            f.write('<polygon points="%s %s %s" fill="%s"/>\n' % (xy(t[0]), xy(t[1]), xy(t[2]), colour(d / spread)))
        f.write("</g>\n")
        if circle:
            c = xy((0.0, 0.0)).split(",")
            f.write('<circle cx="%s" cy="%s" r="%.3f" fill="none" stroke="#000" stroke-width="1"/>\n' % (c[0], c[1], s))
        f.write("</svg>\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("mesh", nargs="?", default=default_mesh())
    ap.add_argument("-o", "--output", default="ricci_flow_output/flatten_to_svg.svg")
    ap.add_argument("--boundary", default="free", choices=["free", "circle"])
    ap.add_argument("--cones", help="a cones file: 'VERTEX_INDEX CURVATURE' per line")
    a = ap.parse_args()

    V, F = ricci_flow.read_mesh(a.mesh)
    last = [0.0]

    def progress(iteration, error):
        if iteration == 1 or iteration % 10 == 0:
            print("  iteration %d  max|k - k*| = %.2g" % (iteration, error), file=sys.stderr)

    try:
        uv, report = ricci_flow.flatten(V, F, boundary=a.boundary, cones=a.cones, progress=progress)
    except ricci_flow.Error as e:
        print("ricci_flow: %s: %s" % (e.status, e.message), file=sys.stderr)
        return 1
    corners = uv[F] if uv.ndim == 2 else uv  # per vertex (n, 2) or per corner (m, 3, 2)
    used = np.zeros(len(F), dtype=bool)
    area3 = triangle_areas(V, F)
    area2 = 0.5 * ((corners[:, 1, 0] - corners[:, 0, 0]) * (corners[:, 2, 1] - corners[:, 0, 1]) -
                   (corners[:, 1, 1] - corners[:, 0, 1]) * (corners[:, 2, 0] - corners[:, 0, 0]))
    used = (area3 > 0) & (area2 > 0)
    distortion = np.zeros(len(F))
    ratio = area2[used] / area3[used]
    distortion[used] = np.log(ratio / np.exp(np.mean(np.log(ratio))))
    out = a.output
    if os.path.dirname(out):
        os.makedirs(os.path.dirname(out), exist_ok=True)
    write_svg(out, corners, distortion, "ricci_flow.flatten of " + os.path.basename(a.mesh), a.boundary == "circle")
    print("%s: %d vertices, %d faces: %s in %d iterations (max |k - k*| = %.2g), %d flips, %.3f s; "
          "area distortion exp(+-%.2f) (98th percentile)"
          % (os.path.basename(a.mesh), report["vertices"], report["faces"], report["status"], report["iterations"],
             report["max_curvature_error"], report["flips"], report["seconds_total"],
             float(np.percentile(np.abs(distortion), 98))))
    print("wrote " + out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
