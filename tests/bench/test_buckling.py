"""The buckling benchmark (pigfem.bench.buckling)."""

import pytest

pytest.importorskip("skfem")


@pytest.mark.slow
def test_bench_reports_the_ratios():
    from pigfem.bench.buckling import bench

    out = bench(harmonics=4, repeat=1)
    assert out["harmonics"] == 5
    assert out["check_s"] > out["harmonic_tangent_s"] > 0
    assert out["check_over_iteration"] > out["factorizations_over_iteration"] > 0
