"""``pigfem verify`` (pigfem.cli.verify)."""

import json

from pigfem.cli import main


def test_verify_json(capsys):
    assert main(["verify", "wall_force_table51", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["passed"] is True and len(out["results"]) == 2


def test_verify_two_workers_keeps_the_order(capsys):
    names = ["wall_force_table51", "shore_table_b1"]
    assert main(["verify", *names, "--workers", "2", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["passed"] is True
    assert [c["case"] for c in out["cases"]] == names
    assert [r["case"] for r in out["results"]] == sorted(
        [r["case"] for r in out["results"]], key=names.index
    )


def test_verify_announces_each_case_once(capsys):
    names = ["shore_table_b1", "hertz_formulas", "wall_force_table51"]
    assert main(["verify", *names, "--workers", "2"]) == 0
    err = capsys.readouterr().err
    assert sorted(line.split()[1] for line in err.splitlines()) == sorted(names)


def test_report_keeps_figures_only_with_figures_dir(tmp_path, capsys):
    out, figs = tmp_path / "rep", tmp_path / "figs"
    args = ["report", "--cases", "shore_table_b1", "--no-cache", "--no-render", "--json"]
    assert main([*args, "--out", str(out), "--workers", "1"]) == 0
    assert sorted(p.name for p in out.iterdir()) == ["index.html", "report.md", "results.json"]
    capsys.readouterr()
    assert main([*args, "--out", str(out), "--figures-dir", str(figs), "--workers", "1"]) == 0
    assert json.loads(capsys.readouterr().out)["figures_dir"] == str(figs)
    assert figs.is_dir()


def test_report_help_shows_the_defaults(capsys):
    import pytest

    with pytest.raises(SystemExit):
        main(["report", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "(default: quick)" in text and "default: reports/LEVEL" in text


def test_render_flags_a_scene_does_not_take_are_errors(capsys):
    assert main(["render", "hertz", "--mu", "0.2"]) == 2
    assert "does not take --mu" in capsys.readouterr().err
    assert main(["render", "disk", "--oversize", "1", "2"]) == 2
    assert "one --oversize" in capsys.readouterr().err


def test_render_disk_takes_oversize_material_mu():
    from pigfem.cli import build_parser
    from pigfem.cli.verify import _scene_params

    args = build_parser().parse_args(
        ["render", "disk", "--oversize", "3", "--material", "svk", "--mu", "0.2"]
    )
    assert _scene_params(args) == {"oversize_pct": 3.0, "material": "svk", "mu": 0.2}
