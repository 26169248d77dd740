"""Unit tests of the Winkler-EHL model (pigfem.lubrication) and the thesis scheme."""

import dataclasses
from types import SimpleNamespace

import numpy as np
import pytest

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.lubrication import (
    WINKLER_CONSTANT,
    EHLParams,
    contact_geometry,
    dry_film_height,
    ehl,
    geometry_of,
    graded_mesh,
    plot_stribeck,
    solve_ehl,
    stribeck,
)

P = EHLParams()


def test_geometry_root_is_positive_and_carries_the_wall_force():
    g = contact_geometry(P.fwall, P.beta, chamfer=P.chamfer, E=P.E, nu=P.nu)
    assert g.delta_o > 0
    assert g.m == pytest.approx(1.0 / np.tan(P.beta))
    assert g.a_minus == pytest.approx(-g.delta_o / g.m)
    assert g.a_plus == pytest.approx(P.chamfer + g.delta_o * g.m)
    assert 2 * g.a == pytest.approx(g.a_plus - g.a_minus)
    x = np.linspace(g.a_minus, g.a_plus, 200001)
    x = np.union1d(x, [0.0, P.chamfer])
    load = np.trapezoid(g.stiffness * (g.delta_o - g.ho(x)), x)
    assert load == pytest.approx(P.fwall, rel=1e-9)
    assert g.ho(g.a_minus) == pytest.approx(g.delta_o)
    assert g.ho(g.a_plus) == pytest.approx(g.delta_o)


def test_geometry_without_chamfer_is_c1_and_accepts_wall_force_objects():
    wf = SimpleNamespace(fwall=300.0, beta=0.9)
    g = contact_geometry(wf, chamfer=0.0, E=P.E, nu=P.nu)
    c1 = 300.0 * (1 - P.nu**2) / (WINKLER_CONSTANT * P.E)
    assert g.delta_o == pytest.approx(c1, rel=1e-14)
    p = EHLParams.from_wall_force(
        SimpleNamespace(fwall=300.0, beta=0.9, E=1e7, nu=0.4), chamfer=0.002
    )
    assert (p.fwall, p.beta, p.E, p.nu, p.chamfer) == (300.0, 0.9, 1e7, 0.4, 0.002)


def test_from_real_wall_force():
    analytical = pytest.importorskip("pigfem.analytical.wall")
    disk = pytest.importorskip("pigfem.core.disk").get_disk("bh-53", chamfer=0.001)
    wf = analytical.wall_force(disk, 1.0, E=12.25e6, nu=0.45, mu=0.9)
    p = EHLParams.from_wall_force(wf, chamfer=0.001)
    assert p.fwall == pytest.approx(410.0, abs=0.5)
    assert p.beta == pytest.approx(0.6929, abs=1e-4)


@pytest.mark.parametrize(
    "kw",
    [
        {"fwall": -1.0},
        {"beta": 0.0},
        {"beta": 2.0},
        {"chamfer": -1e-3},
        {"nu": 0.5},
        {"sigma": 0.0},
        {"eta": float("nan")},
        {"Ks": 0.0},
        {"mu_dry": -0.1},
    ],
)
def test_bad_parameters_raise_input_error(kw):
    with pytest.raises(InputError):
        EHLParams(**kw)


def test_bad_speed_mesh_and_scheme():
    with pytest.raises(InputError):
        solve_ehl(P, -1.0)
    with pytest.raises(InputError):
        solve_ehl(P, 1.0, n_nodes=3)
    with pytest.raises(InputError):
        solve_ehl(P, 1.0, scheme="upwind")
    with pytest.raises(InputError):
        contact_geometry(410.0, chamfer=0.0, E=P.E, nu=P.nu)
    with pytest.raises(InputError):
        stribeck(P, [1.0, 0.5])


def test_graded_mesh_has_nodes_on_the_kinks():
    g = geometry_of(P)
    x = graded_mesh(g, 200)
    assert x.size == 200 and np.all(np.diff(x) > 0)
    for f in (g.a_minus, 0.0, P.chamfer, g.a_plus):
        assert np.min(np.abs(x - f)) < 1e-15
    # graded: the smallest cell is at a corner, far smaller than the largest
    dx = np.diff(x)
    assert dx.min() < 1e-2 * dx.max()


