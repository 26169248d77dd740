"""Derived fields of a solved :class:`~pigfem.fem.solid.SolidProblem`: Cauchy stress,
von Mises stress and vertex values, for reports and renders."""

from __future__ import annotations

import numpy as np

__all__ = ["cauchy_stress", "vertex_displacement", "vertex_field", "von_mises"]


def cauchy_stress(problem, x) -> np.ndarray:
    """Cauchy stress [Pa] at the quadrature points, shape ``(3, 3, ne, nq)``.

    Notes
    -----
    :math:`\\sigma = J^{-1} P F^T`; for the small-strain model ``P`` is already the (linear)
    stress and is only symmetrized. The mixed form adds its pressure field ``p dg/dF``.
    """
    from pigfem.fem.constitutive import det3

    F = problem.forms.deformation_gradient(x)
    model = problem.model
    if problem.forms.mixed:
        _, P, _ = model.deviatoric(F, tangent=False)
        _, G, _ = model.volumetric(F, tangent=False)
        P = P + problem.forms.pressure_qp(x) * G
    else:
        P = model.stress(F)
    if getattr(model, "small_strain", False):
        return 0.5 * (P + np.swapaxes(P, 0, 1))
    return np.einsum("iJ...,kJ...->ik...", P, F) / det3(F)


def von_mises(sigma) -> np.ndarray:
    """Von Mises equivalent stress [Pa] of stresses ``(3, 3, ...)``."""
    dev = sigma - np.trace(sigma)[None, None] / 3.0 * np.eye(3).reshape(
        (3, 3) + (1,) * (sigma.ndim - 2)
    )
    return np.sqrt(1.5 * np.einsum("ij...,ij...->...", dev, dev))


def vertex_field(problem, values_qp) -> np.ndarray:
    """A quadrature-point field ``(ne, nq)`` as P1 values at the mesh vertices (L2 projection)."""
    from skfem import ElementTriP1

    b1 = problem.ubasis.with_element(ElementTriP1())
    return b1.project(values_qp)


def vertex_displacement(problem, x) -> np.ndarray:
    """Displacement ``(2, n_vertices)`` [m] at the mesh vertices."""
    from skfem import ElementTriP2

    split = problem.ubasis.split_indices()
    nodal = problem.ubasis.with_element(ElementTriP2()).nodal_dofs[0]
    return np.vstack([x[split[0]][nodal], x[split[1]][nodal]])
