"""The axisymmetric convention (coordinate 0 is r, 1 is z), checked by Pappus's theorem."""

import numpy as np
import pytest

from pigfem.core import axisym

#: P1 quadrature integrates the linear weight r exactly, Pappus is a product: round-off
VOLUME_ROUND_OFF = 1e-13


def test_indices_fixed():
    assert (axisym.R, axisym.Z) == (0, 1)


def test_pappus_rectangle_by_fem_quadrature():
    skfem = pytest.importorskip("skfem")
    ri, ro, h = 0.05, 0.16, 0.015
    mesh = skfem.MeshTri.init_tensor(np.linspace(ri, ro, 9), np.linspace(0.0, h, 4))
    basis = skfem.Basis(mesh, skfem.ElementTriP1())

    @skfem.Functional
    def volume(w):
        return axisym.per_radian_weight(w.x)

    per_radian = volume.assemble(basis)
    exact = np.pi * (ro**2 - ri**2) * h
    pappus = axisym.revolved_volume((ro - ri) * h, 0.5 * (ri + ro))
    # a volume of 1e-3 m^3: abs=0, or 1e-12 would decide instead of rel
    assert 2 * np.pi * per_radian == pytest.approx(exact, rel=VOLUME_ROUND_OFF, abs=0)
    assert pappus == pytest.approx(exact, rel=VOLUME_ROUND_OFF, abs=0)


def test_radius_is_coordinate_zero():
    x = np.array([[0.1, 0.2], [5.0, 6.0]])
    np.testing.assert_array_equal(axisym.radius(x), [0.1, 0.2])
    np.testing.assert_allclose(axisym.hoop_stretch(x, np.array([0.01, -0.02])), [1.1, 0.9])
