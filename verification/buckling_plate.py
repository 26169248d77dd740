"""Thin solid circular plate under uniform radial edge compression: critical load.

A plate of radius ``a`` and thickness ``t`` (t/a = 0.02, Hencky with E = 1 MPa, nu = 0.3: the
critical strains are ~1e-4, so the material is linear) is loaded by a dead radial traction
on its edge face. pigfem follows the nonlinear axisymmetric state in the load factor and finds
where the smallest eigenvalue of the harmonic tangent ``K_0`` crosses zero
(:func:`~pigfem.fem.buckling.load.critical_load_factor`); the axis ``r = 0`` carries each
harmonic's regularity conditions. The classical solutions (Timoshenko & Gere, Theory of Elastic
Stability, 2nd ed., 1961, Sec. 9.9; Bryan 1891) for the edge force per length
``N = k D / a^2``, ``D = E t^3 / 12 (1 - nu^2)``, with the axisymmetric mode critical:
clamped edge ``k = j_{1,1}^2 = 14.682``; simply supported ``k = x^2`` with
``x J_0(x) = (1 - nu) J_1(x)``, ``k = 4.198`` at nu = 0.3. In the continuum the clamp holds
the whole edge face (``U_r = U_z = U_t = 0``), the simple support only ``U_z`` (and ``U_t``)
on it, so the face can rotate freely. The ladder refines the radial element size at two
quadratic elements through the thickness; the observed order is that of the differences
of successive meshes. Where the fixed edge face meets the free faces the mode has a corner
singularity (Williams 1952, exponent ~0.54 for a clamped-free right angle), so the
eigenvalue converges at about twice that, ~h^1.1, not h^4. At the full level the thickness
ladder shows where the continuum departs from plate theory (transverse shear, ~(t/a)^2).
"""

from __future__ import annotations

import time

import numpy as np

from pigfem.verify import Case, compare, order_result

NAME = "buckling_plate"
SOURCE = "Timoshenko & Gere, Theory of Elastic Stability (1961), Sec. 9.9"
E, NU, A = 1.0e6, 0.3, 1.0
T_A = 0.02
#: continuum vs Kirchhoff plate at t/a = 0.02: transverse shear lowers the load by ~0.2 %,
#: the clamp of the whole face stiffens it by O(t/a); mesh error of the finest rung < 0.2 %
ERROR_CAP = 0.01
#: the corner singularity (exponent ~0.54) limits the eigenvalue order to ~1.1
EXPECTED_ORDER = 1.0
ORDER_TOL = 0.1
NR = {"quick": (10, 20, 40, 80), "full": (10, 20, 40, 80, 160)}
NZ = 2
THICKNESS = {"quick": (), "full": (0.01, 0.05, 0.1)}


def _k_reference(edge: str) -> float:
    from scipy.optimize import brentq
    from scipy.special import j0, j1, jn_zeros

    if edge == "clamped":
        return float(jn_zeros(1, 1)[0] ** 2)
    x = brentq(lambda s: s * j0(s) - (1.0 - NU) * j1(s), 1.0, 3.0)
    return float(x * x)


def critical_k(edge: str, nr: int, t_a: float = T_A, nz: int = NZ):
    """``N_cr a^2 / D`` of the continuum plate, its harmonic DOFs and the eigenvalues of
    n = 1, 2 at the critical state (both must be positive: the axisymmetric mode is first)."""
    from skfem import MeshTri

    from pigfem.core.materials import Hencky
    from pigfem.fem.buckling import AxisRegularity, StabilityCheck, Support
    from pigfem.fem.buckling.load import critical_load_factor
    from pigfem.fem.solid import Fix, SolidProblem, Traction

    t = t_a * A
    D = E * t**3 / (12.0 * (1.0 - NU**2))
    mesh = MeshTri.init_tensor(np.linspace(0.0, A, nr + 1), np.linspace(-t / 2, t / 2, nz + 1))
    mesh = mesh.with_boundaries(
        {"axis": lambda x: x[0] < 1e-12 * A, "edge": lambda x: x[0] > A * (1 - 1e-12)}
    )
    guess = _k_reference(edge) * D / A**2 / t  # only scales the load pattern
    prob = SolidProblem(
        mesh,
        Hencky(E, NU),
        conditions=[
            Fix("r", 0.0, boundary="axis"),
            Fix("z", 0.0, point=(A, 0.0)),
            Traction("edge", (-guess, 0.0)),
        ],
    )
    supports = [AxisRegularity("axis"), Support("z", "edge"), Support("t", "edge")]
    if edge == "clamped":
        supports.append(Support("r", "edge"))
    check = StabilityCheck(prob, supports)
    crit = critical_load_factor(prob, check, 0, 0.5)
    others = [e.smallest for e in check.check(crit.x, [1, 2])]
    k = crit.load_factor * guess * t * A**2 / D
    return k, check.forms.ndofs, others


