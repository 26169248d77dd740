"""The Winkler-EHL solve (pigfem.lubrication.ehl): balance, limits, continuation, warm start."""

import dataclasses

import numpy as np
import pytest

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.lubrication.ehl import solve_ehl
from pigfem.lubrication.ehl_system import has_wiggles
from pigfem.lubrication.footprint import EHLParams, dry_film_height

P = EHLParams()


def test_bad_speed_mesh_and_scheme():
    with pytest.raises(InputError):
        solve_ehl(P, -1.0)
    with pytest.raises(InputError):
        solve_ehl(P, 1.0, n_nodes=3)
    with pytest.raises(InputError):
        solve_ehl(P, 1.0, scheme="upwind")


def test_table51_point_converges_and_balances():
    sol = solve_ehl(P, 1.0, n_nodes=200)
    assert sol.residual < 1e-8
    assert sol.iterations <= 10
    assert np.all(sol.film_height > 0)
    # Pt - Pa - Pf = 0 node by node, so the loads add up
    np.testing.assert_allclose(
        sol.pressure_contact,
        sol.pressure_asperity + sol.pressure_fluid,
        atol=1e-8 * P.fwall / (2 * sol.geometry.a),
    )
    load = np.trapezoid(sol.pressure_contact, sol.x)
    assert sol.force_conservation == pytest.approx(P.fwall / load, rel=1e-12, abs=0)
    assert sol.mu == pytest.approx(sol.friction / P.fwall)
    assert sol.friction == pytest.approx(sol.friction_asperity + sol.friction_fluid)
    # the diverging edge a- has the under-pressure, the converging edge a+ the fluid inlet
    assert sol.x[np.argmin(sol.pressure_fluid)] < sol.x[np.argmax(sol.pressure_fluid)]
    assert sol.pressure_fluid.min() < 0
    s = sol.summary()
    assert {
        "film_height_max",
        "film_height_min",
        "mu",
        "force_conservation",
        "iterations",
        "runtime_s",
    } <= set(s)


def test_dry_limit_and_zero_speed():
    sol0 = solve_ehl(P, 0.0, n_nodes=100)
    np.testing.assert_allclose(sol0.film_height, dry_film_height(P, sol0.x), rtol=1e-9)
    assert np.max(np.abs(sol0.pressure_fluid)) < 1e-6
    with pytest.raises(ConvergenceError, match="no positive film"):
        solve_ehl(dataclasses.replace(P, chamfer=0.0), 0.0, n_nodes=100)


def test_central_flux_saw_tooth_is_a_named_error_and_the_fitted_flux_resolves_it():
    p = dataclasses.replace(P, chamfer=0.001)
    with pytest.raises(ConvergenceError) as info:
        solve_ehl(p, 0.31, n_nodes=400, scheme="fv")
    # the continuation comes down from 10x the target speed and stops at the saw-tooth's
    # onset: smooth there, saw-tooth within its smallest step (10^-0.002, 0.5 %) below
    last = info.value.last_converged
    assert 0.31 < last < 3.1
    assert not has_wiggles(solve_ehl(p, last, n_nodes=400, scheme="fv").film_height)
    with pytest.raises(ConvergenceError, match="odd-even"):
        solve_ehl(p, 0.99 * last, n_nodes=400, scheme="fv", continuation=False)
    fitted = solve_ehl(p, 0.31, n_nodes=400)
    fine = solve_ehl(p, 0.31, n_nodes=1600, scheme="fv")
    assert fitted.scheme == "fitted" and fine.scheme == "fv"
    assert fitted.mu == pytest.approx(fine.mu, rel=1e-3)
    assert not has_wiggles(fitted.film_height)


def test_initial_solution_warm_start():
    a = solve_ehl(P, 1.0, n_nodes=120)
    b = solve_ehl(P, 1.2, n_nodes=120, initial=a)
    assert b.iterations <= 4
    assert b.mu < a.mu


def test_pressure_drop_lifts_the_outlet_edge():
    sol = solve_ehl(dataclasses.replace(P, dp=5e4), 1.0, n_nodes=150)
    assert sol.pressure_fluid[0] == pytest.approx(5e4)
    assert sol.film_height[0] > solve_ehl(P, 1.0, n_nodes=150).film_height[0]