def test_dry_film_solves_the_local_balance():
    g = geometry_of(P)
    x = graded_mesh(g, 100)
    h = dry_film_height(P, x)
    pt = g.stiffness * (g.delta_o - g.ho(x) + h)
    pa = P.asperity_pressure0 * np.exp(-h / P.sigma)
    np.testing.assert_allclose(pt, pa, rtol=1e-12)


@pytest.mark.parametrize("scheme", ["fitted", "fv", "thesis"])
def test_jacobian_matches_finite_differences(scheme):
    g = geometry_of(P)
    x = graded_mesh(g, 24)
    prob = ehl._Problem(P, 2.0, x, scheme)
    rng = np.random.default_rng(0)
    z = ehl._state(prob, dry_film_height(P, x) * (1 + 0.3 * rng.random(x.size)))
    _, h, _, _, pa, jac, scale = prob.residual(z)
    ab = prob.jacobian(h, pa, jac, scale)
    n = z.size
    for j in range(n):
        e = np.zeros(n)
        e[j] = 1e-7
        col = (prob.residual(z + e, scale)[0] - prob.residual(z - e, scale)[0]) / 2e-7
        rows = np.arange(max(0, j - 2), min(n, j + 4))
        np.testing.assert_allclose(ab[2 + rows - j, j], col[rows], rtol=1e-5, atol=1e-7)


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
    assert sol.force_conservation == pytest.approx(P.fwall / load, rel=1e-12)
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
    assert info.value.last_converged is None or info.value.last_converged > 0.31
    fitted = solve_ehl(p, 0.31, n_nodes=400)
    fine = solve_ehl(p, 0.31, n_nodes=1600, scheme="fv")
    assert fitted.scheme == "fitted" and fine.scheme == "fv"
    assert fitted.mu == pytest.approx(fine.mu, rel=1e-3)
    assert not ehl._wiggles(fitted.film_height)


def test_wiggle_detector():
    saw = np.array([1.0, 2.0, 1.0, 2.0, 1.0, 2.0, 1.0])
    dip = np.array([5.0, 4.0, 2.0, 2.8, 2.69, 2.716, 2.711])
    assert ehl._wiggles(saw) and not ehl._wiggles(dip)
    assert not ehl._wiggles(np.linspace(1.0, 2.0, 10))


def test_initial_solution_warm_start():
    a = solve_ehl(P, 1.0, n_nodes=120)
    b = solve_ehl(P, 1.2, n_nodes=120, initial=a)
    assert b.iterations <= 4
    assert b.mu < a.mu


def test_pressure_drop_lifts_the_outlet_edge():
    sol = solve_ehl(dataclasses.replace(P, dp=5e4), 1.0, n_nodes=150)
    assert sol.pressure_fluid[0] == pytest.approx(5e4)
    assert sol.film_height[0] > solve_ehl(P, 1.0, n_nodes=150).film_height[0]


def test_stribeck_falls_and_plots(tmp_path):
    pytest.importorskip("matplotlib")
    curve = stribeck(P, np.geomspace(0.01, 10.0, 8), n_nodes=150)
    assert np.all(np.diff(curve.mu) < 0)
    assert np.allclose(curve.lubrication, P.eta * curve.speed / P.fwall)
    assert np.allclose(curve.mu, curve.mu_asperity + curve.mu_fluid)
    path = plot_stribeck(curve, tmp_path / "s.png")
    assert path.stat().st_size > 1000


def test_thesis_scheme_agrees_and_fixed_point_reaches_it():
    from pigfem.lubrication.fixed_point import fixed_point_solve

    fv = solve_ehl(P, 0.31, n_nodes=120)
    th = solve_ehl(P, 0.31, n_nodes=120, scheme="thesis")
    assert th.mu == pytest.approx(fv.mu, rel=5e-3)
    # the budget is only a cap (about 0.5 s needed); generous so a slow machine cannot fail it
    fp = fixed_point_solve(P, 0.31, n_nodes=120, time_budget=60.0)
    assert fp.converged and fp.imbalance < 1.0
    np.testing.assert_allclose(fp.film_height, th.film_height, rtol=1e-4)


def test_fixed_point_time_budget_is_reported():
    from pigfem.lubrication.fixed_point import fixed_point_solve

    fp = fixed_point_solve(P, 10.0, n_nodes=100, time_budget=0.05)
    assert not fp.converged
    assert fp.runtime_s >= 0.05 and fp.iterations > 0 and np.isfinite(fp.imbalance)
