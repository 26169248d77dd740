"""``pigfem wall-force`` and ``pigfem shore`` (pigfem.cli.analytical)."""

import json

import pytest

from pigfem.cli import main


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_wall_force_table51(capsys):
    out = _json(
        capsys,
        [
            "wall-force",
            "--disk",
            "bh-53",
            "--oversize",
            "1",
            "--chamfer",
            "0.001",
            "--mu",
            "0.9",
            "--E",
            "12.25e6",
            "--nu",
            "0.45",
            "--json",
        ],
    )
    row = out["results"][0]
    assert set(row) >= {
        "oversize_pct",
        "beta",
        "R",
        "fwall",
        "fcirc",
        "ffriction",
        "faxial",
        "beta_beyond_half_pi",
    }
    assert row["beta"] == pytest.approx(0.6929, abs=5e-5)
    assert row["fwall"] == pytest.approx(410, abs=0.5)


def test_wall_force_table_and_custom_geometry(capsys):
    assert (
        main(
            [
                "wall-force",
                "--rs",
                "0.16",
                "--ri",
                "0.05",
                "--thickness",
                "0.015",
                "--clamping",
                "0.76",
                "--oversize",
                "2",
                "6",
                "--mu",
                "0.3",
                "--E",
                "1e7",
            ]
        )
        == 0
    )
    text = capsys.readouterr().out
    assert "fwall" in text and "outside the thesis" in text


def test_shore(capsys):
    out = _json(capsys, ["shore", "75", "--json"])
    assert out["results"][0]["E_gent"] == pytest.approx(7.05e6, abs=5e3)
