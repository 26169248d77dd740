"""Interior displacement and stress of a BEM solution (pigfem.bem.interior)."""

import numpy as np
import pytest

from pigfem.bem.assembly import BoundaryConditions, solve
from pigfem.bem.geometry import polygon_mesh
from pigfem.bem.interior import interior_displacement, interior_stress
from pigfem.core.errors import GeometryError

#: quadrature-level accuracy of the BEM on fields it represents exactly (here u = const)
PATCH_TOL = 1e-6


def test_points_outside_or_too_near_the_boundary_raise_named_errors():
    mesh = polygon_mesh([[0, 0], [1, 0], [1, 1], [0, 1]], 4)
    bc = BoundaryConditions(np.ones((mesh.n_nodes, 2), bool), np.zeros((mesh.n_nodes, 2)))
    sol = solve(mesh, bc, 1.0, 0.3)
    with pytest.raises(GeometryError, match="inside"):
        interior_displacement(sol, [[2.0, 0.5]])
    with pytest.raises(GeometryError, match="element lengths"):
        interior_stress(sol, [[0.5, 1e-12]])


def test_rigid_translation_is_reproduced_inside_without_stress():
    E, L = 1000.0, 2.0
    mesh = polygon_mesh([[0, 0], [L, 0], [L, 1], [0, 1]], 6)
    u0 = np.array([0.3, -0.1])
    bc = BoundaryConditions(np.ones((mesh.n_nodes, 2), bool), np.tile(u0, (mesh.n_nodes, 1)))
    sol = solve(mesh, bc, E, 0.3)
    stress_scale = E * np.abs(u0).max() / L  # what a strain of |u0| / L would give
    np.testing.assert_allclose(sol.t, 0.0, atol=PATCH_TOL * stress_scale)
    pts = np.array([[1.0, 0.5], [0.1, 0.9], [1.9, 0.05]])
    np.testing.assert_allclose(
        interior_displacement(sol, pts), np.tile(u0, (3, 1)), atol=PATCH_TOL * np.abs(u0).max()
    )
    np.testing.assert_allclose(interior_stress(sol, pts), 0.0, atol=PATCH_TOL * stress_scale)
