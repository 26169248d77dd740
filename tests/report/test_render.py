"""Render tests: geometry of the revolved section (no GL needed) and real off-screen renders
(marker ``render``; skipped with the reason when this machine cannot render)."""

import numpy as np
import pytest

pv = pytest.importorskip("pyvista")

from pigfem.report import render  # noqa: E402

#: a 60-segment polygon underestimates the revolved volume by ~(2 pi / 60)^2 / 6 relative
TOL_POLYGON = 2e-3


def _rectangle_section(ri=0.05, ro=0.16, h=0.015, n=8):
    r, z = np.meshgrid(np.linspace(ri, ro, n), np.linspace(0, h, 3))
    p = np.vstack([r.ravel(), z.ravel()])
    from scipy.spatial import Delaunay

    return p, Delaunay(p.T).simplices.T


def test_revolved_sector_volume_is_pappus():
    p, t = _rectangle_section()
    surf = render.revolve_section(p, t, angle_deg=180.0, n_theta=60)
    exact = 0.5 * np.pi * (0.16**2 - 0.05**2) * 0.015
    assert surf.is_manifold
    assert abs(surf.volume) == pytest.approx(exact, rel=TOL_POLYGON)


@pytest.fixture(scope="module")
def can_render():
    ok, reason = render.can_render()
    if not ok:
        pytest.skip(reason)


def _nonblank(path, size):
    from matplotlib.image import imread

    img = imread(str(path))
    assert img.shape[1] == size[0] and img.shape[0] == size[1]
    assert float(img[..., :3].std()) > 0.02


@pytest.mark.render
def test_draw_disk_sector(tmp_path, can_render):
    p, t = _rectangle_section()
    u = np.zeros_like(p)
    u[1] = -0.3 * (p[0] - 0.05) ** 2 / 0.11
    vm = 1e6 * (1 + p[0])
    out = render.draw_disk_sector(p, u, t, vm, 0.155, tmp_path / "d.png", title="test")
    _nonblank(out, render.WINDOW)


@pytest.mark.render
def test_draw_profiles_and_beam(tmp_path, can_render):
    x = np.linspace(0.08, 0.16, 20)
    curves = {f"{k} %": np.vstack([x, -k * 0.01 * (x - 0.08)]) for k in (1, 3, 6)}
    _nonblank(render.draw_profiles(curves, tmp_path / "p.png", pipe_radius=0.155), render.WINDOW)
    box = np.array([[0, 5, 5, 0], [0, 0, 1, 1]], float)
    _nonblank(
        render.draw_beam(
            box, box + np.array([[0, 0, 0, 0], [0, -0.2, -0.2, 0]]), tmp_path / "b.png"
        ),
        render.WINDOW,
    )
