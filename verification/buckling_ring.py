"""Long thin cylinder (ring) under uniform external dead pressure: critical load and n.

A cylinder of mid radius ``R`` and wall ``h`` (h/R = 0.02, Hencky E = 1 MPa, nu = 0.3) in
plane strain (``u_z = 0`` on both end faces, the cross-section one element long in z) is
loaded by a dead radial traction ``q`` on its outer face. pigfem follows the axisymmetric
state in the load factor and drives the smallest eigenvalue of ``K_n`` to zero for
``n = 2, 3, 4``
(:func:`~pigfem.fem.buckling.load.critical_load_factor`). Reference: the inextensional thin
ring with loads that keep their direction (Simitses, An Introduction to the Elastic Stability
of Structures, 1976, Sec. 7; the hydrostatic case is Timoshenko & Gere 1961, Sec. 7.4,
``q = (n^2 - 1) D / R^3``): the energy balance
:math:`D n^2 (n^2 - 1)^2 = q R^3 (n^2 - 1)^2` gives ``q_cr = n^2 D / R^3``,
``D = E h^3 / 12 (1 - nu^2)``, lowest for ``n = 2`` (``n = 1`` is the rigid translation a
dead load does not resist). The load acts on the outer face ``R_o = R + h/2``: per unit mid
length it is ``q R_o / R``, and the outer fibre moves inward by ``h phi^2 / 4`` more than the
mid-surface when the wall rotates by ``phi``, so the reference is
``q_cr = n^2 D / R^3 (R / R_o)^2``; what remains is the thin-ring approximation, of relative
order ``n^2 (h/R)^2``. The observed order is that of the differences of successive meshes
(radial elements through the wall).
"""

from __future__ import annotations

import time

import numpy as np

from pigfem.verify import Case, compare, order_result

NAME = "buckling_ring"
SOURCE = "Simitses (1976) Sec. 7: thin ring under constant-direction pressure, q = n^2 D/R^3"
E, NU, R = 1.0e6, 0.3, 1.0
H_R = 0.02
HARMONICS = (2, 3, 4)


#: thin-ring theory neglects terms of relative order n^2 (h/R)^2 (shear, extension)
def _tolerance(n: int) -> float:
    return n * n * H_R**2


#: P2 elements through a smooth wall field: fourth order expected in the eigenvalue
EXPECTED_ORDER = 4.0
ORDER_TOL = 0.5
#: beyond 8 elements the differences reach the ~1e-7 floor of the critical-load iteration
#: (the Newton tolerance of the state), so the full ladder is the quick one
NR = {"quick": (1, 2, 4, 8), "full": (1, 2, 4, 8)}


def critical_q(nr: int, n: int, h_r: float = H_R):
    """``q_cr / (n^2 D / R^3)`` [-] of the continuum cylinder and its harmonic DOFs."""
    from skfem import MeshTri

    from pigfem.core.materials import Hencky
    from pigfem.fem.buckling import StabilityCheck, Support
    from pigfem.fem.buckling.load import critical_load_factor
    from pigfem.fem.solid import Fix, SolidProblem, Traction

    h = h_r * R
    D = E * h**3 / (12.0 * (1.0 - NU**2))
    ro = R + h / 2
    mesh = MeshTri.init_tensor(np.linspace(R - h / 2, ro, nr + 1), np.array([0.0, h]))
    mesh = mesh.with_boundaries(
        {
            "outer": lambda x: x[0] > ro - 1e-9 * R,
            "ends": lambda x: (x[1] < 1e-9 * R) | (x[1] > h * (1 - 1e-9)),
        }
    )
    q_ref = n * n * D / R**3
    prob = SolidProblem(
        mesh,
        Hencky(E, NU),
        conditions=[Fix("z", 0.0, boundary="ends"), Traction("outer", (-q_ref, 0.0))],
    )
    check = StabilityCheck(prob, [Support("z", "ends")])
    crit = critical_load_factor(prob, check, n, 0.5)
    return crit.load_factor, check.forms.ndofs, ro


def compute(level):
    results, series = [], {}
    finest = {}
    for n in HARMONICS:
        vals, hs, rungs = [], [], []
        for nr in NR[level]:
            t0 = time.perf_counter()
            v, dofs, ro = critical_q(nr, n)
            vals.append(v)
            hs.append(H_R * R / nr)
            dt = time.perf_counter() - t0
            rungs.append((dofs, dt))
        ref = (R / ro) ** 2
        finest[n] = vals[-1]
        series[f"q_n{n}"] = {"h": hs, "q_over_n2D_R3": vals}
        # the coarser rungs of the ladder: their error against their run time
        for h, v, (d, t) in list(zip(hs, vals, rungs, strict=True))[:-1]:
            results.append(
                compare(
                    NAME,
                    f"q_cr R^3 / (n^2 D), n={n}, rung h = {h:.3g} m [-]",
                    v,
                    ref,
                    _tolerance(n),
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
                f"q_cr R^3 / (n^2 D), n={n}, finest mesh [-]",
                vals[-1],
                ref,
                _tolerance(n),
                resolution=hs[-1],
                dofs=dofs,
                runtime_s=dt,
                source=SOURCE,
                note="reference n^2 D/R^3 (R/R_o)^2: load on the outer face",
            )
        )
        if n == HARMONICS[0]:
            results.append(
                order_result(
                    NAME,
                    f"observed order of q_cr, n={n} (successive differences) [-]",
                    hs[:-1],
                    np.abs(np.diff(vals)),
                    EXPECTED_ORDER,
                    ORDER_TOL,
                    source="P2 elements, smooth mode",
                )
            )
    q = {n: finest[n] * n * n for n in HARMONICS}
    n_crit = min(q, key=q.get)
    results.append(compare(NAME, "critical n [-]", n_crit, 2, 0.0, kind="abs", source=SOURCE))
    return {"results": results, "series": series}


CASE = Case(
    name=NAME,
    title="Thin cylinder under external dead pressure: critical load vs the thin ring's",
    source=SOURCE,
    description=__doc__.strip(),
    tolerance_reason=(
        "n^2 (h/R)^2 (0.16 % for n = 2 at h/R = 0.02): the thin-ring approximation; order "
        "4 +- 0.5 for P2 elements and a smooth mode"
    ),
    compute=compute,
    ladders={"quick": "h/R = 0.02, 1-8 P2 elements through the wall", "full": "the same"},
)
