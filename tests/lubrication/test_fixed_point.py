"""The thesis's fixed-point EHL scheme (pigfem.lubrication.fixed_point): its first-order
Reynolds FDSCHEME and the fixed point against Newton on the same discretization."""

import numpy as np
import pytest

from pigfem.lubrication.ehl import solve_ehl
from pigfem.lubrication.fixed_point import fd_pressure, fixed_point_solve
from pigfem.lubrication.footprint import EHLParams
from pigfem.lubrication.reynolds import slider_pressure

P = EHLParams()
L, H0, H1, U, ETA = 1.0, 1e-3, 2e-3, 5.0, 1e-3


def _slider_error(x):
    h = H1 - (H1 - H0) * x / L
    ref = slider_pressure(x, L, H0, H1, U, ETA)
    return np.max(np.abs(fd_pressure(x, h, ETA, U, 0.0, 0.0) - ref)) / ref.max()


def test_thesis_scheme_is_first_order():
    errs = [_slider_error(np.linspace(0, L, n)) for n in (50, 100, 200)]
    p = -np.polyfit(np.log((50, 100, 200)), np.log(errs), 1)[0]
    assert 0.9 < p < 1.2


def test_thesis_scheme_agrees_and_fixed_point_reaches_it():
    fv = solve_ehl(P, 0.31, n_nodes=120)
    th = solve_ehl(P, 0.31, n_nodes=120, scheme="thesis")
    assert th.mu == pytest.approx(fv.mu, rel=5e-3)
    # the budget is only a cap (about 0.5 s needed); generous so a slow machine cannot fail it
    fp = fixed_point_solve(P, 0.31, n_nodes=120, time_budget=60.0)
    assert fp.converged and fp.imbalance < 1.0
    np.testing.assert_allclose(fp.film_height, th.film_height, rtol=1e-4)


def test_fixed_point_time_budget_is_reported():
    fp = fixed_point_solve(P, 10.0, n_nodes=100, time_budget=0.05)
    assert not fp.converged
    assert fp.runtime_s >= 0.05 and fp.iterations > 0 and np.isfinite(fp.imbalance)
