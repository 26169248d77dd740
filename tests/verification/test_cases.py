"""Every verification case in ``verification/`` runs at the quick level and passes."""

import json

import pytest

from pigfem.verify import discover

CASES = discover()


@pytest.mark.parametrize("name", sorted(CASES))
def test_case_quick(name):
    run = CASES[name].run("quick")
    failed = [
        f"{r.quantity}: value={r.value!r} ref={r.reference!r} error={r.error!r} "
        f"tol={r.tolerance!r}"
        for r in run.results
        if not r.passed and not r.informational
    ]
    bad = [f"{s.model} {s.inputs}: {s.outcome} {s.detail}" for s in run.stability if not s.ok]
    assert run.error is None, run.error + "\n" + run.series.get("traceback", {}).get("text", "")
    assert any(not r.informational for r in run.results), "a case must check something"
    assert not failed and not bad, "\n".join(failed + bad)
    assert run.passed
    json.dumps(run.to_dict(), allow_nan=False)
