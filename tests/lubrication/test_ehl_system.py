"""The discrete EHL system (pigfem.lubrication.ehl_system): Jacobian, saw-tooth detector."""

import numpy as np
import pytest

from pigfem.lubrication.ehl_system import EHLSystem, has_wiggles, state_of
from pigfem.lubrication.footprint import EHLParams, dry_film_height, geometry_of, graded_mesh

P = EHLParams()


@pytest.mark.parametrize("scheme", ["fitted", "fv", "thesis"])
def test_jacobian_matches_finite_differences(scheme):
    g = geometry_of(P)
    x = graded_mesh(g, 24)
    prob = EHLSystem(P, 2.0, x, scheme)
    rng = np.random.default_rng(0)
    z = state_of(prob, dry_film_height(P, x) * (1 + 0.3 * rng.random(x.size)))
    _, h, _, _, pa, jac, scale = prob.residual(z)
    ab = prob.jacobian(h, pa, jac, scale)
    n = z.size
    for j in range(n):
        e = np.zeros(n)
        e[j] = 1e-7
        col = (prob.residual(z + e, scale)[0] - prob.residual(z - e, scale)[0]) / 2e-7
        rows = np.arange(max(0, j - 2), min(n, j + 4))
        np.testing.assert_allclose(ab[2 + rows - j, j], col[rows], rtol=1e-5, atol=1e-7)


def test_wiggle_detector():
    saw = np.array([1.0, 2.0, 1.0, 2.0, 1.0, 2.0, 1.0])
    dip = np.array([5.0, 4.0, 2.0, 2.8, 2.69, 2.716, 2.711])
    assert has_wiggles(saw) and not has_wiggles(dip)
    assert not has_wiggles(np.linspace(1.0, 2.0, 10))
