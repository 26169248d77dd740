"""Unit tests of pigfem.fem.newton on small algebraic systems."""

import numpy as np
import pytest
from scipy import sparse

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.fem.newton import (
    NewtonOptions,
    StepOptions,
    continuation,
    newton,
    sparse_solve,
)


def cubic(t=8.0):
    """r(z) = z^3 - t, one unknown."""

    def fun(z):
        r = z**3 - t
        return r, sparse.csr_matrix(3 * z[None, :] ** 2), float(abs(r[0]) / t)

    return fun


def test_newton_converges_quadratically_and_reports():
    log = []
    out = newton(cubic(), np.array([3.0]), NewtonOptions(callback=log.append))
    assert out.converged and out.z[0] == pytest.approx(2.0, rel=1e-12)
    r = np.array(out.residuals)
    # quadratic: log r_{k+1} / log r_k close to 2 in the last iterations
    assert np.log(r[-1]) / np.log(r[-2]) > 1.7
    assert [i["iteration"] for i in log] == list(range(out.iterations + 1))


def test_verbose_prints_residuals(capsys):
    newton(cubic(), np.array([3.0]), NewtonOptions(verbose=True), label="t=1")
    lines = capsys.readouterr().out.strip().splitlines()
    assert len(lines) >= 4 and "|r| =" in lines[0] and "t=1" in lines[0]


def test_line_search_rescues_a_bad_start():
    # from z = 0.05 the full Newton step of z^3 - 8 overshoots to ~1000
    out = newton(cubic(), np.array([0.05]))
    assert out.converged and out.z[0] == pytest.approx(2.0)


def test_continuation_cuts_back_and_names_last_converged():
    # r = z^2 - 1 + t has a root only for t <= 1 (limit point at t = 1)
    def make(t):
        def fun(z):
            r = z**2 - 1.0 + t
            return r, sparse.csr_matrix(2 * z[None, :]), float(abs(r[0]))

        return fun

    with pytest.raises(ConvergenceError) as info:
        continuation(make, np.array([1.0]), 0.0, 2.0, steps=StepOptions(initial=0.25))
    last = info.value.last_converged
    assert 0.99 < last <= 1.0
    assert "last converged" in str(info.value)


def test_continuation_reaches_end_and_records_steps():
    path = continuation(
        lambda t: cubic(8.0 + t), np.array([2.0]), 0.0, 19.0, steps=StepOptions(initial=0.5)
    )
    assert path.parameter == 19.0 and path.z[0] == pytest.approx(3.0)
    assert all(s.iterations >= 1 for s in path.steps)


def test_min_iterations_moves_a_start_below_a_loose_tolerance():
    # z = 1.995 meets rtol 1e-2 at once (|r| / t = 7.5e-3): it is accepted as it stands unless
    # one iteration is required
    loose = NewtonOptions(rtol=1e-2, etol=1e-2)
    assert newton(cubic(), np.array([1.995]), loose).iterations == 0
    out = newton(cubic(), np.array([1.995]), NewtonOptions(rtol=1e-2, etol=1e-2, min_iterations=1))
    assert out.converged and out.iterations == 1
    assert abs(out.z[0] - 2.0) < abs(1.995 - 2.0) / 10.0
    with pytest.raises(InputError):
        NewtonOptions(max_iter=3, min_iterations=4)


def test_singular_matrix_and_bad_options():
    with pytest.raises(ConvergenceError, match="singular"):
        sparse_solve(sparse.csr_matrix((2, 2)), np.ones(2))
    with pytest.raises(InputError):
        NewtonOptions(rtol=0.0)
    with pytest.raises(InputError):
        StepOptions(initial=2.0)


def test_residual_only_evaluations_keep_the_iterates_and_save_tangents():
    """A system that can skip its Jacobian converges through the same iterates."""
    calls = {"tangent": 0, "residual": 0}

    def eager(z):
        r = np.array([z[0] ** 3 + z[1] - 3.0, np.sin(z[1]) - 0.5])
        J = sparse.csr_matrix([[3.0 * z[0] ** 2, 1.0], [0.0, np.cos(z[1])]])
        return r, J, float(np.abs(r).max())

    def lazy(z, tangent=True):
        r, J, rn = eager(z)
        calls["tangent" if tangent else "residual"] += 1
        return r, (J if tangent else None), rn

    z0 = np.array([2.0, 0.2])
    a, b = newton(eager, z0), newton(lazy, z0)
    assert a.converged and b.converged
    assert a.iterations == b.iterations and a.residuals == b.residuals
    np.testing.assert_array_equal(a.z, b.z)
    # one evaluation per iteration plus the start; the converged one needs no tangent
    assert calls["residual"] >= 1
    assert calls["tangent"] + calls["residual"] >= a.iterations + 1
    assert calls["tangent"] <= a.iterations
