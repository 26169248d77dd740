"""Every verification case in ``verification/`` runs at the quick level and passes.

The cases are independent and they dominate the time of the test tier, so the selected ones
run once, side by side in worker processes (:func:`pigfem.verify.parallel.run_parallel`),
when the first test of this module needs them; each test then checks the run of its case.
"""

import json

import pytest

from pigfem.verify import discover
from pigfem.verify.parallel import run_parallel

CASES = discover()

#: pytest cache entry holding the cases' last run times [s]: the slowest start first
RUNTIMES_KEY = "pigfem/verification_runtimes"


@pytest.fixture(scope="module")
def runs(request):
    """The quick run of every case selected in this session, by name."""
    if hasattr(request.config, "workerinput"):
        # a pytest-xdist worker collects every test but runs only its share, and the
        # workers are the parallelism already: each case runs here when its test asks
        return _OnDemand()
    # only the selected cases run: `-k shore` must not wait for all thirty
    names = [
        item.callspec.params["name"]
        for item in request.session.items
        if getattr(item, "function", None) is test_case_quick
    ]
    cache = getattr(request.config, "cache", None)  # absent with -p no:cacheprovider
    hints = cache.get(RUNTIMES_KEY, {}) if cache is not None else {}
    done = run_parallel(names, "quick", expected_s=hints)
    if cache is not None:
        cache.set(RUNTIMES_KEY, {**hints, **{r.case: r.runtime_s for r in done}})
    return {r.case: r for r in done}


class _OnDemand(dict):
    """Runs of the cases, each made in this process the first time it is looked up."""

    def __missing__(self, name):
        run = self[name] = CASES[name].run("quick")
        return run


@pytest.mark.parametrize("name", sorted(CASES))
def test_case_quick(name, runs):
    run = runs[name]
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
