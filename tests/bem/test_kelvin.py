"""Kelvin's plane-strain kernels and their Stokes limit (pigfem.bem.kelvin)."""

import numpy as np
import pytest

from pigfem.bem.kelvin import (
    kelvin_D,
    kelvin_S,
    kelvin_T,
    kelvin_U,
    kelvin_UT,
    stokes_pressure,
    stokeslet,
    stresslet,
)

#: central differences of smooth kernels with step 1e-6 at unit distance: ~1e-9 truncation
FD_TOL = 1e-6
#: the fused kernel evaluates the same formulas as the separate ones in another order
FUSED_ROUND_OFF = 1e-13
#: Kelvin's kernels at nu = 1/2 are the Stokes kernels term by term: a few ulps
STOKES_LIMIT = 1e-14

X = np.array([0.7, -0.4])
N = np.array([0.6, 0.8])
X0 = np.array([0.1, 0.2])


def _fd_stress(ufun, x, nu, h=1e-6):
    """Plane-strain Hooke stress (unit shear modulus) of ``ufun`` by central differences."""
    lam = 2 * nu / (1 - 2 * nu)
    g = np.zeros((2, 2))
    for m in range(2):
        e = np.zeros(2)
        e[m] = h
        g[:, m] = (ufun(x + e) - ufun(x - e)) / (2 * h)
    eps = 0.5 * (g + g.T)
    return lam * np.trace(eps) * np.eye(2) + 2 * eps


@pytest.mark.parametrize("nu", [0.0, 0.3, 0.45])
def test_traction_kernel_is_traction_of_displacement_kernel(nu):
    for ll in range(2):
        s = _fd_stress(lambda x, ll=ll: kelvin_U(x - X0, nu)[ll], X, nu)
        np.testing.assert_allclose(kelvin_T(X - X0, N, nu)[ll], s @ N, atol=FD_TOL)


@pytest.mark.parametrize("nu", [0.0, 0.3])
def test_stress_kernels_are_derivatives_of_somigliana(nu):
    for k in range(2):
        s_d = _fd_stress(lambda xi, k=k: kelvin_U(X - xi, nu)[k], X0, nu)
        np.testing.assert_allclose(kelvin_D(X - X0, nu)[k], s_d, atol=FD_TOL)
        s_s = _fd_stress(lambda xi, k=k: -kelvin_T(X - xi, N, nu)[:, k], X0, nu)
        np.testing.assert_allclose(kelvin_S(X - X0, N, nu)[k], -s_s, atol=FD_TOL)


def test_fused_kernel_matches_separate_ones():
    r = np.random.default_rng(1).normal(size=(5, 3, 2))
    n = np.broadcast_to(N, r.shape)
    ut = kelvin_UT(r, n, 0.3, 2.5)
    np.testing.assert_allclose(ut[..., 0, :, :], kelvin_U(r, 0.3, 2.5), rtol=FUSED_ROUND_OFF)
    np.testing.assert_allclose(ut[..., 1, :, :], kelvin_T(r, n, 0.3), rtol=FUSED_ROUND_OFF)


def test_fused_kernel_components_first_is_the_same_array():
    r = np.random.default_rng(2).normal(size=(4, 6, 2))
    n = np.broadcast_to(N, r.shape)
    last = kelvin_UT(r, n, 0.3, 2.5)
    first = kelvin_UT(r, n, 0.3, 2.5, components_first=True)
    assert first.shape == (2, 2, 2, 4, 6) and first.flags.c_contiguous
    np.testing.assert_array_equal(np.moveaxis(first, (0, 1, 2), (-3, -2, -1)), last)


def test_kelvin_at_half_is_the_stokeslet_and_stresslet():
    r = X - X0
    np.testing.assert_allclose(kelvin_U(r, 0.5), stokeslet(r), rtol=STOKES_LIMIT)
    np.testing.assert_allclose(kelvin_T(r, N, 0.5), stresslet(r, N), rtol=STOKES_LIMIT)


def test_stokeslet_solves_stokes_equations():
    # eta lap(u) - grad(p) + f delta = 0 away from the source, div u = 0
    h = 1e-4
    lap = np.zeros((2, 2))
    div = np.zeros(2)
    gradp = np.zeros((2, 2))
    for m in range(2):
        e = np.zeros(2)
        e[m] = h
        up, um, u0 = stokeslet(X + e - X0), stokeslet(X - e - X0), stokeslet(X - X0)
        lap += (up - 2 * u0 + um) / h**2
        div += (up[:, m] - um[:, m]) / (2 * h)
        gradp[:, m] = (stokes_pressure(X + e - X0) - stokes_pressure(X - e - X0)) / (2 * h)
    np.testing.assert_allclose(lap - gradp, 0.0, atol=1e-5)
    np.testing.assert_allclose(div, 0.0, atol=1e-8)