def compute(level):
    results, series = [], {}
    for edge in ("clamped", "simple"):
        ref = _k_reference(edge)
        ks, hs, rungs = [], [], []
        for nr in NR[level]:
            t0 = time.perf_counter()
            k, dofs, others = critical_k(edge, nr)
            ks.append(k)
            hs.append(A / nr)
            dt = time.perf_counter() - t0
            rungs.append((dofs, dt))
        series[f"k_{edge}"] = {"h": hs, "k": ks}
        # the coarser rungs of the ladder: their error against their run time
        for h, k, (d, t) in list(zip(hs, ks, rungs, strict=True))[:-1]:
            results.append(
                compare(
                    NAME,
                    f"N_cr a^2/D, {edge} edge, rung h = {h:.3g} m [-]",
                    k,
                    ref,
                    ERROR_CAP,
                    resolution=h,
                    dofs=d,
                    runtime_s=t,
                    source=SOURCE,
                    informational=True,
                    note="a coarser rung of the ladder; the finest is the check",
                )
            )
        results.append(
            compare(
                NAME,
                f"N_cr a^2/D, {edge} edge, finest mesh [-]",
                ks[-1],
                ref,
                ERROR_CAP,
                resolution=hs[-1],
                dofs=dofs,
                runtime_s=dt,
                source=SOURCE,
                note=f"t/a = {T_A}; n = 1, 2 eigenvalues at the critical state {others}",
            )
        )
        results.append(
            compare(
                NAME,
                f"axisymmetric mode first, {edge} edge: smallest of n = 1, 2 > 0 [-]",
                float(min(others) > 0),
                1.0,
                0.0,
                kind="abs",
                source=SOURCE,
            )
        )
        diffs = np.abs(np.diff(ks))
        results.append(
            order_result(
                NAME,
                f"observed order of N_cr, {edge} edge (successive differences) [-]",
                hs[:-1],
                diffs,
                EXPECTED_ORDER,
                ORDER_TOL,
                source="corner singularity bound (Williams 1952)",
            )
        )
    for t_a in THICKNESS[level]:
        for edge in ("clamped", "simple"):
            k, dofs, _ = critical_k(edge, NR[level][-2], t_a=t_a)
            results.append(
                compare(
                    NAME,
                    f"N_cr a^2/D, {edge} edge, t/a = {t_a} [-]",
                    k,
                    _k_reference(edge),
                    ERROR_CAP,
                    dofs=dofs,
                    source=SOURCE,
                    informational=True,
                    note="departure of the continuum from Kirchhoff plate theory",
                )
            )
    return {"results": results, "series": series}


CASE = Case(
    name=NAME,
    title="Solid circular plate, uniform radial compression: critical load vs Bryan's",
    source=SOURCE,
    description=__doc__.strip(),
    tolerance_reason=(
        "1 %: continuum vs Kirchhoff plate at t/a = 0.02 (transverse shear ~0.2 %, face clamp "
        "O(t/a)) plus the finest mesh's error; order >= 0.9: corner singularity bound ~1.1"
    ),
    compute=compute,
    ladders={
        "quick": "t/a = 0.02, nr = 10..80, 2 P2 elements through t",
        "full": "nr = 10..160; t/a = 0.01, 0.05, 0.1 at nr = 80",
    },
)
