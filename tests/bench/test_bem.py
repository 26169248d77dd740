"""The BEM benchmark (pigfem.bench.bem)."""

from pigfem.bench.bem import bench


def test_bench_reports_timings():
    out = bench(nodes=(40, 80, 160))
    assert len(out["assembly_s"]) == 3 and all(t > 0 for t in out["total_s"])
    assert {"assembly_exponent", "solve_exponent", "crossover_nodes"} <= set(out)
