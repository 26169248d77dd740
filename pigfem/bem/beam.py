"""BEM solution of the end-loaded plane-strain cantilever (thesis Ch. 6, Table 6.1).

The beam and its exact elasticity solution are in :mod:`pigfem.analytical.cantilever`. Two
versions of the problem:

- ``"thesis"``: the thesis's boundary conditions (clamped face ``x = 0`` fixed in ``x`` at
  every node and in ``y`` at its mid node only, uniform shear traction ``P/h`` at ``x = L``),
  compared with the Bernoulli deflection ``P L^3 / (3 E* I)`` as the thesis did;
- ``"exact"``: boundary data from the exact elasticity solution of the end-loaded cantilever
  (Timoshenko & Goodier 1970, Sec. 21; plane strain through ``E -> E/(1-nu^2)``,
  ``nu -> nu/(1-nu)``): displacement on the clamped face, the exact parabolic shear traction
  at the loaded end, free top and bottom. The exact solution is a cubic polynomial, so the
  tip deflection error is pure discretization error.

"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from pigfem.analytical.cantilever import (
    TABLE_6_1,
    CantileverProblem,
    exact_displacement,
    exact_stress,
    tip_deflection,
)
from pigfem.bem.assembly import BemSolution, BoundaryConditions, solve
from pigfem.bem.geometry import BoundaryMesh, polygon_mesh
from pigfem.bem.interior import boundary_value
from pigfem.core.errors import InputError

__all__ = [
    "TABLE_6_1",
    "CantileverProblem",
    "CantileverResult",
    "cantilever_mesh",
    "exact_boundary_conditions",
    "exact_displacement",
    "exact_stress",
    "solve_cantilever",
    "thesis_boundary_conditions",
    "tip_deflection",
]


def cantilever_mesh(pb: CantileverProblem, nodes: int) -> BoundaryMesh:
    """Uniform boundary mesh of about ``nodes`` nodes (edge counts proportional to length).

    The end edges get an odd count so that a node sits at mid height (the thesis's support).
    """
    nodes = int(nodes)
    if nodes < 12:
        raise InputError(f"the cantilever needs at least 12 boundary nodes, got {nodes}")
    per = 2.0 * (pb.L + pb.h)
    n_long = max(2, round(nodes * pb.L / per))
    n_end = max(3, round(nodes * pb.h / per))
    n_end += 1 - n_end % 2
    c = pb.h / 2.0
    verts = [[0.0, -c], [pb.L, -c], [pb.L, c], [0.0, c]]
    return polygon_mesh(verts, [n_long, n_end, n_long, n_end])


def exact_boundary_conditions(
    pb: CantileverProblem, mesh: BoundaryMesh, clamp: str = "face"
) -> BoundaryConditions:
    """Exact displacement on the clamped face, exact tractions elsewhere (edges 0-2)."""
    nrm = mesh.normals
    t = np.einsum("nij,nj->ni", exact_stress(pb, mesh.nodes), nrm)
    bc = BoundaryConditions.traction_free(mesh.n_nodes).with_traction(np.arange(mesh.n_nodes), t)
    clamp_nodes = mesh.nodes_on(3)
    u_clamp = exact_displacement(pb, mesh.nodes[clamp_nodes], clamp)
    return bc.with_displacement(clamp_nodes, u_clamp)


def thesis_boundary_conditions(pb: CantileverProblem, mesh: BoundaryMesh) -> BoundaryConditions:
    """Thesis Ch. 6: ``u_x = 0`` on the clamp, ``u_y = 0`` at its mid node, ``P/h`` at L."""
    clamp_nodes = mesh.nodes_on(3)
    mid = clamp_nodes[np.argmin(np.abs(mesh.nodes[clamp_nodes, 1]))]
    bc = BoundaryConditions.traction_free(mesh.n_nodes)
    bc = bc.with_traction(mesh.nodes_on(1), -pb.P / pb.h, component=1)
    bc = bc.with_displacement(clamp_nodes, 0.0, component=0)
    return bc.with_displacement(mid, 0.0, component=1)


@dataclass(frozen=True)
class CantileverResult:
    """One BEM cantilever solve.

    Attributes
    ----------
    nodes : int
        Boundary nodes.
    tip_deflection : float
        BEM downward deflection of ``(L, 0)`` [m].
    reference : float
        Exact (``"exact"``) or Bernoulli (``"thesis"``) deflection [m].
    reference_name : str
        ``"exact"`` or ``"bernoulli"``.
    rel_error : float
        ``|tip - reference| / reference``.
    runtime_s : float
        Assembly and solve time [s].
    """

    nodes: int
    tip_deflection: float
    reference: float
    reference_name: str
    rel_error: float
    runtime_s: float
    solution: BemSolution | None = None


def solve_cantilever(
    nodes: int,
    bcs: str = "exact",
    pb: CantileverProblem = TABLE_6_1,
    clamp: str = "face",
) -> CantileverResult:
    """Solve the cantilever with the BEM and compare the tip deflection with its reference.

    Parameters
    ----------
    nodes : int
        About this many boundary nodes.
    bcs : {"exact", "thesis"}
        Exact-solution boundary data (reference: exact tip deflection) or the thesis's
        conditions (reference: Bernoulli, as the thesis).
    pb : CantileverProblem
        Default: Table 6.1.
    clamp : {"face", "axis"}
        Rotation convention of the exact solution.

    Returns
    -------
    CantileverResult

    Examples
    --------
    With exact boundary data the error is pure discretization error, 1.6 % at 98 nodes:

    >>> from pigfem.bem.beam import solve_cantilever
    >>> r = solve_cantilever(96)
    >>> print(f"{r.nodes} nodes: tip {r.tip_deflection:.3e} m, exact {r.reference:.3e} m")
    98 nodes: tip 3.911e-05 m, exact 3.975e-05 m
    >>> r.rel_error < 0.02
    True
    """
    t0 = time.perf_counter()
    mesh = cantilever_mesh(pb, nodes)
    if bcs == "exact":
        bc = exact_boundary_conditions(pb, mesh, clamp)
        ref, name = tip_deflection(pb, "exact", clamp), "exact"
    elif bcs == "thesis":
        bc = thesis_boundary_conditions(pb, mesh)
        ref, name = tip_deflection(pb, "bernoulli"), "bernoulli"
    else:
        raise InputError(f"bcs must be 'exact' or 'thesis', got {bcs!r}")
    sol = solve(mesh, bc, pb.E, pb.nu)
    tip = float(-boundary_value(sol, sol.u, [[pb.L, 0.0]])[0, 1])
    dt = time.perf_counter() - t0
    return CantileverResult(mesh.n_nodes, tip, ref, name, abs(tip - ref) / ref, dt, sol)
