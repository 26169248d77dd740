"""Headless PyVista renders of pigfem's scenes (imported lazily; PyVista only when drawing).

Off-screen rendering on a machine without a display needs EGL (Debian's ``libegl1``) or
OSMesa; :func:`configure_offscreen` selects EGL before VTK creates a window. Without either,
VTK's ``screenshot()`` crashes the process instead of raising, so :func:`can_render` probes
in a subprocess first.

The drawing functions take plain arrays (meridian-plane points with coordinate 0 = r and
1 = z, triangles, nodal values), so each scene computes only what it draws. The pictures of
the models beyond the thesis (buckling mode, lubricant film) are drawn by
:mod:`pigfem.report.render_studies` with the same helpers.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np

from pigfem.core.axisym import R, Z
from pigfem.core.errors import InputError

__all__ = [
    "can_render",
    "configure_offscreen",
    "draw_beam",
    "draw_disk_sector",
    "draw_profiles",
    "draw_surface_field",
    "revolve_section",
]

#: default picture size [px]
WINDOW = (1200, 900)
#: a title longer than this many characters is wrapped onto a second line, so that it
#: fits the window at the title font size below
TITLE_WIDTH = 80
TITLE_FONT = 11
#: zoom of the revolved view of :func:`draw_film_pressure` (the sector fills its viewport)
CAMERA_ZOOM = 0.8


def _scalar_bar(title: str) -> dict:
    """A vertical colour bar at the right edge: its title above it, five labels beside it,
    so that neither the title nor the labels overlap (a horizontal bar crowds them)."""
    return {
        "title": title,
        "color": "black",
        "vertical": True,
        "position_x": 0.87,
        "position_y": 0.12,
        "width": 0.05,
        "height": 0.7,
        "n_labels": 5,
        "fmt": "%.3g",
        "title_font_size": 14,
        "label_font_size": 13,
    }


def _title(pl, title: str) -> None:
    """The title at the top edge, wrapped to :data:`TITLE_WIDTH` characters a line."""
    import textwrap

    if title:
        text = "\n".join(textwrap.wrap(title, TITLE_WIDTH))
        pl.add_text(text, position="upper_edge", font_size=TITLE_FONT, color="black")


def configure_offscreen() -> None:
    """Select VTK's EGL window and PyVista's off-screen mode (idempotent)."""
    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    import pyvista

    pyvista.OFF_SCREEN = True


_PROBE = """
import os
os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
import pyvista as pv
pv.OFF_SCREEN = True
p = pv.Plotter(off_screen=True, window_size=(64, 48))
p.add_mesh(pv.Sphere())
img = p.screenshot(return_img=True)
print(float(img.std()))
"""


def can_render(timeout: float = 60.0) -> tuple[bool, str]:
    """Whether off-screen rendering works here, probed in a subprocess (a crash is a no).

    Returns
    -------
    ok, reason : bool, str
    """
    try:
        out = subprocess.run(
            [sys.executable, "-c", _PROBE], capture_output=True, text=True, timeout=timeout
        )
    except subprocess.TimeoutExpired:
        return False, "render probe timed out"
    if out.returncode != 0:
        tail = (out.stderr or "").strip().splitlines()[-1:] or [f"exit {out.returncode}"]
        return False, f"render probe failed: {tail[0]}"
    try:
        ok = float(out.stdout.strip().splitlines()[-1]) > 0
    except (ValueError, IndexError):
        return False, "render probe printed nothing"
    return ok, "ok" if ok else "render probe gave a blank image"


def revolve_section(points, triangles, values=None, angle_deg: float = 180.0, n_theta: int = 60):
    """Revolve a triangulated meridian section about the z axis into a closed sector surface.

    Parameters
    ----------
    points : array_like, shape (2, n)
        Section nodes [m], coordinate 0 = r, 1 = z (may be deformed).
    triangles : array_like, shape (3, m)
        Node indices of the section's triangles.
    values : array_like, shape (n,), optional
        Nodal scalar carried onto the surface.
    angle_deg : float
        Sector angle [deg]; 180 shows half the disk with its cross-section on the cut.
    n_theta : int
        Circumferential subdivisions.

    Returns
    -------
    pyvista.PolyData
        The two cut faces (the section itself) and the swept boundary edges.
    """
    import pyvista as pv

    p = np.asarray(points, dtype=float)
    t = np.asarray(triangles, dtype=int)
    if p.ndim != 2 or p.shape[0] != 2 or t.shape[0] != 3:
        raise InputError("points must be (2, n) and triangles (3, m)")
    n = p.shape[1]
    # counter-clockwise triangles in (r, z), so the cut faces and the swept band orient alike
    area2 = (p[R, t[1]] - p[R, t[0]]) * (p[Z, t[2]] - p[Z, t[0]]) - (p[R, t[2]] - p[R, t[0]]) * (
        p[Z, t[1]] - p[Z, t[0]]
    )
    t = np.where(area2 < 0, t[[0, 2, 1]], t)
    # directed boundary edges: those of one triangle only, in that triangle's direction
    directed = np.concatenate([t[[0, 1]], t[[1, 2]], t[[2, 0]]], axis=1)
    _, inverse, counts = np.unique(
        np.sort(directed, axis=0), axis=1, return_inverse=True, return_counts=True
    )
    bnd = directed[:, counts[inverse.ravel()] == 1]
    theta = np.radians(np.linspace(0.0, angle_deg, n_theta + 1))
    # node k at ring j has index j * n + k
    xyz = np.stack(
        [
            np.outer(np.cos(theta), p[R]),
            np.outer(np.sin(theta), p[R]),
            np.broadcast_to(p[Z], (theta.size, n)),
        ],
        axis=-1,
    ).reshape(-1, 3)
    j = np.arange(n_theta)[:, None]
    a, b = bnd[0][None, :], bnd[1][None, :]
    quads = np.stack([j * n + a, (j + 1) * n + a, (j + 1) * n + b, j * n + b], axis=-1)
    quads = quads.reshape(-1, 4)
    last = n_theta * n
    # the cut at theta = 0 faces -theta (keeps the ccw order), the far cut is reversed
    tri0, tri1 = t.T, t[[0, 2, 1]].T + last
    faces = np.concatenate(
        [
            np.hstack([np.full((quads.shape[0], 1), 4), quads]).ravel(),
            np.hstack([np.full((tri0.shape[0], 1), 3), tri0]).ravel(),
            np.hstack([np.full((tri1.shape[0], 1), 3), tri1]).ravel(),
        ]
    )
    surf = pv.PolyData(xyz, faces)
    if values is not None:
        v = np.asarray(values, dtype=float)
        surf.point_data["value"] = np.tile(v, theta.size)
    return surf


def _plotter(window=WINDOW):
    configure_offscreen()
    import pyvista as pv

    pl = pv.Plotter(off_screen=True, window_size=window)
    pl.set_background("white")
    return pl


def _oblique_view(pl, azimuth: float, elevation: float, zoom: float) -> None:
    """Look at the revolved body from the side (x-z plane), turned by ``azimuth`` and
    raised by ``elevation`` [degrees], fitted and zoomed by ``zoom``."""
    pl.camera_position = "xz"
    pl.camera.azimuth = azimuth
    pl.camera.elevation = elevation
    pl.reset_camera()
    pl.camera.zoom(zoom)


def _save(pl, out) -> Path:
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    pl.screenshot(str(out))
    pl.close()
    return out


def draw_disk_sector(
    points_ref,
    displacement,
    triangles,
    von_mises,
    pipe_radius,
    out,
    title: str = "",
    angle_deg: float = 180.0,
) -> Path:
    """The deformed disk revolved into a sector, colored by von Mises stress, with the
    undeformed outline and the pipe wall.

    Parameters
    ----------
    points_ref : array_like, shape (2, n)
        Reference nodes [m] (r, z).
    displacement : array_like, shape (2, n)
        Nodal displacement [m].
    triangles : array_like, shape (3, m)
        Triangles.
    von_mises : array_like, shape (n,)
        Nodal von Mises stress [Pa]; shown in MPa.
    pipe_radius : float
        Pipe inner radius [m].
    out : path
        PNG file to write.
    """
    import pyvista as pv

    x = np.asarray(points_ref, float)
    u = np.asarray(displacement, float)
    # nodal averaging can undershoot zero; von Mises stress is never negative
    vm = np.maximum(np.asarray(von_mises, float), 0.0) / 1e6
    sector = revolve_section(x + u, triangles, vm, angle_deg)
    ref = revolve_section(x, triangles, None, angle_deg).extract_feature_edges(
        boundary_edges=True, feature_edges=True, manifold_edges=False, feature_angle=30
    )
    pl = _plotter()
    pl.add_mesh(
        sector,
        scalars="value",
        cmap="viridis",
        show_edges=False,
        scalar_bar_args=_scalar_bar("von Mises [MPa]"),
    )
    pl.add_mesh(ref, color="gray", line_width=1, opacity=0.5)
    zmin, zmax = float(np.min(x[Z] + u[Z])), float(np.max(x[Z]))
    length = max(zmax - zmin, 1e-3) * 4
    pipe = pv.Cylinder(
        center=(0, 0, 0.5 * (zmin + zmax)),
        direction=(0, 0, 1),
        radius=pipe_radius,
        height=length,
        resolution=120,
        capping=False,
    )
    pipe = pipe.clip(normal=(0, -1, 0), origin=(0, 0, 0))
    pl.add_mesh(pipe, color="lightsteelblue", opacity=0.25)
    _title(pl, title)
    _oblique_view(pl, azimuth=20.0, elevation=25.0, zoom=1.5)
    return _save(pl, out)


def draw_profiles(curves, out, title: str = "", pipe_radius=None) -> Path:
    """Meridian curves (r, z) overlaid in one view, e.g. deformed mid-surfaces at several
    oversizes; ``curves`` maps a label to an array of shape (2, k) [m]."""
    import pyvista as pv

    pl = _plotter()
    colors = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2"]
    for i, (label, c) in enumerate(curves.items()):
        c = np.asarray(c, float)
        pts = np.column_stack([c[R], np.zeros(c.shape[1]), c[Z]])
        pl.add_mesh(
            pv.lines_from_points(pts),
            color=colors[i % len(colors)],
            line_width=4,
            label=str(label),
        )
    if pipe_radius is not None:
        allz = np.concatenate([np.asarray(c)[Z] for c in curves.values()])
        line = np.array([[pipe_radius, 0, allz.min()], [pipe_radius, 0, allz.max()]])
        pl.add_mesh(pv.lines_from_points(line), color="black", line_width=2, label="pipe")
    # the curves run from the clamp (upper left) down to the rim: the lower left is free
    pl.add_legend(bcolor="white", face=None, loc="lower left", size=(0.18, 0.25))
    _title(pl, title)
    pl.view_xz()
    # fit the camera to the curves (a flat drawing otherwise fills a third of the window)
    pl.camera.tight(padding=0.12, adjust_render_window=False, view="xz")
    return _save(pl, out)


def draw_surface_field(
    points,
    triangles,
    values,
    out,
    label: str,
    title: str = "",
    displacement=None,
    scale: float = 1.0,
) -> Path:
    """A plane field (e.g. contact pressure or stress near a Hertz contact) on a triangulated
    section, optionally on the deformed shape (``displacement`` times ``scale``)."""
    import pyvista as pv

    p = np.asarray(points, float)
    if displacement is not None:
        p = p + scale * np.asarray(displacement, float)
    t = np.asarray(triangles, int)
    xyz = np.column_stack([p[0], p[1], np.zeros(p.shape[1])])
    faces = np.hstack([np.full((t.shape[1], 1), 3), t.T]).ravel()
    surf = pv.PolyData(xyz, faces)
    surf.point_data[label] = np.asarray(values, float)
    pl = _plotter()
    pl.add_mesh(
        surf,
        scalars=label,
        cmap="plasma",
        show_edges=False,
        scalar_bar_args=_scalar_bar(label),
    )
    _title(pl, title)
    pl.view_xy()
    return _save(pl, out)


def draw_beam(boundary_ref, boundary_def, out, title: str = "", factor: float = 1.0) -> Path:
    """A BEM body's boundary, undeformed (gray) and deformed (colored by displacement
    magnitude); both arrays of shape (2, n) [m], closed polygons in order; the deformed
    one drawn with its displacement magnified by ``factor`` (the colors show the true
    magnitude in micrometres)."""
    import pyvista as pv

    ref = np.asarray(boundary_ref, float)
    dfm = np.asarray(boundary_def, float)
    pl = _plotter()
    for pts, kw in (
        (ref, {"color": "gray", "line_width": 3}),
        (dfm, {"line_width": 6, "cmap": "viridis"}),
    ):
        xyz = np.column_stack([pts[0], pts[1], np.zeros(pts.shape[1])])
        xyz = np.vstack([xyz, xyz[:1]])
        line = pv.lines_from_points(xyz)
        if "cmap" in kw:
            mag = 1e6 * np.linalg.norm(dfm - ref, axis=0) / factor
            line.point_data["displacement [um]"] = np.append(mag, mag[:1])
            pl.add_mesh(
                line,
                scalars="displacement [um]",
                scalar_bar_args=_scalar_bar("displacement [um]"),
                **kw,
            )
        else:
            pl.add_mesh(line, **kw)
    _title(pl, title)
    pl.view_xy()
    return _save(pl, out)
