"""What the commands say they assumed (pigfem.cli.common): ``inputs`` in ``--json``, the
header line of the tables, the correction factor choice, defaults in ``--help``."""

import json

import pytest

from pigfem.cli import main
from pigfem.core.constants import CORRECTION_THESIS, E_THESIS
from pigfem.studies.correction import derived_factor


def _json(capsys, argv):
    assert main([*argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_wall_force_inputs_name_every_assumption(capsys):
    out = _json(capsys, ["wall-force", "--disk", "bh-53", "--oversize", "1", "--mu", "0.3"])
    inp = out["inputs"]
    for key in ("disk", "material", "E", "nu", "mu", "load", "oversize_definition"):
        assert key in inp
    assert inp["disk"]["name"] == "bh-53" and inp["nu"] == 0.45
    assert inp["correction"]["choice"] == "thesis"
    assert inp["E"] == pytest.approx(CORRECTION_THESIS * E_THESIS, rel=1e-12)


def test_correction_derived_replaces_the_thesis_factor(capsys):
    base = ["wall-force", "--disk", "bh-76", "--oversize", "2", "--mu", "0.3"]
    thesis = _json(capsys, [*base, "--correction", "thesis"])
    derived = _json(capsys, [*base, "--correction", "derived"])
    c = derived_factor(0.76, 0.015)
    assert derived["inputs"]["correction"] == {
        "choice": "derived",
        "factor": c,
        "applied": "E_fit = C x 12.25 MPa",
    }
    assert derived["E"] == pytest.approx(c * E_THESIS, rel=1e-12)
    # the analytical force is linear in E: the ratio of the factors
    ratio = derived["results"][0]["fwall"] / thesis["results"][0]["fwall"]
    assert ratio == pytest.approx(c / CORRECTION_THESIS, rel=1e-9)


def test_correction_derived_needs_a_disk_with_a_factor(capsys):
    base = ["wall-force", "--oversize", "1", "--mu", "0.3", "--correction", "derived"]
    assert main([*base, "--disk", "rosen-75"]) == 2
    assert "measured E_fit" in capsys.readouterr().err
    assert main([*base, "--disk", "bh-53", "--E", "12e6"]) == 2
    assert "leave out --E" in capsys.readouterr().err
    with pytest.raises(SystemExit):  # argparse: usage error, exit code 2
        main(
            [
                "wall-force",
                "--disk",
                "bh-53",
                "--oversize",
                "1",
                "--mu",
                "0.3",
                "--correction",
                "often",
            ]
        )


def test_table_output_starts_with_what_was_assumed(capsys):
    assert main(["wall-force", "--disk", "bh-53", "--oversize", "1", "--mu", "0.3"]) == 0
    head = capsys.readouterr().out.split("oversize [%]")[0]
    for word in (
        "disk bh-53",
        "E 17.76 MPa",
        "nu 0.45",
        "mu 0.3",
        "oversize definition",
        "correction thesis C 1.45",
    ):
        assert word in " ".join(head.split())


def test_pig_says_which_factor_it_used(capsys):
    argv = ["pig", "--disk", "bh-53", "--oversize", "2", "--disks", "4", "--mu", "0.3"]
    out = _json(capsys, [*argv, "--correction", "derived"])
    assert out["inputs"]["correction"]["choice"] == "derived"
    assert out["inputs"]["E"] == pytest.approx(derived_factor(0.5325, 0.015) * E_THESIS)


def test_help_shows_defaults(capsys):
    with pytest.raises(SystemExit):
        main(["disk", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "(default: 0.3)" in text and "(default: 0.45)" in text and "(default: t/3)" in text
