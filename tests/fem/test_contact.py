"""Unit tests of rigid-obstacle contact (pigfem.fem.contact)."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("skfem")
pytest.importorskip("gmsh")

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.core.materials import LinearElastic
from pigfem.fem.contact import RigidContact, RigidCylinder, RigidFlat, solve_contact
from pigfem.fem.solid import Fix, SolidProblem
from pigfem.mesh.geometry import rectangle_mesh

E, NU = 10.0e6, 0.3
#: uniform states are reproduced exactly by P2; the rest is the Uzawa multiplier
#: tolerance (1e-6 of the peak pressure) and Newton's residual tolerance
EXACT = 1e-6
#: a coordinate that should vanish on the 1 m block: round-off of the node positions
LENGTH_ROUND_OFF = 1e-12 * 1.0
#: force balance of a converged solve, and the penalty law p = eps g at the solution:
#: Newton's residual tolerance
NEWTON_BALANCE = 1e-9
#: central differences of a piecewise-linear contact force: O(h^2) away from the kinks
FD_TOL = 1e-5


def _block(kinematics="plane_strain", conditions=()):
    m = rectangle_mesh(1.0, 0.5, 0.25).mesh
    return SolidProblem(
        m, LinearElastic(E, NU), kinematics=kinematics, order=2, conditions=conditions
    )


def test_block_on_flat_uniform_pressure():
    delta, H = 1e-3, 0.5
    pb = _block(
        conditions=[Fix("y", -delta, boundary="top", ramp=True), Fix("x", 0.0, point=(0.0, 0.5))]
    )
    c = RigidContact(pb, "bottom", RigidFlat())
    sol, _ = solve_contact(pb, [c], 1.0)
    st = c.state(sol.x, 1.0)
    p_exact = E / (1 - NU**2) * delta / H
    # small-strain stress is per reference area; the Cauchy pressure is per current area,
    # which the block widens by the lateral strain nu / (1 - nu) x delta / H
    assert np.allclose(c.nominal_pressure(sol.x, 1.0), p_exact, rtol=EXACT)
    widen = 1.0 + NU / (1 - NU) * delta / H
    assert np.allclose(st.pressure, p_exact / widen, rtol=EXACT)
    assert st.normal_force == pytest.approx(p_exact * 1.0, rel=EXACT)
    # the left edge stays at x = 0 (fixed point on it, uniform strain)
    assert st.extent == pytest.approx((0.0, widen), rel=EXACT, abs=LENGTH_ROUND_OFF)
    assert st.penetration <= EXACT * delta
    assert -pb.reaction(sol, boundary="top", component="y") == pytest.approx(
        st.normal_force, rel=NEWTON_BALANCE
    )


@pytest.mark.parametrize("smoothing", [0.0, 1e-4])
def test_pure_penalty_penetrates_by_p_over_eps(smoothing):
    pb = _block(
        conditions=[Fix("y", -1e-3, boundary="top", ramp=True), Fix("x", 0.0, point=(0.0, 0.5))]
    )
    c = RigidContact(pb, "bottom", RigidFlat(), augmented=False, penalty=1e10, smoothing=smoothing)
    sol, uzawa = solve_contact(pb, [c], 1.0)
    st = c.state(sol.x, 1.0)
    assert uzawa == 0
    # a penetration of microns: abs=0, or 1e-12 m would decide instead of rel
    assert st.penetration == pytest.approx(
        c.nominal_pressure(sol.x, 1.0).max() / 1e10, rel=NEWTON_BALANCE, abs=0
    )


def test_pipe_wall_compresses_a_solid_cylinder_uniformly():
    # sigma_rr = sigma_tt = E eps / (1 - nu), sigma_zz = 0: p = E d / (R (1 - nu))
    d, R = 1e-3, 1.0
    pb = _block("axisymmetric", [Fix("r", 0.0, boundary="left"), Fix("z", 0.0, boundary="bottom")])
    c = RigidContact(pb, "right", RigidCylinder(R - d, start=R))
    sol, _ = solve_contact(pb, [c], 1.0)
    st = c.state(sol.x, 1.0)
    p_exact = E * (d / R) / (1 - NU)
    # nominal pressure per reference area; the Cauchy one per current area (r shrinks)
    assert st.normal_force == pytest.approx(p_exact * R * 0.5, rel=1e-5)
    assert c.obstacle.radius_at(0.5) == pytest.approx(R - d / 2)


def test_friction_tangent_is_consistent_and_forces_balance():
    pb = _block(
        conditions=[Fix("y", -1e-3, boundary="top", ramp=True), Fix("x", 0.0, boundary="top")]
    )
    c = RigidContact(pb, "bottom", RigidFlat(), mu=0.4, slip=(-1.0, 0.0))
    sol, _ = solve_contact(pb, [c], 1.0)
    assert pb.tangent_error(sol.x, 1.0) < FD_TOL
    st = c.state(sol.x, 1.0)
    fx = pb.reaction(sol, boundary="top", component="x")
    assert st.tangential_force == pytest.approx(0.4 * st.normal_force)
    assert fx == pytest.approx(0.4 * st.normal_force, rel=1e-8)


def test_no_contact_gives_zero_force():
    pb = _block(
        conditions=[
            Fix("y", 1e-3, boundary="top", ramp=True),
            Fix("x", 0.0, point=(0.0, 0.5)),
            Fix("y", 1e-3, boundary="bottom", ramp=True),
        ]
    )
    c = RigidContact(pb, "bottom", RigidFlat())
    sol, _ = solve_contact(pb, [c], 1.0)
    st = c.state(sol.x, 1.0)
    assert st.normal_force == 0.0 and st.length == 0.0 and st.penetration == 0.0


def test_uzawa_limit_is_a_named_error():
    pb = _block(
        conditions=[Fix("y", -1e-3, boundary="top", ramp=True), Fix("x", 0.0, point=(0.0, 0.5))]
    )
    c = RigidContact(pb, "bottom", RigidFlat(), penalty=1e3)
    with pytest.raises(ConvergenceError, match="Uzawa"):
        solve_contact(pb, [c], 1.0, max_uzawa=2)


@pytest.mark.parametrize(
    "make",
    [
        lambda: RigidFlat(normal=(0.0, 2.0)),
        lambda: RigidFlat(point=(np.nan, 0.0)),
        lambda: RigidCylinder(-1.0),
        lambda: RigidCylinder(1.0, start=0.0),
    ],
)
def test_bad_obstacles(make):
    with pytest.raises(InputError):
        make()


@pytest.mark.parametrize(
    "kwargs",
    [
        {"mu": -0.1},
        {"mu": 0.3},
        {"mu": 0.3, "slip": (0.0, 1.0)},
        {"mu": 0.3, "slip": (2.0, 0.0)},
        {"penalty": 0.0},
        {"smoothing": -1.0},
        {"obstacle": "flat"},
        {"obstacle": RigidCylinder(1.0)},
    ],
)
def test_bad_contact_input(kwargs):
    pb = _block()
    obstacle = kwargs.pop("obstacle", RigidFlat())
    with pytest.raises(InputError):
        RigidContact(pb, "bottom", obstacle, **kwargs)


def test_state_force_must_be_callable():
    with pytest.raises(InputError):
        _block().add_state_force(3.0)
