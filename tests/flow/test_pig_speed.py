"""The speed of a bypass pig (pigfem.flow.pig_speed): thesis Eq. 2.7 and the stuck pig."""

import pytest

from pigfem.core.errors import InputError
from pigfem.flow.pig_speed import bypass_pig_velocity
from pigfem.flow.pressure_drop import WATER, BypassGeometry, bypass_dp

#: exact relations: round-off
TOL = 1e-12


def test_bypass_speed_root_closes_eq_2_7():
    g = BypassGeometry(D=0.3, d=0.08, L=0.55, roughness=1e-6)
    st = bypass_pig_velocity(2e4, 3.0, g, WATER)
    assert 0 < st.pig_velocity < 3.0 and not st.stuck
    assert bypass_dp(g, 3.0 - st.pig_velocity, WATER) == pytest.approx(2e4, rel=1e-11)
    assert st.cd_pipe == pytest.approx(st.cd / g.area_ratio**2, rel=TOL)
    # continuity through the pig
    assert st.bypass_velocity * g.area_ratio == pytest.approx(st.relative_velocity, rel=TOL, abs=0)


def test_stuck_pig_is_a_result():
    g = BypassGeometry(D=0.3, d=0.28, L=0.55)
    st = bypass_pig_velocity(2e4, 3.0, g, WATER)
    assert st.stuck and st.pig_velocity == 0.0 and 0 < st.dp < 2e4
    assert st.dp == pytest.approx(bypass_dp(g, 3.0, WATER), rel=TOL)


def test_no_friction_or_no_flow():
    g = BypassGeometry(D=0.3, d=0.1, L=0.55)
    assert bypass_pig_velocity(0.0, 3.0, g).pig_velocity == 3.0
    st = bypass_pig_velocity(1e4, 0.0, g)
    assert st.pig_velocity == 0.0 and not st.stuck and st.cd is None


def test_bad_input_raises_input_error():
    with pytest.raises(InputError):
        bypass_pig_velocity(-1.0, 3.0, BypassGeometry(D=0.3, d=0.1, L=0.5))
