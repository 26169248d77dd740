"""Stiff and extreme inputs of the BEM: nu = 0.5, 1:100 elements, near-boundary points, L/h = 50.

Each entry converges with sane output or stops with a named error. Two of them are also
measured against the exact cantilever solution: the slender beam (second order, so the
error at a fixed node count grows with L/h) and the stress at interior points 1e-3 element
lengths from the boundary (the graded near rule of ``pigfem.bem.quadrature``; the remaining
error there is the first-order tangential derivative of the linear boundary data).
"""

from __future__ import annotations

from functools import cache

import numpy as np

from pigfem.verify import Case, compare, probe

NAME = "bem_stability"
#: slender beam L/h = 50 on 802 nodes (12 elements over the height): measured 5.0 %
SLENDER_NODES = {"quick": 802, "full": 1602}
SLENDER_TOL = {"quick": 0.08, "full": 0.02}  # full: measured 1.3 %
#: interior stress 1e-3 element lengths from the boundary, 388-node beam: measured 0.31 %.
#: So close to the boundary the stress is set by the tangential derivative of the linear
#: boundary interpolant, first order and position dependent (6 % on 196 nodes, 0.2 % on 776)
NEAR_TOL = 0.01
NEAR_DISTANCE = 1e-3
NEAR_NODES = 388


@cache
def _beam_error(nodes, **kw):
    from pigfem.bem.beam import CantileverProblem, solve_cantilever

    return solve_cantilever(nodes, "exact", CantileverProblem(**kw)).rel_error


@cache
def _near_stress(distance: float, nodes: int = NEAR_NODES):
    from pigfem.bem.beam import TABLE_6_1, exact_stress, solve_cantilever
    from pigfem.bem.interior import interior_stress

    sol = solve_cantilever(nodes, "exact").solution
    ell = sol.mesh.lengths.min()
    pts = np.array([[1.0, 0.5 - distance * ell], [4.0, -0.5 + distance * ell]])
    s, se = interior_stress(sol, pts), exact_stress(TABLE_6_1, pts)
    return float(np.abs(s - se).max() / np.abs(se).max())


def _graded_patch(ratio: float) -> float:
    """Linear displacement field on a rectangle whose elements jump 1:ratio at corners."""
    from pigfem.bem.assembly import BoundaryConditions, solve
    from pigfem.bem.geometry import polygon_mesh

    m = polygon_mesh([[0, 0], [2, 0], [2, 1], [0, 1]], 12, grading=[ratio, 1 / ratio] * 2)
    eps = np.array([[1e-3, 2e-4], [2e-4, -1e-3]])
    G, p = 1.0 / 3.0, 0.2
    sig = -p * np.eye(2) + 2 * G * eps
    top = m.nodes_on(2)
    t_ex = np.einsum("ij,nj->ni", sig, m.normals)
    bc = BoundaryConditions(np.ones((m.n_nodes, 2), bool), m.nodes @ eps.T)
    sol = solve(m, bc.with_traction(top, t_ex[top]), 1.0, 0.5)
    return float(np.abs(sol.t - t_ex).max() / np.abs(sig).max())


def _unconstrained():
    from pigfem.bem.assembly import BoundaryConditions, solve
    from pigfem.bem.geometry import polygon_mesh

    m = polygon_mesh([[0, 0], [1, 0], [1, 1], [0, 1]], 6)
    return solve(m, BoundaryConditions.traction_free(m.n_nodes), 1e6, 0.3).u


