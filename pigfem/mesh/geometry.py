"""Parametric gmsh meshes with named boundaries, as scikit-fem meshes, cached on disk.

Three geometries, all in the meridian / plane-strain plane with coordinate 0 = ``r`` (or
``x``) and 1 = ``z`` (see :mod:`pigfem.core.axisym`):

- :func:`disk_mesh`: the sealing disk cross-section ``ri <= r <= rs``, ``-t/2 <= z <= t/2``
  with groups ``clamp_front``, ``clamp_back`` (``ri..rp``), ``face_front``, ``face_back``
  (``rp..rim``), ``rim``, ``bore`` and ``chamfer`` when ``disk.chamfer > 0`` or ``edge``
  (the rounded front corner) when ``disk.edge_radius > 0``;
- :func:`half_cylinder_mesh`: the lower half of a cylinder of radius ``R`` touching
  ``z = 0`` at ``r = 0``, flat cut face ``flat`` at ``z = R`` (where the load goes),
  ``contact`` (the refined arc ``|x| <= contact_width``) and ``arc`` (the rest);
- :func:`rectangle_mesh`: ``L x h`` from an origin with ``left``, ``right``, ``bottom``,
  ``top`` (cantilever; with an origin ``(ri, 0)`` the thick-cylinder section of Lame).

Meshes are first order (scikit-fem 12.0 keeps the boundary tags of first-order gmsh meshes
only and drops those of second-order ones); the FEM puts ``ElementTriP2`` on them, and
``half_cylinder_mesh(..., order=2)`` and ``disk_mesh(..., order=2)`` return a ``MeshTri2``
with the mid-edge nodes of their arcs on the circle. Conversion reads the gmsh API
directly (nodes, elements, the line elements of each physical curve) and matches boundary
segments to ``mesh.facets`` (:mod:`pigfem.mesh.data`), so no tag passes through a file;
``MeshResult.write`` gives ``.msh`` files that ``skfem.MeshTri.load`` reads back with the
same boundaries.

A mesh is cached as one ``.npz`` in ``meshes/`` (or ``$PIGFEM_MESH_CACHE``, or the
``cache_dir`` argument) keyed by a hash of the geometry, the sizes, the gmsh version (read
from the package metadata, so a cache hit never imports gmsh) and :data:`MESH_CODE_VERSION`
(:mod:`pigfem.mesh.build` runs gmsh and the cache).
"""

from __future__ import annotations

import math

import numpy as np

from pigfem.core.errors import GeometryError, InputError
from pigfem.mesh.build import GRADING, MESH_CODE_VERSION, build
from pigfem.mesh.build import spec as make_spec
from pigfem.mesh.data import MeshInfo, MeshResult, cache_dir, min_angles_deg

__all__ = [
    "MAX_ELEMENTS",
    "MESH_CODE_VERSION",
    "MeshInfo",
    "MeshResult",
    "cache_dir",
    "disk_mesh",
    "half_cylinder_mesh",
    "min_angles_deg",
    "rectangle_mesh",
]

#: refuse meshes beyond this many estimated elements (a size typo in mm instead of m)
MAX_ELEMENTS = 2_000_000
#: most halvings of the element size at refined features (2**8 = 256 x finer)
MAX_REFINE = 8


