"""Boundary element quadrature (pigfem.bem.quadrature): the dense far rule."""

import numpy as np

from pigfem.bem.geometry import polygon_mesh
from pigfem.bem.kelvin import kelvin_UT, kelvin_UT_components
from pigfem.bem.quadrature import integrate_dense_far, integrate_pairs, pair_rule

#: the same Gauss sums in another order: equal to a few round-offs of the largest entry
LAYOUT_ROUND_OFF = 1e-13


def _mesh():
    return polygon_mesh([[0, 0], [2.0, 0], [2.0, 0.5], [0, 0.5]], [6, 3, 6, 3])


def test_dense_far_rule_is_the_pairwise_far_rule():
    mesh = _mesh()
    x0 = mesh.nodes[:5]
    first = integrate_dense_far(
        mesh, x0, lambda dx, dy, nx, ny, w: kelvin_UT_components(dx, dy, nx, ny, 0.3, 4.0, w)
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


#: what the far and distant rules promise: below this fraction of each pair's largest entry
RULE_ACCURACY = 1e-7


def test_far_and_distant_rules_meet_their_accuracy_beyond_their_ratios():
    # a slender boundary with many elements: pairs from touching distance to far away
    from pigfem.bem.quadrature import (
        DISTANT_RATIO,
        FAR_RATIO,
        distance_to_elements,
        gauss_legendre,
    )

    mesh = polygon_mesh([[0, 0], [5.0, 0], [5.0, 1.0], [0, 1.0]], [100, 20, 100, 20])
    ii, ee = np.nonzero(np.ones((mesh.n_nodes, mesh.n_elements), bool))
    dist, _ = distance_to_elements(mesh, mesh.nodes[ii], ee)
    ratio = dist / mesh.lengths[ee]

    def kernel(r, n):
        return kelvin_UT(r, n, 0.3, 12.0)

    for kind, lo, hi in (("far", FAR_RATIO, DISTANT_RATIO), ("distant", DISTANT_RATIO, np.inf)):
        sel = np.flatnonzero((ratio >= lo) & (ratio < hi))
        assert sel.size > 100
        args = (mesh, mesh.nodes[ii[sel]], ee[sel])
        ref = integrate_pairs(*args, *gauss_legendre(16), kernel).reshape(sel.size, -1)
        got = integrate_pairs(*args, *pair_rule(kind), kernel).reshape(sel.size, -1)
        err = np.abs(got - ref).max(axis=1) / np.abs(ref).max(axis=1)
        assert err.max() < RULE_ACCURACY, kind
        # and the rule is not needlessly fine: one point fewer misses the promise
        n = pair_rule(kind)[0].size
        fewer = integrate_pairs(*args, *gauss_legendre(n - 1), kernel).reshape(sel.size, -1)
        assert (np.abs(fewer - ref).max(axis=1) / np.abs(ref).max(axis=1)).max() > RULE_ACCURACY
