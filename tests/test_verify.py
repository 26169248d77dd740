import math

import pytest

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.verify import Case, compare, observed_order, order_result, probe


def test_compare_rel_abs_and_verdict():
    r = compare("c", "q", 1.01, 1.0, 0.02)
    assert r.error == pytest.approx(0.01) and r.passed
    r = compare("c", "q", 1.5, 1.0, 0.1, kind="abs")
    assert r.error == pytest.approx(0.5) and not r.passed
    assert not compare("c", "q", math.nan, 1.0, 1.0).passed
    with pytest.raises(InputError):
        compare("c", "q", 1.0, 0.0, 0.1)
    assert compare("c", "q", math.inf, 1.0, 1.0).to_dict()["value"] is None


def test_observed_order_recovers_slope():
    h = [0.1, 0.05, 0.025, 0.0125]
    assert observed_order(h, [3 * x**2 for x in h]) == pytest.approx(2.0)
    with pytest.raises(InputError):
        observed_order(h[:2], [1, 2])
    assert order_result("c", "p", h, [x**3 for x in h], 2.0, 0.2).passed  # above: fine
    assert not order_result("c", "p", h, [x for x in h], 2.0, 0.2).passed


def test_probe_classifies_outcomes():
    assert probe("m", "ok", lambda: 1.0).outcome == "converged"
    assert probe("m", "nan", lambda: math.nan).outcome == "failed"

    def named():
        raise ConvergenceError("stuck", last_converged=0.5)

    e = probe("m", "named", named)
    assert e.outcome == "named error" and "0.5" in e.detail and e.ok
    assert probe("m", "boom", lambda: 1 / 0).outcome == "failed"
    assert probe("m", "insane", lambda: -1.0, sane=lambda v: v > 0).outcome == "failed"


def test_broken_case_is_reported_not_raised():
    def compute(level):
        raise RuntimeError("broken on purpose")

    run = Case("broken", "t", "s", "d", "r", compute).run("quick")
    assert not run.passed and "broken on purpose" in run.error
    assert run.to_dict()["passed"] is False
    with pytest.raises(InputError):
        Case("x", "t", "s", "d", "r", compute).run("medium")


def test_case_without_results_does_not_pass():
    assert not Case("empty", "t", "s", "d", "r", lambda level: []).run("quick").passed
