# Copyright (c) 2026 Ricci_flow contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Discrete surface Ricci flow on triangle meshes (the CGAL Ricci_flow package), from numpy.

Every function runs the command of the ``ricci_flow`` program of the same contract in memory:
the same option checks, the same computation, the same report (the dict has exactly the keys
and values of the command's REPORT.json, doc/Ricci_flow/schema/<command>.schema.json), and the
same numbers to the last bit as the program's OBJ file. A mesh is given as ``V`` (n x 3, float)
and ``F`` (m x 3, integer, 0-based), or as a file path (the program's reader).

    import ricci_flow
    V, F = ricci_flow.read_mesh("examples/Ricci_flow/data/nefertiti.off")
    uv, report = ricci_flow.flatten(V, F)                    # free boundary
    uv, report = ricci_flow.riemann_map(V, F)                # onto the unit disk
    X, report = ricci_flow.cap(V, F, flow=0.05)              # convex cap of the flowed metric
    frames, uv, report = ricci_flow.deform(V, F, frames=10)  # flat disk -> convex cap
    X, report = ricci_flow.uniformize(V, F)                  # closed: sphere, flat torus, Poincare disk

Failures raise :class:`Error` (its ``status`` is the name of the package's Status, e.g.
``"WRONG_TOPOLOGY"``, ``message`` the report's message, ``report`` the report); with
``check=False`` the functions return the failed result (``None`` arrays) with its report instead.
The flows run without the GIL; ``progress(iteration, error)`` is called at every flow iteration
(returning False stops the flow: status INTERRUPTED), ``max_seconds`` limits a flow, and Ctrl-C
stops the flow and raises KeyboardInterrupt. The input arrays are never modified.
"""

import json as _json
import numbers as _numbers
import os as _os

import numpy as _np

from . import _ricci_flow

__version__ = _ricci_flow.__version__
__all__ = ["Error", "read_mesh", "flatten", "riemann_map", "cap", "deform", "uniformize", "status_names",
           "__version__"]


class Error(Exception):
    """A refused input or a failed computation: ``status`` (a Status name), ``message``, and
    ``report`` (the command's report as a dict, or None where no command ran)."""

    def __init__(self, status, message, report=None):
        Exception.__init__(self, "%s: %s" % (status, message))
        self.status = status
        self.message = message
        self.report = report


def status_names():
    """The names of the package's Status values (the values of a report's ``status``)."""
    return list(_ricci_flow._status_names())


def _invalid(message):
    return Error("INVALID_PARAMETER", _ricci_flow._status_message("INVALID_PARAMETER") + " (" + message + ")")


def read_mesh(path):
    """Reads a mesh file with the program's reader (OFF, OBJ, PLY, STL, plain or .gz; .ts through
    CGAL's): returns ``(V, F)``, float64 (n, 3) and int64 (m, 3). Raises :class:`Error` with the
    reader's status (FILE_NOT_READABLE, FILE_PARSE_ERROR, UNSUPPORTED_FILE_FORMAT) or
    NOT_TRIANGLE_MESH when a face is not a triangle."""
    r = _ricci_flow._read_mesh(_os.fspath(path))
    if r["status"] != "OK":
        raise Error(r["status"], r["message"])
    if "faces" not in r:
        raise Error("NOT_TRIANGLE_MESH", _ricci_flow._status_message("NOT_TRIANGLE_MESH") + " (" + _os.fspath(path) + ")")
    return r["points"], r["faces"]


def _arrays(V, F):
    """contiguous float64 (n, 3) and int64 (m, k) copies where needed (never the caller's arrays
    modified); refuses what is not a mesh with INVALID_PARAMETER or INVALID_FACE_INDEX"""
    try:
        v = _np.asarray(V)
        f = _np.asarray(F)
    except Exception as e:  # (ragged lists)
        raise _invalid("V and F must be arrays: %s" % e)
    if v.dtype.kind not in "fiu" or v.dtype.kind == "f" and v.dtype.itemsize > 8:
        raise _invalid("V must be a float array (n x 3), not dtype %s" % v.dtype)
    if v.ndim != 2 or v.shape[1] != 3:
        raise _invalid("V must have shape (n, 3), not %s" % (v.shape,))
    if f.dtype.kind not in "iu":
        raise _invalid("F must be an integer array (m x 3), not dtype %s" % f.dtype)
    if f.ndim != 2 or f.shape[1] < 1:
        raise _invalid("F must have shape (m, 3), not %s" % (f.shape,))
    if f.size and f.min() < 0:
        i = int(_np.argmax((f < 0).any(axis=1)))
        raise Error("INVALID_FACE_INDEX", _ricci_flow._status_message("INVALID_FACE_INDEX") +
                    " (face %d has the index %d)" % (i, int(f[i].min())))
    if f.dtype.kind == "u" and f.size and f.max() > _np.iinfo(_np.int64).max:
        raise Error("INVALID_FACE_INDEX", _ricci_flow._status_message("INVALID_FACE_INDEX") + " (an index beyond int64)")
    return _np.ascontiguousarray(v, dtype=_np.float64), _np.ascontiguousarray(f, dtype=_np.int64)


def _number_text(x, name):
    if isinstance(x, bool) or not isinstance(x, _numbers.Real):
        raise _invalid("%s must be a number, not %r" % (name, x))
    return repr(float(x))


def _integer_text(x, name):
    if isinstance(x, bool) or not isinstance(x, _numbers.Integral):
        raise _invalid("%s must be an integer, not %r" % (name, x))
    return str(int(x))


def _on_off(x, name):
    if not isinstance(x, (bool, _np.bool_)):
        raise _invalid("%s must be True or False, not %r" % (name, x))
    return "on" if x else "off"


def _vertex_values(value, name, texts):
    """the file argument of --cones, --corners, --scale: a path, or {vertex: value} / pairs,
    given to the command as the text of a file named <name>"""
    if isinstance(value, (str, bytes, _os.PathLike)):
        return _os.fsdecode(value)
    items = value.items() if isinstance(value, dict) else value
    lines = []
    try:
        for pair in items:
            i, x = pair
            if isinstance(i, bool) or not isinstance(i, _numbers.Integral) or i < 0:
                raise _invalid("%s: %r is not a vertex index" % (name, i))
            lines.append("%d %s" % (int(i), _number_text(x, name)))
    except TypeError:
        raise _invalid("%s must be a file path, a dict {vertex: value} or (vertex, value) pairs" % name)
    key = "<%s>" % name
    texts[key] = "\n".join(lines) + "\n"
    return key


def _run(command, arguments, mesh, F, texts, progress, check):
    if progress is not None and not callable(progress):
        raise _invalid("progress must be callable (iteration, error)")
    if F is None:
        if not isinstance(mesh, (str, bytes, _os.PathLike)):
            raise _invalid("give V and F, or a file path")
        V, F, path = None, None, _os.fsdecode(mesh)
    else:
        V, F = _arrays(mesh, F)
        path = "<arrays>"
    r = _ricci_flow._run(command, arguments, V, F, path, texts, progress)
    if "usage_error" in r:
        raise _invalid(r["usage_error"])
    report = _json.loads(r["report"])
    if check and report["status"] != "OK":
        raise Error(report["status"], report["message"], report)
    return r["meshes"], report


def _corner_uv(mesh):
    """the OBJ's texture coordinates: per vertex (n, 2), or per corner (m, 3, 2) when the OBJ has
    a vt per face corner"""
    if mesh["uv"] is None:
        return None
    if mesh["uv_index"] is None:
        return mesh["uv"]
    return mesh["uv"][mesh["uv_index"]]


def flatten(V, F=None, boundary="free", cones=None, corners=None, scale=None, scheme="vertex-scaling", flips=None,
            tolerance=1e-10, solver="newton", max_iterations=None, time_step=None, max_seconds=None,
            boundary_flips=False, self_folded=True, precision="double", mollify=None, dynamic_flips=False,
            repair=False, reject_unreferenced=False, progress=None, check=True):
    """The flat conformal map of a topological disk (``ricci_flow disk``): returns ``(uv, report)``.

    ``uv`` is as the program's OBJ has it: per vertex, float64 (n, 2), when the layout is one
    point per vertex (``report["layout_per_vertex"]``), else per face corner (m, 3, 2) (cones).
    With ``precision="quad"`` it holds the nearest doubles of the binary128 layout.

    boundary: "free" (u = 0 on the boundary), "circle" (the discrete Riemann map onto the unit
      disk), "polygon" (corner angles in degrees from ``corners``), "mixed" (u on boundary
      vertices from ``scale``).
    cones, corners, scale: a file path, a dict {vertex index: value} or (index, value) pairs
      (cone curvatures in radians at interior vertices; corner angles in degrees; u values).
    scheme: "vertex-scaling", "thurston", "tangential", "inversive", "virtual".
    flips: intrinsic Delaunay flips inside the flow; None is the program's default (on for
      vertex scaling, off for the circle packings, which cannot flip).
    tolerance: max |k - k*| reached (radians); solver: "newton" or "gradient";
    max_iterations, time_step (gradient flow), max_seconds: None for the program's defaults.
    boundary_flips, self_folded, precision ("double" or "quad"), mollify (EPS in (0, 1)),
    dynamic_flips, repair, reject_unreferenced: as the program's options of the same names.
    progress: called as progress(iteration, max_error) at every iteration; False stops the flow.
    check: False returns ``(None, report)`` for a failed run instead of raising :class:`Error`.
    """
    texts = {}
    a = ["--boundary", str(boundary), "--scheme", str(scheme), "--tolerance", _number_text(tolerance, "tolerance"),
         "--solver", str(solver), "--precision", str(precision),
         "--boundary-flips", _on_off(boundary_flips, "boundary_flips"), "--self-folded", _on_off(self_folded, "self_folded")]
    if cones is not None:
        a += ["--cones", _vertex_values(cones, "cones", texts)]
    if corners is not None:
        a += ["--corners", _vertex_values(corners, "corners", texts)]
    if scale is not None:
        a += ["--scale", _vertex_values(scale, "scale", texts)]
    if flips is not None:
        a += ["--flips", _on_off(flips, "flips")]
    if max_iterations is not None:
        a += ["--max-iterations", _integer_text(max_iterations, "max_iterations")]
    if time_step is not None:
        a += ["--time-step", _number_text(time_step, "time_step")]
    if max_seconds is not None:
        a += ["--max-seconds", _number_text(max_seconds, "max_seconds")]
    if mollify is not None:
        a += ["--mollify", _number_text(mollify, "mollify")]
    for flag, value in (("--dynamic-flips", dynamic_flips), ("--repair", repair),
                        ("--reject-unreferenced", reject_unreferenced)):
        if _on_off(value, flag[2:].replace("-", "_")) == "on":
            a.append(flag)
    meshes, report = _run("disk", a, V, F, texts, progress, check)
    return (_corner_uv(meshes[0]) if meshes else None), report


def riemann_map(V, F=None, **options):
    """The discrete Riemann map onto the unit disk: ``flatten(V, F, boundary="circle", ...)``."""
    if "boundary" in options:
        raise _invalid("riemann_map sets boundary='circle'")
    return flatten(V, F, boundary="circle", **options)


def cap(V, F=None, flow=None, progress=None, check=True):
    """The convex cap of a disk's metric (``ricci_flow cap``): returns ``(X, report)``, X the cap's
    vertex positions, float64 (n, 3), in the input's vertex order (boundary in z = 0).

    flow: None embeds the input metric (refused with METRIC_NOT_CONVEX or
      BOUNDARY_NOT_STRICTLY_CONVEX where it is not convex); EPS in (0, 1), or True for 0.05,
      first flows the metric conformally to the convex target of EPS.
    The report is the program's; its texture coordinates (the flat conformal map) are
    ``flatten(V, F)``'s, moved into the unit square.
    """
    a = []
    if flow is True:
        a.append("--flow")
    elif flow is not None and flow is not False:
        a.append("--flow=" + _number_text(flow, "flow"))
    meshes, report = _run("cap", a, V, F, {}, progress, check)
    return (meshes[0]["points"] if meshes else None), report


def deform(V, F=None, frames=10, epsilon=0.05, progress=None, check=True):
    """The conformal deformation from the flat disk to a convex cap (``ricci_flow deform``):
    returns ``(frames, uv, report)``: a list of the frames' vertex positions, float64 (n, 3) each
    (the program's frame_NNNN.obj), the texture coordinates every frame has (frame 0's layout in
    the unit square, (n, 2)), and the report (``frame_reports`` per frame)."""
    a = ["--frames", _integer_text(frames, "frames"), "--epsilon", _number_text(epsilon, "epsilon")]
    meshes, report = _run("deform", a, V, F, {}, progress, check)
    positions = [m["points"] for m in meshes]
    uv = meshes[0]["uv"] if meshes else None
    if not positions:
        positions = None
    return positions, uv, report


def uniformize(V, F=None, max_seconds=None, progress=None, check=True):
    """The constant-curvature metric of a closed surface (``ricci_flow uniformize``): returns
    ``(X, report)``. Genus 0 (``report["geometry"] == "spherical"``): X the vertices on the unit
    sphere, (n, 3). Genus 1 ("euclidean"): X the flat torus's fundamental domain per face corner,
    (m, 3, 2), with ``report["periods"]`` and ``report["tau"]``. Genus >= 2 ("hyperbolic"): X the
    fundamental domain in the Poincare disk per face corner, (m, 3, 2), with
    ``report["hyperbolic_area"]``, ``report["generators"]`` (the side pairings as SU(1,1)
    matrices), ``report["translation_lengths"]`` and ``report["boundary_word"]``."""
    a = []
    if max_seconds is not None:
        a += ["--max-seconds", _number_text(max_seconds, "max_seconds")]
    meshes, report = _run("uniformize", a, V, F, {}, progress, check)
    if not meshes:
        return None, report
    m = meshes[0]
    return (_corner_uv(m) if m["uv"] is not None else m["points"]), report
