"""The FEM peer benchmark (pigfem.bench.peer): pigfem against FElupe on the same disk."""

import sys

import numpy as np
import pytest

#: the two codes assemble the same discretization (mesh, P2 space, quadrature, load vector),
#: so only their Newton stopping points (1e-9 relative residual) can separate the Fcirc
FCIRC_RTOL = 1e-8
#: a shape-function gradient against central differences (step 1e-6): truncation ~1e-11
GRADIENT_ATOL = 1e-8


def test_fcirc_agrees_with_felupe_on_a_coarse_mesh():
    pytest.importorskip("felupe")
    from pigfem.bench.peer import compare

    out = compare(
        sizes=(0.015,), targets=(0.25, 0.5, 1.0), report_at=(0.5, 1.0), repeat=1, stock_check=False
    )
    n = out["dofs"][0]
    assert out["dofs_felupe"] == [n]
    assert np.all(np.abs(out[f"fcirc_rel_diff_{n}"]) < FCIRC_RTOL)
    assert out["fcirc_max_rel_diff_all_targets"][0] < FCIRC_RTOL
    assert out["load_vector_rel_diff"][0] < FCIRC_RTOL
    assert out["felupe_sweep_s"][0] > 0 and out["pigfem_s_per_iteration"][0] > 0
    # FElupe with SuperLU reaches the same states as with pigfem's LDL^T
    assert out["felupe_superlu_fcirc_rel_diff"][0] < FCIRC_RTOL
    assert out["felupe_superlu_over_pigfem_sweep"][0] > 0


def test_bench_p2_element_has_the_derivatives_of_its_shape_functions():
    fem = pytest.importorskip("felupe")
    from pigfem.bench.felupe_disk import p2_triangle

    el = p2_triangle(fem)
    h = 1e-6
    for rs in ((0.1, 0.3), (0.6, 0.2), (0.25, 0.5)):
        x = np.array(rs)
        fd = np.stack(
            [(el.function(x + h * e) - el.function(x - h * e)) / (2 * h) for e in np.eye(2)],
            axis=1,
        )
        assert np.abs(el.gradient(x) - fd).max() < GRADIENT_ATOL
        assert el.function(x).sum() == pytest.approx(1.0)


def test_bench_without_felupe_is_skipped(monkeypatch):
    from pigfem.bench.felupe_disk import FELUPE_MISSING
    from pigfem.bench.registry import BENCHES

    monkeypatch.setitem(sys.modules, "felupe", None)  # import felupe now raises ImportError
    assert BENCHES["fem-peer"]() == {"skipped": FELUPE_MISSING}
    assert "pip install 'pigfem[peer]'" in FELUPE_MISSING