# ---------------------------------------------------------------- public builders
def disk_mesh(
    disk,
    size=None,
    refine=2,
    *,
    element="triangle",
    chamfer_angle=math.pi / 4,
    order=1,
    cache_dir=None,
    use_cache=True,
) -> MeshResult:
    """Mesh the cross-section of a sealing disk in (r, z).

    Parameters
    ----------
    disk : pigfem.core.sealing_disk.SealingDisk
        Geometry: ``rs``, ``ri``, ``t`` [m], ``clamping`` [-] (``rp = clamping rs``),
        ``chamfer``, ``edge_radius`` [m].
    size : float, optional
        Element size away from the rim and spacer edge [m]; default ``t / 4``.
    refine : int, optional
        Halvings of the size at the rim and at the spacer edge ``r = rp``.
    element : {"triangle", "quad"}
        Element shape (quads by recombination and one subdivision).
    chamfer_angle : float, optional
        Rim rotation ``beta_w`` [rad] at which the worn flat lay parallel to the pipe wall.
        The chamfer is the straight cut of length ``c = disk.chamfer`` at the front
        (``z = +t/2``) rim corner, ``c cos(beta_w)`` along the rim face and
        ``c sin(beta_w)`` along the front face, so that it is parallel to the wall when the
        rim has rotated by ``beta_w`` (thesis Fig. 3.3).
    order : {1, 2}
        2 returns a ``skfem.MeshTri2`` whose mid-edge nodes on the rounded edge lie on its
        circle (as in :func:`half_cylinder_mesh`): chords would leave a sagitta
        ``h^2 / (8 R_e)`` in the surface, of the order of a lubricant film.
    cache_dir : path-like, optional
        Cache directory (default ``$PIGFEM_MESH_CACHE`` or the repository's ``meshes/``).
    use_cache : bool
        Read and write the cache.

    Notes
    -----
    Thesis Ch. 2.1.3, Fig. 3.3, 3.6, Eq. 3.5, 4.1-4.2: ``rp = zeta rs``. The pig
    travels to ``+z``; the rim trails (bends to ``-z``), so the front rim corner touches the
    wall and wears: that is where the chamfer is. The spacer clamps ``ri <= r <= rp`` on
    both faces. A cut parallel to the wall at rim rotation :math:`\\beta` lies
    :math:`e = c \\sin\\beta \\cos\\beta` inside the sharp corner, the term of the thesis's
    projected height:

    .. math:: l' = r - r_p - \\tfrac{t}{2} \\sin\\beta + c \\sin\\beta \\cos\\beta

    A rounded edge of radius :math:`R_e` is the quarter circle about
    :math:`(r_s - R_e, t/2 - R_e)` from the rim face to the front face (group ``edge``,
    meshed as a circular arc and refined with the rim).
    """
    rs, ri, t, rp, c = (float(v) for v in (disk.rs, disk.ri, disk.t, disk.rp, disk.chamfer))
    re = float(getattr(disk, "edge_radius", 0.0))
    size = t / 4.0 if size is None else size
    hmin = _check_sizes(size, refine, t, "disk thickness t")
    if not 0 < ri < rp < rs or t <= 0:
        raise GeometryError(f"need 0 < ri < rp < rs and t > 0, got ri={ri}, rp={rp}, rs={rs}")
    if not 0 <= c < t:
        raise GeometryError(f"chamfer must lie in [0, t={t}) m, got {c}")
    if not 0 < chamfer_angle < math.pi / 2:
        raise GeometryError(f"chamfer_angle must lie in (0, pi/2) rad, got {chamfer_angle}")
    depth, along = c * math.sin(chamfer_angle), c * math.cos(chamfer_angle)
    if c > 0 and rs - depth <= rp + hmin:
        raise GeometryError(f"chamfer depth {depth:.4g} m reaches the spacer edge rp={rp:.4g} m")
    if not 0 <= re < t / 2 or (re > 0 and c > 0):
        raise GeometryError(f"edge_radius must lie in [0, t/2) m without a chamfer, got {re}")
    if re > 0 and rs - re <= rp + hmin:
        raise GeometryError(f"edge_radius {re:.4g} m reaches the spacer edge rp={rp:.4g} m")
    # refined: the rim with its cut or arc (at most t long) and the two spacer edges
    _check_count((rs - ri) * t, hmin, size, fine_length=t, fine_points=2)
    h = t / 2.0
    pts = [(ri, -h), (rp, -h), (rs, -h)]
    if c > 0:
        pts += [(rs, h - along), (rs - depth, h)]
    elif re > 0:
        pts += [(rs, h - re), (rs - re, h)]
    else:
        pts += [(rs, h)]
    pts += [(rp, h), (ri, h)]
    n = len(pts)
    edge = "chamfer" if c > 0 else "edge" if re > 0 else None
    names = ["clamp_back", "face_back", "rim"] + ([edge] if edge else [])
    names += ["face_front", "clamp_front", "bore"]
    curves = [("line", i, (i + 1) % n, nm) for i, nm in enumerate(names)]
    if re > 0:
        # the arc's centre is a geometry-only point after the loop's points
        pts.append((rs - re, h - re))
        curves[3] = ("arc", 3, n, 4, "edge")
    # the spacer edges (points 1, n-2) and the whole rim (with its chamfer or edge)
    fine = [("points", [1, n - 2]), ("curves", [2, 3] if edge else [2])]
    params = {
        "rs": rs,
        "ri": ri,
        "t": t,
        "rp": rp,
        "chamfer": c,
        "chamfer_angle": float(chamfer_angle),
    }
    if re > 0:  # only then: the cache keys of the other disks stay as they were
        params["edge_radius"] = re
    if order not in (1, 2) or (order == 2 and element != "triangle"):
        raise InputError(f"order must be 1, or 2 with triangles, got {order!r} ({element})")
    spec = make_spec("disk", params, pts, curves, fine, size, refine, element)
    return build(spec, cache_dir, use_cache, order)


