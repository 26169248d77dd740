"""Headless PyVista renders of the models beyond the thesis: the buckling mode of a disk and
the lubricant film on the FE disk in the pipe.

They use the off-screen set-up and the helpers of :mod:`pigfem.report.render` and, like
its functions, take plain arrays (meridian-plane points with coordinate 0 = r and 1 = z,
triangles, nodal values).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from pigfem.core.axisym import R, Z
from pigfem.report.render import (
    CAMERA_ZOOM,
    TITLE_FONT,
    TITLE_WIDTH,
    WINDOW,
    _oblique_view,
    _plotter,
    _save,
    _scalar_bar,
    _title,
    configure_offscreen,
    revolve_section,
)

__all__ = ["draw_film_pressure", "draw_mode"]


def draw_mode(points, state, mode_rz, mode_t, triangles, n: int, out, title: str = "") -> Path:
    """A buckling mode of the disk: the revolved critical state with ``n`` waves added.

    Parameters
    ----------
    points : array_like, shape (2, m)
        Reference nodes [m] (r, z).
    state : array_like, shape (2, m)
        Displacement of the critical axisymmetric state [m].
    mode_rz : array_like, shape (2, m)
        Mode amplitudes ``U_r``, ``U_z`` at the nodes, already scaled for display [m].
    mode_t : array_like, shape (m,)
        Mode amplitude ``U_t`` at the nodes [m].
    triangles : array_like, shape (3, k)
        Triangles of the section.
    n : int
        Wave number: ``u_r = U_r cos(n theta)``, ``u_theta = U_t sin(n theta)``,
        ``u_z = U_z cos(n theta)``.
    out : path
        PNG file to write.
    """
    x = np.asarray(points, float) + np.asarray(state, float)
    mrz, mt = np.asarray(mode_rz, float), np.asarray(mode_t, float)
    n_theta = max(120, 12 * int(n))
    surf = revolve_section(x, triangles, None, 360.0, n_theta)
    theta = np.radians(np.linspace(0.0, 360.0, n_theta + 1))[:, None]
    c, sn = np.cos(int(n) * theta), np.sin(int(n) * theta)
    r = x[R][None] + mrz[R][None] * c
    ut = mt[None] * sn
    xyz = np.stack(
        [
            r * np.cos(theta) - ut * np.sin(theta),
            r * np.sin(theta) + ut * np.cos(theta),
            x[Z][None] + mrz[Z][None] * c,
        ],
        axis=-1,
    ).reshape(-1, 3)
    surf.points = xyz
    # the colour is the axial wave (up and down around the circumference): a sealing disk
    # buckles out of its plane
    surf.point_data["u_z"] = (mrz[Z][None] * c).ravel()
    lim = float(np.max(np.abs(mrz[Z]))) or 1.0
    pl = _plotter()
    pl.add_mesh(
        surf,
        scalars="u_z",
        cmap="coolwarm",
        clim=(-lim, lim),
        show_edges=False,
        scalar_bar_args=_scalar_bar("mode u_z [m]"),
    )
    _title(pl, title)
    _oblique_view(pl, azimuth=30.0, elevation=20.0, zoom=1.3)
    return _save(pl, out)


def draw_film_pressure(
    points_ref,
    displacement,
    triangles,
    vertex_pressure,
    film_points,
    film_pressure,
    pipe_radius,
    out,
    title: str = "",
    zoom_half: float | None = None,
) -> Path:
    """The lubricated disk in the pipe coloured by the film (fluid plus asperity) pressure:
    the deformed disk revolved into a sector (left) and the meridian section at the rim with
    its mesh, the film path and the pressure diagram beyond the wall (right).

    Parameters
    ----------
    points_ref : array_like, shape (2, n)
        Reference nodes [m] (r, z).
    displacement : array_like, shape (2, n)
        Nodal displacement [m].
    triangles : array_like, shape (3, m)
        Triangles of the section.
    vertex_pressure : array_like, shape (n,)
        Film pressure at the vertices on the film path, 0 elsewhere [Pa]; shown in MPa.
    film_points : array_like, shape (2, k)
        Deformed positions of the film nodes in their order along the wall [m].
    film_pressure : array_like, shape (k,)
        Film pressure at those nodes [Pa].
    pipe_radius : float
        Pipe inner radius [m] (the wall).
    out : path
        PNG file to write.
    zoom_half : float, optional
        Half height of the zoomed section view [m] (default twice the width of the loaded
        film, at least 2 mm).
    """
    import textwrap

    import pyvista as pv

    x = np.asarray(points_ref, float) + np.asarray(displacement, float)
    pv_mpa = np.maximum(np.asarray(vertex_pressure, float), 0.0) / 1e6
    fp = np.asarray(film_points, float)
    fpress = np.maximum(np.asarray(film_pressure, float), 0.0) / 1e6
    top = float(fpress.max()) or 1.0
    # below a thousandth of the peak the surface counts as unloaded (shown gray)
    clim = (1e-3 * top, top)
    bar = _scalar_bar("film pressure [MPa]")
    configure_offscreen()
    pl = pv.Plotter(
        off_screen=True, window_size=WINDOW, shape=(1, 2), border=True, border_color="gray"
    )
    pl.set_background("white")

    # left: the revolved deformed disk seen from outside the pipe, the rim face towards
    # the camera (the pipe left out: it would hide the film band)
    pl.subplot(0, 0)
    sector = revolve_section(x, triangles, pv_mpa, 180.0, n_theta=120)
    # the unloaded surface gray: only the film band is coloured
    pl.add_mesh(
        sector,
        scalars="value",
        cmap="plasma",
        clim=clim,
        below_color="lightgray",
        show_scalar_bar=False,
    )
    zc_rim = float(np.mean(fp[Z]))
    pl.camera.focal_point = (0.0, 0.55 * pipe_radius, zc_rim)
    pl.camera.position = (0.0, 4.5 * pipe_radius, zc_rim + 1.0 * pipe_radius)
    pl.camera.up = (0.0, 0.0, 1.0)
    pl.camera.zoom(CAMERA_ZOOM)

    # right: the meridian section at the rim, the film path and the pressure diagram
    pl.subplot(0, 1)
    t = np.asarray(triangles, int)
    faces = np.hstack([np.full((t.shape[1], 1), 3), t.T]).ravel()
    section = pv.PolyData(np.column_stack([x[R], x[Z], np.zeros(x.shape[1])]), faces)
    pl.add_mesh(section, color="lightgray", show_edges=True, edge_color="gray")
    path = pv.lines_from_points(np.column_stack([fp[R], fp[Z], np.full(fp.shape[1], 1e-6)]))
    path.point_data["film pressure [MPa]"] = fpress
    pl.add_mesh(
        path,
        scalars="film pressure [MPa]",
        cmap="plasma",
        clim=clim,
        line_width=8,
        scalar_bar_args=bar,
    )
    loaded = fpress > 1e-3 * top
    zl = fp[Z][loaded] if loaded.any() else fp[Z]
    zc = 0.5 * float(zl.min() + zl.max())
    half = zoom_half or max(2.0 * float(zl.max() - zl.min()), 2e-3)
    # the diagram beyond the wall: the pressure as a distance outward, the peak at 0.3 of
    # the view's half height (clear of the colour bar)
    k = 0.3 * half / top
    diagram = np.column_stack([pipe_radius + k * fpress, fp[Z], np.full(fp.shape[1], 2e-6)])
    near = np.abs(fp[Z] - zc) <= 2.0 * half
    if near.sum() >= 2:
        d = pv.lines_from_points(diagram[near])
        d.point_data["film pressure [MPa]"] = fpress[near]
        pl.add_mesh(
            d,
            scalars="film pressure [MPa]",
            cmap="plasma",
            clim=clim,
            line_width=4,
            show_scalar_bar=False,
        )
    wall = np.array([[pipe_radius, zc - 2 * half, 3e-6], [pipe_radius, zc + 2 * half, 3e-6]])
    pl.add_mesh(pv.lines_from_points(wall), color="black", line_width=3)
    pl.add_text(
        f"rim section; wall (black),\npressure diagram beyond it\n(peak {top:.3g} MPa)",
        position="lower_right",
        font_size=9,
        color="black",
    )
    pl.view_xy()
    pl.enable_parallel_projection()
    pl.camera.focal_point = (pipe_radius + 0.05 * half, zc, 0.0)
    pos = pl.camera.position
    pl.camera.position = (pipe_radius + 0.05 * half, zc, pos[2])
    pl.camera.parallel_scale = half
    pl.subplot(0, 0)
    # half the window wide: wrapped at half the width of a full-window title
    if title:
        text = "\n".join(textwrap.wrap(title, TITLE_WIDTH // 2))
        pl.add_text(text, position="upper_edge", font_size=TITLE_FONT, color="black")
    return _save(pl, out)
