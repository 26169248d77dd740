"""The Stribeck curve (pigfem.lubrication.stribeck_curve)."""

import numpy as np
import pytest

from pigfem.core.errors import InputError
from pigfem.lubrication.footprint import EHLParams
from pigfem.lubrication.stribeck_curve import plot_stribeck, stribeck

P = EHLParams()
#: a product and a sum of a few floats: round-off
ROUND_OFF = 1e-12


def test_stribeck_falls_and_plots(tmp_path):
    pytest.importorskip("matplotlib")
    curve = stribeck(P, np.geomspace(0.01, 10.0, 8), n_nodes=150)
    assert np.all(np.diff(curve.mu) < 0)
    # lubrication numbers of 1e-8 and below: a default atol of 1e-8 would accept anything
    np.testing.assert_allclose(
        curve.lubrication, P.eta * curve.speed / P.fwall, rtol=ROUND_OFF, atol=0
    )
    np.testing.assert_allclose(
        curve.mu, curve.mu_asperity + curve.mu_fluid, rtol=ROUND_OFF, atol=0
    )
    path = plot_stribeck(curve, tmp_path / "s.png")
    assert path.stat().st_size > 1000


def test_speeds_must_increase():
    with pytest.raises(InputError):
        stribeck(P, [1.0, 0.5])