def half_cylinder_mesh(
    radius,
    size=None,
    refine=3,
    *,
    contact_width=None,
    quarter=False,
    element="triangle",
    order=1,
    cache_dir=None,
    use_cache=True,
) -> MeshResult:
    """Mesh the lower half of a cylinder for a Hertz line-contact check (plane strain).

    Parameters
    ----------
    radius : float
        Cylinder radius ``R`` [m]; centre at ``(0, R)``, initial contact point ``(0, 0)``.
    size : float, optional
        Element size away from the contact zone [m]; default ``R / 8``.
    refine : int, optional
        Halvings of the size on the contact arc.
    contact_width : float, optional
        Half-width of the refined arc, ``|x| <= contact_width`` [m]; default ``R / 4``.
    quarter : bool
        Mesh only ``x >= 0`` and add the group ``symmetry`` at ``x = 0``.
    order : {1, 2}
        2 returns a ``skfem.MeshTri2`` (triangles only) with the mid-edge nodes of ``contact``
        and ``arc`` on the circle, so a P2 field sees the exact circle to O(h^3) instead of
        chords with sagitta ``h^2 / (8 R)``; built from the same cached first-order mesh.
    element, cache_dir, use_cache
        As in :func:`disk_mesh`.

    Notes
    -----
    Groups: ``contact`` (refined arc), ``arc`` (rest of the curved face), ``flat`` (the cut
    face ``z = R`` through the centre, where the load or displacement is applied) and
    ``symmetry`` for ``quarter``. A node sits at the initial contact point.
    """
    R = _positive("radius", radius)
    size = R / 8.0 if size is None else size
    hmin = _check_sizes(size, refine, R, "radius")
    w = R / 4.0 if contact_width is None else _positive("contact_width", contact_width)
    if not hmin <= w < 0.95 * R:
        raise GeometryError(f"contact_width must lie in [{hmin:.3g}, 0.95 R) m, got {w}")
    _check_count((0.5 if quarter else 1.0) * math.pi * R**2 / 2, hmin, size, w)
    zw = R - math.sqrt(R * R - w * w)
    if quarter:
        pts = [(0.0, R), (0.0, 0.0), (w, zw), (R, R)]
        curves = [
            ("line", 0, 1, "symmetry"),
            ("arc", 1, 0, 2, "contact"),
            ("arc", 2, 0, 3, "arc"),
            ("line", 3, 0, "flat"),
        ]
        fine = [("curves", [1])]
    else:
        pts = [(0.0, R), (-R, R), (-w, zw), (0.0, 0.0), (w, zw), (R, R)]
        curves = [
            ("arc", 1, 0, 2, "arc"),
            ("arc", 2, 0, 3, "contact"),
            ("arc", 3, 0, 4, "contact"),
            ("arc", 4, 0, 5, "arc"),
            ("line", 5, 1, "flat"),
        ]
        fine = [("curves", [1, 2])]
    if order not in (1, 2) or (order == 2 and element != "triangle"):
        raise InputError(f"order must be 1, or 2 with triangles, got {order!r} ({element})")
    params = {"radius": R, "contact_width": w, "quarter": bool(quarter)}
    spec = make_spec("half_cylinder", params, pts, curves, fine, size, refine, element)
    return build(spec, cache_dir, use_cache, order)


