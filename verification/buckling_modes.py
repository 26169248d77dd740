"""Harmonic tangents of the sealing disk: free-body zero modes, n = 0 and the mounting.

pigfem's harmonic stiffness ``K_n`` (perturbations ``cos(n theta)`` / ``sin(n theta)`` of the
axisymmetric state, the same total-Lagrangian energy and mesh as the solver) is checked on
the Baker Hughes 53 % disk with Hencky: (1) unloaded and without supports, ``K_n`` has exactly
the zero modes of a free body, two for ``n = 0`` (axial translation, torsion), two for
``n = 1`` (lateral translation, tilt) and none for ``n >= 2``; (2) at a loaded tip-load state
``K_0`` restricted to the meridian fields equals the solver's tangent to round-off, for the
displacement form and the mixed u/p form (nu = 0.49); (3) with the clamp (axial only, as in
the thesis) and the bore seated on the pig body (``U_r = 0`` at ``ri`` for ``n >= 1``,
``U_t = 0`` at ``ri``) every ``K_n``, ``n = 0..20``, of the unloaded disk is positive
definite: its smallest eigenvalue is far above round-off.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, Result, compare

NAME = "buckling_modes"
SOURCE = "rigid-body motions of a free body; pigfem axisymmetric tangent (same energy)"
E = 12.25e6
#: an eigenvalue lambda rs^2 / mu below this is a zero mode: round-off of K relative to its
#: largest entries is ~1e-13, the smallest elastic eigenvalue of the disk ~1e-2
ZERO_MODE = 1e-8
#: K_0 against the solver's tangent: both are sums of the same element matrices
ROUNDOFF = 1e-12
HARMONICS = {"quick": tuple(range(21)), "full": tuple(range(41))}
SIZE_T = {"quick": 1 / 2, "full": 1 / 3}
EXPECTED_ZERO = {0: 2, 1: 2, 2: 0, 3: 0}


def compute(level):
    import time

    from pigfem.core import Hencky, get_disk
    from pigfem.fem.buckling import HarmonicForms, StabilityCheck, mounted_disk
    from pigfem.fem.disk import DiskModel, TipLoad

    disk = get_disk("bh-53")
    results = []
    t0 = time.perf_counter()
    model = DiskModel(disk, Hencky(E, 0.45), TipLoad(0.3), size=SIZE_T[level] * disk.t)
    free = StabilityCheck(model.problem, (), eigenvalues=4)
    x0 = np.zeros(model.dofs)
    for e in free.check(x0, sorted(EXPECTED_ZERO)):
        count = int(np.sum(np.abs(e.eigenvalues) < ZERO_MODE))
        results.append(
            compare(
                NAME,
                f"zero modes of the free disk, n={e.n} [-]",
                count,
                EXPECTED_ZERO[e.n],
                0.0,
                kind="abs",
                dofs=free.forms.ndofs,
                runtime_s=time.perf_counter() - t0,
                source="rigid-body motions",
            )
        )
    for nu, label in ((0.45, "displacement"), (0.49, "mixed u/p")):
        t1 = time.perf_counter()
        m = DiskModel(disk, Hencky(E, nu), TipLoad(0.3), size=SIZE_T[level] * disk.t)
        x = m.sweep([2.0], keep_states=True).states[0]
        _, K, _ = m.problem.forms.assemble(m.problem.model, x)
        forms = HarmonicForms(m.problem)
        K0 = forms.at(x).matrix(0)
        diff = abs(K0[: forms.nd, : forms.nd] - K).max() / abs(K).max()
        results.append(
            compare(
                NAME,
                f"K_0 - axisymmetric tangent at 2 % ({label}) [-]",
                float(diff),
                0.0,
                ROUNDOFF,
                kind="abs",
                dofs=forms.ndofs,
                runtime_s=time.perf_counter() - t1,
                source="pigfem SolidForms tangent",
            )
        )
    t2 = time.perf_counter()
    mounted = StabilityCheck(model.problem, mounted_disk(), eigenvalues=2)
    eig = mounted.check(x0, HARMONICS[level])
    low = min(eig, key=lambda e: e.smallest)
    results.append(
        Result(
            case=NAME,
            quantity="smallest eigenvalue of the mounted disk, n = "
            f"0..{HARMONICS[level][-1]} (at n={low.n}) [-]",
            value=low.smallest,
            reference=0.0,
            error=low.smallest,
            tolerance=ZERO_MODE,
            passed=bool(all(e.stable for e in eig) and low.smallest > 1e3 * ZERO_MODE),
            dofs=mounted.forms.ndofs,
            runtime_s=time.perf_counter() - t2,
            source="positive definite: clamp + seated bore",
            note="passes when every K_n is positive definite (eigenvalue >> zero-mode bound)",
        )
    )
    return results


CASE = Case(
    name=NAME,
    title="Harmonic tangents K_n: free-body zero modes, n = 0 = axisymmetric, mounting",
    source=SOURCE,
    description=__doc__.strip(),
    tolerance_reason=(
        "exact counts; K_0 is a sum of the same element matrices (round-off); a zero mode "
        "is an eigenvalue below 1e-8 of mu / rs^2, the mounted disk's smallest is ~1e-1"
    ),
    compute=compute,
    ladders={"quick": "bh-53, mesh t/2, n = 0..20", "full": "bh-53, mesh t/3, n = 0..40"},
)
