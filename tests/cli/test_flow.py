"""``pigfem pig`` and ``pigfem bypass`` (pigfem.cli.flow)."""

import json

import pytest

from pigfem.cli import main

#: exact relations: round-off
TOL = 1e-12


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_cli_pig_json_keys(capsys):
    out = _json(
        capsys,
        [
            "pig",
            "--disk",
            "bh-53",
            "--pipe-diameter",
            "0.3048",
            "--disks",
            "4",
            "--mu",
            "0.3",
            "--bypass-diameter",
            "0.1",
            "--mixture-velocity",
            "3",
            "--json",
        ],
    )
    assert {
        "fwall",
        "ffriction_per_disk",
        "mu",
        "dp_drive",
        "cordell_K",
        "pig_velocity",
        "stuck",
    } <= set(out)
    assert 0 < out["pig_velocity"] < 3 and out["stuck"] is False
    assert out["cordell_K"] == pytest.approx(out["dp_drive"] * 0.3048, rel=TOL)


def test_cli_pig_stuck_and_table(capsys):
    out = _json(
        capsys,
        [
            "pig",
            "--disk",
            "bh-53",
            "--oversize",
            "3",
            "--disks",
            "4",
            "--mu",
            "0.3",
            "--bypass-diameter",
            "0.25",
            "--mixture-velocity",
            "3",
            "--json",
        ],
    )
    assert out["stuck"] is True and out["pig_velocity"] == 0.0
    assert main(["pig", "--disk", "bh-53", "--oversize", "3", "--disks", "2", "--mu", "0.3"]) == 0
    assert "Cordell K" in capsys.readouterr().out


def test_cli_bypass(capsys):
    out = _json(capsys, ["bypass", "--re", "1e4", "1e5", "--json"])
    rows = out["results"]
    assert [r["kind"] for r in rows] == ["plain", "plain", "disk", "disk"]
    assert rows[1]["darcy"] == pytest.approx(4 * rows[1]["fanning"], rel=TOL, abs=0)
    assert main(["bypass", "--velocity", "2", "--kind", "plain"]) == 0
    assert "Cd" in capsys.readouterr().out


@pytest.mark.parametrize(
    "argv",
    [
        ["pig", "--disk", "bh-53", "--disks", "4", "--mu", "0.3"],
        [
            "pig",
            "--disk",
            "bh-53",
            "--oversize",
            "3",
            "--pipe-diameter",
            "0.3",
            "--disks",
            "4",
            "--mu",
            "0.3",
        ],
        ["pig", "--disk", "bh-53", "--oversize", "3", "--disks", "0", "--mu", "0.3"],
        [
            "pig",
            "--disk",
            "bh-53",
            "--oversize",
            "3",
            "--disks",
            "4",
            "--mu",
            "0.3",
            "--bypass-diameter",
            "1",
        ],
        ["pig", "--disk", "bh-53", "--oversize", "3", "--disks", "4", "--ehl"],
        ["bypass", "--re", "-5"],
        ["bypass", "--re", "1e5", "--bypass-diameter", "0.2"],
    ],
)
def test_cli_bad_input_exit_2(capsys, argv):
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse rejects a flag's value before the model runs
        code = exc.code
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("pigfem:")
