"""Speed of the lubricated FE disk beside its baselines, in one run, as ratios.

One point of the FE soft-EHL disk after the dry state (bh-53, 3 %, default mesh, 1 m/s),
a Stribeck curve by continuation (30 speeds over six decades), the dry pipe-contact solve
it starts from, and the Winkler-EHL point of the same disk (analytical footprint) that the
thesis's model computes. Then the converged rim: the 5 mm rounded rim on rim elements of
0.156 mm (``ROUNDED_REFINE``), reached by mesh sequencing from the default mesh against
the direct start from the dry contact on that mesh (the same state), and its Stribeck curve.
"""

from __future__ import annotations

import time

import numpy as np

__all__ = ["bench"]

#: the rounded rim of the converged curves [m] and its rim refinement (rim t / 96)
EDGE_RADIUS, ROUNDED_REFINE = 0.005, 5


def bench(
    oversize_pct: float = 3.0,
    speed: float = 1.0,
    points: int = 30,
    rounded_refine: int = ROUNDED_REFINE,
) -> dict:
    """Time the FE-EHL point and curve against the dry FE solve and the Winkler-EHL point.

    Parameters
    ----------
    oversize_pct : float
        Oversize of the bh-53 disk [%].
    speed : float
        Pig speed of the single point [m/s].
    points : int
        Speeds of the Stribeck curves (log-spaced from 1e-4 to 1e2 m/s).
    rounded_refine : int
        Rim refinement of the rounded rim (> 2: above the default mesh).

    Returns
    -------
    dict
        JSON-ready timings [s], iterations and ratios; targets: the point within 2 s after
        the dry state, the curve within 30 s.
    """
    out = _default_mesh(oversize_pct, speed, points)
    out.update(_rounded(oversize_pct, speed, points, rounded_refine))
    return out


def _default_mesh(oversize_pct, speed, points):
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


def _rounded(oversize_pct, speed, points, refine):
    from pigfem.core.materials import Hencky
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.lubricated.disk import LubricatedDisk, refined_disk

    disk, material = get_disk("bh-53", edge_radius=EDGE_RADIUS), Hencky(12.25e6, 0.45)
    t0 = time.perf_counter()
    model, _ = refined_disk(disk, material, oversize_pct, refine, speed=speed)
    (sequenced,) = model.run([speed])
    t_seq = time.perf_counter() - t0
    direct = LubricatedDisk(disk, material, oversize_pct, refine=refine)
    t0 = time.perf_counter()
    (point,) = direct.run([speed])
    t_direct = time.perf_counter() - t0
    # the curve from the sequenced state at the nearly dry start speed
    t0 = time.perf_counter()
    start, _ = refined_disk(disk, material, oversize_pct, refine)
    curve = start.run(list(np.logspace(-4, 2, points)))
    t_curve = time.perf_counter() - t0
    return {
        "rounded_dofs": model.dofs,
        "rounded_film_nodes": int(model.contact.dofs.shape[1]),
        "rounded_sequenced_point_s": t_seq,
        "rounded_direct_point_s": t_direct,
        "ratio_sequenced_to_direct": t_seq / t_direct,
        "rounded_mu_sequenced": sequenced.mu,
        "rounded_mu_direct": point.mu,
        "rounded_curve_s": t_curve,
        "rounded_curve_iterations": int(sum(r.iterations for r in curve)),
    }
