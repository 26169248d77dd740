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
