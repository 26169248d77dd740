"""The force balance of a pig (pigfem.flow.balance): design, driving pressure, Cordell's K,
oversize from the pipe diameter, and the bypass at which a pig sticks."""

import math
from dataclasses import replace

import numpy as np
import pytest

from pigfem.core.errors import InputError
from pigfem.core.sealing_disk import get_disk, get_disk_spec
from pigfem.flow.balance import (
    BYPASS_LENGTH_RATIO,
    PIPE_DIAMETER_RTOL,
    PigDesign,
    cordell_K,
    driving_pressure,
    oversize_for_pipe_diameter,
    resolve_oversize,
    stuck_bypass_diameter,
)
from pigfem.flow.pig_speed import bypass_pig_velocity
from pigfem.flow.pressure_drop import TABLE_8_1, WATER, bypass_dp

SPEC = get_disk_spec("bh-53")
#: exact relations: round-off
TOL = 1e-12


def design(oversize=3.0, d=0.0, **kw):
    return PigDesign(
        SPEC.disk, kw.pop("n_disks", 4), oversize, E=SPEC.E_fit, bypass_diameter=d, **kw
    )


def test_driving_pressure_and_cordell():
    D, n, ff = 0.3, 4, 500.0
    dp = driving_pressure(n, ff, D)
    assert dp * math.pi * D**2 / 4 == pytest.approx(n * ff * math.pi * D, rel=TOL)
    assert cordell_K(dp, D) == pytest.approx(4 * n * ff, rel=TOL)


def test_driving_pressure_and_cordell_k_take_arrays():
    ff = np.array([100.0, 250.0, 1000.0])
    dp = driving_pressure(3, ff, 0.25)
    np.testing.assert_allclose(dp, 4 * 3 * ff / 0.25, rtol=TOL, atol=0)
    # a constant K is a constant friction per metre of circumference, whatever the pipe
    np.testing.assert_allclose(cordell_K(dp, 0.25), 12 * ff, rtol=TOL, atol=0)
    np.testing.assert_allclose(
        cordell_K(driving_pressure(3, ff, 0.6), 0.6), cordell_K(dp, 0.25), rtol=TOL, atol=0
    )


def test_design_pipe_and_default_bypass():
    des = design(3.0, d=0.1)
    assert des.pipe_diameter == pytest.approx(2 * SPEC.disk.rs / 1.03, rel=TOL, abs=0)
    assert des.pipe_radius == pytest.approx(0.5 * des.pipe_diameter, rel=TOL, abs=0)
    # Table 8.1's L / D scaled to this pipe
    assert BYPASS_LENGTH_RATIO == pytest.approx(0.1752 / 0.095, rel=TOL)
    assert des.bypass.L == pytest.approx(
        TABLE_8_1.L / TABLE_8_1.D * des.pipe_diameter, rel=TOL, abs=0
    )
    assert (des.bypass.D, des.bypass.d) == (des.pipe_diameter, 0.1)
    assert des.bypass_kind == "plain"
    assert design(d=0.1, bypass_length=0.3).bypass.L == 0.3
    disk = design(d=0.1, deflector_diameter=0.11, deflector_gap=0.035)
    assert disk.bypass_kind == "disk" and disk.bypass.dplate == 0.11


def test_oversize_and_pipe_diameter():
    disk = get_disk("bh-53")
    ov = oversize_for_pipe_diameter(disk, 0.3048)
    assert 2 * disk.pipe_radius(ov) == pytest.approx(0.3048, rel=TOL, abs=0)
    assert resolve_oversize(disk, pipe_diameter=0.3048) == pytest.approx(ov)
    assert resolve_oversize(disk, ov, 0.3048) == ov
    with pytest.raises(InputError, match="pipe"):
        resolve_oversize(disk, 3.0, 0.3048)
    with pytest.raises(InputError):
        resolve_oversize(disk)


def test_oversize_and_pipe_diameter_agree_to_the_stated_tolerance():
    disk = get_disk("bh-53")
    D = 2 * disk.pipe_radius(3.0)
    assert resolve_oversize(disk, 3.0, D * (1 + 0.5 * PIPE_DIAMETER_RTOL)) == 3.0
    with pytest.raises(InputError, match="give one of them"):
        resolve_oversize(disk, 3.0, D * (1 + 2 * PIPE_DIAMETER_RTOL))
    with pytest.raises(InputError):
        oversize_for_pipe_diameter(disk, -0.3)


def test_stuck_bypass_diameter_closes_eq_2_7_at_rest():
    des = design(d=0.05)
    dp, umix = 2e4, 3.0
    d_star = stuck_bypass_diameter(des, dp, umix)
    assert 0.05 < d_star < des.pipe_diameter

    def bypass(d):
        return replace(des, bypass_diameter=d, bypass_length=des.bypass.L).bypass

    # the whole flow through the bypass just builds the driving pressure
    assert bypass_dp(bypass(d_star), umix, WATER) == pytest.approx(dp, rel=TOL)
    # a slightly narrower bypass lets the pig creep, a slightly wider one holds it
    assert bypass_pig_velocity(dp, umix, bypass(0.999 * d_star)).pig_velocity > 0
    assert bypass_pig_velocity(dp, umix, bypass(1.001 * d_star)).stuck
    # a pig with almost no friction never sticks, even in an open tube
    assert stuck_bypass_diameter(design(), 1e-3, 3.0) is None


@pytest.mark.parametrize(
    "make",
    [
        lambda: design(n_disks=0),
        lambda: design(n_disks=2.5),
        lambda: design(n_disks=True),
        lambda: design(oversize=-1.0),
        lambda: design(oversize=math.nan),
        lambda: design(d=1.0),
        lambda: design(d=0.1, deflector_diameter=0.12),
        lambda: stuck_bypass_diameter(design(), 0.0, 3.0),
        lambda: stuck_bypass_diameter(design(), 1e4, 0.0),
    ],
)
def test_bad_input_raises_input_error(make):
    with pytest.raises(InputError):
        make()
