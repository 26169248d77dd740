"""Mesh data without gmsh: the result and quality records, the scikit-fem conversion, the cache.

:mod:`pigfem.mesh.geometry` builds meshes with gmsh; everything that happens after gmsh
(turning node, element and boundary-segment arrays into a scikit-fem mesh with named
boundaries, the quality record, the on-disk cache, writing through meshio) lives here, so a
cache hit never imports gmsh.
"""

from __future__ import annotations

import functools
import json
import os
import tempfile
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from pigfem.core.errors import GeometryError, InputError

__all__ = [
    "MeshInfo",
    "MeshResult",
    "assemble",
    "cache_dir",
    "load",
    "min_angles_deg",
    "store",
    "straight_mesh",
]

#: environment variable overriding the cache directory
ENV = "PIGFEM_MESH_CACHE"
#: a mesh whose smallest angle is below this [deg] is degenerate (a sliver)
MIN_ANGLE_DEG = 1.0
#: stop of the inverse isoparametric map (Newton, L1 norm of the reference-coordinate step
#: per element): skfem's 1e-12 lies below the round-off of elements under about 0.1 mm at
#: 0.16 m from the origin (eps |x| / h per point); 1e-9 places facet points to 1e-9 h
INVERSE_TOL = 1e-9


@dataclass(frozen=True)
class MeshInfo:
    """What was meshed and how well.

    Parameters
    ----------
    kind : str
        ``"disk"``, ``"half_cylinder"`` or ``"rectangle"``.
    nodes, elements : int
        Node and element counts.
    element : str
        ``"triangle"`` or ``"quad"``.
    min_angle_deg : float
        Smallest interior angle of any element [deg].
    size : float
        Requested element size away from refined features [m].
    fine_size : float
        Element size at the refined features, ``size / 2**refine`` [m].
    refine : int
        Halvings of the size at the features.
    cache_hit : bool
        True when the mesh came from the cache (gmsh was not run).
    key : str
        Cache key (hash of the parameters, gmsh version and mesh-code version).
    gmsh_version : str
        Version of the gmsh that built the mesh.
    boundaries : tuple of str
        Names of the boundary groups.
    order : int
        Geometric order of the returned mesh: 1 (straight edges) or 2 (``MeshTri2`` with
        the mid-edge nodes of circular boundaries on the circle).
    """

    kind: str
    nodes: int
    elements: int
    element: str
    min_angle_deg: float
    size: float
    fine_size: float
    refine: int
    cache_hit: bool
    key: str
    gmsh_version: str
    boundaries: tuple[str, ...]
    order: int = 1

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dictionary (SI units)."""
        d = asdict(self)
        d["boundaries"] = list(self.boundaries)
        return d


@dataclass(frozen=True)
class MeshResult:
    """A scikit-fem mesh with its boundary segments and quality record.

    Parameters
    ----------
    mesh : skfem.MeshTri or skfem.MeshQuad
        The mesh; ``mesh.boundaries`` holds facet indices by group name and
        ``mesh.subdomains`` the element indices of the one surface group.
    info : MeshInfo
        Counts, quality and cache record.
    segments : dict of str to numpy.ndarray
        Boundary line elements per group, node index pairs of shape (2, n) in gmsh order
        (for writing, and for rebuilding curved boundaries).
    """

    mesh: Any
    info: MeshInfo
    segments: dict[str, np.ndarray]

    def to_meshio(self):
        """The mesh as a :class:`meshio.Mesh` with ``gmsh:physical`` tags and field data."""
        import meshio

        p = self.mesh.p
        pts = np.vstack([p, np.zeros(p.shape[1])]).T
        names = list(self.segments)
        lines = np.hstack([self.segments[n] for n in names]).T
        ltag = np.concatenate(
            [np.full(self.segments[n].shape[1], i + 1) for i, n in enumerate(names)]
        )
        cell = "triangle" if self.info.element == "triangle" else "quad"
        surf = len(names) + 1
        ne = self.mesh.t.shape[1]
        field = {n: np.array([i + 1, 1]) for i, n in enumerate(names)}
        field[self.info.kind] = np.array([surf, 2])
        return meshio.Mesh(
            pts,
            [("line", lines), (cell, self.mesh.t.T)],
            cell_data={
                "gmsh:physical": [ltag, np.full(ne, surf)],
                "gmsh:geometrical": [ltag, np.full(ne, surf)],
            },
            field_data=field,
        )

    def write(self, path) -> Path:
        """Write the mesh; ``.msh`` as gmsh 2.2 ASCII (tags kept), else by meshio's suffix."""
        import meshio

        path = Path(path)
        if path.suffix == ".msh":
            meshio.write(path, self.to_meshio(), file_format="gmsh22", binary=False)
        else:
            m = self.to_meshio()
            m.field_data = {}
            meshio.write(path, m)
        return path


