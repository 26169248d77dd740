"""The Winkler line contact (pigfem.lubrication.line_contact): the stiffness matched to
Hertz and the dry contact in closed form."""

import numpy as np
import pytest

from pigfem.core.errors import InputError
from pigfem.lubrication.footprint import WINKLER_CONSTANT
from pigfem.lubrication.line_contact import (
    WinklerCylinder,
    dry_line_contact,
    winkler_stiffness,
)

R, W, E_STAR = 0.01, 1000.0, 12.25e6 / (1 - 0.45**2)
#: closed forms evaluated two ways agree to round-off
EXACT = 1e-12


def test_stiffness_matches_hertz_half_width_and_peak_pressure():
    a_hertz = np.sqrt(4 * W * R / (np.pi * E_STAR))
    p0_hertz = np.sqrt(W * E_STAR / (np.pi * R))
    k_a = winkler_stiffness(W, R, E_STAR, constant=3 * np.pi / 8)
    assert dry_line_contact(W, R, k_a).half_width == pytest.approx(a_hertz, rel=EXACT)
    k_p = winkler_stiffness(W, R, E_STAR, constant=8 / (3 * np.pi))
    assert dry_line_contact(W, R, k_p).peak_pressure == pytest.approx(p0_hertz, rel=EXACT)


def test_default_stiffness_is_the_thesis_constant_over_the_own_half_width():
    k = winkler_stiffness(W, R, E_STAR)
    a = dry_line_contact(W, R, k).half_width
    assert k * a == pytest.approx(WINKLER_CONSTANT * E_STAR, rel=EXACT)
    assert a == pytest.approx(np.sqrt(1.5 * W * R / (WINKLER_CONSTANT * E_STAR)), rel=EXACT)


def test_dry_contact_carries_the_load_with_its_closed_form_width_and_peak():
    k = 2.0e10
    d = dry_line_contact(W, R, k)
    assert d.half_width == pytest.approx((3 * W * R / (2 * k)) ** (1 / 3), rel=EXACT)
    assert d.approach == pytest.approx(d.half_width**2 / (2 * R), rel=EXACT)
    assert d.peak_pressure == pytest.approx(3 * W / (4 * d.half_width), rel=EXACT)
    z = np.linspace(-d.half_width, d.half_width, 20001)
    # trapezoid error of a parabola on 20000 cells: 1/(3 * 20000^2) / (2/3) of the load
    assert np.trapezoid(d.pressure(z), z) == pytest.approx(W, rel=1e-8)
    assert d.pressure(np.array([-1.01, 1.01]) * d.half_width).tolist() == [0.0, 0.0]


def test_bad_inputs_are_named_errors():
    with pytest.raises(InputError):
        winkler_stiffness(-1.0, R, E_STAR)
    with pytest.raises(InputError):
        winkler_stiffness(W, R, E_STAR, constant=0.0)
    with pytest.raises(InputError):
        dry_line_contact(W, 0.0, 1e10)
    k = winkler_stiffness(W, R, E_STAR)
    with pytest.raises(InputError, match="span the dry contact"):
        WinklerCylinder(R, k, W, eta=0.1, inlet=-1e-4)
    with pytest.raises(InputError):
        WinklerCylinder(R, k, W, eta=0.0)


def test_default_film_ends_are_three_dry_half_widths():
    k = winkler_stiffness(W, R, E_STAR)
    cyl = WinklerCylinder(R, k, W, eta=0.1)
    a = cyl.dry.half_width
    assert (cyl.inlet, cyl.outlet) == pytest.approx((-3 * a, 3 * a), rel=EXACT)
    assert cyl.gap(2 * a) == pytest.approx(2 * a * a / R, rel=EXACT)
