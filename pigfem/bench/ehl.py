"""Speed of the EHL solver: pigfem's Newton against the thesis fixed-point scheme.

Measured in one run, median of several repetitions. "Equal accuracy" means the same error in
the friction coefficient ``mu`` against a fine-mesh reference (Newton, finite volumes, 6400
nodes): pigfem's second-order scheme reaches it on a coarse mesh, the thesis's first-order
scheme needs a finer mesh and its fixed-point iteration many sweeps. The fixed-point scheme is
capped by a time budget; what it reached is reported.
"""

from __future__ import annotations

import time

import numpy as np

__all__ = ["bench"]

#: repetitions of each timed Newton run (the median is reported)
_REPEATS = 5
#: reference mesh of the accuracy comparison (second order: error ~1e-8 in mu)
_REF_NODES = 6400


def _median_time(fn, repeats=_REPEATS):
    times, out = [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return out, float(np.median(times))


def bench(speed: float = 1.0, n_nodes: int = 400, time_budget: float = 20.0) -> dict:
    """Time one Table 5.1 point, a 50-point Stribeck curve and the thesis scheme.

    Parameters
    ----------
    speed : float
        Pig speed of the single point [m/s].
    n_nodes : int
        Mesh of the Newton point.
    time_budget : float
        Cap on the thesis fixed-point runs together [s].

    Returns
    -------
    dict
        JSON-ready timings [s], iterations, errors and ratios; targets: a point to 1e-8 on
        400 nodes under 0.1 s, the Stribeck curve under 5 s.
    """
    from pigfem.lubrication.ehl import solve_ehl
    from pigfem.lubrication.fixed_point import fixed_point_solve
    from pigfem.lubrication.footprint import EHLParams
    from pigfem.lubrication.stribeck_curve import stribeck

    p = EHLParams()
    sol, t_point = _median_time(lambda: solve_ehl(p, speed, n_nodes=n_nodes, rtol=1e-8))
    curve, t_curve = _median_time(lambda: stribeck(p, n_nodes=n_nodes, rtol=1e-8), 3)
    ref = solve_ehl(p, speed, n_nodes=_REF_NODES).mu
    err_newton = abs(sol.mu - ref)

    # the thesis discretization's error on a ladder (solved by Newton: same discrete answer)
    ladder = []
    n_equal = None
    for n in (400, 800, 1600, 3200):
        e = abs(solve_ehl(p, speed, n_nodes=n, scheme="thesis").mu - ref)
        ladder.append({"nodes": n, "mu_error": e})
        if n_equal is None and e <= err_newton:
            n_equal = n
    # nodes the thesis scheme would need, from its observed order on the ladder
    nn = np.array([r["nodes"] for r in ladder], dtype=float)
    ee = np.array([r["mu_error"] for r in ladder])
    slope, icpt = np.polyfit(np.log(nn), np.log(ee), 1)
    n_extrap = float(np.exp((np.log(err_newton) - icpt) / slope))
    # the thesis iteration: same mesh (thesis criterion 1 Pa), then at equal accuracy
    budget = time_budget / 2.0
    same = fixed_point_solve(p, speed, n_nodes=n_nodes, time_budget=budget)
    n_fp = n_equal or ladder[-1]["nodes"]
    equal = fixed_point_solve(p, speed, n_nodes=n_fp, time_budget=budget)
    equal_mu_err = None
    if equal.converged:
        equal_mu_err = _mu_error_of_film(p, speed, equal, ref)
    return {
        "speed": speed,
        "nodes": n_nodes,
        "newton_point_s": t_point,
        "newton_point_iterations": sol.iterations,
        "newton_point_residual": sol.residual,
        "newton_point_target_s": 0.1,
        "stribeck_points": int(curve.speed.size),
        "stribeck_s": t_curve,
        "stribeck_target_s": 5.0,
        "mu_reference": ref,
        "newton_mu_error": err_newton,
        "thesis_scheme_ladder": ladder,
        "thesis_nodes_for_equal_accuracy": n_equal,
        "thesis_scheme_order": -float(slope),
        "thesis_nodes_for_equal_accuracy_extrapolated": n_extrap,
        "fixed_point_same_mesh": {
            "nodes": n_nodes,
            "converged": same.converged,
            "iterations": same.iterations,
            "runtime_s": same.runtime_s,
            "imbalance_pa": same.imbalance,
            "relax": same.relax,
        },
        "fixed_point_equal_accuracy": {
            "nodes": n_fp,
            "converged": equal.converged,
            "iterations": equal.iterations,
            "runtime_s": equal.runtime_s,
            "imbalance_pa": equal.imbalance,
            "relax": equal.relax,
            "mu_error": equal_mu_err,
        },
        "ratio_same_mesh": same.runtime_s / t_point,
        "ratio_equal_accuracy": equal.runtime_s / t_point,
        "ratio_is_lower_bound": not (same.converged and equal.converged),
    }


def _mu_error_of_film(p, speed, fp, ref):
    """``mu`` of a fixed-point film, post-processed like a Newton solution."""
    from pigfem.lubrication.ehl import solution_from_film

    sol = solution_from_film(p, speed, fp.x, fp.film_height, fp.iterations, fp.runtime_s)
    return abs(sol.mu - ref)
