"""The FEM benchmark (pigfem.bench.fem)."""

import pytest

pytest.importorskip("skfem")


def test_disk_like_problem_small():
    from pigfem.bench.fem import disk_like_problem

    prob = disk_like_problem(8, 2)
    sol = prob.solve()
    assert prob.reaction(sol, coupling="rim", component="r") < 0


@pytest.mark.slow
def test_bench_reports_timings():
    from pigfem.bench.fem import bench

    out = bench()
    assert out["dofs"] > 9000 and 0 < out["assembly_fraction"] < 1
    assert out["newton_residuals"][-1] < 1e-9
