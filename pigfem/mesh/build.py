"""How a geometry spec becomes a cached mesh: the cache key, the gmsh run, the extraction.

A spec (:func:`spec`) is the JSON-able description :mod:`pigfem.mesh.geometry` builds:
points, lines and circular arcs with their boundary names, the refined features and the
sizes. :func:`build` returns the cached mesh of a spec or meshes it with gmsh; the key hashes
the spec, the gmsh version (read from the package metadata, so a cache hit never imports
gmsh) and :data:`MESH_CODE_VERSION`.
"""

from __future__ import annotations

import hashlib
import json
import math
import threading
from importlib import metadata

import numpy as np

from pigfem.core.errors import GeometryError, InputError
from pigfem.mesh.data import MeshResult, assemble, cache_dir, load, store

__all__ = ["GRADING", "MESH_CODE_VERSION", "build", "spec"]

#: bump when the geometry or meshing code changes, so stale cache entries are not reused
MESH_CODE_VERSION = 2
#: linear size ramp length in units of (size - fine size): growth about 1.25 per element
GRADING = 4.0
_GMSH_LOCK = threading.Lock()


def spec(kind, params, pts, curves, fine, size, refine, element) -> dict:
    """The JSON-able spec of a geometry (``curves``: ``("line", i, j, name)`` or
    ``("arc", start, centre, end, name)`` over ``pts``; ``fine``: refined points or curves)."""
    if element not in ("triangle", "quad"):
        raise InputError(f"element must be 'triangle' or 'quad', got {element!r}")
    return {
        "kind": kind,
        "params": params,
        "points": [[float(x), float(y)] for x, y in pts],
        "curves": [list(c) for c in curves],
        "fine": [[f[0], list(f[1])] for f in fine],
        "size": float(size),
        "refine": int(refine),
        "element": element,
    }


def _gmsh_version() -> str:
    try:
        return metadata.version("gmsh")
    except metadata.PackageNotFoundError:  # a system gmsh without pip metadata
        return "unknown"


def _key(spec) -> str:
    blob = json.dumps(
        {"spec": spec, "gmsh": _gmsh_version(), "code": MESH_CODE_VERSION}, sort_keys=True
    )
    return hashlib.sha256(blob.encode()).hexdigest()[:20]


def build(spec, cache, use_cache, order=1) -> MeshResult:
    """The mesh of ``spec`` from the cache, or meshed by gmsh and stored."""
    key = _key(spec)
    path = cache_dir(cache) / f"{spec['kind']}-{key}.npz"
    cached = load(path) if use_cache else None
    if cached is not None:
        return assemble(spec, key, _gmsh_version(), *cached, True, order=order)
    p, t, segs = _run_gmsh(spec)
    result = assemble(spec, key, _gmsh_version(), p, t, segs, False, order=order)
    if use_cache:
        store(path, p, t, segs, result.info)
    return result


def _run_gmsh(spec):
    """Build the geometry of ``spec`` in gmsh, mesh it, and return (p, t, segments)."""
    import gmsh

    # gmsh keeps one global state: one mesh at a time per process
    with _GMSH_LOCK:
        owner = not gmsh.isInitialized()
        if owner:
            gmsh.initialize([], readConfigFiles=False, interruptible=False)
        terminal = gmsh.option.getNumber("General.Terminal")
        try:
            gmsh.option.setNumber("General.Terminal", 0)
            gmsh.model.add(f"pigfem-{spec['kind']}")
            return _mesh_spec(gmsh, spec)
        except Exception as exc:  # gmsh raises bare Exceptions with its last error
            raise GeometryError(f"gmsh could not mesh the {spec['kind']}: {exc}") from exc
        finally:
            if owner:
                gmsh.finalize()
            else:  # leave the caller's gmsh state as it was
                gmsh.model.remove()
                gmsh.option.setNumber("General.Terminal", terminal)


