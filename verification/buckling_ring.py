"""Long thin cylinder (ring) under uniform external pressure, dead and hydrostatic.

A cylinder of mid radius ``R`` and wall ``h`` (h/R = 0.02, Hencky E = 1 MPa, nu = 0.3) in
plane strain (``u_z = 0`` on both end faces, the cross-section one element long in z) is
loaded on its outer face by either a dead radial traction ``q`` (constant direction) or a
hydrostatic (follower) pressure ``q`` that stays normal to the deformed face. pigfem follows
the axisymmetric state in the load factor and drives the smallest eigenvalue of ``K_n`` to
zero for ``n = 2, 3, 4`` (:func:`~pigfem.fem.buckling.load.critical_load_factor`; the
follower pressure adds its load stiffness,
:class:`~pigfem.fem.buckling.follower.FollowerStiffness`).

Dead load. Reference: the inextensional thin ring with loads that keep their direction
(Simitses, An Introduction to the Elastic Stability of Structures, 1976, Sec. 7): the
energy balance :math:`D n^2 (n^2 - 1)^2 = q R^3 (n^2 - 1)^2` gives ``q_cr = n^2 D / R^3``,
``D = E h^3 / 12 (1 - nu^2)``, lowest for ``n = 2`` (``n = 1`` is the rigid translation a
dead load does not resist). The load acts on the outer face ``R_o = R + h/2``: per unit mid
length it is ``q R_o / R``, and the outer fibre moves inward by ``h phi^2 / 4`` more than the
mid-surface when the wall rotates by ``phi``, so the reference is
``q_cr = n^2 D / R^3 (R / R_o)^2``.

Hydrostatic load. Reference: the ring under pressure normal to its deformed axis,
``q_cr = (n^2 - 1) D / R^3`` (Timoshenko & Gere, Theory of Elastic Stability, 1961,
Sec. 7.4; Brush & Almroth, Buckling of Bars, Plates and Shells, 1975, Sec. 5.3), lowest for
``n = 2`` (``3 D / R^3``). Here the pressure's potential is ``q`` times the area the outer
face encloses, which for an inextensional wall is that of the mid-line plus ``h/2`` times
its length plus a constant (Steiner's formula for the parallel curve); with the hoop force
``q R_o`` the ``h/2`` terms cancel in the second variation, so the reference needs no
outer-face factor.

What remains in both is the thin-ring approximation, of relative order ``n^2 (h/R)^2``.
The observed order is that of the differences of successive meshes (radial elements
through the wall), fitted on a wall of h/R = 0.05: the smallest eigenvalue near the
critical load carries a round-off floor of about machine precision times the conditioning
of ``K_n``, which grows as ``(R/h)^2 (R/h_e)^2``; at h/R = 0.02 the last difference of the
ladder (4 to 8 elements, ~3e-7) sits on that floor and its order is only reported.
"""

from __future__ import annotations

import time

import numpy as np

from pigfem.verify import Case, compare, order_result

NAME = "buckling_ring"
SOURCE = "Simitses (1976) Sec. 7: thin ring under constant-direction pressure, q = n^2 D/R^3"
SOURCE_HYDRO = "Timoshenko & Gere (1961) Sec. 7.4: ring under normal pressure, (n^2 - 1) D/R^3"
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
#: (the round-off of the smallest eigenvalue), so the full ladder is the quick one
NR = {"quick": (1, 2, 4, 8), "full": (1, 2, 4, 8)}
#: the wall of the order ladder: the finest difference two decades above the floor
ORDER_H_R = 0.05


#: the two loads: (label, reference q_cr R^3 / D as a function of n)
LOADS = {"dead": lambda n: n * n, "hydrostatic": lambda n: n * n - 1}


def critical_q(nr: int, n: int, h_r: float = H_R, load: str = "dead"):
    """``q_cr / (c_n D / R^3)`` [-] of the continuum cylinder, its harmonic DOFs and ``R_o``.

    ``c_n = n^2`` (dead) or ``n^2 - 1`` (hydrostatic).
    """
    from skfem import MeshTri

    from pigfem.core.materials import Hencky
    from pigfem.fem.buckling import StabilityCheck, Support
    from pigfem.fem.buckling.load import critical_load_factor
    from pigfem.fem.solid import Fix, Pressure, SolidProblem, Traction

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
    q_ref = LOADS[load](n) * D / R**3
    if load == "dead":
        pressure = Traction("outer", (-q_ref, 0.0))
    else:
        pressure = Pressure("outer", q_ref, follower=True)
    prob = SolidProblem(mesh, Hencky(E, NU), conditions=[Fix("z", 0.0, boundary="ends"), pressure])
    check = StabilityCheck(prob, [Support("z", "ends")])
    crit = critical_load_factor(prob, check, n, 0.5)
    return crit.load_factor, check.forms.ndofs, ro