def min_angles_deg(p, t) -> np.ndarray:
    """Smallest interior angle of each element [deg] (triangles or quadrilaterals).

    Parameters
    ----------
    p : numpy.ndarray, shape (2, nodes)
        Node coordinates [m].
    t : numpy.ndarray, shape (3 or 4, elements)
        Element connectivity.
    """
    x = p[:, t]  # (2, k, ne)
    k = t.shape[0]
    a = x[:, np.roll(np.arange(k), 1)] - x  # to the previous corner
    b = x[:, np.roll(np.arange(k), -1)] - x  # to the next corner
    cos = np.sum(a * b, axis=0) / (np.linalg.norm(a, axis=0) * np.linalg.norm(b, axis=0))
    return np.degrees(np.arccos(np.clip(cos, -1.0, 1.0))).min(axis=0)


def cache_dir(path=None) -> Path:
    """The mesh cache directory: ``path``, else ``$PIGFEM_MESH_CACHE``, else ``meshes/`` of
    the source checkout, else ``~/.cache/pigfem/meshes``."""
    if path is None:
        path = os.environ.get(ENV) or None
    if path is None:
        repo = Path(__file__).resolve().parents[1] / "meshes"
        path = repo if repo.is_dir() else Path.home() / ".cache" / "pigfem" / "meshes"
    return Path(path)


def load(path: Path):
    """``(p, t, segments)`` of a cache file, or None when it is missing or damaged.

    A damaged file (truncated, empty, bit-flipped: the zip CRC of each array catches it;
    foreign; or arrays that are no mesh) gives one :class:`~pigfem.core.errors.CacheWarning`
    line, and the caller rebuilds the mesh and overwrites the file.
    """
    if not path.is_file():
        return None
    try:
        with np.load(path, allow_pickle=False) as z:
            p, t = z["p"], z["t"]
            segs = {k[4:]: z[k] for k in z.files if k.startswith("seg:")}
            order = json.loads(str(z["meta"]))["boundaries"]
        segs = {n: segs[n] for n in order}
        _check_arrays(p, t, segs)
        return p, t, segs
    except Exception as exc:  # zipfile, zlib, EOF, OS, JSON and format errors alike
        import warnings

        from pigfem.core.errors import CacheWarning

        why = " ".join(str(exc).split())[:120]
        warnings.warn(
            f"mesh cache {path.name} is damaged ({type(exc).__name__}: {why}); it is rebuilt",
            CacheWarning,
            stacklevel=3,
        )
        return None


def _check_arrays(p, t, segs) -> None:
    """ValueError unless ``p``, ``t`` and ``segs`` are a mesh's node, element and segment
    arrays (shapes, finite coordinates, indices in range)."""
    if p.ndim != 2 or p.shape[0] != 2 or not np.all(np.isfinite(p)):
        raise ValueError("the node array is not (2, n) finite coordinates")
    n = p.shape[1]
    for name, a in {"elements": t, **segs}.items():
        if a.ndim != 2 or a.dtype.kind not in "iu" or a.size == 0:
            raise ValueError(f"{name} are not an integer index array")
        if a.min() < 0 or a.max() >= n:
            raise ValueError(f"{name} index nodes that do not exist")
    if t.shape[0] not in (3, 4):
        raise ValueError("elements are neither triangles nor quadrilaterals")


def store(path: Path, p, t, segs, info: MeshInfo) -> None:
    """Write a cache file atomically (a failed write leaves no file); a cache folder that
    cannot be written is skipped with one warning line (the mesh is still returned)."""
    arrays = {"p": p, "t": t, "meta": np.array(json.dumps(info.to_dict()))}
    arrays.update({f"seg:{n}": s for n, s in segs.items()})
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        # write then rename, so a concurrent reader never sees half a file
        fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".npz.tmp")
    except OSError as exc:
        import warnings

        from pigfem.core.errors import CacheWarning

        warnings.warn(
            f"mesh cache {path.parent} not written ({exc.strerror})", CacheWarning, stacklevel=3
        )
        return
    try:
        with os.fdopen(fd, "wb") as fh:
            np.savez_compressed(fh, **arrays)
        os.replace(tmp, path)
    except OSError:
        Path(tmp).unlink(missing_ok=True)


