"""The film solver: Reynolds with Swift-Stieber cavitation, sensitivities, Martin's load."""

import numpy as np
import pytest

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.fem.lubricated.film import (
    Lubricant,
    film_jacobian,
    film_thickness,
    martin_load,
    solve_film,
)

R, H0, ETA = 0.01, 1e-6, 0.1
B = np.sqrt(2 * R * H0)


def _parabola(n, lo=-30.0, hi=10.0):
    s = np.linspace(lo, hi, n) * B
    return s, H0 + s**2 / (2 * R)


def test_martin_constant_and_outlet():
    # Reynolds condition: w = 3 eta U R cos^2(gamma_c) / h0 with tan(gamma_c) = 0.4751
    assert martin_load(1.0, 1.0, 1.0, 1.0) == pytest.approx(2.4475, abs=1e-4)
    # a finite inlet carries less
    assert martin_load(R, H0, ETA, 1.0, inlet=-5 * B) < martin_load(R, H0, ETA, 1.0)


def test_film_converges_to_martin_at_second_order():
    ref = martin_load(R, H0, ETA, 1.0, inlet=-30 * B)
    errs = []
    for n in (201, 401, 801, 1601):
        s, h = _parabola(n)
        p = solve_film(s, h, Lubricant(eta=ETA, speed=1.0)).pressure
        errs.append(abs(np.trapezoid(p, s) / ref - 1))
    order = np.polyfit(np.log([1 / 201, 1 / 401, 1 / 801, 1 / 1601]), np.log(errs), 1)[0]
    assert order > 1.5 and errs[-1] < 5e-4


def test_cavitation_holds_the_reynolds_condition():
    s, h = _parabola(401)
    sol = solve_film(s, h, Lubricant(eta=ETA, speed=1.0))
    assert sol.pressure.min() >= -1e-9 * sol.pressure.max()
    assert sol.cavitated.any() and np.all(s[sol.cavitated] > 0)  # the diverging side
    full = solve_film(s, h, Lubricant(eta=ETA, speed=1.0, p_cav=-np.inf))
    assert full.pressure.min() < -0.1 * full.pressure.max()  # Sommerfeld: sub-ambient


@pytest.mark.parametrize("which", ["h", "s"])
def test_sensitivities_match_finite_differences(which):
    s, h = _parabola(61, -5, 3)
    lub = Lubricant(eta=ETA, speed=1.0)
    sol = solve_film(s, h, lub, derivatives=True)
    j, eps = 27, 1e-6
    d = np.zeros_like(s)
    if which == "h":
        d[j] = eps * H0
        pp, pm = solve_film(s, h + d, lub).pressure, solve_film(s, h - d, lub).pressure
        exact = sol.dp_dh[:, j]
    else:
        d[j] = eps * B
        pp, pm = solve_film(s + d, h, lub).pressure, solve_film(s - d, h, lub).pressure
        exact = sol.dp_ds[:, j]
    fd = (pp - pm) / (2 * d[j])
    assert np.abs(fd - exact).max() <= 1e-5 * np.abs(exact).max()


def test_jacobian_rows_are_identity_where_pressure_is_fixed():
    s, h = _parabola(41, -5, 3)
    lub = Lubricant(eta=ETA, speed=1.0)
    sol = solve_film(s, h, lub)
    A, Rh, Rs = film_jacobian(s, h, sol.pressure, sol.cavitated, lub)
    fixed = sol.cavitated.copy()
    fixed[[0, -1]] = True
    assert np.allclose(A.toarray()[fixed], np.eye(s.size)[fixed], atol=0)
    assert Rh.toarray()[fixed].any() == 0 and Rs.toarray()[fixed].any() == 0


def test_film_thickness_is_the_gap_in_a_full_film():
    h, dh = film_thickness(np.array([-5e-6, 0.0, 5e-5]), 1e-6)
    assert h[-1] == pytest.approx(5e-5, rel=1e-12) and dh[-1] == pytest.approx(1.0, abs=1e-12)
    assert 0 < h[0] < 1e-8 and np.all(np.diff(h) > 0)


def test_bad_inputs_are_named_errors():
    s, h = _parabola(11)
    with pytest.raises(InputError):
        Lubricant(eta=0.0)
    with pytest.raises(InputError):
        Lubricant(p_cav=1.0)
    with pytest.raises(ConvergenceError):
        solve_film(s, -h, Lubricant())
    with pytest.raises(ConvergenceError):
        solve_film(s[::-1], h, Lubricant())
