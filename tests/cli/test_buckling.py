"""``pigfem buckling`` (pigfem.cli.buckling)."""

import json

import pytest

pytest.importorskip("gmsh")
pytest.importorskip("skfem")

from pigfem.cli import main

KEYS = {"buckling_oversize_pct", "n", "eigenvalues", "hoop_stress", "radial_stress"}


def test_cli_buckling_tip_json(capsys):
    argv = ["buckling", "--disk", "bh-53", "--load", "tip", "--max-oversize", "1"]
    argv += ["--harmonics", "4", "--size", "0.0075", "--refinements", "0", "--json"]
    assert main(argv) == 0
    out = json.loads(capsys.readouterr().out)
    assert KEYS | {"runtime_s", "dofs"} <= set(out)
    assert out["n"] == 3 and 0.0 < out["buckling_oversize_pct"] < 1.0
    assert set(out["eigenvalues"]) == {"0", "1", "2", "3", "4"}
    assert len(out["eigenvalues"]["3"]) == len(out["oversizes_pct"]) == 2
    # the rim is in hoop compression at the critical state
    assert out["hoop_stress"] < 0 and out["dofs"] > 0


def test_cli_buckling_table(capsys):
    argv = ["buckling", "--disk", "bh-53", "--load", "tip", "--max-oversize", "0.5"]
    argv += ["--harmonics", "2", "--size", "0.0075", "--refinements", "0"]
    assert main(argv) == 0
    text = capsys.readouterr().out
    assert "n=2" in text and ("no buckling up to" in text or "buckles at" in text)


def test_cli_buckling_bad_input(capsys):
    assert main(["buckling", "--disk", "bh-53", "--material", "linear", "--C10", "1e5"]) == 2
    assert "C10" in capsys.readouterr().err
