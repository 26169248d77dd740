"""``pigfem bench``: every model timed beside a baseline in the same run, as ratios.

Wall-clock times on a shared machine vary, so each benchmark reports medians of several
runs and, above all, the ratio to a baseline that is also code of this project, measured in
the same process moments apart. Nothing here is asserted in the tests.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable

__all__ = ["BENCHES", "bench_analytical", "bench_bem_vs_fem", "bench_disk", "run_benches"]

#: repetitions of the cheap benchmarks (the median is reported)
REPEAT = 5
#: Poisson ratio of the BEM-vs-FEM cantilever bench, where displacement P2 does not lock
BEM_VS_FEM_NU = 0.3


def _median_time(fn: Callable[[], object], repeat: int = REPEAT) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def bench_analytical(n: int = 10_000) -> dict:
    """Vectorized wall force model on ``n`` oversizes vs a Python loop of scalar calls."""
    import numpy as np

    from pigfem.analytical.wall import wall_force
    from pigfem.core.sealing_disk import get_disk

    disk = get_disk("bh-53")
    ov = np.linspace(0.5, 10.0, n)
    vec = _median_time(lambda: wall_force(disk, ov, E=12.25e6, nu=0.45, mu=0.3))
    k = 200
    loop = _median_time(
        lambda: [wall_force(disk, float(o), E=12.25e6, nu=0.45, mu=0.3) for o in ov[:k]], 3
    ) * (n / k)
    return {
        "evaluations": n,
        "vectorized_s": vec,
        "scalar_loop_s (extrapolated)": loop,
        "speedup": loop / vec,
    }


def bench_disk(repeat: int = 3) -> dict:
    """One Fcirc-oversize curve (0.5-7 %, Mooney-Rivlin, default mesh), and its baseline:
    the same curve measured at the load point (no outermost-point corrections)."""
    from pigfem.core.materials import default_mooney_rivlin
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.disk.tip import DiskModel, TipLoad

    disk = get_disk("bh-53")
    ov = [0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]

    def curve(measure):
        model = DiskModel(disk, default_mooney_rivlin(), TipLoad(0.3))
        return model.sweep(ov, measure=measure)

    outer = _median_time(lambda: curve("outermost"), repeat)
    load = _median_time(lambda: curve("load_point"), repeat)
    sw = curve("outermost")
    return {
        "dofs": sw.dofs,
        "points": len(sw.points),
        "curve_outermost_s": outer,
        "curve_load_point_s": load,
        "outermost_over_load_point": outer / load,
        "newton_iterations": sum(p.newton_iterations for p in sw.points),
    }


def bench_bem_vs_fem(repeat: int = 3) -> dict:
    """The exact-data cantilever (Table 6.1, nu = 0.3): BEM with 386 nodes against FEM P2 at
    h = 0.125 m, run time and tip error of each, and the FEM's speed-up at its accuracy."""
    from dataclasses import replace

    from pigfem.analytical.cantilever import TABLE_6_1
    from pigfem.bem.beam import solve_cantilever
    from pigfem.fem.cantilever import fem_cantilever

    pb = replace(TABLE_6_1, nu=BEM_VS_FEM_NU)
    bem = [solve_cantilever(386, "exact", pb) for _ in range(repeat)]
    fem = [fem_cantilever(pb, 0.125, "displacement") for _ in range(repeat)]
    t_bem = statistics.median(r.runtime_s for r in bem)
    t_fem = statistics.median(r.runtime_s for r in fem)
    return {
        "bem_nodes": 386,
        "bem_s": t_bem,
        "bem_tip_error": bem[0].rel_error,
        "fem_dofs": fem[0].dofs,
        "fem_s": t_fem,
        "fem_tip_error": fem[0].rel_error,
        "bem_over_fem_time": t_bem / t_fem,
        "bem_over_fem_error": bem[0].rel_error / fem[0].rel_error,
    }


def _buckling():
    from pigfem.bench.buckling import bench

    return bench()


def _fe_ehl():
    from pigfem.bench.fe_ehl import bench

    return bench()


def _fem():
    from pigfem.bench.fem import bench

    return bench()


def _ehl():
    from pigfem.bench.ehl import bench

    return bench()


def _bem():
    from pigfem.bench.bem import bench

    return bench()


def _sweep():
    from pigfem.bench.sweep import bench_sweep

    return bench_sweep()


def _bem_dense():
    from pigfem.bench.bem_dense import bench

    return bench()


def _fem_peer():
    # FElupe is optional: without it the bench returns {"skipped": ...}
    from pigfem.bench.peer import bench

    return bench()


#: the benches of ``pigfem bench`` by name, each returning its rows
BENCHES: dict[str, Callable[[], dict]] = {
    "analytical": bench_analytical,
    "disk": bench_disk,
    "fem": _fem,
    "ehl": _ehl,
    "bem": _bem,
    "bem-dense": _bem_dense,
    "bem-vs-fem": bench_bem_vs_fem,
    "sweep": _sweep,
    "fem-peer": _fem_peer,
    "buckling": _buckling,
    "fe-ehl": _fe_ehl,
}


def run_benches(names=None, progress: Callable[[str], None] | None = None) -> dict:
    """Run the named benchmarks (all by default); each result keyed by name."""
    from pigfem.core.errors import InputError

    names = list(names) if names else list(BENCHES)
    unknown = [n for n in names if n not in BENCHES]
    if unknown:
        raise InputError(f"unknown bench {unknown[0]!r} (known: {', '.join(BENCHES)})")
    out = {}
    for name in names:
        if progress is not None:
            progress(name)
        t0 = time.perf_counter()
        out[name] = BENCHES[name]()
        out[name]["bench_wall_s"] = time.perf_counter() - t0
    return out
