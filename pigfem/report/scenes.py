"""Render scenes: what each picture shows, the data it needs, and a cache for that data.

A scene is a data function (runs only the model it needs and returns plain arrays) and a
draw function from :mod:`pigfem.report.render`. The data is cached as ``.npz`` keyed by the scene,
its parameters and the pigfem sources, so a second render of an unchanged scene solves
nothing and imports neither gmsh nor scikit-fem; only drawing imports PyVista.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from pigfem.core.errors import InputError
from pigfem.core.inputs import DEFAULT_MATERIAL
from pigfem.verify.discovery import source_digest

__all__ = ["SCENES", "Scene", "render_scene", "scene_data"]

#: default cache of scene data (beside the report cache)
CACHE = Path("reports") / ".cache" / "scenes"


@dataclass(frozen=True)
class Scene:
    """A named picture: ``data(**params) -> dict of arrays``, ``draw(data, out) -> Path``."""

    name: str
    title: str
    data: Callable[..., dict]
    draw: Callable[[dict, Path], Path]
    params: dict = field(default_factory=dict)


# ---------------------------------------------------------------- data functions
def _disk_data(disk="bh-53", oversize_pct=6.0, material=DEFAULT_MATERIAL, mu=0.3):
    from pigfem.core.inputs import material_from
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.disk.tip import DiskModel, TipLoad

    d = get_disk(disk)
    model = DiskModel(d, material_from(material), TipLoad(mu))
    sw = model.sweep([float(oversize_pct)], keep_states=True)
    x = sw.states[-1]
    mesh = model.problem.mesh
    return {
        "points": mesh.p,
        "triangles": mesh.t,
        "displacement": model.vertex_displacement(x),
        "von_mises": model.von_mises(x),
        "pipe_radius": np.array(sw.points[-1].pipe_radius),
        "fcirc": np.array(sw.points[-1].fcirc),
        # what the title states: the disk, its oversize, material and friction
        "label": np.array(f"{disk}, {oversize_pct:g} % oversize, {material}, mu {mu:g}"),
    }


def _shapes_data(
    disk="bh-53", oversizes=(1.0, 2.0, 3.0, 4.0, 5.0, 6.0), material=DEFAULT_MATERIAL, mu=0.3
):
    from pigfem.core.inputs import material_from
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.disk.tip import DiskModel, TipLoad

    d = get_disk(disk)
    model = DiskModel(d, material_from(material), TipLoad(mu))
    sw = model.sweep(list(oversizes), keep_states=True)
    out = {
        "oversizes": np.array([p.oversize_pct for p in sw.points]),
        "label": np.array(f"{disk}, {material}, mu {mu:g}"),
        # the unloaded disk, for reference
        "mid_0.0": model.midsurface(np.zeros_like(sw.states[0])),
    }
    for pt, x in zip(sw.points, sw.states, strict=True):
        out[f"mid_{pt.oversize_pct:.1f}"] = model.midsurface(x)
    return out


def _hertz_data(indentation=0.05, material="linear", size=0.1):
    from pigfem.fem.fields import cauchy_stress, vertex_displacement, vertex_field
    from pigfem.fem.hertz import HertzFEM

    model = HertzFEM(material, size=size, max_indentation=indentation)
    pt = model.run([float(indentation)])[-1]
    x = model.solution.x
    mesh = model.mesh
    nv = int(np.max(mesh.t)) + 1
    sig_yy = vertex_field(model.problem, cauchy_stress(model.problem, x)[1, 1])
    return {
        "points": mesh.p[:, :nv],
        "triangles": mesh.t[:3],
        "displacement": vertex_displacement(model.problem, x)[:, :nv],
        "pressure": -sig_yy[:nv],
        "half_width": np.array(pt.half_width),
        "half_width_hertz": np.array(pt.half_width_hertz),
        "peak_pressure": np.array(pt.peak_pressure),
    }


def _beam_data(nodes=200, scale=0.08):
    from pigfem.bem.beam import TABLE_6_1, solve_cantilever

    res = solve_cantilever(int(nodes), "exact", TABLE_6_1)
    sol = res.solution
    ref = sol.mesh.nodes.T
    u = sol.u.T
    mag = float(np.max(np.linalg.norm(u, axis=0)))
    factor = scale * TABLE_6_1.L / mag
    return {
        "ref": ref,
        "deformed": ref + factor * u,
        "factor": np.array(factor),
        "tip_deflection": np.array(res.tip_deflection),
    }


def _mode_data(disk="bh-53", material=DEFAULT_MATERIAL, mu=0.3, max_oversize_pct=1.0):
    """The critical mode of the free-rim tip-loaded disk (harmonic stability scan)."""
    from pigfem.core.inputs import material_from
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.buckling import disk_buckling
    from pigfem.fem.disk.tip import DiskModel, TipLoad

    d = get_disk(disk)
    model = DiskModel(d, material_from(material), TipLoad(mu))
    res = disk_buckling(model, max_oversize_pct, step_pct=max_oversize_pct / 4)
    if res.buckling_oversize_pct is None or res.mode is None:
        raise InputError(
            f"{disk} does not buckle up to {max_oversize_pct:g} % oversize: no mode to render"
        )
    sw = model.sweep([res.buckling_oversize_pct], keep_states=True)
    nd, nv = model.problem.ndofs, model.problem.mesh.p.shape[1]
    mode = np.asarray(res.mode, float)
    rz = model.vertex_displacement(mode[:nd])
    # skfem numbers the vertex DOFs of a P2 field first: U_t at the vertices
    ut = mode[nd : nd + nv]
    # the largest mode displacement shown as half the disk's thickness: visible waves
    scale = 0.5 * d.t / max(float(np.max(np.abs(np.concatenate([rz.ravel(), ut])))), 1e-300)
    return {
        "points": model.problem.mesh.p,
        "triangles": model.problem.mesh.t,
        "state": model.vertex_displacement(sw.states[-1]),
        "mode_rz": scale * rz,
        "mode_t": scale * ut,
        "n": np.array(res.n),
        "oversize_pct": np.array(res.buckling_oversize_pct),
        "label": np.array(f"{disk}, {material}, mu {mu:g}"),
    }


# ---------------------------------------------------------------- draw functions
def _draw_disk(data, out):
    from pigfem.report.render import draw_disk_sector

    return draw_disk_sector(
        data["points"],
        data["displacement"],
        data["triangles"],
        data["von_mises"],
        float(data["pipe_radius"]),
        out,
        title=f"Sealing disk {data['label'] if 'label' in data else 'bh-53'} in the pipe: "
        f"Fcirc = {float(data['fcirc']):.0f} N/rad",
    )


def _draw_mode(data, out):
    from pigfem.report.render_studies import draw_mode

    n = int(data["n"])
    return draw_mode(
        data["points"],
        data["state"],
        data["mode_rz"],
        data["mode_t"],
        data["triangles"],
        n,
        out,
        title=f"Buckling mode of {data['label']} (free rim, rim load): n = {n} waves at "
        f"{float(data['oversize_pct']):.3g} % oversize (amplitude scaled)",
    )


def _draw_shapes(data, out):
    from pigfem.report.render import draw_profiles

    curves = {
        ("unloaded" if k == "mid_0.0" else f"{k[4:]} %"): v
        for k, v in data.items()
        if k.startswith("mid_")
    }
    what = f" of {data['label']}" if "label" in data else ""
    return draw_profiles(curves, out, title=f"Deformed mid-surfaces{what} by oversize (FEM)")


def _draw_hertz(data, out):
    from pigfem.report.render import draw_surface_field

    a = float(data["half_width"])
    return draw_surface_field(
        data["points"],
        data["triangles"],
        data["pressure"] / 1e6,
        out,
        label="-sigma_yy [MPa]",
        displacement=data["displacement"],
        title=(
            f"Hertz cylinder R = 2 m on a flat (quarter model): a = {a:.3f} m "
            f"(Hertz {float(data['half_width_hertz']):.3f} m), "
            f"p0 = {float(data['peak_pressure']) / 1e6:.2f} MPa"
        ),
    )


def _draw_beam(data, out):
    from pigfem.report.render import draw_beam

    factor = float(data["factor"])
    return draw_beam(
        data["ref"],
        data["deformed"],
        out,
        factor=factor,
        title=f"BEM cantilever (Table 6.1), displacement x {factor:.3g}",
    )


#: the render scenes by name (what ``pigfem render`` draws)
SCENES: dict[str, Scene] = {
    s.name: s
    for s in (
        Scene("disk", "deformed disk revolved, von Mises stress", _disk_data, _draw_disk),
        Scene(
            "oversize-shapes",
            "mid-surfaces at 1-6 % oversize (cf. Fig. 3.11)",
            _shapes_data,
            _draw_shapes,
        ),
        Scene(
            "hertz", "Hertz contact zone with the contact-normal stress", _hertz_data, _draw_hertz
        ),
        Scene("bem-beam", "BEM cantilever deformed boundary", _beam_data, _draw_beam),
        Scene(
            "buckling-mode",
            "critical buckling mode of the free-rim disk, revolved with its n waves",
            _mode_data,
            _draw_mode,
        ),
    )
}


def _key(scene: Scene, params: dict) -> str:
    h = hashlib.sha256(scene.name.encode())
    h.update(json.dumps(params, sort_keys=True, default=str).encode())
    h.update(source_digest().encode())
    return h.hexdigest()[:16]


def scene_data(name: str, cache_dir: Path | None = CACHE, **params) -> dict:
    """The data of a scene, from the cache when the scene and pigfem are unchanged."""
    if name not in SCENES:
        raise InputError(f"unknown scene {name!r} (known: {', '.join(SCENES)})")
    scene = SCENES[name]
    params = {**scene.params, **params}
    path = None
    if cache_dir is not None:
        path = Path(cache_dir) / f"{name}-{_key(scene, params)}.npz"
        if path.exists():
            cached = _read_scene(path)
            if cached is not None:
                return cached
    data = {k: np.asarray(v) for k, v in scene.data(**params).items()}
    if path is not None:
        _write_scene(path, data)
    return data


def _digest(data: dict) -> str:
    """SHA-256 of the names, dtypes, shapes and bytes of a scene's arrays."""
    h = hashlib.sha256()
    for k in sorted(data):
        a = np.ascontiguousarray(data[k])
        h.update(f"{k}|{a.dtype.str}|{a.shape}|".encode())
        h.update(a.tobytes())
    return h.hexdigest()


