"""Tests of pigfem.mesh.geometry: shapes, named boundaries, quality, cache, a caller's gmsh."""

from __future__ import annotations

import math
import subprocess
import sys
import textwrap
from types import SimpleNamespace

import numpy as np
import pytest

pytest.importorskip("gmsh")
skfem = pytest.importorskip("skfem")

from pigfem.core.errors import CacheWarning, GeometryError, InputError  # noqa: E402
from pigfem.core.sealing_disk import get_disk  # noqa: E402
from pigfem.mesh import geometry as pm  # noqa: E402

#: straight-sided polygons are meshed exactly: areas and lengths agree to round-off
#: (relative; the areas of a few cm^2 are too small for an absolute default to mean anything)
EXACT = 1e-10
#: coordinates that should vanish on meshes of metre size: round-off of gmsh's nodes
COORD_ROUND_OFF = 1e-12
#: gmsh's frontal mesher follows the requested element size only roughly
SIZE_TOL = 0.3


def _area(m):
    x = m.p[:, m.t]
    if m.t.shape[0] == 3:
        a, b = x[:, 1] - x[:, 0], x[:, 2] - x[:, 0]
        return 0.5 * np.abs(a[0] * b[1] - a[1] * b[0]).sum()
    xs, ys = x[0], x[1]  # shoelace per quad
    return 0.5 * np.abs(np.sum(xs * np.roll(ys, -1, 0) - np.roll(xs, -1, 0) * ys, 0)).sum()


def _facet_xy(m, name):
    f = m.facets[:, m.boundaries[name]]
    return m.p[:, f]  # (2, 2, n)


def _length(m, name):
    x = _facet_xy(m, name)
    return np.linalg.norm(x[:, 1] - x[:, 0], axis=0).sum()


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("PIGFEM_MESH_CACHE", str(tmp_path / "cache"))
    return tmp_path / "cache"


def test_chamfer_is_parallel_to_the_wall_at_the_wear_angle(cache):
    beta = 0.6929  # thesis Table 5.1
    d = get_disk("bh-53", chamfer=0.004)
    m = pm.disk_mesh(d, size=0.003, refine=1, chamfer_angle=beta).mesh
    x = _facet_xy(m, "chamfer").reshape(2, -1)
    tip = x[:, np.argmax(x[1])] - x[:, np.argmax(x[0])]  # rim end -> front-face end
    rot = np.array([[math.cos(beta), math.sin(beta)], [-math.sin(beta), math.cos(beta)]])
    r, z = rot @ tip  # the rim rotated by beta towards -z (the disk bent backwards)
    assert abs(r) < COORD_ROUND_OFF and math.hypot(r, z) == pytest.approx(0.004, rel=EXACT, abs=0)


@pytest.mark.parametrize("chamfer", [0.0, 0.002])
def test_disk_groups_geometry_and_quality(cache, chamfer):
    d = get_disk("bh-53", chamfer=chamfer)
    res = pm.disk_mesh(d, size=0.003, refine=2)
    m, info = res.mesh, res.info
    names = {"clamp_front", "clamp_back", "face_front", "face_back", "rim", "bore"}
    assert set(m.boundaries) == names | ({"chamfer"} if chamfer else set())
    depth = along = chamfer * math.sqrt(0.5)  # the default wear angle pi/4
    area = (d.rs - d.ri) * d.t - 0.5 * along * depth
    assert _area(m) == pytest.approx(area, rel=EXACT, abs=0)
    h = d.t / 2
    x = _facet_xy(m, "clamp_front")
    assert np.allclose(x[1], h) and x[0].min() == pytest.approx(d.ri)
    assert x[0].max() == pytest.approx(d.rp)
    x = _facet_xy(m, "clamp_back")
    assert np.allclose(x[1], -h) and x[0].max() == pytest.approx(d.rp)
    assert _length(m, "face_back") == pytest.approx(d.rs - d.rp, rel=EXACT)
    assert _length(m, "face_front") == pytest.approx(d.rs - d.rp - depth, rel=EXACT)
    assert _length(m, "rim") == pytest.approx(d.t - along, rel=EXACT)
    assert np.allclose(_facet_xy(m, "rim")[0], d.rs)
    assert np.allclose(_facet_xy(m, "bore")[0], d.ri)
    if chamfer:
        assert _length(m, "chamfer") == pytest.approx(chamfer, rel=EXACT, abs=0)
    # every boundary facet belongs to exactly one group, and all of them are covered
    tagged = np.concatenate(list(m.boundaries.values()))
    assert np.array_equal(np.sort(tagged), np.sort(m.boundary_facets()))
    assert info.min_angle_deg > 25.0
    assert info.nodes == m.p.shape[1] and info.elements == m.t.shape[1]
    assert m.subdomains["disk"].size == m.t.shape[1]


