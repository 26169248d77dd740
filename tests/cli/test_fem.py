"""``pigfem mesh`` and ``pigfem hertz`` (pigfem.cli.fem)."""

import json

import pytest

pytest.importorskip("gmsh")
pytest.importorskip("skfem")

from pigfem.cli import main

HERTZ_KEYS = {
    "indentation",
    "force",
    "half_width",
    "peak_pressure",
    "half_width_hertz",
    "peak_pressure_hertz",
    "radius",
    "E",
    "nu",
}


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("PIGFEM_MESH_CACHE", str(tmp_path / "cache"))
    return tmp_path / "cache"


def test_cli_mesh_disk(cache, tmp_path, capsys):
    out = tmp_path / "bh53.msh"
    argv = ["mesh", "disk", "--disk", "bh-53", "--size", "0.004", "--refine", "1", "--json"]
    assert main([*argv, "--out", str(out)]) == 0
    first = json.loads(capsys.readouterr().out)
    assert out.is_file() and first["out"] == str(out)
    assert first["mesh"]["cache_hit"] is False and first["mesh"]["min_angle_deg"] > 20
    assert main(argv) == 0
    second = json.loads(capsys.readouterr().out)
    assert second["mesh"]["cache_hit"] is True
    assert second["mesh"]["nodes"] == first["mesh"]["nodes"] > 0
    assert set(second["boundary_facets"]) >= {"clamp_front", "rim", "bore"}
    assert main(["mesh", "rectangle", "--length", "1", "--height", "0.5", "--size", "0.25"]) == 0
    assert "cache hit" in capsys.readouterr().out
    assert main(["mesh", "half-cylinder", "--radius", "2", "--size", "0.5", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["mesh"]["kind"] == "half_cylinder"
    assert main(["mesh", "disk", "--disk", "bh-53", "--size", "0.5"]) == 2
    assert "larger than" in capsys.readouterr().err


def test_cli_hertz_json(capsys):
    rc = main(["hertz", "--size", "0.4", "--indentation", "0.02", "0.05", "--json"])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    rows = out["results"]
    assert [set(r) for r in rows] == [HERTZ_KEYS, HERTZ_KEYS]
    assert rows[0]["force"] < rows[1]["force"]
    assert rows[0]["radius"] == 2.0 and rows[0]["E"] == 12.25e6 and rows[0]["nu"] == 0.45


def test_cli_hertz_bad_size(capsys):
    with pytest.raises(SystemExit):
        main(["hertz", "--size", "-1"])


def test_cli_disk_defaults_and_the_old_material_spelling(capsys):
    """``pigfem disk`` uses the one default material; an old spelling works with a message."""
    argv = ["disk", "--disk", "bh-53", "--oversize", "1", "--size", "0.015", "--json"]
    assert main(argv) == 0
    default = json.loads(capsys.readouterr().out)
    assert default["material"] == "hencky"
    assert main([*argv, "--material", "stvk"]) == 0
    out = capsys.readouterr()
    assert out.err.strip().splitlines()[0] == (
        "pigfem: deprecated: material 'stvk' is deprecated; use 'svk'"
    )
    old = json.loads(out.out)
    assert main([*argv, "--material", "svk"]) == 0
    new = json.loads(capsys.readouterr().out)
    assert old["material"] == new["material"] == "svk"
    assert old["results"][0]["fcirc"] == new["results"][0]["fcirc"]
    # Hencky and St.Venant-Kirchhoff differ at 1 %: the default is not the old one
    assert default["results"][0]["fcirc"] != new["results"][0]["fcirc"]
