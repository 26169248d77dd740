"""``pigfem sweep`` (pigfem.cli.sweep)."""

import json
from pathlib import Path

from pigfem.cli import main
from pigfem.sweep.models import MODELS


def outputs(rows):
    """Rows without their run times (the only part that may differ between runs)."""
    return [{k: v for k, v in r.items() if k != "runtime_s"} for r in rows]


def test_cli_sweep_json_and_resume(tmp_path, capsys):
    path = tmp_path / "s.toml"
    path.write_text(
        'model = "analytical"\n[fixed]\ndisk = "bh-53"\nE = 12.25e6\nmu = 0.9\n'
        "[grid]\noversize_pct = [1.0, 2.0, 4.0]\n"
    )
    argv = [
        "sweep",
        str(path),
        "--workers",
        "1",
        "--out",
        str(tmp_path / "o.csv"),
        "--no-progress",
        "--json",
    ]
    assert main([*argv, "--plot", str(tmp_path / "o.png")]) == 0
    first = json.loads(capsys.readouterr().out)
    assert (first["n_points"], first["computed"], first["failed"]) == (3, 3, 0)
    assert Path(first["plot"]).exists()
    assert main(argv) == 0
    again = json.loads(capsys.readouterr().out)
    assert (again["computed"], again["skipped"]) == (0, 3)
    assert outputs(again["rows"]) == outputs(first["rows"])


def test_cli_bad_spec_and_list(tmp_path, capsys):
    path = tmp_path / "s.toml"
    path.write_text('model = "analytical"\n[grid]\nvelocity = [1.0]\n')
    assert main(["sweep", str(path)]) == 2
    assert "velocity" in capsys.readouterr().err
    assert main(["sweep", "--list-models", "--json"]) == 0
    models = json.loads(capsys.readouterr().out)["models"]
    assert set(models) == set(MODELS)


def test_cli_never_touches_a_foreign_output_file(tmp_path, capsys):
    path = tmp_path / "s.toml"
    path.write_text(
        'model = "analytical"\n[fixed]\ndisk = "bh-53"\nmu = 0.3\n[grid]\noversize_pct = [1.0]\n'
    )
    for name, content in (("my_results.csv", b"a,b\n1,2\n3,4"), ("t.parquet", b"PAR1xxPAR1")):
        out = tmp_path / name
        out.write_bytes(content)
        assert (
            main(["sweep", str(path), "--out", str(out), "--no-progress", "--workers", "1"]) == 2
        )
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "leaves it as it is" in err[0]
        assert out.read_bytes() == content
