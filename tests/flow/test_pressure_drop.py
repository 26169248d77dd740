"""Tests of pigfem.flow.pressure_drop and pigfem.flow.losses: Churchill, Idelchik, dP."""

import math

import numpy as np
import pytest

from pigfem.core.errors import InputError
from pigfem.flow.losses import (
    churchill_darcy,
    churchill_fanning,
    contraction_idelchik,
    deflector_disk_loss,
    expansion_borda_carnot,
)
from pigfem.flow.pressure_drop import (
    TABLE_8_1,
    WATER,
    BypassGeometry,
    Fluid,
    bypass_cd,
    bypass_pressure_drop,
    reynolds_number,
)

fluids = pytest.importorskip("fluids")

#: pigfem against the fluids library (relative): round-off of two implementations
TOL_LIBRARY = 1e-10
#: Churchill's correlation at Re = 50 is the laminar 16/Re up to its turbulent term (1e-16)
LAMINAR = 1e-12
#: one closed form evaluated twice (another input, the same formula typed out): a few ulps
ROUND_OFF = 1e-14


@pytest.mark.parametrize("eps", [0.0, 1e-6 / 0.032, 1e-4, 1e-2, 0.05])
def test_churchill_darcy_matches_fluids(eps):
    re = np.geomspace(1e-2, 1e9, 400)
    ref = np.array([fluids.friction.Churchill_1977(float(r), eps) for r in re])
    np.testing.assert_allclose(churchill_darcy(re, eps), ref, rtol=TOL_LIBRARY, atol=0)


def test_thesis_factor_two_is_fanning():
    # laminar limit: Fanning 16/Re, Darcy 64/Re
    assert churchill_fanning(50.0, 0.0) == pytest.approx(16.0 / 50.0, rel=LAMINAR, abs=0)
    assert churchill_darcy(50.0, 0.0) == pytest.approx(64.0 / 50.0, rel=LAMINAR)
    assert churchill_darcy(1e5, 1e-4) == pytest.approx(4 * churchill_fanning(1e5, 1e-4))


def test_churchill_no_overflow_at_extremes():
    f = churchill_fanning(np.array([1e-30, 1e-12, 1e15]), 0.0)
    assert np.all(np.isfinite(f))
    assert f[0] == pytest.approx(16e30, rel=1e-10)
    assert isinstance(churchill_fanning(1e4, 0.0), float)


def test_fittings_against_fluids():
    a = TABLE_8_1.area_ratio
    assert expansion_borda_carnot(a) == pytest.approx(
        fluids.fittings.diffuser_sharp(TABLE_8_1.d, TABLE_8_1.D, method="Rennels"),
        rel=ROUND_OFF,
        abs=0,
    )
    assert contraction_idelchik(0.0) == fluids.fittings.entrance_sharp(method="Idelchik")
    assert contraction_idelchik(1.0) == 0.0 and expansion_borda_carnot(1.0) == 0.0


def test_plain_cd_is_sum_of_library_parts():
    g = TABLE_8_1
    re = 1.2e5
    fd = fluids.friction.Churchill_1977(re, g.roughness / g.d)
    contraction = 0.5 * (1.0 - g.area_ratio) ** 0.75  # Idelchik, not in fluids
    ref = (
        contraction + fluids.core.K_from_f(fd, g.L, g.d) + fluids.fittings.diffuser_sharp(g.d, g.D)
    )
    assert bypass_cd(g, re) == pytest.approx(ref, rel=TOL_LIBRARY)
    printed = fluids.core.K_from_f(fd, g.L, g.D)
    assert bypass_cd(g, re, friction_on="pipe") == pytest.approx(
        ref - fluids.core.K_from_f(fd, g.L, g.d) + printed, rel=TOL_LIBRARY
    )


def test_disk_term_is_idelchik_disk_valve_form():
    d, dp_, w = 0.032, 0.0356, 0.0112
    b = 0.5 * (dp_ - d)
    assert deflector_disk_loss(d, dp_, w) == pytest.approx(
        0.55 + 4 * (b / d - 0.1) + 0.155 / (w / d) ** 2, rel=ROUND_OFF, abs=0
    )


def test_pressure_drop_re_and_velocity_agree():
    g = TABLE_8_1
    by_re = bypass_pressure_drop(g, WATER, re=[3e4, 2e5], kind="disk")
    by_u = bypass_pressure_drop(g, WATER, velocity=by_re.velocity, kind="disk")
    np.testing.assert_allclose(by_u.re, by_re.re, rtol=ROUND_OFF)
    np.testing.assert_allclose(
        by_u.dp, 0.5 * WATER.rho * by_re.cd * by_re.velocity**2, rtol=ROUND_OFF
    )
    assert np.all(by_re.cd > bypass_pressure_drop(g, WATER, re=[3e4, 2e5]).cd)
    assert reynolds_number(1.0, 0.032, WATER) == pytest.approx(998 * 0.032 / 1e-3)


@pytest.mark.parametrize(
    "make",
    [
        lambda: Fluid(rho=-1.0, viscosity=1e-3),
        lambda: Fluid(rho=998.0, viscosity=0.0),
        lambda: BypassGeometry(D=0.1, d=0.2, L=0.1),
        lambda: BypassGeometry(D=0.1, d=-0.01, L=0.1),
        lambda: BypassGeometry(D=0.1, d=0.05, L=0.0),
        lambda: BypassGeometry(D=0.1, d=0.05, L=0.1, roughness=-1e-6),
        lambda: BypassGeometry(D=0.1, d=0.05, L=0.1, dplate=0.06),
        lambda: churchill_fanning(0.0, 0.0),
        lambda: churchill_fanning(math.nan, 0.0),
        lambda: churchill_fanning(1e4, -0.1),
        lambda: contraction_idelchik(1.5),
        lambda: bypass_cd(TABLE_8_1, 1e5, kind="orifice"),
        lambda: bypass_cd(TABLE_8_1, 1e5, friction_on="wall"),
        lambda: bypass_cd(BypassGeometry(D=0.1, d=0.03, L=0.1), 1e5, kind="disk"),
        lambda: bypass_cd(BypassGeometry(D=0.1, d=0.0, L=0.1), 1e5),
        lambda: bypass_pressure_drop(TABLE_8_1, WATER),
        lambda: bypass_pressure_drop(TABLE_8_1, WATER, re=1e4, velocity=1.0),
        lambda: deflector_disk_loss(0.03, 0.0, 0.01),
    ],
)
def test_bad_input_raises_input_error(make):
    with pytest.raises(InputError):
        make()
