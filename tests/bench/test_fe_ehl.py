"""The lubricated FE disk benchmark (pigfem.bench.fe_ehl)."""

import pytest

pytest.importorskip("gmsh")
pytest.importorskip("skfem")

#: the sequenced and the direct start solve one state to Newton's tolerance
SAME_STATE = 1e-6


@pytest.mark.slow
def test_bench_reports_the_ratios_and_one_state():
    from pigfem.bench.fe_ehl import bench

    out = bench(points=3, rounded_refine=4)
    assert out["fe_ehl_curve_points"] == 3 and out["ratio_point_to_dry"] > 0
    assert out["rounded_mu_sequenced"] == pytest.approx(out["rounded_mu_direct"], rel=SAME_STATE)
    assert out["ratio_sequenced_to_direct"] > 0 and out["rounded_curve_s"] > 0
