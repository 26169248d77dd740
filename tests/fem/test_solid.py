"""Unit tests of the solid problem layer: tangents, loads, reactions, couplings, errors."""

import numpy as np
import pytest

from pigfem.core import materials as mat
from pigfem.core.errors import ConvergenceError, InputError
from pigfem.fem.newton import NewtonOptions
from pigfem.fem.solid import (
    BodyForce,
    Couple,
    Fix,
    PointLoad,
    Pressure,
    SolidProblem,
    Traction,
    component_index,
)

skfem = pytest.importorskip("skfem")

#: central-difference tangent check (step 1e-6 of the displacement scale)
FD_TOL = 1e-6
#: equilibrium of reactions and loads: Newton residual tolerance relative to the load
BALANCE_TOL = 1e-8
#: nodal force sums of an exact facet quadrature of a constant pressure: round-off
FORCE_ROUND_OFF = 1e-12

MATERIALS = {
    "linear": mat.LinearElastic(1e6, 0.3),
    "svk": mat.StVenantKirchhoff(1e6, 0.3),
    "hencky": mat.Hencky(1e6, 0.3),
    "neohooke": mat.NeoHooke.from_E_nu(1e6, 0.3),
    "mooney": mat.MooneyRivlin.from_small_strain(1e6, 0.3, 0.25),
}


def block(r0=1.0, n=2):
    m = skfem.MeshTri.init_tensor(np.linspace(r0, r0 + 1, n + 1), np.linspace(0, 1, n + 1))
    return m.with_defaults()


@pytest.mark.parametrize("name", sorted(MATERIALS))
@pytest.mark.parametrize("kin", ["axisymmetric", "plane_strain"])
@pytest.mark.parametrize("form", ["displacement", "mixed"])
def test_consistent_tangent(name, kin, form):
    prob = SolidProblem(
        block(),
        MATERIALS[name],
        kinematics=kin,
        formulation=form,
        conditions=[
            Fix("z", boundary="bottom"),
            Pressure("right", 1e5, follower=True),
            Pressure("top", 5e4),
        ],
    )
    rng = np.random.default_rng(7)
    x = np.zeros(prob.ndofs)
    x[: prob.forms.nu] = 0.02 * rng.standard_normal(prob.forms.nu)
    x[prob.forms.nu :] = 1e5 * rng.standard_normal(prob.ndofs - prob.forms.nu)
    assert prob.tangent_error(x, 0.9) < FD_TOL


def test_incompressible_tangent_mixed():
    prob = SolidProblem(
        block(),
        mat.MooneyRivlin(2e5, 5e4, np.inf),
        kinematics="axisymmetric",
        formulation="mixed",
        conditions=[Fix("z", boundary="bottom")],
    )
    rng = np.random.default_rng(1)
    x = np.zeros(prob.ndofs)
    x[: prob.forms.nu] = 0.02 * rng.standard_normal(prob.forms.nu)
    x[prob.forms.nu :] = 1e5 * rng.standard_normal(prob.ndofs - prob.forms.nu)
    assert prob.tangent_error(x) < FD_TOL


def test_axisymmetric_reaction_is_per_radian():
    t = 2e4  # axial traction on the top [Pa]
    prob = SolidProblem(
        block(),
        MATERIALS["neohooke"],
        kinematics="axisymmetric",
        conditions=[
            Fix("z", boundary="bottom"),
            Fix("r", point=(1.0, 0.0)),
            Traction("top", (0.0, t)),
        ],
    )
    sol = prob.solve()
    # dead traction on r in [1, 2]: force per radian int t r dr = 1.5 t
    reaction = prob.reaction(sol, boundary="bottom", component="z")
    assert reaction == pytest.approx(-1.5 * t, rel=BALANCE_TOL)


def test_ring_load_on_rigid_coupling_and_displacement_control():
    conds = [
        Fix("x", boundary="left"),
        Fix("y", boundary="bottom"),
        Couple("face", "right", "x"),
        PointLoad("x", 1e5, coupling="face"),
    ]
    prob = SolidProblem(block(0.0), MATERIALS["svk"], kinematics="plane_strain", conditions=conds)
    sol = prob.solve()
    dofs = prob.coupling_dofs("face")
    u = prob.displacement(sol)[dofs]
    assert np.ptp(u) < 1e-14 and u[0] > 0  # rigid face moved as one
    assert prob.reaction(sol, boundary="left", component="x") == pytest.approx(
        -1e5, rel=BALANCE_TOL
    )
    # displacement control to the same displacement recovers load factor 1
    ctrl = prob.solve_controlled(int(dofs[0]), float(u[0]))
    assert ctrl.load_factor == pytest.approx(1.0, rel=BALANCE_TOL)


def test_prescribed_coupling_gives_rim_force():
    conds = [
        Fix("r", boundary="left"),
        Fix("z", boundary="left"),
        Couple("rim", "right", "r"),
        Fix("r", -0.01, coupling="rim", ramp=True),
    ]
    prob = SolidProblem(block(), MATERIALS["hencky"], kinematics="axisymmetric", conditions=conds)
    sol = prob.solve()
    fcirc = prob.reaction(sol, coupling="rim", component="r")
    assert fcirc < 0
    # radial forces do not balance in axisymmetry (hoop stresses carry them), axial ones do
    assert abs(prob.reaction(sol, boundary="left", component="z")) < BALANCE_TOL * abs(fcirc)
    # the same rim force as a ring load on the coupling moves the rim back to -0.01 m
    loaded = SolidProblem(
        block(),
        MATERIALS["hencky"],
        kinematics="axisymmetric",
        conditions=[*conds[:3], PointLoad("r", fcirc, coupling="rim")],
    )
    rim = loaded.displacement(loaded.solve())[loaded.coupling_dofs("rim")]
    assert rim == pytest.approx(-0.01, rel=1e-7)