def compute(level):
    results, series = [], {}
    for load, source in (("dead", SOURCE), ("hydrostatic", SOURCE_HYDRO)):
        label = "n^2" if load == "dead" else "(n^2 - 1)"
        tag = "" if load == "dead" else "hydrostatic "
        finest = {}
        for n in HARMONICS:
            vals, hs, rungs = [], [], []
            for nr in NR[level]:
                t0 = time.perf_counter()
                v, dofs, ro = critical_q(nr, n, load=load)
                vals.append(v)
                hs.append(H_R * R / nr)
                dt = time.perf_counter() - t0
                rungs.append((dofs, dt))
            # the dead load on the outer face: (R / R_o)^2; the hydrostatic one: none
            ref = (R / ro) ** 2 if load == "dead" else 1.0
            finest[n] = vals[-1]
            key = f"q_n{n}" if load == "dead" else f"q_hydrostatic_n{n}"
            series[key] = {"h": hs, f"q_over_{'n2' if load == 'dead' else 'n2m1'}D_R3": vals}
            quantity = f"{tag}q_cr R^3 / ({label} D), n={n}"
            # the coarser rungs of the ladder: their error against their run time
            for h, v, (d, t) in list(zip(hs, vals, rungs, strict=True))[:-1]:
                results.append(
                    compare(
                        NAME,
                        f"{quantity}, rung h = {h:.3g} m [-]",
                        v,
                        ref,
                        _tolerance(n),
                        resolution=h,
                        dofs=d,
                        runtime_s=t,
                        source=source,
                        informational=True,
                        note="a coarser rung of the ladder; the finest is the check",
                    )
                )
            results.append(
                compare(
                    NAME,
                    f"{quantity}, finest mesh [-]",
                    vals[-1],
                    ref,
                    _tolerance(n),
                    resolution=hs[-1],
                    dofs=dofs,
                    runtime_s=dt,
                    source=source,
                    note=(
                        "reference n^2 D/R^3 (R/R_o)^2: load on the outer face"
                        if load == "dead"
                        else "reference (n^2 - 1) D/R^3: the follower load's potential "
                        "needs no outer-face factor"
                    ),
                )
            )
            if n == HARMONICS[0]:
                results.append(
                    order_result(
                        NAME,
                        f"observed order of {tag}q_cr, n={n} (successive differences) [-]",
                        hs[:-1],
                        np.abs(np.diff(vals)),
                        EXPECTED_ORDER,
                        ORDER_TOL,
                        source="P2 elements, smooth mode",
                        informational=True,
                        note="h/R = 0.02: the last difference is at the round-off floor",
                    )
                )
                t0 = time.perf_counter()
                ladder = [critical_q(nr, n, h_r=ORDER_H_R, load=load)[0] for nr in NR[level]]
                results.append(
                    order_result(
                        NAME,
                        f"observed order of {tag}q_cr, n={n}, h/R = {ORDER_H_R:g} "
                        "(successive differences) [-]",
                        [ORDER_H_R * R / nr for nr in NR[level]][:-1],
                        np.abs(np.diff(ladder)),
                        EXPECTED_ORDER,
                        ORDER_TOL,
                        runtime_s=time.perf_counter() - t0,
                        source="P2 elements, smooth mode",
                    )
                )
        q = {n: finest[n] * LOADS[load](n) for n in HARMONICS}
        n_crit = min(q, key=q.get)
        results.append(
            compare(NAME, f"{tag}critical n [-]", n_crit, 2, 0.0, kind="abs", source=source)
        )
    return {"results": results, "series": series}


CASE = Case(
    name=NAME,
    title="Thin cylinder under external dead and hydrostatic pressure: critical load vs the "
    "thin ring's",
    source=SOURCE,
    description=__doc__.strip(),
    tolerance_reason=(
        "n^2 (h/R)^2 (0.16 % for n = 2 at h/R = 0.02): the thin-ring approximation, for both "
        "loads; order 4 +- 0.5 for P2 elements and a smooth mode (on h/R = 0.05, above the "
        "round-off floor)"
    ),
    compute=compute,
    ladders={
        "quick": "h/R = 0.02 (order: 0.05), 1-8 P2 elements through the wall, dead and "
        "hydrostatic",
        "full": "the same",
    },
)
