"""``pigfem fe-ehl cylinder`` and ``pigfem fe-ehl disk`` (pigfem.cli.fe_ehl)."""

import json

import pytest

pytest.importorskip("gmsh")
pytest.importorskip("skfem")

from pigfem.cli import main

KEYS = {"h_min", "h_central", "mu", "load", "iterations", "runtime_s", "dofs", "z", "h", "p"}
DISK_KEYS = KEYS | {"fwall", "fcirc", "ffriction", "contact_length"}


def test_cli_fe_ehl_cylinder_json(capsys):
    argv = ["fe-ehl", "cylinder", "--radius", "0.01", "--E", "1.225e11", "--nu", "0.45"]
    argv += ["--load", "100", "--speed", "1", "--viscosity", "0.1", "--refine", "3", "--json"]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert KEYS <= set(out)
    assert out["load"] == pytest.approx(100.0, rel=1e-6)
    assert len(out["z"]) == len(out["h"]) == len(out["p"]) and min(out["h"]) > 0


def test_cli_fe_ehl_disk_json(capsys):
    argv = ["fe-ehl", "disk", "--disk", "bh-53", "--oversize", "3", "--speed", "0.1"]
    argv += ["--size", "0.0075", "--json", "--no-progress"]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert DISK_KEYS <= set(out)
    assert out["fwall"] > 0 and out["mu"] == pytest.approx(out["ffriction"] / out["fwall"])


def test_cli_fe_ehl_bad_input_exits_2(capsys):
    argv = ["fe-ehl", "cylinder", "--radius", "0.01", "--E", "1e7", "--load", "10"]
    with pytest.raises(SystemExit) as exc:
        main([*argv, "--speed", "-1"])
    assert exc.value.code == 2


def test_cli_fe_ehl_several_speeds_is_one_stribeck_curve(capsys):
    argv = ["fe-ehl", "disk", "--disk", "bh-53", "--oversize", "3", "--speed", "1", "0.01"]
    argv += ["--size", "0.0075", "--json", "--no-progress"]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    # the speeds run upward from the dry state; the top-level record is the fastest one
    assert [c["speed"] for c in out["curve"]] == [0.01, 1.0]
    assert out["speed"] == 1.0 and out["mu"] == out["curve"][-1]["mu"]


def test_cli_fe_ehl_disk_refined_rounded_rim(capsys):
    # a rounded rim two refinements beyond the default, reached by mesh sequencing
    argv = ["fe-ehl", "disk", "--disk", "bh-53", "--edge-radius", "0.005", "--oversize", "3"]
    argv += ["--speed", "1", "--size", "0.0075", "--rim-refine", "3", "--json", "--no-progress"]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert DISK_KEYS <= set(out)
    # the start on the finest mesh is counted; the film carries part of the wall force
    assert out["iterations"] > 0 and 0.0 < out["fluid_share"] < 1.0
    assert out["dofs"] > 2000 and 0.0 < out["mu"] < 0.9


def test_cli_analytical_models_refuse_a_rounded_rim(capsys):
    argv = ["wall-force", "--disk", "bh-53", "--edge-radius", "0.005", "--oversize", "3"]
    assert main([*argv, "--mu", "0.3"]) == 2
    assert "rounded edge" in capsys.readouterr().err
