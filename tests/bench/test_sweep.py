"""The sweep benchmark (pigfem.bench.sweep)."""

import pytest


@pytest.mark.slow
def test_bench_runs():
    from pigfem.bench.sweep import bench_sweep as bench

    out = bench(n_points=4, cost=2, repeats=1)
    assert out["speedup_2_vs_1"] > 0 and out["pool1_per_point_s"] > 0
