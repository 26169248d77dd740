"""Tests of pigfem.analytical.hertz: Hertz line contact, Winkler K2, Johnson's approach."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from pigfem.analytical import hertz as hz
from pigfem.core.errors import InputError

E, NU, R = 12.25e6, 0.45, 2.0  # the thesis's Hertz check (App. D.2)
#: closed forms against adaptive quadrature: quadrature accuracy
QUAD = 1e-9
#: the same closed form evaluated twice (scalar and array, forward and inverse): round-off
ROUND_OFF = 1e-12
#: one closed form rearranged (p0 from F and a, the mean from p0): a few ulps
REARRANGED = 1e-14


def test_effective_modulus_and_radius():
    assert hz.effective_modulus(E, NU) == pytest.approx(E / (1 - NU**2), rel=1e-15)
    assert hz.effective_modulus(E, NU, E, NU) == pytest.approx(E / (2 * (1 - NU**2)))
    assert hz.effective_modulus(1.0, 0.0, 3.0, 0.0) == pytest.approx(0.75)
    assert hz.effective_radius(R) == R
    assert hz.effective_radius(R, R) == pytest.approx(R / 2)
    np.testing.assert_allclose(
        hz.effective_modulus(np.array([1.0, 2.0]), 0.0), [1.0, 2.0], rtol=ROUND_OFF, atol=0
    )
    for bad in [(0.0, NU), (-E, NU), (math.nan, NU), (E, 0.6), (E, -1.0)]:
        with pytest.raises(InputError):
            hz.effective_modulus(*bad)
    with pytest.raises(InputError, match="two flats"):
        hz.effective_radius(math.inf, math.inf)
    with pytest.raises(InputError):
        hz.effective_radius(-1.0)


def test_hertz_consistency_and_profile():
    Es = hz.effective_modulus(E, NU)
    F = 1.2e5
    h = hz.hertz_line_contact(F, R, Es)
    assert h.peak_pressure == pytest.approx(2 * F / (math.pi * h.half_width), rel=REARRANGED)
    assert h.mean_pressure == pytest.approx(math.pi * h.peak_pressure / 4, rel=REARRANGED)
    total, _ = quad(h.pressure, -h.half_width, h.half_width, epsabs=0, epsrel=1e-12)
    assert total == pytest.approx(F, rel=QUAD)
    assert h.pressure(1.5 * h.half_width) == 0.0
    # scaling: a ~ sqrt(F R / E*), p0 ~ sqrt(F E* / R)
    h4 = hz.hertz_line_contact(4 * F, R, Es)
    assert h4.half_width == pytest.approx(2 * h.half_width, rel=ROUND_OFF, abs=0)
    assert h4.peak_pressure == pytest.approx(2 * h.peak_pressure, rel=ROUND_OFF)
    arr = hz.hertz_line_contact(np.array([F, 4 * F]), R, Es)
    np.testing.assert_allclose(
        arr.half_width, [h.half_width, h4.half_width], rtol=ROUND_OFF, atol=0
    )
    with pytest.raises(InputError):
        arr.pressure(0.0)
    for bad in [(0.0, R, Es), (F, 0.0, Es), (F, R, -Es), (math.inf, R, Es)]:
        with pytest.raises(InputError):
            hz.hertz_line_contact(*bad)


def test_winkler_constants_match_hertz():
    f = hz.WINKLER_FACTORS
    assert round(f["half_width"], 3) == 1.178 and round(f["peak"], 3) == 0.849
    assert math.floor(f["peak"] * 1000) / 1000 == 0.848  # the thesis truncates 0.8488
    assert round(f["mean"], 3) == 1.013 and f["mean"] == pytest.approx(1.0134618, abs=1e-7)
    Es = hz.effective_modulus(E, NU)
    F = 3.0e5
    herz = hz.hertz_line_contact(F, R, Es)
    for match, attr in [("half_width", "half_width"), ("peak", "peak_pressure")]:
        K2 = hz.winkler_stiffness(Es, match)
        w = hz.winkler_line_contact(3 * F / (4 * K2), R, K2)  # the indentation carrying F
        assert w.force == pytest.approx(F, rel=REARRANGED)
        assert getattr(w, attr) == pytest.approx(getattr(herz, attr), rel=1e-13, abs=0)
    with pytest.raises(InputError, match="match"):
        hz.winkler_stiffness(Es, "median")


def test_winkler_force_is_integral_of_pressure():
    K2 = hz.winkler_stiffness(hz.effective_modulus(E, NU))
    for d in (0.02, 0.5):
        w = hz.winkler_line_contact(d, R, K2)
        assert w.half_width == pytest.approx(math.sqrt(2 * R * d))
        total, _ = quad(w.pressure, -w.half_width, w.half_width, epsabs=0, epsrel=1e-12)
        assert total == pytest.approx(4 * K2 * d / 3, rel=QUAD)
        assert w.force == pytest.approx(total, rel=QUAD)
    with pytest.raises(InputError):
        hz.winkler_line_contact(-0.01, R, K2)


def _axis_strain(E, nu, sx, sz):
    """Plane-strain axial strain from the in-plane stresses."""
    return ((1 - nu**2) * sz - nu * (1 + nu) * sx) / E


def _mcewen(p0, a, z):
    """Hertz (McEwen) stresses on the symmetry axis at depth z."""
    s = np.sqrt(a * a + z * z)
    return -p0 * ((a * a + 2 * z * z) / (a * s) - 2 * z / a), -p0 * a / s


@pytest.mark.parametrize("nu", [0.3, 0.45, 0.499])
def test_johnson_depth_form_is_the_integrated_axis_strain(nu):
    F = 1e4
    h = hz.hertz_line_contact(F, R, E / (1 - nu**2))
    a, p0 = h.half_width, h.peak_pressure
    d = 1000 * a

    def strain(z):
        sx, sz = _mcewen(p0, a, z)
        return -_axis_strain(E, nu, sx, sz)

    integral, _ = quad(strain, 0, d, points=[a, 10 * a, 100 * a], limit=200, epsrel=1e-12)
    approach = hz.cylinder_approach(F, R, E, nu, reference="depth", depth=d)
    # the closed form is the d >> a limit; the remainder is O((a/d)^2)
    assert approach == pytest.approx(integral, rel=1e-5)


def test_johnson_centre_form_is_the_integrated_disc_strain():
    """Centre approach of a disc with Hertz pressure on top and the reaction at the bottom.

    Along the loaded diameter the disc stress is McEwen's field of the contact, Flamant's
    field of the opposite line load, and the uniform tension F/(pi R) that frees the circle.
    """
    F = 1e3  # a / R ~ 3e-3
    h = hz.hertz_line_contact(F, R, E / (1 - NU**2))
    a, p0 = h.half_width, h.peak_pressure

    def strain(y):
        sx, sz = _mcewen(p0, a, y)
        sz = sz - 2 * F / (math.pi * (2 * R - y)) + F / (math.pi * R)
        sx = sx + F / (math.pi * R)
        return -_axis_strain(E, NU, sx, sz)

    integral, _ = quad(strain, 0, R, points=[a, 10 * a, 100 * a], limit=200, epsrel=1e-12)
    assert hz.cylinder_approach(F, R, E, NU) == pytest.approx(integral, rel=1e-4)


@pytest.mark.parametrize(
    ("reference", "depth", "top"), [("centre", None, 0.5), ("depth", 2.0, 0.3)]
)
def test_johnson_inverse_round_trip(reference, depth, top):
    d = np.array([0.02, 0.1, top])
    j = hz.cylinder_on_flat(d, R, E, NU, reference=reference, depth=depth)
    back = hz.cylinder_approach(j.force, R, E, NU, reference=reference, depth=depth)
    # approaches of centimetres: a default atol of 1e-8 m would hide a 1e-6 relative error
    np.testing.assert_allclose(back, d, rtol=ROUND_OFF, atol=0)
    assert np.all(np.diff(j.force) > 0)
    h = hz.hertz_line_contact(j.force, R, E / (1 - NU**2))
    np.testing.assert_allclose(j.half_width, h.half_width, rtol=ROUND_OFF, atol=0)
    assert j.reference == reference


def test_johnson_bad_input():
    with pytest.raises(InputError, match="largest approach"):
        hz.cylinder_on_flat(2.0, R, E, NU)  # beyond 4 R / e^2 = 1.08 m
    with pytest.raises(InputError, match="reference"):
        hz.cylinder_approach(1e4, R, E, NU, reference="surface")
    with pytest.raises(InputError, match="depth"):
        hz.cylinder_approach(1e4, R, E, NU, reference="depth")
    with pytest.raises(InputError, match="nu"):
        hz.cylinder_on_flat(0.01, R, E, 0.7)