def test_disk_refinement_near_rim_and_spacer_edge(cache):
    d = get_disk("bh-53")
    m = pm.disk_mesh(d, size=0.004, refine=2).mesh
    seg = _facet_xy(m, "face_back")
    length = np.linalg.norm(seg[:, 1] - seg[:, 0], axis=0)
    mid = 0.5 * (seg[0, 0] + seg[0, 1])
    near_edge = length[np.abs(mid - d.rp) < 0.002].mean()
    far = length[np.abs(mid - 0.5 * (d.rp + d.rs)) < 0.004].mean()
    rim = np.linalg.norm(np.diff(_facet_xy(m, "rim"), axis=1), axis=0).mean()
    assert near_edge < 0.5 * far and rim < 0.5 * far
    assert rim == pytest.approx(0.001, rel=SIZE_TOL)  # size / 2**refine


def test_half_cylinder(cache):
    R, w = 2.0, 0.4
    m = pm.half_cylinder_mesh(R, size=0.25, refine=2, contact_width=w).mesh
    assert set(m.boundaries) == {"contact", "arc", "flat"}
    x = _facet_xy(m, "contact").reshape(2, -1)
    np.testing.assert_allclose(np.hypot(x[0], x[1] - R), R, rtol=0, atol=COORD_ROUND_OFF * R)
    assert np.all(np.abs(x[0]) <= w + COORD_ROUND_OFF)
    assert np.any(np.all(np.isclose(m.p, 0.0, atol=1e-14), axis=0))  # node at the contact
    assert np.allclose(_facet_xy(m, "flat")[1], R)
    assert _length(m, "flat") == pytest.approx(2 * R, rel=EXACT)
    # inscribed polygon: area below pi R^2 / 2 by at most the chord sagittas
    assert 0.99 * math.pi * R**2 / 2 < _area(m) < math.pi * R**2 / 2
    contact_h = np.linalg.norm(np.diff(_facet_xy(m, "contact"), axis=1), axis=0).mean()
    assert contact_h == pytest.approx(0.25 / 4, rel=SIZE_TOL)
    q = pm.half_cylinder_mesh(R, size=0.25, refine=2, contact_width=w, quarter=True).mesh
    assert set(q.boundaries) == {"contact", "arc", "flat", "symmetry"}
    np.testing.assert_allclose(_facet_xy(q, "symmetry")[0], 0.0, atol=COORD_ROUND_OFF * R)
    assert _area(q) == pytest.approx(_area(m) / 2, rel=1e-2)


def test_half_cylinder_order2_puts_arc_nodes_on_the_circle(cache):
    R = 2.0
    straight = pm.half_cylinder_mesh(R, size=0.5, refine=1)
    curved = pm.half_cylinder_mesh(R, size=0.5, refine=1, order=2)
    assert curved.info.cache_hit and curved.info.order == 2  # same first-order mesh
    m = curved.mesh
    assert isinstance(m, skfem.MeshTri2) and set(m.boundaries) == set(straight.mesh.boundaries)
    for g in ("contact", "arc"):
        dofs = m.dofs.get_facet_dofs(m.boundaries[g]).flatten()
        x = m.doflocs[:, dofs]
        assert np.allclose(np.hypot(x[0], x[1] - R), R, atol=1e-13)
    flat = m.doflocs[:, m.dofs.get_facet_dofs(m.boundaries["flat"]).flatten()]
    assert np.allclose(flat[1], R)
    one = skfem.Functional(lambda w: w.x[0] * 0 + 1.0)
    exact = math.pi * R**2 / 2
    e1 = abs(one.assemble(skfem.Basis(straight.mesh, skfem.ElementTriP1())) - exact)
    e2 = abs(one.assemble(skfem.Basis(m, skfem.ElementTriP2(), intorder=6)) - exact)
    assert e2 < 1e-2 * e1
    with pytest.raises(InputError, match="order"):
        pm.half_cylinder_mesh(R, size=0.5, order=2, element="quad")


