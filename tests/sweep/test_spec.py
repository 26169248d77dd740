"""Sweep specs (pigfem.sweep.spec): grids, points, keys, validation, TOML files."""

from pathlib import Path

import numpy as np
import pytest

from pigfem.core.errors import InputError
from pigfem.sweep.spec import load_spec, parse_spec, point_key

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
BASE = {
    "model": "analytical",
    "fixed": {"disk": "bh-53", "chamfer": 0.001, "E": 12.25e6, "nu": 0.45, "mu": 0.9},
    "grid": {"clamping": [0.5325, 0.6228], "oversize_pct": {"start": 1, "stop": 7, "num": 3}},
}


def spec(**changes):
    return parse_spec({**BASE, **changes})


def test_grid_expands_in_order_with_defaults():
    pts = spec().points_list()
    assert len(pts) == 6
    assert [p["oversize_pct"] for _, p in pts[:3]] == [1.0, 4.0, 7.0]
    assert [p["clamping"] for _, p in pts] == [0.5325] * 3 + [0.6228] * 3
    assert pts[0][1]["dp"] == 0.0 and pts[0][1]["moving"] is False
    assert len({k for k, _ in pts}) == 6


def test_points_times_grid_and_log_axis():
    s = parse_spec(
        {
            "model": "ehl",
            "fixed": {"fwall": 410.0},
            "points": [{"beta": 0.5}, {"beta": 0.7}],
            "grid": {"speed": {"start": 0.01, "stop": 10.0, "num": 4, "log": True}},
        }
    )
    pts = [p for _, p in s.points_list()]
    assert len(pts) == 8
    assert np.allclose([p["speed"] for p in pts[:4]], [0.01, 0.1, 1.0, 10.0], rtol=1e-12, atol=0)
    assert s.axes == ["speed", "beta"]


def test_point_key_is_stable():
    a = point_key("analytical", {"oversize_pct": 1, "mu": 0.9, "E": None})
    assert a == point_key("analytical", {"mu": 0.9, "oversize_pct": 1.0})
    assert a != point_key("pig", {"mu": 0.9, "oversize_pct": 1.0})
    assert a != point_key("analytical", {"mu": 0.9, "oversize_pct": 1.1})


@pytest.mark.parametrize(
    "data",
    [
        {"model": "nope", "grid": {"oversize_pct": [1]}},
        {**BASE, "fixed": {**BASE["fixed"], "thickness": 0.01}},  # unknown parameter
        {**BASE, "fixed": {**BASE["fixed"], "mu": "high"}},  # wrong type
        {**BASE, "grid": {"oversize_pct": []}},
        {**BASE, "grid": {}},
        {**BASE, "grid": {"mu": [0.1, 0.2]}, "fixed": BASE["fixed"]},  # set twice
        {**BASE, "grid": {"oversize_pct": {"start": 1, "stop": 2}}},
        {**BASE, "fixed": {k: v for k, v in BASE["fixed"].items() if k != "mu"}},  # needs mu
        {**BASE, "output": {"file": "out.txt"}},
        {**BASE, "plot": {"z": "nothing"}},
        {**BASE, "runs": 3},
        {**BASE, "grid": {"oversize_pct": [1.0, True]}},
        {**BASE, "points": [{"mu": 0.1}]},  # a point sets a fixed parameter
        {**BASE, "batch": True},  # the analytical model has no load path to batch along
        {**BASE, "batch": "yes"},
    ],
)
def test_bad_spec_is_input_error(data):
    with pytest.raises(InputError):
        parse_spec(data)


def test_load_spec_errors(tmp_path):
    with pytest.raises(InputError, match="not found"):
        load_spec(tmp_path / "missing.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("model = \n")
    with pytest.raises(InputError, match="TOML"):
        load_spec(bad)


@pytest.mark.parametrize("name", ["sweep_analytical.toml", "sweep_fem.toml"])
def test_example_specs_parse(name):
    s = load_spec(EXAMPLES / name)
    assert len(s.points_list()) >= 16


@pytest.mark.parametrize(
    "change",
    [
        {"model": ["analytical"]},
        {"plot": {"x": ["oversize_pct"]}},
        {"output": {"file": 5}},
        {"description": 5},
        {"fixed": {**BASE["fixed"], "disk": 5}},
        {"fixed": {**BASE["fixed"], "mu": 50.0}},
    ],
    ids=["model-list", "plot-list", "file-number", "description", "disk-number", "mu-50"],
)
def test_wrong_types_are_input_errors(change):
    with pytest.raises(InputError):
        parse_spec({**BASE, **change})


def test_a_grid_too_large_in_total_is_refused_with_its_size():
    axis = {"start": 1.0, "stop": 2.0, "num": 1000}
    grid = {"oversize_pct": axis, "E": {**axis, "start": 1e6, "stop": 2e7}, "nu": axis}
    with pytest.raises(InputError, match=r"1e\+09 design points \(1000 x 1000 x 1000"):
        parse_spec({**BASE, "grid": grid, "fixed": {"disk": "bh-53", "mu": 0.3}})


@pytest.mark.parametrize("content", [b"\x89PNG\r\n\x1a\n\xff\xfe", None], ids=["binary", "dir"])
def test_unreadable_spec_files_are_input_errors(tmp_path, content):
    path = tmp_path / "spec.toml"
    if content is None:
        path.mkdir()
    else:
        path.write_bytes(content)
    with pytest.raises(InputError, match="spec"):
        load_spec(path)
