"""The BEM cantilever (pigfem.bem.beam): boundary data, solves, mesh, bad input."""

import numpy as np
import pytest

from pigfem.bem.beam import TABLE_6_1, CantileverProblem, cantilever_mesh, solve_cantilever
from pigfem.core.errors import InputError


def test_exact_data_second_order_and_thesis_bcs():
    errs = [solve_cantilever(n).rel_error for n in (96, 192)]
    assert errs[1] < 0.01
    assert np.log2(errs[0] / errs[1]) > 1.7  # second order (expected 2)
    r = solve_cantilever(96, "thesis")
    assert r.reference_name == "bernoulli"
    assert 0.03 < r.rel_error < 0.08  # shear deflection that Bernoulli leaves out


def test_mesh_has_a_mid_node_on_the_clamp_and_bad_input():
    mesh = cantilever_mesh(TABLE_6_1, 60)
    clamp = mesh.nodes[mesh.nodes_on(3)]
    assert np.abs(clamp[:, 1]).min() < 1e-12
    with pytest.raises(InputError):
        cantilever_mesh(TABLE_6_1, 8)
    with pytest.raises(InputError):
        CantileverProblem(h=-1.0)
    with pytest.raises(InputError):
        solve_cantilever(50, "nonsense")
