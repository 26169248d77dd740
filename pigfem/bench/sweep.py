"""Speed of parameter sweeps: 2 workers against 1, the Dask path against the process pool.

Run by :func:`pigfem.sweep.run.bench`. The bench points are the analytical wall force model
vectorized over many oversizes (a fixed, known cost per point); the FEM sweep is optional
(seconds per point).
"""

from __future__ import annotations

import os
import statistics
import time
from collections.abc import Mapping
from pathlib import Path

from pigfem.core.errors import PigfemError
from pigfem.core.threads import single_threaded_children
from pigfem.sweep.models import Model
from pigfem.sweep.run import dask_executor, process_pool, run_sweep
from pigfem.sweep.spec import SweepSpec, parse_spec

__all__ = ["bench_sweep"]


def _bench_point(p: Mapping) -> dict:
    """A bench point of fixed cost: ``n`` analytical solves over 64 oversizes each (small,
    cache-resident arrays: the cost is arithmetic, not memory bandwidth, like a FEM point's
    element loops)."""
    from pigfem.analytical.wall import wall_force
    from pigfem.core.sealing_disk import get_disk

    d = get_disk("bh-53")
    over = [1.0 + 9.0 * i / 63 for i in range(64)]
    total = 0.0
    for _ in range(p["n"]):
        total += float(wall_force(d, over, E=12.25e6, nu=0.45, mu=p["mu"]).fcirc.sum())
    return {"fcirc": total}


def _timed_sweep(ex, spec: SweepSpec, tmp: Path, tag: str, point_times=None) -> float:
    """Wall time of a sweep [s]; appends the points' median run time to ``point_times``."""
    t0 = time.perf_counter()
    n = len(spec.points_list())
    res = run_sweep(spec, executor=ex, out=tmp / f"{tag}.csv", progress=False, in_flight=4 * n)
    wall = time.perf_counter() - t0
    if res.failed:
        raise PigfemError(f"bench sweep {tag} had {res.failed} failed points: {res.rows[0]}")
    if point_times is not None:
        point_times.append(statistics.median(r["runtime_s"] for r in res.rows))
    return wall


def bench_sweep(
    n_points: int = 32, cost: int = 100, repeats: int = 3, fem_points: int = 0
) -> dict:
    """Speed-up of a sweep on 2 workers against 1, and the Dask per-point overhead.

    Parameters
    ----------
    n_points : int
        Points per sweep.
    cost : int
        Analytical solves per bench point (0.6 ms each on the 2-core reference machine):
        100 is about 0.06 s a point.
    repeats : int
        Timed repetitions; medians are reported.
    fem_points : int
        If > 0, also time a ``fem-tip`` sweep of this many oversizes (BH disk, Hencky) once
        on 1 and on 2 workers (needs :mod:`pigfem.fem.disk.tip`; seconds per point).

    Returns
    -------
    dict
        ``speedup_2_vs_1`` (pool of 2 against pool of 1, same points), per-point wall
        times [s], and, when ``distributed`` is installed, ``dask_overhead_per_point_s``:
        the per-point wall time of cheap points (``cost = 1``) on a 2-worker
        ``LocalCluster`` minus that on a 2-process pool, all in the same run;
        ``load_average`` (1 min, at the start): other work on the machine lowers the
        speed-up.
    """
    import tempfile

    model = Model("bench", _bench_point, {"n": (int, None), "mu": (float, None)}, {"fcirc": float})

    def work(n: int, c: int) -> SweepSpec:
        return SweepSpec(model=model, fixed={"n": c}, grid={"mu": [1e-3 * i for i in range(n)]})

    out: dict = {
        "n_points": n_points,
        "cost": cost,
        "repeats": repeats,
        "cpus": os.cpu_count(),
        "load_average": os.getloadavg()[0],
    }
    names = ("pool1", "pool2", "point1", "point2", "cheap_pool2", "cheap_dask2")
    walls: dict[str, list] = {k: [] for k in names}
    with tempfile.TemporaryDirectory() as td:
        tmp = Path(td)
        with single_threaded_children():
            pools = {1: process_pool(1), 2: process_pool(2)}
        try:
            for w, ex in pools.items():
                _timed_sweep(ex, work(2 * w, 10), tmp, f"warm{w}")  # start the workers
            for i in range(repeats):
                for w, ex in pools.items():
                    walls[f"pool{w}"].append(
                        _timed_sweep(ex, work(n_points, cost), tmp, f"{w}{i}", walls[f"point{w}"])
                    )
                walls["cheap_pool2"].append(
                    _timed_sweep(pools[2], work(n_points, 1), tmp, f"c{i}")
                )
            if fem_points > 0:
                fem_dict = {
                    "model": "fem-tip",
                    "fixed": {"disk": "bh-53", "E": 12.25e6, "nu": 0.45, "mu": 0.3},
                }
                fem = parse_spec(
                    {
                        **fem_dict,
                        "grid": {"oversize_pct": {"start": 1, "stop": 6, "num": fem_points}},
                    }
                )
                warm = parse_spec({**fem_dict, "grid": {"oversize_pct": [0.5, 0.6]}})
                for w, ex in pools.items():  # gmsh, scikit-fem imports and the mesh cache
                    _timed_sweep(ex, warm, tmp, f"fw{w}")
                fem_wall = {w: _timed_sweep(ex, fem, tmp, f"fem{w}") for w, ex in pools.items()}
                out["fem_points"] = fem_points
                out["fem_pool1_per_point_s"] = fem_wall[1] / fem_points
                out["fem_speedup_2_vs_1"] = fem_wall[1] / fem_wall[2]
        finally:
            for ex in pools.values():
                ex.shutdown()
        med = {k: statistics.median(v) for k, v in walls.items() if v}
        out["pool1_per_point_s"] = med["pool1"] / n_points
        out["pool2_per_point_s"] = med["pool2"] / n_points
        out["speedup_2_vs_1"] = med["pool1"] / med["pool2"]
        # > 1: the two workers slow each other (shared cores, memory bandwidth), which
        # caps the speed-up at 2 / ratio
        out["point_time_ratio_2_vs_1"] = med["point2"] / med["point1"]
        out["pool2_cheap_per_point_s"] = med["cheap_pool2"] / n_points
        try:
            import distributed  # noqa: F401
        except ImportError:
            out["dask_overhead_per_point_s"] = None
            return out
        with dask_executor(local_workers=2) as (ex, _):
            _timed_sweep(ex, work(4, 10), tmp, "warm_dask")
            for i in range(repeats):
                walls["cheap_dask2"].append(_timed_sweep(ex, work(n_points, 1), tmp, f"d{i}"))
        dask_pp = statistics.median(walls["cheap_dask2"]) / n_points
        out["dask2_cheap_per_point_s"] = dask_pp
        out["dask_overhead_per_point_s"] = dask_pp - out["pool2_cheap_per_point_s"]
    return out
