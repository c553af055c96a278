#!/usr/bin/env python3
# Copyright (c) 2026 Ricci_flow contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The Python module `ricci_flow` (python/): unittest, run by ctest (test/Ricci_flow/CMakeLists.txt).

  test_python.py --program BUILD/bin/ricci_flow --source REPO --part core|corpus

core: the oracles of the C++ tests on generated meshes (Moebius exactness of the Riemann map of
a disk lifted onto the sphere, a planar disk kept by the free-boundary flow, the modulus of a
torus of revolution), bad inputs raising the right status with the arrays left as they were,
numpy dtypes and layouts, the report against the command's JSON Schema, the results equal to
the program's OBJ and REPORT.json to the last bit, the progress callback, max_seconds, Ctrl-C,
the GIL released. corpus: the same comparison with the program on meshes of ../shared/meshes
(exit 77, ctest's *Skipped*, when the corpus is absent).
"""
import argparse
import json
import math
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import numpy as np

import ricci_flow

ARGS = None
SKIP_CODE = 77
TIMING_KEYS = {"input", "output", "directory"}  # and every key seconds*


# ------------------------------------------------------------------------------------------------
# generated meshes

def hexagonal_disk(rings):
    """the triangular lattice clipped to a hexagon of `rings` rings, scaled into the unit disk:
    a strictly Delaunay planar disk (every interior edge between two equilateral triangles)"""
    index, pts = {}, []
    for a in range(-rings, rings + 1):
        for b in range(-rings, rings + 1):
            if abs(a) <= rings and abs(b) <= rings and abs(a + b) <= rings:
                index[(a, b)] = len(pts)
                pts.append((a + 0.5 * b, b * math.sqrt(3) / 2))
    tris = []
    for (a, b), i in index.items():
        for t in (((a + 1, b), (a, b + 1)), ((a, b + 1), (a - 1, b + 1))):
            if t[0] in index and t[1] in index:
                tris.append((i, index[t[0]], index[t[1]]))
    z = np.array([complex(x, y) for x, y in pts]) / (rings * 1.0001)
    return z, np.array(tris, dtype=np.int64)


def ring_disk(rings):
    """concentric rings of the unit disk (6k vertices on the ring of radius k / rings, each ring
    turned by half a step), consecutive rings zipped by angle: a planar disk whose boundary
    vertices are on the unit circle"""
    z = [0j]
    ring = [[0]]
    for k in range(1, rings + 1):
        n = 6 * k
        ring.append(list(range(len(z), len(z) + n)))
        z += [k / rings * np.exp(2j * math.pi * (j + 0.5 * (k % 2)) / n) for j in range(n)]
    z = np.array(z)
    tris = []
    for k in range(1, rings + 1):
        inner, outer = ring[k - 1], ring[k]
        if k == 1:
            tris += [(0, outer[j], outer[(j + 1) % 6]) for j in range(6)]
            continue
        def angle(v, turns):
            return (np.angle(z[v]) % (2 * math.pi)) + 2 * math.pi * turns
        ia = sorted(inner, key=lambda v: np.angle(z[v]) % (2 * math.pi))
        oa = sorted(outer, key=lambda v: np.angle(z[v]) % (2 * math.pi))
        i = j = 0
        while i < len(ia) or j < len(oa):
            a_next = angle(ia[(i + 1) % len(ia)], (i + 1) // len(ia)) if i < len(ia) else float("inf")
            o_next = angle(oa[(j + 1) % len(oa)], (j + 1) // len(oa)) if j < len(oa) else float("inf")
            if o_next <= a_next:
                tris.append((ia[i % len(ia)], oa[j % len(oa)], oa[(j + 1) % len(oa)]))
                j += 1
            else:
                tris.append((ia[i % len(ia)], oa[j % len(oa)], ia[(i + 1) % len(ia)]))
                i += 1
    F = []
    for t in tris:
        a, b, c = (z[v] for v in t)
        F.append(t if ((b - a).conjugate() * (c - a)).imag > 0 else (t[0], t[2], t[1]))
    return z, np.array(F, dtype=np.int64)


def lawson_flips(z, F):
    """the Delaunay triangulation of the planar points z from the triangulation F (Lawson's flips
    of the edges whose opposite angles sum to more than pi)"""
    F = [list(map(int, t)) for t in F]

    def incircle(a, b, c, d):  # > 0: d inside the circle of the counter-clockwise a, b, c
        q = z[d]
        m = np.array([[p.real - q.real, p.imag - q.imag, abs(p - q) ** 2] for p in (z[a], z[b], z[c])])
        return np.linalg.det(m)
    changed = True
    while changed:
        changed = False
        edge = {}
        for f, t in enumerate(F):
            for k in range(3):
                edge[(t[k], t[(k + 1) % 3])] = (f, t[(k + 2) % 3])
        for (i, j), (f, c) in edge.items():
            if (j, i) not in edge or i > j:
                continue
            g, d = edge[(j, i)]
            if incircle(i, j, c, d) > 1e-12:
                F[f], F[g] = [c, i, d], [d, j, c]
                changed = True
                break
    return np.array(F, dtype=np.int64)


def automorphism(z, a):
    return (z - a) / (1 - np.conj(a) * z)


def lift_to_sphere(z):
    """inverse stereographic projection from the north pole: the unit disk onto the lower hemisphere"""
    q = np.abs(z) ** 2
    return np.stack([2 * z.real / (1 + q), 2 * z.imag / (1 + q), (q - 1) / (1 + q)], axis=1)


def planar(z):
    return np.stack([z.real, z.imag, np.zeros(len(z))], axis=1)


def torus_of_revolution(R, r, n, m):
    """an n x m grid on the torus of revolution of radii R > r (n around the axis)"""
    V, F = [], []
    for i in range(n):
        phi = 2 * math.pi * i / n
        for j in range(m):
            theta = 2 * math.pi * j / m
            V.append(((R + r * math.cos(theta)) * math.cos(phi), (R + r * math.cos(theta)) * math.sin(phi), r * math.sin(theta)))
    for i in range(n):
        for j in range(m):
            a, b = i * m + j, ((i + 1) % n) * m + j
            c, d = ((i + 1) % n) * m + (j + 1) % m, i * m + (j + 1) % m
            F += [(a, b, c), (a, c, d)]
    return np.array(V), np.array(F, dtype=np.int64)


def octahedron_sphere(levels):
    """the octahedron subdivided `levels` times, on the unit sphere"""
    V = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    F = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
    V = [np.array(v, dtype=float) for v in V]
    for _ in range(levels):
        mid, G = {}, []

        def m(i, j):
            k = (min(i, j), max(i, j))
            if k not in mid:
                p = V[i] + V[j]
                V.append(p / np.linalg.norm(p))
                mid[k] = len(V) - 1
            return mid[k]
        for a, b, c in F:
            ab, bc, ca = m(a, b), m(b, c), m(c, a)
            G += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
        F = G
    return np.array(V), np.array(F, dtype=np.int64)


def polycube(cells):
    """the boundary of a slab of unit cubes (`cells`: rows of '#' a cube, '.' a hole), each square
    split into two triangles, oriented outwards: genus = the number of holes"""
    index, V, F = {}, [], []
    full = lambda x, y, z: z == 0 and 0 <= y < len(cells) and 0 <= x < len(cells[0]) and cells[y][x] == "#"

    def vid(p):
        if p not in index:
            index[p] = len(V)
            V.append(p)
        return index[p]
    for y in range(len(cells)):
        for x in range(len(cells[0])):
            if not full(x, y, 0):
                continue
            c = (x, y, 0)
            for k in range(3):
                for sg in (-1, 1):
                    n = list(c)
                    n[k] += sg
                    if full(*n):
                        continue
                    k1, k2 = (k + 1) % 3, (k + 2) % 3
                    quad = []
                    for da, db in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        g = [0, 0, 0]
                        g[k] = c[k] + (1 if sg > 0 else 0)
                        g[k1] = c[k1] + da
                        g[k2] = c[k2] + db
                        quad.append(vid(tuple(g)))
                    if sg < 0:
                        quad = quad[::-1]
                    F += [(quad[0], quad[1], quad[2]), (quad[0], quad[2], quad[3])]
    return np.array(V, dtype=float), np.array(F, dtype=np.int64)


def cross_ratio(z, q):
    a, b, c, d = (z[i] for i in q)
    return (a - c) * (b - d) / ((a - d) * (b - c))


def max_cross_ratio_error(w, z, count=400, seed=3):
    """the largest relative difference of the complex cross-ratios of `count` quadruples of
    vertices (Moebius invariant) between the points w and z"""
    rng = np.random.default_rng(seed)
    worst = 0.0
    n = len(z)
    for _ in range(count):
        q = rng.choice(n, 4, replace=False)
        cz = cross_ratio(z, q)
        worst = max(worst, abs(cross_ratio(w, q) - cz) / abs(cz))
    return worst


def validate(command, report):
    """the report against doc/Ricci_flow/schema/<command>.schema.json (None when jsonschema is absent)"""
    try:
        import jsonschema
        validator = jsonschema.Draft202012Validator
    except (ImportError, AttributeError):
        return None
    with open(os.path.join(ARGS.source, "doc", "Ricci_flow", "schema", command + ".schema.json")) as f:
        schema = json.load(f)
    errors = sorted(validator(schema).iter_errors(report), key=str)
    return [e.message for e in errors]


# ------------------------------------------------------------------------------------------------
# the program, for the comparisons

def run_program(args, cwd):
    r = subprocess.run([ARGS.program] + args + ["--quiet"], cwd=cwd, capture_output=True, text=True, timeout=600)
    return r


def read_obj(path):
    """v, vt, and per face the (v, vt) index triples of an OBJ file the program wrote"""
    v, vt, f = [], [], []
    with open(path) as fh:
        for line in fh:
            t = line.split()
            if not t:
                continue
            if t[0] == "v":
                v.append([float(x) for x in t[1:4]])
            elif t[0] == "vt":
                vt.append([float(x) for x in t[1:3]])
            elif t[0] == "f":
                f.append([[int(y) - 1 if y else -1 for y in (c.split("/") + [""])[:2]] for c in t[1:]])
    return np.array(v), np.array(vt), f


def obj_uv(path):
    """the program's map as the module returns it: vt per vertex (n, 2) when the OBJ's faces
    use the vertex index as vt index, else per face corner (m, 3, 2)"""
    v, vt, f = read_obj(path)
    per_vertex = all(c[0] == c[1] for face in f for c in face)
    if per_vertex:
        return vt
    return np.array([[vt[c[1]] for c in face] for face in f])


def same_report(test, a, b, what):
    """equal keys in the same order, equal values but the times and paths"""
    test.assertEqual(list(a.keys()), list(b.keys()), what + ": the keys")
    for k in a:
        if k in TIMING_KEYS or k.startswith("seconds"):
            continue
        if k == "frame_reports":
            test.assertEqual(len(a[k]), len(b[k]))
            for fa, fb in zip(a[k], b[k]):
                test.assertEqual({x: y for x, y in fa.items() if not x.startswith("seconds")},
                                 {x: y for x, y in fb.items() if not x.startswith("seconds")}, what + ": a frame")
            continue
        test.assertEqual(a[k], b[k], "%s: report key %s" % (what, k))


def bitwise_equal(a, b):
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return a.shape == b.shape and a.tobytes() == b.tobytes()


# ------------------------------------------------------------------------------------------------
# core

class Oracles(unittest.TestCase):
    def test_riemann_map_of_a_moved_disk_on_the_sphere_is_exact(self):
        # vertex scaling is Moebius invariant: the lift of a planar Delaunay disk w (boundary on the
        # unit circle) onto the sphere has w as its Riemann map, up to a Moebius map (cross-ratios
        # equal), with and without flips (the Delaunay triangulation is the solution's)
        z, F = ring_disk(8)
        F = lawson_flips(z, F)
        w = automorphism(z, 0.55 + 0.1j)
        e = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
        for radius in (1.0, 0.8):  # the lower hemisphere, a smaller cap off the pole
            V = lift_to_sphere(w if radius == 1.0 else radius * w + 0.15)
            for flips in (True, False):
                uv, rep = ricci_flow.riemann_map(V, F, flips=flips)
                self.assertEqual(rep["status"], "OK")
                self.assertTrue(rep["layout_injective"] and rep["layout_per_vertex"])
                self.assertEqual(rep["flips"], 0)
                self.assertLessEqual(rep["max_curvature_error"], 1e-10)
                zu = uv[:, 0] + 1j * uv[:, 1]
                err = max_cross_ratio_error(zu, w)
                self.assertLessEqual(err, 1e-10, "cap %g, flips %s: cross-ratios of the map against w: %g" % (radius, flips, err))
                on_circle = np.abs(np.abs(zu[self.boundary_vertices(F)]) - 1).max()
                self.assertLessEqual(on_circle, 1e-12)
                self.assertEqual(validate("disk", rep) or [], [])
            # free boundary: the cap's boundary is a circle of the sphere; the projection from its
            # pole makes u constant on it, so the free-boundary map is also a Moebius image of w;
            # for the hemisphere the equator's chords are the planar lengths (u = 0 on the
            # boundary): the map is w itself, up to a rigid motion
            uv, rep = ricci_flow.flatten(V, F)
            zu = uv[:, 0] + 1j * uv[:, 1]
            self.assertLessEqual(max_cross_ratio_error(zu, w), 1e-10)
            if radius == 1.0:
                l0, l1 = np.abs(w[e[:, 0]] - w[e[:, 1]]), np.abs(zu[e[:, 0]] - zu[e[:, 1]])
                self.assertLessEqual(np.abs(l1 / l0 - 1).max(), 1e-10)
            # negative control: one interior vertex 1% off the sphere, and the map is no Moebius
            # image of w any more
            bumped = V.copy()
            bumped[int(np.argmin(np.abs(w - 0.55 - 0.1j)))] *= 1.01
            uv, rep = ricci_flow.riemann_map(bumped, F)
            self.assertGreater(max_cross_ratio_error(uv[:, 0] + 1j * uv[:, 1], w), 1e-5)

    @staticmethod
    def boundary_vertices(F):
        count = {}
        for t in F:
            for k in range(3):
                e = tuple(sorted((int(t[k]), int(t[(k + 1) % 3]))))
                count[e] = count.get(e, 0) + 1
        return sorted({v for e, c in count.items() if c == 1 for v in e})

    def test_planar_disk_is_kept(self):
        z, F = hexagonal_disk(6)
        rng = np.random.default_rng(5)
        z = z + 0.02 * (rng.random(len(z)) - 0.5) + 0.02j * (rng.random(len(z)) - 0.5)
        V = planar(z)
        uv, rep = ricci_flow.flatten(V, F)
        self.assertEqual(rep["status"], "OK")
        # the flat disk with u = 0 on the boundary is the input itself, up to a rigid motion
        e = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
        l0 = np.linalg.norm(V[e[:, 0], :2] - V[e[:, 1], :2], axis=1)
        l1 = np.linalg.norm(uv[e[:, 0]] - uv[e[:, 1]], axis=1)
        self.assertLessEqual(np.abs(l1 / l0 - 1).max(), 1e-10)
        self.assertEqual(rep["input_faces_flipped"], 0)

    def test_polygon_corners_and_cones(self):
        # a rectangle: four 90-degree corners; the layout's corner angles are 90 degrees
        z, F = hexagonal_disk(5)
        V = planar(z)
        b = Oracles.boundary_vertices(F)
        ang = np.angle(z[b])
        corners = {int(b[int(np.argmin(np.abs(np.angle(np.exp(1j * (ang - t))))))]): 90.0 for t in (0.3, 1.9, 3.5, 5.0)}
        uv, rep = ricci_flow.flatten(V, F, boundary="polygon", corners=corners)
        self.assertEqual(rep["status"], "OK")
        # the same as a list of pairs and as a file
        uv2, _ = ricci_flow.flatten(V, F, boundary="polygon", corners=list(corners.items()))
        self.assertTrue(bitwise_equal(uv, uv2))
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "corners.txt")
            with open(path, "w") as f:
                for k, a in corners.items():
                    f.write("%d %r\n" % (k, a))
            uv3, _ = ricci_flow.flatten(V, F, boundary="polygon", corners=path)
            self.assertTrue(bitwise_equal(uv, uv3))
        # Gauss-Bonnet refused: three right angles
        three = dict(list(corners.items())[:3])
        with self.assertRaises(ricci_flow.Error) as c:
            ricci_flow.flatten(V, F, boundary="polygon", corners=three)
        self.assertEqual(c.exception.status, "GAUSS_BONNET_VIOLATED")
        # a cone at the centre vertex: per-corner map
        centre = int(np.argmin(np.abs(z)))
        uvc, rep = ricci_flow.flatten(V, F, cones={centre: math.pi / 2})
        self.assertEqual(rep["status"], "OK")
        self.assertEqual(rep["cones"], 1)
        self.assertEqual(uvc.shape, (len(F), 3, 2))
        # a cone on the boundary is refused, naming the argument
        with self.assertRaises(ricci_flow.Error) as c:
            ricci_flow.flatten(V, F, cones={b[0]: 0.5})
        self.assertEqual(c.exception.status, "INVALID_PARAMETER")
        self.assertIn("<cones>", c.exception.message)
        self.assertIn("on the boundary", c.exception.message)

    def test_torus_of_revolution_modulus(self):
        # the flat torus of a torus of revolution is the rectangle 2 pi x 2 pi r / sqrt(R^2 - r^2)
        R, r = 3.0, 1.0
        exact = r / math.sqrt(R * R - r * r)
        errs = []
        for n, m in ((24, 12), (48, 24)):
            V, F = torus_of_revolution(R, r, n, m)
            X, rep = ricci_flow.uniformize(V, F)
            self.assertEqual(rep["geometry"], "euclidean")
            self.assertEqual(X.shape, (len(F), 3, 2))
            t = complex(*rep["tau_reduced"])
            modulus = t.imag if abs(t.real) < 1e-6 else float("nan")
            self.assertEqual(validate("uniformize", rep) or [], [])
            errs.append(abs(min(modulus, 1 / modulus) - min(exact, 1 / exact)))
        self.assertLessEqual(errs[1], 2e-2 * min(exact, 1 / exact), "modulus of the finer torus: %r" % errs)
        self.assertLess(errs[1], errs[0], "the modulus converges under refinement: %r" % errs)

    def test_genus_2(self):
        # the hyperbolic metric: area 4 pi (g - 1), the fundamental domain in the Poincare disk
        V, F = polycube(["#####", "#.#.#", "#####"])
        X, rep = ricci_flow.uniformize(V, F)
        self.assertEqual((rep["genus"], rep["geometry"]), (2, "hyperbolic"))
        self.assertAlmostEqual(rep["hyperbolic_area"], 4 * math.pi, delta=1e-9)
        self.assertEqual(X.shape, (len(F), 3, 2))
        self.assertLess(np.linalg.norm(X, axis=2).max(), 1)
        self.assertEqual(len(rep["generators"]), 4)
        self.assertEqual(sorted(rep["boundary_word"].split()), sorted(["x1", "x2", "x3", "x4", "X1", "X2", "X3", "X4"]))
        self.assertLessEqual(rep["relation_error"], 1e-8)
        self.assertEqual(validate("uniformize", rep) or [], [])

    def test_sphere(self):
        V, F = octahedron_sphere(3)
        X, rep = ricci_flow.uniformize(V, F)
        self.assertEqual(rep["geometry"], "spherical")
        self.assertEqual(X.shape, V.shape)
        self.assertLessEqual(np.abs(np.linalg.norm(X, axis=1) - 1).max(), 1e-9)
        self.assertEqual(rep["inverted_faces"], 0)
        self.assertEqual(validate("uniformize", rep) or [], [])


class Inputs(unittest.TestCase):
    def setUp(self):
        z, self.F = hexagonal_disk(4)
        self.V = planar(z)

    def assert_refused(self, status, V, F, **kw):
        Vc, Fc = np.array(V, copy=True), np.array(F, copy=True)
        with self.assertRaises(ricci_flow.Error) as c:
            ricci_flow.flatten(V, F, **kw)
        self.assertEqual(c.exception.status, status, c.exception.message)
        self.assertTrue(np.array_equal(np.asarray(V), Vc, equal_nan=True) and np.array_equal(np.asarray(F), Fc),
                        "the arrays are left as they were")
        return c.exception

    def test_bad_inputs_raise_with_their_status(self):
        V, F = self.V, self.F
        Vn = V.copy()
        Vn[3, 1] = np.nan
        self.assert_refused("NON_FINITE_COORDINATES", Vn, F)
        Fi = F.copy()
        Fi[2, 1] = len(V) + 5
        self.assert_refused("INVALID_FACE_INDEX", V, Fi)
        Fi[2, 1] = -1
        self.assert_refused("INVALID_FACE_INDEX", V, Fi)
        Fr = F.copy()
        Fr[4, 2] = Fr[4, 0]
        self.assert_refused("REPEATED_FACE_VERTEX", V, Fr)
        Fo = F.copy()
        Fo[0] = Fo[0, ::-1]
        self.assert_refused("INCONSISTENT_ORIENTATION", V, Fo)
        self.assert_refused("NOT_TRIANGLE_MESH", V, np.concatenate([F, F[:, :1]], axis=1))
        self.assert_refused("EMPTY_MESH", V, np.zeros((0, 3), dtype=np.int64))
        Vs, Fs = octahedron_sphere(1)
        e = self.assert_refused("WRONG_TOPOLOGY", Vs, Fs)
        self.assertEqual(e.report["status"], "WRONG_TOPOLOGY")
        self.assertEqual(validate("disk", e.report) or [], [])
        # usage errors of the program are INVALID_PARAMETER
        self.assert_refused("INVALID_PARAMETER", V, F, boundary="square")
        self.assert_refused("INVALID_PARAMETER", V, F, tolerance=-1.0)
        self.assert_refused("INVALID_PARAMETER", V, F, boundary="polygon")
        self.assert_refused("INVALID_PARAMETER", V, F, scheme="thurston", flips=True)
        self.assert_refused("INVALID_PARAMETER", V, F, progress=3)
        with self.assertRaises(ricci_flow.Error):
            ricci_flow.cap(V, F, flow=1.5)
        # with check=False the report instead of the exception
        uv, rep = ricci_flow.flatten(Vs, Fs, check=False)
        self.assertIsNone(uv)
        self.assertEqual(rep["status"], "WRONG_TOPOLOGY")
        self.assertEqual(rep["output"], None)
        # a disk is not a closed surface: uniformize refuses it with its status
        with self.assertRaises(ricci_flow.Error) as c:
            ricci_flow.uniformize(V, F)
        self.assertEqual(c.exception.status, "WRONG_TOPOLOGY")

    def test_dtypes_and_layouts(self):
        V, F = self.V, self.F
        uv, rep = ricci_flow.flatten(V, F)
        for v, f, what in ((V.astype(np.float32).astype(np.float64), F, "float32 round trip"),
                           (V, F.astype(np.int32), "int32 faces"),
                           (V, F.astype(np.uint64), "uint64 faces"),
                           (np.asfortranarray(V), np.asfortranarray(F), "Fortran order"),
                           (np.repeat(V, 2, axis=1)[:, ::2], np.repeat(F, 3, axis=0)[::3], "strided views"),
                           (V.tolist(), F.tolist(), "lists")):
            u2, _ = ricci_flow.flatten(v, f)
            if what == "float32 round trip":
                u3, _ = ricci_flow.flatten(V.astype(np.float32), F)
                self.assertTrue(bitwise_equal(u2, u3), "float32 is converted to float64 exactly")
                continue
            self.assertTrue(bitwise_equal(uv, u2), what)
        for v, f, what in ((V, F.astype(np.float64), "float faces"),
                           (V.astype(np.complex128), F, "complex points"),
                           (V[:, :2], F, "two coordinates"),
                           (np.array(["a"] * 9).reshape(3, 3), F, "strings")):
            with self.assertRaises(ricci_flow.Error) as c:
                ricci_flow.flatten(v, f)
            self.assertEqual(c.exception.status, "INVALID_PARAMETER", what)
        # the input arrays are not written (read-only arrays work)
        Vr, Fr = V.copy(), F.copy()
        Vr.setflags(write=False)
        Fr.setflags(write=False)
        u4, _ = ricci_flow.flatten(Vr, Fr)
        self.assertTrue(bitwise_equal(uv, u4))

    def test_read_mesh(self):
        V, F = ricci_flow.read_mesh(os.path.join(ARGS.source, "examples", "Ricci_flow", "data", "nefertiti.off"))
        self.assertEqual((V.shape, F.shape, V.dtype, F.dtype), ((299, 3), (562, 3), np.float64, np.int64))
        with self.assertRaises(ricci_flow.Error) as c:
            ricci_flow.read_mesh("/nonexistent/mesh.off")
        self.assertEqual(c.exception.status, "FILE_NOT_READABLE")
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "quad.off")
            with open(p, "w") as f:
                f.write("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")
            with self.assertRaises(ricci_flow.Error) as c:
                ricci_flow.read_mesh(p)
            self.assertEqual(c.exception.status, "NOT_TRIANGLE_MESH")
            p = os.path.join(d, "bad.off")
            with open(p, "w") as f:
                f.write("OFF\n3 1 0\n0 0 0\n1 0\n")
            with self.assertRaises(ricci_flow.Error) as c:
                ricci_flow.read_mesh(p)
            self.assertEqual(c.exception.status, "FILE_PARSE_ERROR")
            p = os.path.join(d, "mesh.xyz")
            with open(p, "w") as f:
                f.write("0 0 0\n")
            with self.assertRaises(ricci_flow.Error) as c:
                ricci_flow.read_mesh(p)
            self.assertEqual(c.exception.status, "UNSUPPORTED_FILE_FORMAT")

    def test_status_names(self):
        names = ricci_flow.status_names()
        self.assertEqual(names[0], "OK")
        with open(os.path.join(ARGS.source, "doc", "Ricci_flow", "schema", "disk.schema.json")) as f:
            self.assertEqual(names, json.load(f)["properties"]["status"]["enum"])


class Runs(unittest.TestCase):
    def setUp(self):
        z, self.F = hexagonal_disk(12)
        self.V = lift_to_sphere(automorphism(z, 0.3))

    def test_progress_callback(self):
        seen = []
        uv, rep = ricci_flow.flatten(self.V, self.F, progress=lambda i, e: seen.append((i, e)))
        self.assertEqual(len(seen), rep["iterations"])
        self.assertEqual([i for i, _ in seen], list(range(1, len(seen) + 1)))
        self.assertLessEqual(seen[-1][1], 1e-10)
        # False stops the flow: INTERRUPTED
        with self.assertRaises(ricci_flow.Error) as c:
            ricci_flow.flatten(self.V, self.F, progress=lambda i, e: i < 2)
        self.assertEqual(c.exception.status, "INTERRUPTED")
        self.assertEqual(c.exception.report["iterations"], 2)
        self.assertIn("progress callback", c.exception.message)
        # an exception in the callback comes out of the call as it was raised
        def boom(i, e):
            raise ValueError("from the callback")
        with self.assertRaises(ValueError):
            ricci_flow.flatten(self.V, self.F, progress=boom)
        # and the next call works
        uv2, _ = ricci_flow.flatten(self.V, self.F)
        self.assertTrue(bitwise_equal(uv, uv2))

    def test_max_seconds(self):
        uv, rep = ricci_flow.flatten(self.V, self.F, solver="gradient", max_iterations=10 ** 9, tolerance=1e-300,
                                     max_seconds=0.3, check=False)
        self.assertIsNone(uv)
        self.assertEqual(rep["status"], "TIME_LIMIT_REACHED")
        self.assertLess(rep["seconds_flow"], 5)

    def test_ctrl_c_interrupts_the_flow(self):
        # SIGINT to this process 0.5 s into a long gradient flow: KeyboardInterrupt, promptly
        # (tolerance 1e-300 is never reached: the flow runs until the signal; Python's own SIGINT
        # handler is installed, since a shell starting ctest in the background ignores SIGINT)
        previous = signal.signal(signal.SIGINT, signal.default_int_handler)
        try:
            timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
            t0 = time.monotonic()
            timer.start()
            with self.assertRaises(KeyboardInterrupt):
                ricci_flow.flatten(self.V, self.F, solver="gradient", max_iterations=10 ** 9, tolerance=1e-300, max_seconds=120)
            self.assertLess(time.monotonic() - t0, 10)
            timer.join()
        finally:
            signal.signal(signal.SIGINT, previous)
        uv, rep = ricci_flow.flatten(self.V, self.F)
        self.assertEqual(rep["status"], "OK")

    def test_gil_is_released(self):
        out = {}
        def work():
            out["r"] = ricci_flow.flatten(self.V, self.F, solver="gradient", max_iterations=4000, tolerance=1e-300, check=False)
        t = threading.Thread(target=work)
        count = 0
        t.start()
        while t.is_alive():
            count += 1
        t.join()
        self.assertGreater(out["r"][1]["iterations"], 100)
        self.assertGreater(count, 10000, "the main thread ran while the flow ran")

    def test_threads_give_the_serial_results(self):
        serial = [ricci_flow.flatten(self.V, self.F)[0], ricci_flow.riemann_map(self.V, self.F)[0]]
        results = [None, None]
        def one(k):
            results[k] = (ricci_flow.flatten if k == 0 else ricci_flow.riemann_map)(self.V, self.F)[0]
        ts = [threading.Thread(target=one, args=(k,)) for k in range(2)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()
        self.assertTrue(bitwise_equal(serial[0], results[0]) and bitwise_equal(serial[1], results[1]))


class Program(unittest.TestCase):
    """the module's results are the program's, to the last bit"""

    def compare(self, command, mesh, py_call, program_args=(), name="m"):
        with tempfile.TemporaryDirectory() as d:
            if command == "deform":
                r = run_program([command, mesh, "-o", os.path.join(d, "out")] + list(program_args), d)
                report_path = os.path.join(d, "out", "REPORT.json")
            else:
                r = run_program([command, mesh, "-o", os.path.join(d, "out.obj")] + list(program_args), d)
                report_path = os.path.join(d, "out_report.json")
            with open(report_path) as f:
                program_report = json.load(f)
            result = py_call(mesh)
            py_report = result[-1]
            same_report(self, py_report, program_report, "%s %s" % (command, name))
            self.assertEqual(validate(command, py_report) or [], [], "the module's report against the schema")
            self.assertEqual(r.returncode, 0 if py_report["status"] == "OK" else 1)
            print("  %s %s: %s, the report equal to the program's" % (command, name, py_report["status"]), file=sys.stderr)
            if py_report["status"] != "OK":
                return
            V, F = ricci_flow.read_mesh(mesh)
            arrays = py_call((V, F))
            same_report(self, arrays[-1], program_report, "%s %s from arrays" % (command, name))
            if command == "disk":
                expected = obj_uv(os.path.join(d, "out.obj"))
                self.assertTrue(bitwise_equal(result[0], expected), "disk %s: uv equal to the OBJ's vt" % name)
                self.assertTrue(bitwise_equal(arrays[0], expected), "disk %s: uv from arrays" % name)
            elif command == "cap":
                v, vt, _ = read_obj(os.path.join(d, "out.obj"))
                self.assertTrue(bitwise_equal(result[0], v) and bitwise_equal(arrays[0], v), "cap %s: the cap's points" % name)
            elif command == "uniformize":
                expected = obj_uv(os.path.join(d, "out.obj")) if py_report["geometry"] != "spherical" else \
                    read_obj(os.path.join(d, "out.obj"))[0]
                self.assertTrue(bitwise_equal(result[0], expected) and bitwise_equal(arrays[0], expected))
            elif command == "deform":
                for i, p in enumerate(result[0]):
                    v, vt, _ = read_obj(os.path.join(d, "out", "frame_%04d.obj" % i))
                    self.assertTrue(bitwise_equal(p, v) and bitwise_equal(arrays[0][i], v), "deform frame %d" % i)
                    self.assertTrue(bitwise_equal(result[1], vt), "deform frame %d vt" % i)

    def call(self, f, **kw):
        def g(mesh):
            if isinstance(mesh, tuple):
                return f(mesh[0], mesh[1], check=False, **kw)
            return f(mesh, check=False, **kw)
        return g

    def test_equal_to_the_program(self):
        data = os.path.join(ARGS.source, "examples", "Ricci_flow", "data")
        nef = os.path.join(data, "nefertiti.off")
        self.compare("disk", nef, self.call(ricci_flow.flatten), name="nefertiti")
        self.compare("disk", nef, self.call(ricci_flow.riemann_map), ["--boundary", "circle"], "nefertiti circle")
        self.compare("disk", nef, self.call(ricci_flow.flatten, solver="gradient", tolerance=1e-6), ["--solver", "gradient", "--tolerance", "1e-06"],
                     "nefertiti gradient")
        cap = os.path.join(data, "paraboloid_cap.off")
        self.compare("cap", cap, self.call(ricci_flow.cap), name="paraboloid")
        self.compare("cap", nef, self.call(ricci_flow.cap), name="nefertiti (refused)")
        self.compare("cap", nef, self.call(ricci_flow.cap, flow=0.1), ["--flow", "0.1"], "nefertiti flow")
        self.compare("deform", nef, self.call(ricci_flow.deform, frames=3), ["--frames", "3"], "nefertiti")
        with tempfile.TemporaryDirectory() as d:
            for name, (V, F) in (("torus", torus_of_revolution(3.0, 1.0, 16, 8)), ("sphere", octahedron_sphere(2)),
                                 ("genus 2", polycube(["#####", "#.#.#", "#####"]))):
                p = os.path.join(d, name + ".off")
                with open(p, "w") as f:
                    f.write("OFF\n%d %d 0\n" % (len(V), len(F)))
                    for x in V:
                        f.write("%r %r %r\n" % tuple(float(c) for c in x))
                    for t in F:
                        f.write("3 %d %d %d\n" % tuple(t))
                self.compare("uniformize", p, self.call(ricci_flow.uniformize), name=name)

    def test_version(self):
        r = subprocess.run([ARGS.program, "--version"], capture_output=True, text=True)
        self.assertIn(ricci_flow.__version__, r.stdout)


class Installed(unittest.TestCase):
    """`cmake --install` puts the package into the interpreter's layout under the prefix, where it
    imports and runs; the example script writes its SVG"""

    def test_install_and_import(self):
        if not ARGS.build:
            self.skipTest("no --build")
        with tempfile.TemporaryDirectory() as d:
            r = subprocess.run(["cmake", "--install", ARGS.build, "--prefix", d], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            site = os.path.join(d, ARGS.site)
            self.assertTrue(os.path.exists(os.path.join(site, "ricci_flow", "__init__.py")), site)
            env = dict(os.environ, PYTHONPATH=site)
            code = ("import ricci_flow, numpy as np; V, F = ricci_flow.read_mesh(%r); uv, r = ricci_flow.flatten(V, F); "
                    "print(ricci_flow.__file__, uv.shape, r['status'])"
                    % os.path.join(ARGS.source, "examples", "Ricci_flow", "data", "nefertiti.off"))
            r = subprocess.run([sys.executable, "-c", code], cwd=d, env=env, capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue(r.stdout.startswith(site), r.stdout)
            self.assertIn("(299, 2) OK", r.stdout)

    def test_example_script(self):
        import xml.etree.ElementTree as ET
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "map.svg")
            mesh = os.path.join(ARGS.source, "examples", "Ricci_flow", "data", "nefertiti.off")
            for boundary in ("free", "circle"):
                r = subprocess.run([sys.executable, os.path.join(ARGS.source, "examples", "Ricci_flow", "python", "flatten_to_svg.py"),
                                    mesh, "-o", out, "--boundary", boundary], capture_output=True, text=True)
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assertIn("wrote " + out, r.stdout)
                root = ET.parse(out).getroot()
                polygons = root.findall(".//{http://www.w3.org/2000/svg}polygon")
                self.assertEqual(len(polygons), 562)
                self.assertEqual(len(root.findall(".//{http://www.w3.org/2000/svg}circle")), 1 if boundary == "circle" else 0)


# ------------------------------------------------------------------------------------------------
# corpus

class Corpus(unittest.TestCase):
    """the module equal to the program on corpus meshes (disks, a torus, a sphere, refusals)"""

    def test_corpus_meshes_equal_to_the_program(self):
        p = Program("test_equal_to_the_program")
        for m, commands in (("disk/cgal_mushroom.off", ("disk", "circle", "cap")),
                            ("disk/bff_hemisphere.obj", ("disk", "circle", "cap")),
                            ("disk/igl_camelhead.off", ("disk", "circle")),
                            ("genus1/cgal_elk.off", ("uniformize", "disk")),
                            ("genus0/cgal_ellipsoid.off", ("uniformize",)),
                            ("genus0/cgal_sphere966.off", ("uniformize",)),
                            ("genus2plus/cgal_eight.off", ("uniformize",))):
            path = os.path.join(corpus_root(), m)
            self.assertTrue(os.path.exists(path), path)
            for c in commands:
                if c == "disk":
                    p.compare("disk", path, p.call(ricci_flow.flatten), name=m)
                elif c == "circle":
                    p.compare("disk", path, p.call(ricci_flow.riemann_map), ["--boundary", "circle"], m + " circle")
                elif c == "cap":
                    p.compare("cap", path, p.call(ricci_flow.cap, flow=0.05), ["--flow", "0.05"], m + " cap")
                else:
                    p.compare("uniformize", path, p.call(ricci_flow.uniformize), name=m)


def corpus_root():
    root = os.path.join(os.path.dirname(os.path.abspath(ARGS.source)), "shared", "meshes")
    return os.environ.get("RICCI_FLOW_SHARED_MESHES", root)


def main():
    global ARGS
    ap = argparse.ArgumentParser()
    ap.add_argument("--program", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--part", choices=["core", "corpus"], default="core")
    ap.add_argument("--build", help="the build folder, for the cmake --install test")
    ap.add_argument("--site", default="", help="RICCI_FLOW_PYTHON_INSTALL_DIR: the package's folder under the prefix")
    ARGS, rest = ap.parse_known_args()
    if ARGS.part == "corpus":
        if not os.path.isdir(corpus_root()):
            print("SKIP: the shared corpus %s is absent" % corpus_root())
            return SKIP_CODE
        suite = unittest.defaultTestLoader.loadTestsFromTestCase(Corpus)
    else:
        suite = unittest.TestSuite()
        for c in (Oracles, Inputs, Runs, Program, Installed):
            suite.addTests(unittest.defaultTestLoader.loadTestsFromTestCase(c))
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    skipped = validate("disk", {}) is None
    print("%d passed, %d failed, %d skipped" % (result.testsRun - len(result.failures) - len(result.errors),
                                               len(result.failures) + len(result.errors), 1 if skipped else 0))
    if skipped:
        print("skipped: the reports against their schemas (python3-jsonschema is not installed)")
    if not result.wasSuccessful():
        return 1
    return SKIP_CODE if skipped else 0


if __name__ == "__main__":
    sys.exit(main())
