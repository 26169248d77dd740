"""Follower-pressure load stiffness: n = 0 is the solver's, conservative or refused, ring."""

import numpy as np
import pytest
from skfem import MeshTri

from pigfem.core.errors import InputError
from pigfem.core.materials import Hencky
from pigfem.fem.buckling import HarmonicForms, StabilityCheck, Support
from pigfem.fem.buckling.load import critical_load_factor
from pigfem.fem.solid import Fix, Pressure, SolidProblem

#: the n = 0 meridian block uses the same facet quadrature as the solver: round-off
ROUNDOFF = 1e-13
#: thin-ring theory neglects terms of relative order n^2 (h/R)^2 (h/R = 0.02, n = 2)
RING_RTOL = 4 * 0.02**2


def _ring(nr=2, q=1.0, h=0.02):
    mesh = MeshTri.init_tensor(np.linspace(1 - h / 2, 1 + h / 2, nr + 1), np.array([0.0, h]))
    mesh = mesh.with_boundaries(
        {
            "outer": lambda x: x[0] > 1 + h / 2 - 1e-12,
            "ends": lambda x: (x[1] < 1e-12) | (x[1] > h - 1e-12),
        }
    )
    cond = [Fix("z", 0.0, boundary="ends"), Pressure("outer", q, follower=True)]
    return SolidProblem(mesh, Hencky(1e6, 0.3), conditions=cond)


def test_n0_meridian_block_is_the_solver_follower_tangent():
    prob = _ring(q=2e3)
    x = prob.solve(0.7).x
    forms = HarmonicForms(prob)
    L0, L1 = forms.follower.data(x, 0.7)
    ff, p = prob._followers[0]
    _, Ki = ff.follower_pressure(p, x, True)
    from scipy import sparse

    A = sparse.csr_matrix((L0, forms.mass.indices, forms.mass.indptr), shape=forms.mass.shape)
    nd = forms.nd
    # the stiffness is minus the load's derivative (K = K_int - df_ext/dx)
    assert abs(A[:nd, :nd] + 0.7 * Ki).max() <= ROUNDOFF * abs(Ki).max() * 0.7
    B = sparse.csr_matrix((L1, forms.mass.indices, forms.mass.indptr), shape=forms.mass.shape)
    assert abs(B - B.T).max() == 0.0  # the n part is symmetric by construction
    assert abs(B[:nd, :nd]).max() == 0.0  # and couples only with U_t


def test_load_factor_is_needed():
    prob = _ring()
    with pytest.raises(InputError, match="load_factor"):
        HarmonicForms(prob).at(np.zeros(prob.ndofs))


def test_open_loaded_boundary_is_refused():
    """Free ends of the loaded curve: the end terms make the load stiffness unsymmetric."""
    mesh = MeshTri.init_tensor(np.linspace(1.0, 2.0, 3), np.linspace(-0.1, 0.1, 2))
    mesh = mesh.with_boundaries({"outer": lambda x: x[0] > 2 - 1e-9})
    cond = [Fix("z", 0.0, point=(1.0, -0.1)), Pressure("outer", 1e4, follower=True)]
    prob = SolidProblem(mesh, Hencky(1e6, 0.3), conditions=cond)
    x = prob.solve(1.0).x
    with pytest.raises(InputError, match="conservative"):
        StabilityCheck(prob).check(x, [2], load_factor=1.0)


def test_hydrostatic_ring_critical_load():
    """n = 2 of a thin cylinder under hydrostatic pressure: 3 D / R^3 (not the dead 4 D/R^3)."""
    E, nu, h = 1e6, 0.3, 0.02
    D = E * h**3 / (12 * (1 - nu**2))
    prob = _ring(nr=2, q=3 * D)
    check = StabilityCheck(prob, [Support("z", "ends")])
    crit = critical_load_factor(prob, check, 2, 0.5)
    assert crit.load_factor == pytest.approx(1.0, abs=RING_RTOL)