def rectangle_mesh(
    length,
    height,
    size=None,
    *,
    origin=(0.0, 0.0),
    element="triangle",
    structured=True,
    cache_dir=None,
    use_cache=True,
) -> MeshResult:
    """Mesh the rectangle ``origin + [0, L] x [0, h]`` (cantilever, Lame section).

    Parameters
    ----------
    length, height : float
        Side lengths along coordinate 0 and 1 [m].
    size : float, optional
        Element size [m]; default ``min(L, h) / 4``.
    origin : tuple of float
        Lower-left corner [m]; ``(ri, 0)`` gives the thick-cylinder section ``ri..ri+L``.
    structured : bool
        A transfinite grid of ``ceil(L/size) x ceil(h/size)`` cells (quads, or each split
        into two right triangles), so a ladder halves ``h`` exactly; else unstructured.
    element, cache_dir, use_cache
        As in :func:`disk_mesh`.
    """
    L, H = _positive("length", length), _positive("height", height)
    x0, y0 = (float(v) for v in origin)
    if not (math.isfinite(x0) and math.isfinite(y0)):
        raise GeometryError(f"origin must be finite, got {origin}")
    size = min(L, H) / 4.0 if size is None else size
    hmin = _check_sizes(size, 0, min(L, H), "shorter side")
    _check_count(L * H, hmin, size)
    pts = [(x0, y0), (x0 + L, y0), (x0 + L, y0 + H), (x0, y0 + H)]
    curves = [
        ("line", 0, 1, "bottom"),
        ("line", 1, 2, "right"),
        ("line", 2, 3, "top"),
        ("line", 3, 0, "left"),
    ]
    params = {"length": L, "height": H, "origin": [x0, y0]}
    spec = make_spec("rectangle", params, pts, curves, [], size, 0, element)
    if structured:
        spec["structured"] = [
            max(1, math.ceil(L / size - 1e-9)),
            max(1, math.ceil(H / size - 1e-9)),
        ]
    return build(spec, cache_dir, use_cache)


# ---------------------------------------------------------------- validation
def _positive(name, value) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise GeometryError(f"{name} must be a number, got {value!r}") from None
    if not (math.isfinite(v) and v > 0):
        raise GeometryError(f"{name} must be finite and > 0, got {value!r}")
    return v


def _check_sizes(size, refine, span, what) -> float:
    size = _positive("size", size)
    if size > span:
        raise GeometryError(f"size {size:.4g} m is larger than the {what} {span:.4g} m")
    if isinstance(refine, bool) or not isinstance(refine, (int, np.integer)):
        raise InputError(f"refine must be an integer, got {refine!r}")
    if not 0 <= refine <= MAX_REFINE:
        raise InputError(f"refine must lie in [0, {MAX_REFINE}], got {refine}")
    return size / 2.0**refine


def _check_count(area, hmin, size, fine_extent=None, *, fine_length=0.0, fine_points=0):
    """Refuse a mesh whose estimated element count exceeds :data:`MAX_ELEMENTS`.

    Equilateral triangles of side ``h`` cover ``a h^2`` with ``a = sqrt(3) / 4``. A fine
    strip of half-width ``fine_extent`` is counted at the fine size; refined curves (total
    length ``fine_length``) and points at their graded band: the size grows linearly,
    ``h(d) = hmin + d / G``, so a curve's band holds ``(1 + G) / (a hmin)`` elements per
    unit length on each side and a point's ``2 pi G^2 (1 + ln(size / hmin)) / a``.
    """
    a = math.sqrt(3) / 4
    coarse = area / (a * size**2)
    if fine_extent is not None:
        fine = min(area, 4.0 * fine_extent**2) / (a * hmin**2)
    else:
        band = 2.0 * fine_length * (1.0 + GRADING) / (a * hmin)
        band += fine_points * 2 * math.pi * GRADING**2 * (1.0 + math.log(size / hmin)) / a
        fine = min(area / (a * hmin**2), band)
    if coarse + fine > MAX_ELEMENTS:
        raise GeometryError(
            f"about {coarse + fine:.3g} elements exceed MAX_ELEMENTS={MAX_ELEMENTS} "
            f"(size {size:.3g} m, fine size {hmin:.3g} m): are the sizes in metres?"
        )
