"""Speed of the lubricated FE disk beside its baselines, in one run, as ratios.

One point of the FE soft-EHL disk after the dry state (bh-53, 3 %, default mesh, 1 m/s),
a Stribeck curve by continuation (30 speeds over six decades), the dry pipe-contact solve
it starts from, and the Winkler-EHL point of the same disk (analytical footprint) that the
thesis's model computes.
"""

from __future__ import annotations

import time

import numpy as np

__all__ = ["bench"]


def bench(oversize_pct: float = 3.0, speed: float = 1.0, points: int = 30) -> dict:
    """Time the FE-EHL point and curve against the dry FE solve and the Winkler-EHL point.

    Parameters
    ----------
    oversize_pct : float
        Oversize of the bh-53 disk [%].
    speed : float
        Pig speed of the single point [m/s].
    points : int
        Speeds of the Stribeck curve (log-spaced from 1e-4 to 1e2 m/s).

    Returns
    -------
    dict
        JSON-ready timings [s], iterations and ratios; targets: the point within 2 s after
        the dry state, the curve within 30 s.
    """
    from pigfem.analytical import wall_force
    from pigfem.core.materials import Hencky
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.lubricated.disk import LubricatedDisk
    from pigfem.lubrication import EHLParams, solve_ehl

    disk, material = get_disk("bh-53"), Hencky(12.25e6, 0.45)
    model = LubricatedDisk(disk, material, oversize_pct)
    t0 = time.perf_counter()
    dry, _, _, _ = model.dry_state()
    t_dry = time.perf_counter() - t0
    t0 = time.perf_counter()
    (point,) = model.run([speed])
    t_point = time.perf_counter() - t0
    curve_model = LubricatedDisk(disk, material, oversize_pct)
    curve_model.dry = model.dry
    t0 = time.perf_counter()
    curve = curve_model.run(list(np.logspace(-4, 2, points)))
    t_curve = time.perf_counter() - t0
    wf = wall_force(disk, oversize_pct, E=12.25e6, nu=0.45, mu=0.9)
    params = EHLParams(fwall=dry.fwall, beta=float(wf.beta), chamfer=0.001)
    t0 = time.perf_counter()
    winkler = solve_ehl(params, speed)
    t_winkler = time.perf_counter() - t0
    return {
        "dofs": model.dofs,
        "film_nodes": int(model.contact.dofs.shape[1]),
        "dry_solve_s": t_dry,
        "fe_ehl_point_s": t_point,
        "fe_ehl_point_iterations": point.iterations,
        "fe_ehl_curve_s": t_curve,
        "fe_ehl_curve_points": len(curve),
        "fe_ehl_curve_iterations": int(sum(r.iterations for r in curve)),
        "winkler_point_s": t_winkler,
        "ratio_point_to_dry": t_point / t_dry,
        "ratio_point_to_winkler": t_point / t_winkler,
        "mu_fe": point.mu,
        "mu_winkler": winkler.mu,
    }