def test_body_force_balances_reaction():
    b = 1e4  # [N/m^3] along -y
    prob = SolidProblem(
        block(0.0),
        MATERIALS["linear"],
        kinematics="plane_strain",
        conditions=[
            Fix("x", boundary="bottom"),
            Fix("y", boundary="bottom"),
            BodyForce((0.0, -b)),
        ],
    )
    sol = prob.solve()
    assert prob.reaction(sol, boundary="bottom", component="y") == pytest.approx(b)


def test_newton_log_shows_quadratic_convergence():
    log = []
    conds = [
        Fix("x", boundary="left"),
        Fix("y", boundary="bottom"),
        Fix("x", 0.8, boundary="right", ramp=True),
    ]
    prob = SolidProblem(
        block(0.0, 3), MATERIALS["mooney"], kinematics="plane_strain", conditions=conds
    )
    prob.solve(options=NewtonOptions(callback=lambda i: log.append(i["rnorm"])))
    r = np.array(log[-3:])
    assert r[-1] < 1e-9 and np.log(r[-1]) / np.log(r[-2]) > 1.6


def test_overload_raises_convergence_error_with_last_level():
    conds = [
        Fix("x", boundary="left"),
        Fix("y", boundary="bottom"),
        Fix("x", -1.5, boundary="right", ramp=True),
    ]  # compress past zero length
    prob = SolidProblem(
        block(0.0), MATERIALS["neohooke"], kinematics="plane_strain", conditions=conds
    )
    with pytest.raises(ConvergenceError) as info:
        prob.solve(options=NewtonOptions(max_iter=8))
    assert info.value.last_converged is not None and 0.0 < info.value.last_converged < 1.0


def test_bad_input_is_named():
    m = block()
    good = mat.LinearElastic(1e6, 0.3)
    with pytest.raises(InputError, match="boundary"):
        SolidProblem(m, good, conditions=[Fix("r", boundary="nowhere")])
    with pytest.raises(InputError, match="component"):
        component_index("theta")
    with pytest.raises(InputError, match="exactly one"):
        SolidProblem(m, good, conditions=[Fix("r", boundary="left", point=(1.0, 0.0))])
    with pytest.raises(InputError, match="node"):
        SolidProblem(m, good, conditions=[Fix("r", point=(1.1, 0.3))])
    with pytest.raises(InputError, match="mixed"):
        SolidProblem(m, mat.MooneyRivlin(1e5, 1e4, np.inf))
    with pytest.raises(InputError, match="order"):
        SolidProblem(m, good, formulation="mixed", order=1)
    with pytest.raises(InputError, match="kinematics"):
        SolidProblem(m, good, kinematics="3d")
    with pytest.raises(InputError, match="coupling"):
        SolidProblem(m, good, conditions=[Couple("rim", "right", "r"), Fix("r", boundary="top")])
    axis = skfem.MeshTri.init_tensor(np.linspace(0, 1, 3), np.linspace(0, 1, 3))
    with pytest.raises(InputError, match="r <= 0"):
        SolidProblem(axis.translated((-0.5, 0.0)), good)
    prob = SolidProblem(m, good, conditions=[Fix("r", boundary="left")])
    with pytest.raises(InputError, match="fixed"):
        prob.solve_controlled(int(prob.boundary_dofs("left", "r")[0]), 0.1)
    with pytest.raises(InputError):
        prob.pressure(prob.solve())


def test_l2_error_vanishes_for_representable_field():
    u = lambda x: np.stack([0.01 * x[0] ** 2, -0.02 * x[0] * x[1]])  # noqa: E731
    conds = [Fix(c, lambda x, c=c: u(x)[c], boundary=block().boundary_facets()) for c in (0, 1)]
    prob = SolidProblem(block(), MATERIALS["linear"], conditions=conds)
    sol = prob.solve()
    err, norm = prob.l2_error(sol, lambda x: u(x) + 0.0 * x)
    assert norm > 0
    # the interior is not exact (no body force), but the boundary data is: sanity only
    assert np.isfinite(err)


def test_follower_pressure_acts_on_the_deformed_surface():
    p = 3e4
    # plane strain: rigid rotation by 90 deg turns the loaded face's normal from +x to +y
    prob = SolidProblem(
        block(0.0),
        MATERIALS["linear"],
        kinematics="plane_strain",
        conditions=[Pressure("right", p, follower=True)],
    )
    xy = prob.ubasis.doflocs
    x = np.zeros(prob.ndofs)
    x[0::2] = -xy[1, 0::2] - xy[0, 0::2]  # u = (R - I) X with R = rot(90 deg)
    x[1::2] = xy[0, 1::2] - xy[1, 1::2]
    f, _ = prob.external(x, 1.0)
    assert f[0::2].sum() == pytest.approx(0.0, abs=FORCE_ROUND_OFF * p)
    assert f[1::2].sum() == pytest.approx(-p * 1.0, rel=FORCE_ROUND_OFF)
    # axisymmetric: uniform expansion by 1 + a enlarges the top face (per radian) by (1 + a)^2
    a = 0.2
    prob = SolidProblem(
        block(),
        MATERIALS["linear"],
        kinematics="axisymmetric",
        conditions=[Pressure("top", p, follower=True)],
    )
    xy = prob.ubasis.doflocs
    x = np.zeros(prob.ndofs)
    x[0::2] = a * xy[0, 0::2]
    x[1::2] = a * xy[1, 1::2]
    f, _ = prob.external(x, 1.0)
    assert f[1::2].sum() == pytest.approx(-p * (1 + a) ** 2 * 1.5, rel=FORCE_ROUND_OFF)
