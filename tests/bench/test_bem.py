"""The BEM benchmark (pigfem.bench.bem)."""

import numpy as np

from pigfem.bench.bem import bench


def test_bench_reports_timings():
    out = bench(nodes=(40, 80, 160))
    assert len(out["assembly_s"]) == 3 and all(t > 0 for t in out["total_s"])
    assert {"assembly_exponent", "solve_exponent", "crossover_nodes"} <= set(out)


#: both assemblies use the same rules per pair, so they differ by summation order only
DENSE_RTOL = 1e-12


def test_dense_reference_assembly_agrees_with_pigfem():
    from pigfem.bem.assembly import assemble
    from pigfem.bem.beam import TABLE_6_1, cantilever_mesh
    from pigfem.bench.bem_dense import bench, dense_assemble

    mesh = cantilever_mesh(TABLE_6_1, 40)
    ref, mats = dense_assemble(mesh, TABLE_6_1.nu), assemble(mesh, TABLE_6_1.nu)
    for a, b in ((ref.G, mats.G), (ref.H, mats.H)):
        assert np.abs(a - b).max() <= DENSE_RTOL * np.abs(b).max()
    out = bench(nodes=(40,), repeat=1)
    assert out["G_max_rel_diff"][0] <= DENSE_RTOL and out["u_max_rel_diff"][0] < 1e-9
    assert out["dense_assembly_s"][0] > 0 and out["pigfem_solve_s"][0] > 0
