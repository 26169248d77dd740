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


def _modules_after(code):
    import subprocess
    import sys

    probe = (
        "\nimport sys\nheavy = ('gmsh', 'skfem', 'pyvista', 'vtk')\n"
        "print('MODULES=' + ','.join(m for m in heavy if m in sys.modules))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code + probe], capture_output=True, text=True, check=True
    )
    return out.stdout.strip().splitlines()[-1].removeprefix("MODULES=")


def test_scene_data_loads_only_what_it_needs(tmp_path):
    cache = str(tmp_path)
    # the BEM scene needs neither gmsh nor scikit-fem (nor PyVista for its data)
    assert (
        _modules_after(
            "from pigfem.report.scenes import scene_data; "
            f"scene_data('bem-beam', {cache!r}, nodes=60)"
        )
        == ""
    )
    # the disk scene solves the FEM once; from the cache it imports no solver at all
    first = _modules_after(
        f"from pigfem.report.scenes import scene_data; scene_data('disk', {cache!r})"
    )
    assert "skfem" in first
    assert (
        _modules_after(
            f"from pigfem.report.scenes import scene_data; scene_data('disk', {cache!r})"
        )
        == ""
    )


@pytest.mark.render
@pytest.mark.parametrize("name", ["disk", "oversize-shapes", "hertz", "bem-beam"])
def test_scene_renders_are_real_pictures(name, tmp_path, can_render):
    from pigfem.report.scenes import render_scene

    out = render_scene(name, tmp_path / f"{name}.png", cache_dir=tmp_path)
    _nonblank(out, render.WINDOW)
