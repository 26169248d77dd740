"""The BEM assembly and solve (pigfem.bem.assembly): Stokes flow, patch test, free term,
the singular integral in closed form, bad material and conditions."""

import numpy as np
import pytest

from pigfem.bem.assembly import BoundaryConditions, _singular_G, assemble, solve
from pigfem.bem.geometry import polygon_mesh
from pigfem.bem.interior import boundary_value, interior_displacement, interior_stress
from pigfem.bem.kelvin import kelvin_U
from pigfem.bem.quadrature import integrate_pairs, pair_rule
from pigfem.core.errors import InputError

#: Poiseuille flow, 8 linear elements over the channel: second-order error, measured 1.0e-3
POISEUILLE_TOL = 2e-3
#: quadrature-level accuracy of the BEM on fields it represents exactly (linear u, const t)
PATCH_TOL = 1e-6
#: interior displacements of the patch test (about 2e-3 m), down to 1e-3 from the edge:
#: near-singular quadrature
PATCH_INTERIOR_ATOL = 1e-8
#: graded Gauss quadrature of the log-singular kernel integral against its closed form
SINGULAR_ATOL = 1e-8


def test_poiseuille_flow_by_the_bem_at_half():
    # plane Poiseuille flow: the BEM at nu = 0.5 with E = 3 eta is Stokes flow
    eta, H, L, dpdx = 2e-3, 1.0, 3.0, -0.5
    mesh = polygon_mesh([[0, 0], [L, 0], [L, H], [0, H]], [13, 9, 13, 9])

    def vel(p):
        y = p[:, 1]
        return np.stack([-dpdx / (2 * eta) * y * (H - y), 0 * y], axis=1)

    def stress(p):
        x, y = p[:, 0], p[:, 1]
        s = np.zeros((len(p), 2, 2))
        s[:, 0, 0] = s[:, 1, 1] = -(dpdx * x)
        s[:, 0, 1] = s[:, 1, 0] = -dpdx / 2 * (H - 2 * y)
        return s

    t_ex = np.einsum("nij,nj->ni", stress(mesh.nodes), mesh.normals)
    bc = BoundaryConditions(np.ones((mesh.n_nodes, 2), bool), vel(mesh.nodes))
    outlet = mesh.nodes_on(1)
    sol = solve(mesh, bc.with_traction(outlet, t_ex[outlet]), 3 * eta, 0.5)
    umax = np.abs(vel(mesh.nodes)).max()
    assert np.abs(sol.u - vel(mesh.nodes)).max() < POISEUILLE_TOL * umax
    walls = mesh.nodes_on([0, 2])
    tmax = np.abs(t_ex).max()
    assert np.abs(sol.t[walls] - t_ex[walls]).max() < 10 * POISEUILLE_TOL * tmax
    pts = np.array([[1.5, 0.5], [1.0, 0.25]])
    np.testing.assert_allclose(interior_displacement(sol, pts), vel(pts), atol=0.01 * umax)


@pytest.mark.parametrize("nu", [0.3, 0.5])
def test_patch_test_mixed_conditions(nu):
    E = 1000.0
    G = E / (2 * (1 + nu))
    eps = np.array([[1e-3, 2e-4], [2e-4, -1e-3 if nu == 0.5 else -5e-4]])
    p = 3.0 if nu == 0.5 else -2 * G * nu / (1 - 2 * nu) * np.trace(eps)
    sig = -p * np.eye(2) + 2 * G * eps
    mesh = polygon_mesh([[0, 0], [2, 0], [2.5, 1], [0, 1.2]], [5, 4, 6, 3], grading=[3, 1, 1, 1])
    t_ex = np.einsum("ij,nj->ni", sig, mesh.normals)
    u_ex = mesh.nodes @ eps.T
    bc = BoundaryConditions(np.ones((mesh.n_nodes, 2), bool), u_ex)
    bc = bc.with_traction(mesh.nodes_on(2), t_ex[mesh.nodes_on(2)])
    bc = bc.with_traction(mesh.nodes_on(3), t_ex[mesh.nodes_on(3), 1], component=1)
    sol = solve(mesh, bc, E, nu)
    assert np.abs(sol.t - t_ex).max() < PATCH_TOL * np.abs(sig).max()
    assert np.abs(sol.u - u_ex).max() < PATCH_TOL * np.abs(u_ex).max()
    pts = np.array([[1.0, 0.5], [0.2, 0.9], [1.0, 1e-3]])
    np.testing.assert_allclose(
        interior_displacement(sol, pts), pts @ eps.T, atol=PATCH_INTERIOR_ATOL
    )
    np.testing.assert_allclose(
        interior_stress(sol, pts), np.broadcast_to(sig, (3, 2, 2)), atol=1e-5 * np.abs(sig).max()
    )
    np.testing.assert_allclose(
        boundary_value(sol, sol.u, [[2.0, 0.0], [1.0, 0.0]]),
        np.array([[2.0, 0.0], [1.0, 0.0]]) @ eps.T,
        atol=1e-9,
    )


def test_free_term_on_a_straight_edge_is_one_half():
    mesh = polygon_mesh([[0, 0], [4, 0], [4, 1], [0, 1]], [41, 11, 41, 11])
    mats = assemble(mesh, 0.3)
    i = 20  # middle of the bottom edge, uniform elements on both sides
    block = mats.H[2 * i : 2 * i + 2, 2 * i : 2 * i + 2]
    np.testing.assert_allclose(block, 0.5 * np.eye(2), atol=1e-10)


def test_singular_log_integral_closed_form_matches_graded_quadrature():
    mesh = polygon_mesh([[0, 0], [1, 0], [1, 1], [0, 1]], 4, grading=2.0)
    elems = np.array([0, 1, 2])
    own = np.array([0, 1, 0])  # a corner (discontinuous) node and two continuous ones
    x0 = mesh.nodes[mesh.conn[elems, own]]
    xf = mesh.xi[elems, own]
    xq, wq = pair_rule("near", xf)
    num = integrate_pairs(mesh, x0, elems, xq, wq, lambda r, n: kelvin_U(r, 0.4, 3.0))
    exact = _singular_G(mesh, elems, own, 0.4, 3.0)
    np.testing.assert_allclose(exact, num, atol=SINGULAR_ATOL)


def test_bad_material_and_conditions_raise_named_errors():
    mesh = polygon_mesh([[0, 0], [1, 0], [1, 1], [0, 1]], 4)
    bc = BoundaryConditions(np.ones((mesh.n_nodes, 2), bool), np.zeros((mesh.n_nodes, 2)))
    with pytest.raises(InputError, match="Poisson"):
        solve(mesh, bc, 1.0, 0.6)
    with pytest.raises(InputError, match="Young"):
        solve(mesh, bc, -1.0, 0.3)
    with pytest.raises(InputError, match="singular"):
        solve(mesh, BoundaryConditions.traction_free(mesh.n_nodes), 1.0, 0.3)
    with pytest.raises(InputError, match="shape"):
        solve(mesh, BoundaryConditions.traction_free(3), 1.0, 0.3)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_solve_system_refuses_non_finite_and_empty_systems(bad):
    from pigfem.bem.assembly import solve_system

    A = np.eye(4) + 0.1
    x = solve_system(A, np.ones(4))
    assert np.allclose(A @ x, 1.0, rtol=0.0, atol=1e-12)
    A[2, 1] = bad
    with pytest.raises(InputError, match="non-finite"):
        solve_system(A, np.ones(4))
    A[:, 1] = 0.0
    with pytest.raises(InputError, match="empty column"):
        solve_system(A, np.ones(4))
