#!/usr/bin/env python3
# Copyright (c) 2026 Ricci_flow contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The JSON Schemas (draft 2020-12) of the reports of `ricci_flow`, one per command, in one place.

  scripts/make_report_schemas.py            writes doc/Ricci_flow/schema/<command>.schema.json
  scripts/make_report_schemas.py --check    fails if a schema file differs from what this writes

Each key is listed with its type and its meaning; the README's key tables are generated from the
schemas by scripts/report_key_tables.py. Standard-library Python only.
"""
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "doc", "Ricci_flow", "schema")
BASE = "urn:ricci-flow:report:"

STATUSES = [
    "OK", "EMPTY_MESH", "INVALID_FACE_INDEX", "NOT_TRIANGLE_MESH", "REPEATED_FACE_VERTEX",
    "NON_FINITE_COORDINATES", "NOT_MANIFOLD_EDGE", "NOT_MANIFOLD_VERTEX", "INCONSISTENT_ORIENTATION",
    "NOT_ORIENTABLE", "MULTIPLE_COMPONENTS", "UNREFERENCED_VERTICES", "ZERO_LENGTH_EDGE",
    "DEGENERATE_TRIANGLE", "WRONG_TOPOLOGY", "GAUSS_BONNET_VIOLATED", "TARGET_CURVATURE_OUT_OF_BOUNDS",
    "INVALID_PARAMETER", "METRIC_NOT_CONVEX", "BOUNDARY_NOT_STRICTLY_CONVEX", "CAP_OVERHANGS",
    "TARGET_NOT_FEASIBLE", "TRIANGLE_INEQUALITY_VIOLATED", "LINE_SEARCH_FAILED", "SOLVER_FAILED",
    "NOT_CONVERGED", "TIME_LIMIT_REACHED", "INTERRUPTED", "OUT_OF_MEMORY", "LAYOUT_NOT_INJECTIVE",
    "LAYOUT_BOUNDARY_NOT_SIMPLE", "FILE_NOT_READABLE", "FILE_PARSE_ERROR", "UNSUPPORTED_FILE_FORMAT",
    "FILE_NOT_WRITABLE", "INTERNAL_ERROR", "CONSISTENCY_CHECK_FAILED"]


def count(nullable=False):
    return {"type": ["integer", "null"], "minimum": 0} if nullable else {"type": "integer", "minimum": 0}


def number(nullable=False, minimum=0):
    t = {"type": ["number", "null"] if nullable else "number"}
    if minimum is not None:
        t["minimum"] = minimum
    return t


def string(nullable=False):
    return {"type": ["string", "null"] if nullable else "string"}


def boolean():
    return {"type": "boolean"}


def enum(values, nullable=False):
    return {"enum": list(values) + ([None] if nullable else [])}


def key(schema, description):
    s = dict(schema)
    s["description"] = description
    return s


COMMON_HEAD = [
    ("schema_version", key({"const": 1}, "`1`")),
]
STATUS = ("status", key(enum(STATUSES), "`\"OK\"`, or the name of the failing status (for example `\"NOT_MANIFOLD_EDGE\"`, `\"TRIANGLE_INEQUALITY_VIOLATED\"`); `\"INTERRUPTED\"` after Ctrl-C or SIGTERM; `\"OUT_OF_MEMORY\"` or `\"INTERNAL_ERROR\"` for an exception"))
MESSAGE = ("message", key({"type": "string", "minLength": 1}, "one sentence, with the offending element where there is one"))
INPUT = ("input", key(string(), "INPUT as given"))
INPUT_FIELDS = [
    ("vertices", key(count(True), "vertex count in the file (unreferenced vertices included); `null` if the file was not read")),
    ("faces", key(count(True), "face count in the file; `null` if the file was not read")),
    ("genus", key({"type": ["integer", "null"]}, "genus of the surface; `null` until the checks have established a connected orientable manifold")),
    ("boundaries", key(count(True), "number of boundary loops; `null` until known")),
]
TEXTURE = ("texture", key(enum(["checker", "ibfv"], True), "the `--texture` value (`\"checker\"` or, for `disk`, `\"ibfv\"`); `null` without it"))
TEXTURE_IMAGE = ("texture_image", key(string(True), "`--texture`: the path of the PNG texture, `<OUT stem>_<texture>.png`; `null` if it was not written"))
MATERIAL = ("material", key(string(True), "`--texture`: the path of the MTL file that the OBJ names, `<OUT stem>.mtl`; `null` if it was not written"))
UNREFERENCED = ("unreferenced_vertices", key(count(True), "vertices used by no face; `null` if the file was not read"))

DISK = COMMON_HEAD + [STATUS, MESSAGE, INPUT] + INPUT_FIELDS + [
    ("scheme", key(enum(["vertex_scaling", "thurston", "tangential", "inversive", "virtual"]), "the discrete conformal scheme (`--scheme`): `\"vertex_scaling\"`, `\"thurston\"`, `\"tangential\"`, `\"inversive\"` or `\"virtual\"`")),
    ("clamped_edges", key(count(), "Thurston's packing: edges whose intersection angle from the initial radii was clamped into [0, pi/2] (0 otherwise)")),
    ("initial_length_deviation", key(number(True), "max over the edges of \\|l(u = 0) - l_input\\| / l_input: 0 for vertex scaling, round-off for inversive distance and virtual radius, the distance to the nearby conformal structure that Thurston's and the tangential packing flow")),
    ("shifted_steps", key(count(), "inversive distance, virtual radius (and badly conditioned packings): Newton steps taken with a shifted matrix H + mu I because H did not factor (0 otherwise)")),
    ("warm_start", key(boolean(), "`--boundary circle`: Newton from u = 0 failed and the map was restarted after fixed-point rounds of maps with prescribed boundary curvature")),
    ("warm_start_rounds", key(count(), "the rounds of that warm start (0 without it)")),
    ("solver", key(enum(["newton", "gradient"]), "`\"newton\"` or `\"gradient\"` (`--solver`)")),
    ("boundary", key(enum(["free", "circle", "polygon", "mixed"]), "the `--boundary` value: `\"free\"`, `\"circle\"`, `\"polygon\"` or `\"mixed\"`")),
    ("iterations", key(count(), "Newton or gradient-flow steps taken (0 if no flow ran)")),
    ("factorizations", key(count(), "numerical sparse factorizations")),
    ("linear_solves", key(count(), "triangular solves")),
    ("flips_enabled", key(boolean(), "intrinsic Delaunay flips inside the flow (`--flips`)")),
    ("dynamic_flips", key(boolean(), "`--dynamic-flips` given")),
    ("flips", key(count(), "intrinsic edge flips made by the flow (trial points included)")),
    ("boundary_flips", key(boolean(), "flips across the boundary through the symmetric double (`--boundary-flips`)")),
    ("doubled", key(boolean(), "the flow ran on the symmetric double")),
    ("restoring_flips", key(count(), "on the double: edges that crossed the boundary at the end")),
    ("stuck_edges", key(count(), "on the double: non-Delaunay edges left by the symmetry")),
    ("self_folded_triangles", key(boolean(), "self-folded triangles allowed (`--self-folded`)")),
    ("self_folded_faces", key(count(), "self-folded faces in the final intrinsic triangulation")),
    ("self_folded_flips", key(count(), "the flips that made a self-folded triangle, trial points included")),
    ("precision", key(enum(["double", "quad"]), "the number type of the flow and the layout (`--precision`)")),
    ("double_iterations", key(count(), "`--precision quad`: the Newton steps of the double-precision start (0 where it failed)")),
    ("mollified_edges", key(count(), "`--mollify`: edges whose length grew")),
    ("mollification_delta", key(number(True), "`--mollify`: the length added to every edge")),
    ("max_curvature_error", key(number(True), "final max \\|k - k_target\\| over the vertices with a curvature target (radians; the interior vertices with the free boundary); `null` if no flow ran")),
    ("seconds_total", key(number(), "wall-clock seconds of the whole run")),
    ("seconds_flow", key(number(True), "wall-clock seconds of the flow")),
    ("layout_injective", key(boolean(), "`true` when both exact tests passed (every face positively oriented, boundary polygon simple)")),
    ("layout_per_vertex", key(boolean(), "`true` when every vertex has one position (no cut)")),
    ("flipped_faces", key(count(True), "faces of the layout that are not positively oriented; `null` if no layout was computed")),
    ("max_relative_length_error", key(number(True), "max over edges of \\|\\|uv_j - uv_i\\| - l_ij\\| / l_ij of the layout; `null` if no layout")),
    ("input_faces_flipped", key(count(True), "input faces that fold when drawn straight with the written uv (flips make the intrinsic triangulation differ from the input's); `null` if no layout")),
    ("cones", key(count(), "number of cone vertices (non-zero curvature in the cones file)")),
    UNREFERENCED,
    ("repair", key({"type": "object", "additionalProperties": False, "required": ["requested", "applied"],
                    "properties": {"requested": {"type": "boolean"},
                                   "applied": {"type": "array", "items": {"type": "string"}}}},
                   "`{\"requested\": bool, \"applied\": [...]}`, e.g. `[\"merge 12 duplicate points\", \"reorient 12 faces\"]`")),
    ("output", key(string(True), "the path of OUT.obj, or `null` if it was not written")),
    ("subdivision", key(string(True), "`--subdivision`: the path of `<OUT stem>_subdivision.obj`; `null` otherwise")),
    ("subdivision_triangles", key(count(True), "`--subdivision`: its triangles")),
    ("subdivision_faces_flipped", key(count(True), "`--subdivision`: its triangles that are not positively oriented in uv")),
    TEXTURE,
    TEXTURE_IMAGE,
    MATERIAL,
    ("uv_scale", key(number(True), "`--texture`: the scale s of the similarity that moves the map into the unit square (the OBJ's vt = s * map + uv_offset); `null` otherwise")),
    ("uv_offset", key({"type": ["array", "null"], "items": {"type": ["number", "null"]}, "minItems": 2, "maxItems": 2}, "`--texture`: `[x, y]`, the translation of that similarity; `null` otherwise")),
    ("svg", key(string(True), "`--svg FILE`: the path of the SVG drawing of the layout; `null` if it was not written")),
]

CAP = COMMON_HEAD + [("command", key({"const": "cap"}, "`\"cap\"`")), STATUS, MESSAGE, INPUT] + INPUT_FIELDS + [UNREFERENCED] + [
    ("method", key({"const": "izmestiev"}, "`\"izmestiev\"`")),
    ("iterations", key(count(), "steps of the cap iteration")),
    ("max_defect", key(number(True), "max over interior vertices of \\|kappa\\| = \\|2 pi - angle sum of the cap\\| (radians); `null` if no cap was computed")),
    ("flips", key(count(), "flips of the cap's weighted Delaunay triangulation")),
    ("start_attempts", key(count(), "starting heights tried")),
    ("start_raised_vertices", key(count(), "vertices raised by the start-up")),
    ("start_envelope_raises", key(count(), "raises of the envelope start")),
    ("overhang_vertices", key(count(True), "vertices where the cap leans out over its base (`CAP_OVERHANGS`); `null` before the cap")),
    ("max_relative_length_error", key(number(True), "max over edges of the relative error of the cap's edge lengths; `null` unless OK")),
    ("cap_height", key(number(True), "the largest height; `null` unless OK")),
    ("input_faces_not_in_cap", key(count(True), "input faces that are not faces of the cap's triangulation; `null` unless OK")),
    ("input_edges_not_in_cap", key(count(True), "input edges that are not edges of the cap's triangulation; `null` unless OK")),
    ("flow", key(boolean(), "`--flow` given")),
    ("flow_epsilon", key(number(True), "`--flow EPS`; `null` without it")),
    ("flow_status", key(enum(STATUSES + ["NOT_RUN"], True), "the flow's status (`\"NOT_RUN\"` if it did not start); `null` without `--flow`")),
    ("flow_iterations", key(count(), "the flow's Newton steps (0 without `--flow`)")),
    ("flow_flips", key(count(), "the flow's flips (0 without `--flow`)")),
    ("flow_max_curvature_error", key(number(True), "the flow's final max \\|k - k_target\\|; `null` without `--flow`")),
    ("flow_area_scale", key(number(True), "the factor that scales the flowed metric to the input's area; `null` without `--flow`")),
    ("seconds_flow", key(number(True), "seconds of the flow; `null` without `--flow`")),
    ("seconds_cap", key(number(True), "seconds of the cap iteration")),
    ("seconds_total", key(number(), "wall-clock seconds of the whole run")),
    ("output", key(string(True), "the path of OUT.obj, or `null` if it was not written")),
    ("texture_coordinates", key(boolean(), "the OBJ has texture coordinates: the flat conformal map of the input (free boundary) in the unit square; `false` if that map failed")),
    TEXTURE,
    TEXTURE_IMAGE,
    MATERIAL,
]

FRAME = {
    "type": "object", "additionalProperties": False,
    "required": ["frame", "t", "file", "status", "iterations", "max_defect", "flips", "flow_iterations", "flow_flips",
                 "flow_max_curvature_error", "area_scale", "height", "input_faces_not_in_cap", "max_dihedral_excess",
                 "written", "seconds"],
    "properties": {
        "frame": key(count(), "the frame's index"),
        "t": key(number(), "its parameter t_i = (i / (N - 1))^2"),
        "file": key(string(), "its OBJ, relative to DIR"),
        "status": key(enum(STATUSES), "`\"OK\"` or the failing status"),
        "iterations": key(count(), "cap iterations"),
        "max_defect": key(number(True), "max \\|kappa\\| of its cap (0 for the flat frame 0)"),
        "flips": key(count(), "cap flips"),
        "flow_iterations": key(count(), "flow iterations"),
        "flow_flips": key(count(), "flow flips"),
        "flow_max_curvature_error": key(number(True), "the flow's final error"),
        "area_scale": key(number(True), "the factor scaling the flowed metric to the input's area"),
        "height": key(number(True), "the largest height"),
        "input_faces_not_in_cap": key(count(), "input faces that are not faces of its cap"),
        "max_dihedral_excess": key(number(True, None), "max over interior edges of theta - pi measured from the written positions (<= 0 for a convex frame); `null` if not written"),
        "written": key(boolean(), "its OBJ was written"),
        "seconds": key(number(True), "seconds of the frame"),
        "message": key(string(), "the failure's message (failing frames only)"),
    },
}

DEFORM = COMMON_HEAD + [("command", key({"const": "deform"}, "`\"deform\"`")), STATUS, MESSAGE, INPUT] + INPUT_FIELDS + [UNREFERENCED] + [
    ("frames", key({"type": "integer", "minimum": 2}, "`--frames N`")),
    ("epsilon", key(number(), "`--epsilon EPS`")),
    ("schedule", key({"const": "t_i = (i / (N - 1))^2"}, "the frames' parameters")),
    ("frames_written", key(count(), "frames written")),
    ("iterations", key(count(), "flow and cap iterations over all frames")),
    ("max_defect", key(number(True), "the largest max_defect over the cap frames")),
    ("flips", key(count(), "cap flips over all frames")),
    ("directory", key(string(), "DIR")),
    ("seconds_total", key(number(), "wall-clock seconds of the whole run")),
    ("frame_reports", key({"type": "array", "items": FRAME}, "one object per frame reached (below)")),
    ("texture_coordinates", key(boolean(), "the frames have texture coordinates: frame 0's flat layout in the unit square; `false` if frame 0 was not reached")),
    TEXTURE,
    ("texture_image", key(string(True), "`--texture`: the path of the checkerboard PNG, `DIR/texture_checker.png`; `null` if it was not written")),
    ("material", key(string(True), "`--texture`: the path of the MTL file that every frame names, `DIR/texture.mtl`; `null` if it was not written")),
    ("glb", key(string(True), "`--glb FILE`: the path of the glTF 2.0 binary file of the deformation; `null` if it was not written")),
]

PAIR = {"type": "array", "items": number(minimum=None), "minItems": 2, "maxItems": 2}


def complex_number(description):
    return key(dict(PAIR, type=["array", "null"]), description)


UNIFORMIZE = COMMON_HEAD + [("command", key({"const": "uniformize"}, "`\"uniformize\"`")), STATUS, MESSAGE, INPUT] + INPUT_FIELDS + [UNREFERENCED] + [
    ("geometry", key(enum(["spherical", "euclidean", "hyperbolic"], True), "the geometry the topology chooses: `\"spherical\"` (genus 0), `\"euclidean\"` (genus 1), `\"hyperbolic\"` (genus >= 2); `null` unless the input is a closed surface")),
    ("flips", key(count(), "intrinsic Delaunay flips of the flow")),
    ("iterations", key(count(), "Newton steps of the flow")),
    ("max_curvature_error", key(number(True), "the flow's final max \\|k - k_target\\| (radians); `null` if no flow ran")),
    ("infinity_vertex", key(count(True), "genus 0: the input vertex sent to infinity by the flat step (the south pole before the normalisation); `null` otherwise")),
    ("inverted_faces", key(count(True), "genus 0: faces of the final triangulation of the sphere not positively oriented (exact); `null` otherwise")),
    ("covering_degree", key(number(True), "genus 0: the spherical areas of the final triangulation over 4 pi (1 for a map onto the sphere); `null` otherwise")),
    ("centre_residual", key(number(True), "genus 0: \\|area-weighted centre\\| after the Moebius normalisation; `null` otherwise")),
    ("tau", complex_number("genus 1: `[re, im]` of tau = w2 / w1, Im tau > 0; `null` otherwise")),
    ("tau_reduced", complex_number("genus 1: `[re, im]` of tau in the modular fundamental domain (\\|tau\\| >= 1, \\|Re tau\\| <= 1/2); `null` otherwise")),
    ("tau_reduction", key({"type": ["array", "null"], "items": {"type": "array", "items": {"type": "integer"}, "minItems": 2, "maxItems": 2}, "minItems": 2, "maxItems": 2}, "genus 1: the SL(2, Z) matrix `[[a, b], [c, d]]` with tau_reduced = (a tau + b) / (c tau + d); `null` otherwise")),
    ("periods", key({"type": ["array", "null"], "items": PAIR, "minItems": 2, "maxItems": 2}, "genus 1: the periods w1, w2 (two `[re, im]`), the translations of the fundamental domain's side pairings; `null` otherwise")),
    ("seam_error", key(number(True), "genus 1: max over the cut edges of the distance of their side pairing to the lattice, over \\|w1\\|; `null` otherwise")),
    ("hyperbolic_area", key(number(True), "genus >= 2: the hyperbolic area of the metric of curvature -1 (4 pi (g - 1) at the solution); `null` otherwise")),
    ("boundary_word", key(string(True), "genus >= 2: the boundary of the fundamental domain as a word in the generator loops of the greedy homotopy basis, letters separated by spaces: `x<j>` loop j forwards, `X<j>` backwards (4g letters, each generator once with each sign; not yet the canonical a1 b1 A1 B1 ...); `null` otherwise")),
    ("generators", key({"type": ["array", "null"], "items": {"type": "object", "additionalProperties": False, "required": ["name", "matrix"], "properties": {
        "name": {"type": "string", "description": "`x<j>`: the side pairing across the generator edge of loop j"},
        "matrix": {"type": "array", "items": {"type": "array", "items": {"type": ["number", "null"]}, "minItems": 2, "maxItems": 2}, "minItems": 4, "maxItems": 4,
                   "description": "the SU(1,1) entries a, b, c, d row by row, each `[re, im]`: z -> (a z + b) / (c z + d), c = conj(b), d = conj(a)"}}}},
        "genus >= 2: the 2g side pairings of the fundamental domain across the generator edges, deck transformations of the Poincare disk that generate the surface's Fuchsian group; `null` otherwise")),
    ("translation_lengths", key({"type": ["array", "null"], "items": {"type": ["number", "null"]}}, "genus >= 2: per generator, its translation length 2 arccosh(\\|tr\\|/2), the length of the closed geodesic of its class; `null` otherwise")),
    ("relation_error", key(number(True), "genus >= 2: max over the vertices of the cut graph of the distance from +-I (max entry) of the product of the side pairings around their copies on the domain's boundary; `null` otherwise")),
    ("side_length_error", key(number(True), "genus >= 2: max over the cut edges of the relative difference of the hyperbolic lengths of their two copies in the layout; `null` otherwise")),
    ("input_faces_flipped", key(count(True), "input faces not positively oriented in the output (on the sphere, or in the vt of the fundamental domain: as Euclidean triangles for genus 1, as geodesic triangles of the Poincare disk for genus >= 2; exact); `null` if no map was computed")),
    ("seconds_flow", key(number(True), "seconds of the flow; `null` if no flow ran")),
    ("seconds_total", key(number(), "wall-clock seconds of the whole run")),
    ("output", key(string(True), "the path of OUT.obj, or `null` if it was not written")),
]

BATCH = COMMON_HEAD + [
    ("command", key(enum(["disk", "cap", "deform", "uniformize"]), "the command run")),
    ("options", key({"type": "array", "items": {"type": "string"}}, "the command's options as given (not INPUT, -o, --shard, --timeout, --quiet)")),
    ("shard", key({"type": "array", "items": {"type": "integer", "minimum": 1}, "minItems": 2, "maxItems": 2}, "`[K, N]` (`[1, 1]` unsharded or merged)")),
    ("meshes", key({"type": "array", "items": {"type": "string"}}, "the whole list of meshes, in order (every shard's)")),
    ("names", key({"type": "array", "items": {"type": "string"}}, "the output name of each mesh (its report is `<name>.json`)")),
    ("handled", key(count(), "meshes of this folder handled so far")),
    ("merged_from", key({"type": "array", "items": {"type": "string"}}, "`--merge`: the shard folders (merged folders only)")),
]

COMMANDS = {
    "disk": (DISK, "The report of `ricci_flow disk` (REPORT.json): written on success and on failure."),
    "cap": (CAP, "The report of `ricci_flow cap`: written on success and on failure."),
    "deform": (DEFORM, "The report of `ricci_flow deform` (DIR/REPORT.json): written on success and on failure."),
    "uniformize": (UNIFORMIZE, "The report of `ricci_flow uniformize`: written on success and on failure."),
    "batch": (BATCH, "OUTDIR/batch.json of `ricci_flow batch`: the run's command, options, shard and mesh list."),
}
OPTIONAL = {"batch": {"merged_from"}}


def schema(name):
    keys, description = COMMANDS[name]
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": BASE + name,
        "title": "ricci_flow " + name,
        "description": description,
        "type": "object",
        "additionalProperties": False,
        "required": [k for k, _ in keys if k not in OPTIONAL.get(name, set())],
        "properties": {k: v for k, v in keys},
    }


def text(name):
    return json.dumps(schema(name), indent=2, ensure_ascii=False) + "\n"


def main():
    check = "--check" in sys.argv[1:]
    bad = 0
    for name in COMMANDS:
        path = os.path.join(OUT, name + ".schema.json")
        t = text(name)
        if check:
            old = open(path, encoding="utf-8").read() if os.path.exists(path) else None
            if old != t:
                print("out of date: %s (run scripts/make_report_schemas.py)" % path)
                bad += 1
        else:
            os.makedirs(OUT, exist_ok=True)
            with open(path, "w", encoding="utf-8") as f:
                f.write(t)
            print("wrote", path)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
