"""``pigfem verify`` (pigfem.cli.verify)."""

import json

from pigfem.cli import main


def test_verify_json(capsys):
    assert main(["verify", "wall_force_table51", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["passed"] is True and len(out["results"]) == 2