def test_rounded_edge_is_a_quarter_circle_with_curved_p2_nodes(cache):
    d = get_disk("bh-53", edge_radius=0.004)
    centre = np.array([[d.rs - 0.004], [d.t / 2 - 0.004]])
    straight = pm.disk_mesh(d, size=0.003, refine=2)
    m = straight.mesh
    assert "edge" in m.boundaries and "chamfer" not in m.boundaries
    x = _facet_xy(m, "edge").reshape(2, -1)
    assert np.allclose(np.linalg.norm(x - centre, axis=0), 0.004, rtol=0, atol=COORD_ROUND_OFF)
    # the arc runs from the rim face (r = rs) to the front face (z = t/2)
    assert x[0].max() == pytest.approx(d.rs, abs=COORD_ROUND_OFF)
    assert x[1].max() == pytest.approx(d.t / 2, abs=COORD_ROUND_OFF)
    # a quarter circle of radius 4 mm in chords of about 0.75 mm: short by h^2 / (24 R^2)
    assert _length(m, "edge") == pytest.approx(math.pi / 2 * 0.004, rel=5e-3)
    curved = pm.disk_mesh(d, size=0.003, refine=2, order=2)
    assert curved.info.cache_hit and isinstance(curved.mesh, skfem.MeshTri2)
    q = curved.mesh
    mid = q.doflocs[:, q.dofs.get_facet_dofs(q.boundaries["edge"]).flatten()]
    assert np.allclose(np.linalg.norm(mid - centre, axis=0), 0.004, rtol=0, atol=1e-15)
    # the rim face stays straight: its mid-edge nodes on r = rs
    rim = q.doflocs[:, q.dofs.get_facet_dofs(q.boundaries["rim"]).flatten()]
    assert np.allclose(rim[0], d.rs, rtol=0, atol=COORD_ROUND_OFF)


def test_fine_curved_rim_gets_a_facet_basis(cache):
    # rim elements of 0.04 mm at r = 0.16 m: below skfem's default inverse-map tolerance
    d = get_disk("bh-53", edge_radius=0.005)
    q = pm.disk_mesh(d, size=0.005, refine=7, order=2).mesh
    facets = np.concatenate([q.boundaries["rim"], q.boundaries["edge"]])
    fb = skfem.FacetBasis(q, skfem.ElementTriP2(), facets=facets, intorder=4)
    assert np.all(np.isfinite(np.asarray(fb.normals)))


@pytest.mark.parametrize("element", ["triangle", "quad"])
def test_rectangle_structured_with_origin(cache, element):
    res = pm.rectangle_mesh(1.0, 0.2, 0.05, origin=(0.5, -0.1), element=element)
    m = res.mesh
    assert isinstance(m, skfem.MeshTri if element == "triangle" else skfem.MeshQuad)
    assert m.t.shape[1] == 20 * 4 * (2 if element == "triangle" else 1)
    assert _area(m) == pytest.approx(0.2, rel=EXACT)
    assert np.allclose(_facet_xy(m, "left")[0], 0.5)
    assert np.allclose(_facet_xy(m, "right")[0], 1.5)
    assert np.allclose(_facet_xy(m, "bottom")[1], -0.1)
    assert np.allclose(_facet_xy(m, "top")[1], 0.1)
    assert res.info.min_angle_deg == pytest.approx(45.0 if element == "triangle" else 90.0)


def test_disk_quads(cache):
    res = pm.disk_mesh(get_disk("bh-53"), size=0.004, refine=1, element="quad")
    assert res.mesh.t.shape[0] == 4 and res.info.element == "quad"
    assert _area(res.mesh) == pytest.approx((0.1615 - 0.0585) * 0.015, rel=EXACT, abs=0)
    assert res.info.min_angle_deg > 20.0


def test_cache_hit_same_mesh_and_keys(cache):
    d = get_disk("bh-62")
    a = pm.disk_mesh(d, size=0.004, refine=1)
    b = pm.disk_mesh(d, size=0.004, refine=1)
    assert not a.info.cache_hit and b.info.cache_hit and a.info.key == b.info.key
    assert np.array_equal(a.mesh.p, b.mesh.p) and np.array_equal(a.mesh.t, b.mesh.t)
    for k in a.mesh.boundaries:
        assert np.array_equal(a.mesh.boundaries[k], b.mesh.boundaries[k])
    assert list(cache.glob("disk-*.npz")) == [cache / f"disk-{a.info.key}.npz"]
    c = pm.disk_mesh(d, size=0.004, refine=2)
    assert c.info.key != a.info.key and not c.info.cache_hit
    off = pm.disk_mesh(d, size=0.004, refine=1, use_cache=False)
    assert not off.info.cache_hit
    # a corrupt entry is rebuilt, not fatal
    (cache / f"disk-{a.info.key}.npz").write_bytes(b"not a zip")
    with pytest.warns(CacheWarning, match="damaged"):
        again = pm.disk_mesh(d, size=0.004, refine=1)
    assert not again.info.cache_hit and np.array_equal(again.mesh.t, a.mesh.t)


