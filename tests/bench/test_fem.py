"""The FEM benchmark (pigfem.bench.fem)."""

import pytest

pytest.importorskip("skfem")


def test_disk_like_problem_small():
    from pigfem.bench.fem import disk_like_problem

    prob = disk_like_problem(8, 2)
    sol = prob.solve()
    assert prob.reaction(sol, coupling="rim", component="r") < 0


def test_disk_iteration_parts_on_a_coarse_mesh():
    from pigfem.bench.fem import disk_iteration

    out = disk_iteration(size=0.008, repeat=1)
    # the neo-Hooke tangent under the dead tip load is symmetric: LDL^T, the same correction
    assert out["solve_method"] == "ldl"
    assert out["ldl_lu_diff"] < 1e-8
    assert out["assembly_tangent_s"] > 0 and out["residual_s"] > 0 and out["lu_over_ldl"] > 0


@pytest.mark.slow
def test_bench_reports_timings():
    from pigfem.bench.fem import bench

    out = bench()
    assert out["dofs"] > 9000 and 0 < out["assembly_fraction"] < 1
    assert out["newton_residuals"][-1] < 1e-9