def assemble(spec, key, gmsh_version, p, t, segs, hit, order=1) -> MeshResult:
    """A :class:`MeshResult` from node, element and boundary-segment arrays.

    Parameters
    ----------
    spec : dict
        The mesh specification (``kind``, ``element``, ``size``, ``refine``).
    key, gmsh_version : str
        Cache key and the gmsh version that built the arrays.
    p : numpy.ndarray, shape (2, nodes)
        Node coordinates [m].
    t : numpy.ndarray, shape (3 or 4, elements)
        Connectivity.
    segs : dict of str to numpy.ndarray
        Boundary line elements per group, node pairs of shape (2, n).
    hit : bool
        Whether the arrays came from the cache.
    order : {1, 2}
        2 returns a quadratic ``MeshTri2`` whose mid-edge nodes on circular arcs of ``spec``
        lie on the circle (the min angle is that of the straight-sided triangles).
    """
    from skfem import MeshQuad, MeshTri

    cls = MeshTri if spec["element"] == "triangle" else MeshQuad
    mesh = cls(np.ascontiguousarray(p, dtype=float), np.ascontiguousarray(t, dtype=np.int64))
    facets = mesh.facets
    n = mesh.p.shape[1]
    fkey = np.sort(facets, axis=0)
    fkey = fkey[0] * n + fkey[1]
    perm = np.argsort(fkey)
    bnd = {}
    for name, s in segs.items():
        sk = np.sort(s, axis=0)
        sk = sk[0] * n + sk[1]
        pos = np.searchsorted(fkey, sk, sorter=perm)
        pos = np.minimum(pos, fkey.size - 1)
        idx = perm[pos]
        if not np.array_equal(fkey[idx], sk):
            raise GeometryError(f"boundary group {name!r} does not match the mesh facets")
        bnd[name] = np.sort(idx)
    mesh = replace(mesh, _boundaries=bnd, _subdomains={spec["kind"]: np.arange(mesh.t.shape[1])})
    angles = min_angles_deg(mesh.p, mesh.t)
    refine = spec["refine"]
    info = MeshInfo(
        kind=spec["kind"],
        nodes=int(n),
        elements=int(mesh.t.shape[1]),
        element=spec["element"],
        min_angle_deg=float(angles.min()),
        size=spec["size"],
        fine_size=spec["size"] / 2.0**refine,
        refine=refine,
        cache_hit=hit,
        key=key,
        gmsh_version=gmsh_version,
        boundaries=tuple(segs),
    )
    if not info.min_angle_deg > MIN_ANGLE_DEG:
        raise GeometryError(
            f"degenerate {spec['kind']} mesh: minimum angle {info.min_angle_deg:.3g} deg"
        )
    if order == 2:
        mesh = _curved(mesh, spec)
        info = replace(info, order=2)
    return MeshResult(mesh, info, segs)


def _arcs(spec):
    """``{group: (centre, radius)}`` of the groups made only of arcs of one circle."""
    pts = np.asarray(spec["points"], dtype=float)
    found: dict[str, set] = {}
    for c in spec["curves"]:
        key = (c[2], float(np.linalg.norm(pts[c[1]] - pts[c[2]]))) if c[0] == "arc" else None
        found.setdefault(c[-1], set()).add(key)
    return {
        g: (pts[k[0]], k[1])
        for g, ks in found.items()
        if len(ks) == 1 and None not in ks
        for k in ks
    }


def _curved(mesh, spec):
    """The quadratic version of a triangle mesh, mid-edge nodes of arcs put on the circle."""
    from skfem import MeshTri2

    if spec["element"] != "triangle":
        raise InputError("order=2 meshes are triangles only")
    quad = MeshTri2.from_mesh(mesh)
    if not np.array_equal(quad.facets, mesh.facets):  # facet numbering carries the tags
        raise GeometryError("MeshTri2 renumbered the facets; boundary tags would be wrong")
    x = quad.doflocs.copy()
    for group, (centre, radius) in _arcs(spec).items():
        dofs = quad.dofs.get_facet_dofs(mesh.boundaries[group]).flatten()
        v = x[:, dofs] - centre[:, None]
        x[:, dofs] = centre[:, None] + radius * v / np.linalg.norm(v, axis=0)
    curved = replace(quad, doflocs=x, _boundaries=mesh._boundaries, _subdomains=mesh._subdomains)
    # skfem caches the mesh's mapping under this name; every basis on the mesh takes it
    curved._cached_mapping = _inverse_class()(curved, curved.elem(), curved.bndelem)
    return curved


@functools.cache
def _inverse_class():
    """skfem's isoparametric mapping with the inverse map stopped at :data:`INVERSE_TOL`."""
    from skfem.mapping import MappingIsoparametric

    class ToleranceMapping(MappingIsoparametric):
        def invF(self, x, tind=None, newton_max_iters=50, newton_tol=INVERSE_TOL):
            return super().invF(x, tind, newton_max_iters, newton_tol)

    return ToleranceMapping


def straight_mesh(mesh):
    """The straight ``MeshTri`` of a curved ``MeshTri2``'s vertices (any other mesh as is).

    Its P2 DOFs are numbered as the curved mesh's (vertices, then facets); the two maps
    differ only in the elements at a curved boundary, by its sagitta. skfem's point
    location (``probes``) works on the straight mesh only.

    Examples
    --------
    >>> from skfem import MeshTri, MeshTri2
    >>> from pigfem.mesh.data import straight_mesh
    >>> curved = MeshTri2.init_circle()
    >>> straight = straight_mesh(curved)
    >>> type(straight).__name__, bool(straight.p.shape[1] == curved.nvertices)
    ('MeshTri1', True)
    """
    from skfem import MeshTri, MeshTri2

    if not isinstance(mesh, MeshTri2):
        return mesh
    return MeshTri(mesh.p[:, : mesh.nvertices], mesh.t)