def test_cache_argument_overrides_env(cache, tmp_path):
    other = tmp_path / "other"
    pm.rectangle_mesh(1.0, 1.0, 0.5, cache_dir=other)
    assert len(list(other.glob("rectangle-*.npz"))) == 1
    assert not cache.exists()


def test_cache_hit_and_bad_input_never_import_gmsh(tmp_path):
    cache = tmp_path / "c"
    pm.disk_mesh(get_disk("bh-53"), size=0.004, refine=1, cache_dir=cache)
    code = textwrap.dedent(f"""
        import sys
        from pigfem.core.sealing_disk import get_disk
        from pigfem.core.errors import GeometryError
        from pigfem.mesh.geometry import disk_mesh, rectangle_mesh
        r = disk_mesh(get_disk("bh-53"), size=0.004, refine=1, cache_dir={str(cache)!r})
        assert r.info.cache_hit, r.info
        for bad in (dict(size=0.0), dict(size=1.0), dict(size=1e-7)):
            try:
                disk_mesh(get_disk("bh-53"), cache_dir={str(cache)!r}, **bad)
            except GeometryError:
                pass
            else:
                raise SystemExit("no GeometryError for " + repr(bad))
        print("gmsh" in sys.modules)
    """)
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=False, timeout=120
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "False"


def test_a_callers_gmsh_state_is_left_alone(cache):
    import gmsh

    gmsh.initialize([], readConfigFiles=False, interruptible=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("callers")
        pm.rectangle_mesh(1.0, 1.0, 0.5, use_cache=False)
        assert gmsh.isInitialized() and gmsh.model.getCurrent() == "callers"
    finally:
        gmsh.finalize()


def test_gmsh_prints_nothing(cache, capfd):
    pm.rectangle_mesh(1.0, 0.5, 0.1, structured=False)
    captured = capfd.readouterr()
    assert captured.out == "" and captured.err == ""


def test_bad_input(cache):
    d = get_disk("bh-53")
    with pytest.raises(GeometryError, match="size"):
        pm.disk_mesh(d, size=-1.0)
    with pytest.raises(GeometryError, match="larger than"):
        pm.disk_mesh(d, size=0.02)
    with pytest.raises(GeometryError, match="MAX_ELEMENTS"):
        pm.disk_mesh(d, size=1e-6)
    with pytest.raises(InputError, match="refine"):
        pm.disk_mesh(d, refine=-1)
    with pytest.raises(InputError, match="refine"):
        pm.disk_mesh(d, refine=1.5)
    with pytest.raises(InputError, match="element"):
        pm.disk_mesh(d, element="hex")
    with pytest.raises(GeometryError, match="chamfer_angle"):
        pm.disk_mesh(get_disk("bh-53", chamfer=0.001), chamfer_angle=math.pi / 2)
    # duck-typed disks get the mesh's own checks (SealingDisk already refuses these)
    fake = SimpleNamespace(rs=0.1, ri=0.06, t=0.01, rp=0.05, chamfer=0.0)
    with pytest.raises(GeometryError, match="ri < rp"):
        pm.disk_mesh(fake, size=0.002)
    with pytest.raises(GeometryError, match="chamfer"):
        pm.disk_mesh(SimpleNamespace(rs=0.1, ri=0.02, t=0.01, rp=0.05, chamfer=0.01), size=0.002)
    with pytest.raises(GeometryError, match="spacer"):
        pm.disk_mesh(
            SimpleNamespace(rs=0.1, ri=0.02, t=0.06, rp=0.07, chamfer=0.05), size=0.01, refine=0
        )
    with pytest.raises(GeometryError, match="contact_width"):
        pm.half_cylinder_mesh(1.0, contact_width=1.0)
    with pytest.raises(GeometryError, match="radius"):
        pm.half_cylinder_mesh(float("nan"))
    with pytest.raises(GeometryError, match="origin"):
        pm.rectangle_mesh(1.0, 1.0, origin=(math.inf, 0.0))
    assert not cache.exists()  # nothing was meshed
