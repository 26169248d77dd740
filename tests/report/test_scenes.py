"""Report scenes (pigfem.report.scenes): what their data needs, and real renders (marker
``render``; skipped with the reason when this machine cannot render)."""

import pytest

pv = pytest.importorskip("pyvista")

from pigfem.report import render  # noqa: E402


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
@pytest.mark.parametrize("name", ["disk", "oversize-shapes", "hertz", "bem-beam", "buckling-mode"])
def test_scene_renders_are_real_pictures(name, tmp_path, can_render):
    from pigfem.report.scenes import render_scene

    out = render_scene(name, tmp_path / f"{name}.png", cache_dir=tmp_path)
    _nonblank(out, render.WINDOW)
