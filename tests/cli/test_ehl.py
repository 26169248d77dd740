"""CLI of the EHL model: ``pigfem ehl`` and ``pigfem stribeck``."""

import json

import pytest

from pigfem.cli import main


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_ehl_json_keys(capsys):
    out = _json(capsys, ["ehl", "--speed", "1", "--nodes", "200", "--json"])
    for k in (
        "film_height_max",
        "film_height_min",
        "mu",
        "force_conservation",
        "iterations",
        "runtime_s",
    ):
        assert k in out
    assert 0 < out["force_conservation"] <= 1
    assert out["film_height_min"] < out["film_height_max"]


def test_ehl_from_wall_force(capsys):
    pytest.importorskip("pigfem.analytical.wall")
    out = _json(
        capsys,
        [
            "ehl",
            "--speed",
            "3",
            "--from-wall-force",
            "bh-53",
            "--chamfer",
            "0.001",
            "--nodes",
            "1600",
            "--json",
        ],
    )
    assert out["fwall"] == pytest.approx(410.0, abs=0.5)
    assert out["chamfer"] == 0.001


def test_ehl_table_and_bad_input(capsys):
    assert main(["ehl", "--speed", "1", "--nodes", "100"]) == 0
    assert "force_conservation" in capsys.readouterr().out
    assert main(["ehl", "--speed", "-1"]) == 2
    assert "speed" in capsys.readouterr().err


def test_stribeck_json_and_plot(capsys, tmp_path):
    pytest.importorskip("matplotlib")
    png = tmp_path / "stribeck.png"
    out = _json(
        capsys, ["stribeck", "--points", "5", "--nodes", "120", "--plot", str(png), "--json"]
    )
    assert len(out["mu"]) == 5 and len(out["lubrication"]) == 5
    assert png.stat().st_size > 1000
