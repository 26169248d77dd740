"""The exact end-loaded cantilever (pigfem.analytical.cantilever): elasticity, resultants, tip."""

import numpy as np
import pytest

from pigfem.analytical.cantilever import (
    TABLE_6_1,
    CantileverProblem,
    exact_displacement,
    exact_stress,
    tip_deflection,
)
from pigfem.core.errors import InputError

#: closed forms evaluated two ways (polynomials of O(1) data): round-off
ROUND_OFF = 1e-12
#: central differences of the cubic displacement with step 1e-5 m, per unit end load:
#: round-off eps E |u| / h is about 1e-6 Pa
FD_TOL = 1e-6
#: the clamp centre's displacement and the faces' tractions vanish identically
EXACT_ZERO = 1e-16


def _bending_stress(pb):
    """Largest bending stress, at the clamp's outer fibres [Pa]: the problem's stress scale."""
    return pb.P * pb.L * (pb.h / 2) / pb.I


def _section(pb, x, n=4):
    """Gauss-Legendre points and weights across the section at ``x``: exact for the cubic
    stress profiles of the exact solution."""
    s, w = np.polynomial.legendre.leggauss(n)
    y = 0.5 * pb.h * s
    return np.stack([np.full_like(y, x), y], axis=1), 0.5 * pb.h * w


@pytest.mark.parametrize("nu", [0.3, 0.45])
def test_exact_solution_satisfies_hooke_and_equilibrium(nu):
    pb = CantileverProblem(nu=nu)
    lam = pb.E * nu / ((1 + nu) * (1 - 2 * nu))
    G = pb.shear_modulus
    x = np.array([1.3, 0.2])
    h = 1e-5
    g = np.zeros((2, 2))
    for m in range(2):
        e = np.zeros(2)
        e[m] = h
        g[:, m] = (exact_displacement(pb, x + e) - exact_displacement(pb, x - e)) / (2 * h)
    eps = 0.5 * (g + g.T)
    sig = lam * np.trace(eps) * np.eye(2) + 2 * G * eps
    np.testing.assert_allclose(sig, exact_stress(pb, x), atol=FD_TOL * pb.P)
    # traction free top and bottom, resultant P at the loaded end
    y = np.linspace(-0.5, 0.5, 2001)
    s_end = exact_stress(pb, np.stack([np.full_like(y, pb.L), y], axis=1))
    assert np.trapezoid(s_end[:, 0, 1], y) == pytest.approx(-pb.P, rel=1e-6)
    np.testing.assert_allclose(
        exact_stress(pb, [[2.0, 0.5]])[0, :, 1], 0.0, atol=EXACT_ZERO * _bending_stress(pb)
    )


def test_clamp_conventions_and_bernoulli():
    pb = TABLE_6_1
    bernoulli = tip_deflection(pb, "bernoulli")
    assert tip_deflection(pb, "exact", "axis") == pytest.approx(bernoulli, rel=ROUND_OFF, abs=0)
    shear = 3 * pb.E_plane_strain * 0.25 / (2 * pb.shear_modulus * pb.L**2)
    assert tip_deflection(pb) / bernoulli - 1 == pytest.approx(shear, rel=ROUND_OFF, abs=0)
    origin = exact_displacement(pb, [0.0, 0.0])
    np.testing.assert_allclose(origin, 0.0, atol=EXACT_ZERO * bernoulli)


@pytest.mark.parametrize("L", [5.0, 20.0, 100.0])
def test_tip_deflection_is_bernoulli_plus_shear(L):
    pb = CantileverProblem(nu=0.3, L=L)
    c = pb.h / 2
    bending = pb.P * L**3 / (3 * pb.E_plane_strain * pb.I)
    shear = pb.P * c**2 * L / (2 * pb.I * pb.shear_modulus)
    assert tip_deflection(pb, "bernoulli") == pytest.approx(bending, rel=ROUND_OFF, abs=0)
    assert tip_deflection(pb) == pytest.approx(bending + shear, rel=ROUND_OFF, abs=0)
    assert tip_deflection(pb, clamp="axis") == pytest.approx(bending, rel=ROUND_OFF, abs=0)


def test_long_beams_tend_to_bernoulli_as_h_over_l_squared():
    excess = []
    for L in (5.0, 50.0, 500.0):
        pb = CantileverProblem(nu=0.3, L=L)
        excess.append(tip_deflection(pb) / tip_deflection(pb, "bernoulli") - 1)
    # the shear share 3 E* h^2 / (8 G L^2) falls 100-fold per decade of length; the ratio
    # loses digits to the cancellation in tip / bernoulli - 1 (1e-16 / 6e-6 at L = 500)
    assert excess[0] > 0
    np.testing.assert_allclose(np.array(excess[:-1]) / excess[1:], 100.0, rtol=1e-9)


@pytest.mark.parametrize("nu", [0.3, 0.5])
@pytest.mark.parametrize("x", [0.0, 1.7, 5.0])
def test_section_resultants_are_the_beam_forces(nu, x):
    pb = CantileverProblem(nu=nu)
    pts, w = _section(pb, x)
    s = exact_stress(pb, pts)
    scale = _bending_stress(pb) * pb.h
    # shear force -P in every section, no axial force, bending moment P (L - x)
    assert w @ s[:, 0, 1] == pytest.approx(-pb.P, rel=ROUND_OFF)
    assert w @ s[:, 0, 0] == pytest.approx(0.0, abs=ROUND_OFF * scale)
    assert w @ (s[:, 0, 0] * pts[:, 1]) == pytest.approx(
        pb.P * (pb.L - x), rel=ROUND_OFF, abs=ROUND_OFF * scale * pb.h
    )


def test_free_end_carries_only_the_load_and_the_faces_are_free():
    pb = TABLE_6_1
    pts, w = _section(pb, pb.L)
    s = exact_stress(pb, pts)
    np.testing.assert_allclose(s[:, 0, 0], 0.0, atol=EXACT_ZERO * _bending_stress(pb))
    assert w @ s[:, 0, 1] == pytest.approx(-pb.P, rel=ROUND_OFF)
    x = np.linspace(0.0, pb.L, 11)
    for y in (-pb.h / 2, pb.h / 2):
        faces = exact_stress(pb, np.stack([x, np.full_like(x, y)], axis=1))
        np.testing.assert_allclose(faces[:, :, 1], 0.0, atol=EXACT_ZERO * _bending_stress(pb))


def test_plane_strain_moduli():
    pb = CantileverProblem(nu=0.3)
    assert pb.E_plane_strain == pytest.approx(pb.E / (1 - 0.3**2), rel=ROUND_OFF)
    assert pb.nu_plane_strain == pytest.approx(0.3 / 0.7, rel=ROUND_OFF, abs=0)
    # the shear modulus is the same in both sets of constants
    assert pb.E_plane_strain / (2 * (1 + pb.nu_plane_strain)) == pytest.approx(
        pb.shear_modulus, rel=ROUND_OFF
    )
    assert pb.I == pytest.approx(pb.h**3 / 12, rel=ROUND_OFF, abs=0)


def test_bad_input():
    for bad in ({"h": -1.0}, {"L": 0.0}, {"P": float("nan")}, {"nu": 0.6}, {"nu": -1.0}):
        with pytest.raises(InputError):
            CantileverProblem(**bad)
    with pytest.raises(InputError, match="model"):
        tip_deflection(TABLE_6_1, "timoshenko")
    with pytest.raises(InputError, match="clamp"):
        tip_deflection(TABLE_6_1, clamp="wall")
