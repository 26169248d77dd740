"""``pigfem bem beam`` and ``pigfem bem lubrication`` (pigfem.cli.bem)."""

import json

import pytest

from pigfem.bem.beam import TABLE_6_1, tip_deflection
from pigfem.bem.lubrication import TABLE_7_1, solve_lubrication
from pigfem.cli import main

#: the CLI prints floats with repr, so JSON gives back the model's numbers; only the
#: recomputed state may differ by round-off
SAME = 1e-12


def test_cli_bem_beam_json(capsys):
    assert main(["bem", "beam", "--nodes", "60", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert {"nodes", "tip_deflection", "reference", "rel_error", "runtime_s"} <= set(out)
    assert out["rel_error"] == pytest.approx(
        abs(out["tip_deflection"] / out["reference"] - 1), rel=SAME, abs=0
    )
    assert main(["bem", "beam", "--nodes", "60", "--reference", "bernoulli", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    # a deflection of 4e-5 m: no absolute tolerance, it would swamp the relative one
    assert out["reference"] == pytest.approx(
        tip_deflection(TABLE_6_1, "bernoulli"), rel=SAME, abs=0
    )
    assert main(["bem", "beam", "--nodes", "4"]) == 2


def test_cli_bem_lubrication_json(capsys):
    assert main(["bem", "lubrication", "--nodes", "29", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    direct = solve_lubrication(TABLE_7_1, 29)
    assert out["nodes"] == direct.nodes == 29
    assert (out["law"], out["branch"]) == ("thesis", direct.branch)
    # the printed state is the model's solution (film heights of microns: abs=0)
    for key in ("fwall", "faxial", "mu", "film_height", "film_height_min", "fluid_fraction"):
        assert out[key] == pytest.approx(getattr(direct, key), rel=SAME, abs=0), key
    assert out["film_height_sigma"] == pytest.approx(
        out["film_height"] / TABLE_7_1.sigma, rel=SAME, abs=0
    )
    # and it balances: the clamp reaction carries the contact load, mu is Faxial / Fwall
    assert out["reaction_balance"] < 5e-3
    assert out["mu"] == pytest.approx(out["faxial"] / out["fwall"], rel=SAME, abs=0)
    assert out["film_height_min"] <= out["film_height"] <= out["film_height_max"]