def _read_scene(path: Path) -> dict | None:
    """Cached scene data, or None (one warning line) when the file is damaged: truncated,
    empty, bit-flipped (zip CRC) or not matching its stored digest."""
    import warnings

    from pigfem.core.errors import CacheWarning

    try:
        with np.load(path, allow_pickle=False) as z:
            data = {k: z[k] for k in z.files}
        stored = str(data.pop("__sha256__"))
        if stored != _digest(data):
            raise ValueError("its digest does not match its content")
    except Exception as exc:  # zipfile, zlib, EOF, OS and format errors alike
        warnings.warn(
            f"scene cache {path.name} is damaged ({type(exc).__name__}: "
            f"{' '.join(str(exc).split())[:120]}); it is rebuilt",
            CacheWarning,
            stacklevel=3,
        )
        return None
    return data


def _write_scene(path: Path, data: dict) -> None:
    """Write scene data with its digest atomically (temporary file in the same folder,
    then ``os.replace``); an unwritable cache is skipped with one warning line."""
    import os
    import tempfile
    import warnings

    from pigfem.core.errors import CacheWarning

    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=".tmp")
        try:
            with os.fdopen(fd, "wb") as fh:
                np.savez(fh, __sha256__=np.array(_digest(data)), **data)
            os.replace(tmp, path)
        finally:
            Path(tmp).unlink(missing_ok=True)
    except OSError as exc:
        warnings.warn(f"scene cache {path.parent} not written: {exc}", CacheWarning, stacklevel=3)


