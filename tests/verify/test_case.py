"""Results, probes and cases (pigfem.verify.case)."""

import math

import pytest

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.verify import Case, compare, probe


def test_compare_rel_abs_and_verdict():
    r = compare("c", "q", 1.01, 1.0, 0.02)
    assert r.error == pytest.approx(0.01) and r.passed
    r = compare("c", "q", 1.5, 1.0, 0.1, kind="abs")
    assert r.error == pytest.approx(0.5) and not r.passed
    assert not compare("c", "q", math.nan, 1.0, 1.0).passed
    with pytest.raises(InputError):
        compare("c", "q", 1.0, 0.0, 0.1)
    assert compare("c", "q", math.inf, 1.0, 1.0).to_dict()["value"] is None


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
