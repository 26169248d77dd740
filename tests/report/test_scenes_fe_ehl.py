"""The ``fe-ehl-pressure`` render scene: the lubricated FE disk coloured by its film pressure
(data checks without GL; the render is marked ``render`` and skipped where this machine
cannot render)."""

import numpy as np
import pytest

pytest.importorskip("gmsh")
pytest.importorskip("skfem")


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    return tmp_path_factory.mktemp("scenes")


@pytest.fixture(scope="module")
def data(cache):
    from pigfem.report.scenes import scene_data

    return scene_data("fe-ehl-pressure", cache)


def test_film_pressure_lies_on_the_rim_at_the_wall(data):
    fp, p, pv = data["film_points"], data["film_pressure"], data["vertex_pressure"]
    assert fp.shape == (2, p.size) and pv.shape == (data["points"].shape[1],)
    # the vertices on the film path carry its pressure (at least the peak's neighbours)
    assert np.count_nonzero(pv > 1e-3 * p.max()) >= 2 and pv.max() <= p.max()
    # the loaded film nodes are at the wall: within the asperity approach (tens of um)
    loaded = p > 0.1 * p.max()
    assert np.all(np.abs(fp[0, loaded] - float(data["pipe_radius"])) < 1e-4)
    assert 0.0 < float(data["fluid_share"]) < 1.0 and 0.0 < float(data["mu"]) < 0.9


def test_render_takes_speed_only_for_this_scene(capsys):
    from pigfem.cli import main

    assert main(["render", "disk", "--speed", "1"]) == 2
    assert "--speed" in capsys.readouterr().err


@pytest.mark.render
def test_fe_ehl_pressure_render_is_a_real_picture(data, cache, tmp_path):
    pytest.importorskip("pyvista")
    from matplotlib.image import imread

    from pigfem.report import render
    from pigfem.report.scenes import render_scene

    ok, reason = render.can_render()
    if not ok:
        pytest.skip(reason)
    out = render_scene("fe-ehl-pressure", tmp_path / "fe.png", cache_dir=cache)
    img = imread(str(out))
    assert img.shape[1] == render.WINDOW[0] and img.shape[0] == render.WINDOW[1]
    assert float(img[..., :3].std()) > 0.02
