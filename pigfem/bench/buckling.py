"""Speed of the harmonic stability check against one Newton iteration of the same state.

The state is the tip-loaded Baker Hughes 53 % disk (Hencky, nu = 0.45, mu = 0.3) at 0.3 %
oversize on the mesh ``t/3``. Timed: the stability check of ``n = 0..20`` (the harmonic
tangents of the state, their reduction to the free amplitudes once per support class, then
per harmonic one numeric LDL^T of ``K_n - sigma M`` on the kept ordering, its inertia and
the shift-invert Lanczos iteration), and, as the baseline in the same run, one Newton
iteration of that state (residual and tangent assembly, constraint reduction, sparse solve).
The inertia alone (is each ``K_n`` positive definite, no eigenvalues) and the numeric LDL^T
of one ``K_n`` are timed too: one factorization per harmonic bounds the ratio that any
check of this kind can reach.
"""

from __future__ import annotations

import time

import numpy as np

__all__ = ["bench"]

#: timing repetitions (the minimum is reported)
REPEAT = 3


def _best(fn, repeat):
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def bench(harmonics: int = 20, repeat: int = REPEAT) -> dict:
    """Stability check of one state for ``n = 0..harmonics`` over one Newton iteration.

    Parameters
    ----------
    harmonics : int
        Largest harmonic checked.
    repeat : int
        Timed repetitions (the minimum is reported).

    Returns
    -------
    dict
        ``dofs`` (axisymmetric), ``harmonic_dofs``, ``newton_iteration_s``,
        ``harmonic_tangent_s`` (the three element-matrix sums of ``K_n``), ``check_s``,
        ``per_harmonic_s``, ``ldl_factor_s`` (one numeric LDL^T of ``K_5``), ``stable_s``
        (the inertia alone, :meth:`StabilityCheck.stable`), ``check_over_iteration``,
        ``stable_over_iteration`` and ``factorizations_over_iteration`` (the harmonics'
        numeric LDL^T alone over the Newton iteration).
    """
    from pigfem.core.materials import Hencky
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.buckling import StabilityCheck, mounted_disk
    from pigfem.fem.disk.tip import DiskModel, TipLoad
    from pigfem.fem.newton import sparse_solve

    disk = get_disk("bh-53")
    model = DiskModel(disk, Hencky(12.25e6, 0.45), TipLoad(0.3), size=disk.t / 3)
    x = model.sweep([0.3], keep_states=True).states[0]
    problem = model.problem

    def iteration():
        R, K, _ = problem.full_residual(x, 1.0)
        sparse_solve(problem.reduce_matrix(K), problem.T.T @ R)

    check = StabilityCheck(problem, mounted_disk())
    ns = list(range(harmonics + 1))
    t_it = _best(iteration, repeat)
    t_tan = _best(lambda: check.forms.at(x), repeat)
    t_check = _best(lambda: check.check(x, ns), repeat)
    t_stable = _best(lambda: check.stable(x, ns), repeat)
    _, red, mdata, _ = check._map(5, None)
    a, b, c = (red.reduce(d) for d in check._full_data(check.forms.at(x)))
    adata = a + 5 * b + 25 * c + 1e-7 * check.scale * mdata
    red.factor(adata)
    t_ldl = _best(lambda: red.factor(adata), repeat)
    return {
        "dofs": int(problem.ndofs),
        "harmonic_dofs": int(check.forms.ndofs),
        "harmonics": len(ns),
        "newton_iteration_s": t_it,
        "harmonic_tangent_s": t_tan,
        "check_s": t_check,
        "per_harmonic_s": (t_check - t_tan) / len(ns),
        "ldl_factor_s": t_ldl,
        "stable_s": t_stable,
        "check_over_iteration": t_check / t_it,
        "stable_over_iteration": t_stable / t_it,
        "factorizations_over_iteration": len(ns) * t_ldl / t_it,
    }
