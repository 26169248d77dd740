"""Boundary element quadrature (pigfem.bem.quadrature): the dense far rule."""

import numpy as np

from pigfem.bem.geometry import polygon_mesh
from pigfem.bem.kelvin import kelvin_UT
from pigfem.bem.quadrature import integrate_dense_far, integrate_pairs, pair_rule

#: the same Gauss sums in another order: equal to a few round-offs of the largest entry
LAYOUT_ROUND_OFF = 1e-13


def _mesh():
    return polygon_mesh([[0, 0], [2.0, 0], [2.0, 0.5], [0, 0.5]], [6, 3, 6, 3])


def test_dense_far_rule_is_the_pairwise_far_rule():
    mesh = _mesh()
    x0 = mesh.nodes[:5]
    first = integrate_dense_far(
        mesh, x0, lambda r, n: kelvin_UT(r, n, 0.3, 4.0, components_first=True)
    )
    assert first.shape == (2, 2, 2, 2, 5, mesh.n_elements)
    last = np.moveaxis(first, (-2, -1), (0, 1))
    scale = np.abs(last).max()
    # pairs that do not touch their source point: the same rule element by element
    ii, ee = np.nonzero(np.ones((5, mesh.n_elements), bool))
    keep = ~(mesh.conn[ee] == ii[:, None]).any(axis=1)
    xq, wq = pair_rule("far")
    pairs = integrate_pairs(
        mesh, x0[ii[keep]], ee[keep], xq, wq, lambda r, n: kelvin_UT(r, n, 0.3, 4.0)
    )
    np.testing.assert_allclose(
        last[ii[keep], ee[keep]], pairs, rtol=0, atol=LAYOUT_ROUND_OFF * scale
    )