def compute(level: str):
    from pigfem.bem.lubrication import (
        TABLE_7_1,
        solve_lubrication,
        solve_lubrication_fixed_point,
    )

    def lub_sane(r):
        return r.fwall > 0 and r.reaction_balance < 1e-2

    def lub_describe(r):
        return f"h/sigma {r.film_height / TABLE_7_1.sigma:.3g}, fwall {r.fwall:.4g} N/m"

    stability = [
        probe(
            "bem",
            "nu = 0.5 exactly, exact-data cantilever, 194 nodes",
            lambda: _beam_error(194),
            sane=lambda e: e < 1e-2,
            describe=lambda e: f"tip error {e:.2e}",
        ),
        probe(
            "bem",
            "nu = 0.5 - 1e-12, exact-data cantilever, 194 nodes",
            lambda: _beam_error(194, nu=0.5 - 1e-12),
            sane=lambda e: e < 1e-2,
            describe=lambda e: f"tip error {e:.2e}",
        ),
        probe(
            "bem",
            "patch test, adjacent elements 1:100 at the corners, nu = 0.5",
            lambda: _graded_patch(100.0),
            sane=lambda e: e < 1e-4,
            describe=lambda e: f"traction error {e:.2e}",
        ),
        probe(
            "bem lubrication",
            "land elements graded 1:100 towards the trailing corner, 137 nodes",
            lambda: solve_lubrication(TABLE_7_1, 137, law="thesis", land_grading=100.0),
            sane=lub_sane,
            describe=lub_describe,
            iterations=lambda r: r.iterations,
        ),
        probe(
            "bem lubrication",
            "Coulomb friction on the land, mu_dry 0.91, 65 nodes",
            lambda: solve_lubrication(TABLE_7_1, 65, law="coulomb"),
            sane=lub_sane,
            describe=lub_describe,
            iterations=lambda r: r.iterations,
        ),
        probe(
            "bem",
            f"interior stress {NEAR_DISTANCE:g} element lengths from the boundary",
            lambda: _near_stress(NEAR_DISTANCE),
            sane=lambda e: e < 0.1,
            describe=lambda e: f"stress error {e:.2e}",
        ),
        probe(
            "bem",
            "interior point 1e-10 element lengths from the boundary",
            lambda: _near_stress(1e-10),
        ),
        probe(
            "bem",
            f"slender cantilever L/h = 50, {SLENDER_NODES[level]} nodes",
            lambda: _beam_error(SLENDER_NODES[level], L=50.0),
            sane=lambda e: e < 0.1,
            describe=lambda e: f"tip error {e:.2e}",
        ),
        probe("bem", "body without displacement constraints", _unconstrained),
        probe(
            "bem lubrication",
            "thesis under-relaxed fixed point (RELAX 300, h >= sigma/10), 29 nodes",
            lambda: solve_lubrication_fixed_point(TABLE_7_1, 29, relax=300.0),
            sane=lub_sane,
            describe=lub_describe,
            iterations=lambda r: r.iterations,
        ),
    ]
    err_slender = _beam_error(SLENDER_NODES[level], L=50.0)
    err_near = _near_stress(NEAR_DISTANCE)
    results = [
        compare(
            NAME,
            f"slender cantilever L/h = 50 tip deflection error, {SLENDER_NODES[level]} nodes",
            err_slender,
            0.0,
            SLENDER_TOL[level],
            kind="abs",
            resolution=float(SLENDER_NODES[level]),
            source="Timoshenko & Goodier Sec. 21",
        ),
        compare(
            NAME,
            f"interior stress error {NEAR_DISTANCE:g} element lengths from the boundary [-]",
            err_near,
            0.0,
            NEAR_TOL,
            kind="abs",
            resolution=float(NEAR_NODES),
            source="Timoshenko & Goodier Sec. 21",
        ),
    ]
    return {"results": results, "stability": stability}


CASE = Case(
    name=NAME,
    title="BEM stiff and extreme inputs: nu = 0.5, 1:100 elements, near-boundary points, L/h=50",
    source="pigfem stability matrix; Timoshenko & Goodier (1970) Sec. 21",
    description=__doc__,
    tolerance_reason=(
        "Slender beam: second-order error measured at 5.0 % (802 nodes) and 1.3 % (1602); "
        "near-boundary stress within 1 % (measured 0.31 %), limited by the first-order "
        "tangential derivative of the linear boundary interpolant, not by the quadrature."
    ),
    compute=compute,
    ladders={"quick": [SLENDER_NODES["quick"]], "full": [SLENDER_NODES["full"]]},
)