def render_scene(name: str, out, cache_dir: Path | None = CACHE, **params) -> Path:
    """Render a scene to a PNG file (PyVista off-screen)."""
    data = scene_data(name, cache_dir, **params)
    return SCENES[name].draw(data, Path(out))


# ---------------------------------------------------------------- lubricated disk
def _fe_ehl_pressure_data(
    disk="bh-53",
    oversize_pct=3.0,
    material=DEFAULT_MATERIAL,
    speed=10.0,
    chamfer=0.0,
    edge_radius=0.005,
    refine=4,
):
    """The lubricated FE disk at one pig speed [m/s]: the dry pipe contact on the default
    mesh, mesh sequencing to the rim refinement ``refine`` (4: rim elements of t/48, where
    the 5 mm rounded rim's mu is within 5 % of its mesh limit), one continuation to
    ``speed``; the deformed section and the film along the wall."""
    from pigfem.core.inputs import material_from
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.lubricated.disk import refined_disk

    geometry = get_disk(disk, chamfer=chamfer, edge_radius=edge_radius)
    model, _ = refined_disk(geometry, material_from(material), oversize_pct, refine)
    r = model.run([float(speed)])[-1]
    x = model.state()
    c = model.contact
    o = c.order
    film = c.X[:, o] + x[c.dofs][:, o]
    from pigfem.mesh.data import straight_mesh

    # the vertices and triangles (a curved MeshTri2 lists its mid-edge nodes in p too)
    mesh = straight_mesh(model.problem.mesh)
    verts = mesh.p
    # the film pressure at the mesh vertices on the film path (P2 edge nodes left out)
    pv = np.zeros(verts.shape[1])
    ref = c.X[:, o]
    for j in range(ref.shape[1]):
        d = np.hypot(verts[0] - ref[0, j], verts[1] - ref[1, j])
        k = int(np.argmin(d))
        if d[k] <= 1e-9 * model.disk.rs:
            pv[k] = r.p[j]
    rim = f"rounded {edge_radius * 1e3:g} mm" if edge_radius else f"chamfer {chamfer * 1e3:g} mm"
    return {
        "points": verts,
        "triangles": mesh.t,
        "displacement": model.vertex_displacement(x),
        "vertex_pressure": pv,
        "film_points": film,
        "film_pressure": r.p,
        "film_h": r.h,
        "pipe_radius": np.array(model.pipe_radius),
        "mu": np.array(r.mu),
        "fwall": np.array(r.fwall),
        "fluid_share": np.array(r.fluid_share),
        "h_min": np.array(r.h_min),
        "label": np.array(
            f"{disk}, {oversize_pct:g} % oversize, {rim}, {material}, U = {speed:g} m/s"
        ),
    }


def _draw_fe_ehl_pressure(data, out):
    from pigfem.report.render_studies import draw_film_pressure

    return draw_film_pressure(
        data["points"],
        data["displacement"],
        data["triangles"],
        data["vertex_pressure"],
        data["film_points"],
        data["film_pressure"],
        float(data["pipe_radius"]),
        out,
        title=f"Lubricated disk {data['label']}: film + asperity pressure; "
        f"mu = {float(data['mu']):.3f}, Fwall = {float(data['fwall']):.0f} N/m, film carries "
        f"{100 * float(data['fluid_share']):.1f} %, h_min = {float(data['h_min']) * 1e6:.2f} um",
    )


SCENES["fe-ehl-pressure"] = Scene(
    "fe-ehl-pressure",
    "lubricated FE disk in the pipe coloured by the film pressure (one pig speed)",
    _fe_ehl_pressure_data,
    _draw_fe_ehl_pressure,
)