def _mesh_spec(gmsh, spec):
    geo, opt = gmsh.model.geo, gmsh.option
    quad = spec["element"] == "quad"
    grid = spec.get("structured")
    # a quad subdivision halves every edge, so mesh twice as coarse first
    scale = 2.0 if quad and not grid else 1.0
    size, hmin = scale * spec["size"], scale * spec["size"] / 2.0 ** spec["refine"]
    ptag = [geo.addPoint(x, y, 0.0, size) for x, y in spec["points"]]
    ctag, groups = [], {}
    for c in spec["curves"]:
        if c[0] == "line":
            tag = geo.addLine(ptag[c[1]], ptag[c[2]])
        else:
            tag = geo.addCircleArc(ptag[c[1]], ptag[c[2]], ptag[c[3]])
        ctag.append(tag)
        groups.setdefault(c[-1], []).append(tag)
    loop = geo.addCurveLoop(ctag)
    surf = geo.addPlaneSurface([loop])
    geo.synchronize()
    for name, tags in groups.items():
        gmsh.model.addPhysicalGroup(1, tags, name=name)
    gmsh.model.addPhysicalGroup(2, [surf], name=spec["kind"])

    field = gmsh.model.mesh.field
    fields = []
    for what, idx in spec["fine"] if spec["refine"] > 0 else []:
        d = field.add("Distance")
        if what == "points":
            field.setNumbers(d, "PointsList", [ptag[i] for i in idx])
        else:
            field.setNumbers(d, "CurvesList", [ctag[i] for i in idx])
            # sample each curve at half the fine size, so the field sees the whole curve
            longest = max(_curve_length(spec, spec["curves"][i]) for i in idx)
            field.setNumber(d, "Sampling", int(min(2e4, max(100, 2 * longest / hmin))))
        th = field.add("Threshold")
        field.setNumber(th, "InField", d)
        field.setNumber(th, "SizeMin", hmin)
        field.setNumber(th, "SizeMax", size)
        field.setNumber(th, "DistMin", hmin)
        field.setNumber(th, "DistMax", hmin + GRADING * (size - hmin))
        fields.append(th)
    cst = field.add("MathEval")
    field.setString(cst, "F", repr(size))
    fields.append(cst)
    fmin = field.add("Min")
    field.setNumbers(fmin, "FieldsList", fields)
    field.setAsBackgroundMesh(fmin)
    opt.setNumber("Mesh.MeshSizeExtendFromBoundary", 0)
    opt.setNumber("Mesh.MeshSizeFromPoints", 0)
    opt.setNumber("Mesh.MeshSizeFromCurvature", 0)
    opt.setNumber("Mesh.Algorithm", 8 if quad else 6)
    if grid:
        for tag, nseg in zip(ctag, grid * 2, strict=True):
            gmsh.model.mesh.setTransfiniteCurve(tag, nseg + 1)
        gmsh.model.mesh.setTransfiniteSurface(surf)
        if quad:
            gmsh.model.mesh.setRecombine(2, surf)
    elif quad:
        opt.setNumber("Mesh.RecombineAll", 1)
        opt.setNumber("Mesh.SubdivisionAlgorithm", 1)
    gmsh.model.mesh.generate(2)
    return _extract(gmsh, groups, quad)


def _curve_length(spec, curve) -> float:
    """Length of a line or circular arc of ``spec`` [m]."""
    pts = np.asarray(spec["points"], dtype=float)
    if curve[0] == "line":
        return float(np.linalg.norm(pts[curve[2]] - pts[curve[1]]))
    a, c, b = pts[curve[1]], pts[curve[2]], pts[curve[3]]
    u, v = a - c, b - c
    angle = math.atan2(abs(u[0] * v[1] - u[1] * v[0]), float(u @ v))
    return float(np.linalg.norm(u)) * angle


def _extract(gmsh, groups, quad):
    mesh = gmsh.model.mesh
    tags, coords, _ = mesh.getNodes()
    lookup = np.full(int(tags.max()) + 1, -1, dtype=np.int64)
    lookup[tags.astype(np.int64)] = np.arange(tags.size)
    xy = coords.reshape(-1, 3)[:, :2].T
    etype, k = (3, 4) if quad else (2, 3)
    _, enodes = mesh.getElementsByType(etype)
    if enodes.size == 0:
        raise GeometryError("gmsh produced no elements")
    if quad and mesh.getElementsByType(2)[0].size:
        raise GeometryError("gmsh left triangles in a quadrilateral mesh")
    t = lookup[enodes.astype(np.int64)].reshape(-1, k).T
    segs = {}
    for name, ctags in groups.items():
        parts = [mesh.getElementsByType(1, c)[1] for c in ctags]
        segs[name] = lookup[np.concatenate(parts).astype(np.int64)].reshape(-1, 2).T
    # drop geometry-only nodes (the arc centre) and renumber compactly
    used = np.unique(t)
    new = np.full(xy.shape[1], -1, dtype=np.int64)
    new[used] = np.arange(used.size)
    segs = {n: new[s] for n, s in segs.items()}
    if any(np.any(s < 0) for s in segs.values()):
        raise GeometryError("a boundary segment references a node of no element")
    return xy[:, used], new[t], segs
