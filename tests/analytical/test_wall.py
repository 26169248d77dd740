import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from pigfem.analytical.wall import moments, solve_beta, wall_force
from pigfem.core.errors import GeometryError, InputError
from pigfem.core.sealing_disk import SealingDisk, get_disk

E, NU = 12.25e6, 0.45
#: the same closed form evaluated another way (scalar vs vector, E scaled, by hand): ulps
ROUND_OFF = 1e-14


def test_table51():
    w = wall_force(get_disk("bh-53", chamfer=0.001), 1.0, E=E, nu=NU, mu=0.9)
    assert w.beta == pytest.approx(0.6929, abs=0.5e-4)
    assert w.fwall == pytest.approx(410.0, abs=0.5)
    assert isinstance(w.fwall, float) and w.beta_beyond_half_pi is False


def test_76_percent_root_beyond_half_pi_is_flagged():
    w = wall_force(get_disk("bh-76"), 6.0, E=E, nu=NU, mu=0.3)
    assert np.pi / 2 < w.beta < np.pi
    assert w.beta_beyond_half_pi is True
    assert w.rows()[0]["beta_beyond_half_pi"] is True


def test_vectorized_equals_scalar():
    d = get_disk("bh-62")
    ov = np.array([0.5, 2.0, 7.0])
    vec = wall_force(d, ov, E=E, nu=NU, mu=0.3)
    for i, o in enumerate(ov):
        s = wall_force(d, float(o), E=E, nu=NU, mu=0.3)
        assert s.fwall == pytest.approx(vec.fwall[i], rel=ROUND_OFF)
    assert len(vec.rows()) == 3


def test_correction_scales_e():
    d = get_disk("bh-53")
    a = wall_force(d, 3.0, E=E, nu=NU, mu=0.3)
    b = wall_force(d, 3.0, E=E, nu=NU, mu=0.3, correction=1.45)
    assert b.fwall == pytest.approx(1.45 * a.fwall, rel=ROUND_OFF)
    assert b.E == pytest.approx(1.45 * E)


def test_pressure_moment_uses_r_minus_half_t():
    d = get_disk("bh-53")
    m = moments(1.0, d, E, NU, dp=1000.0)
    rdp = m["R"] - d.t / 2
    expected = 1000.0 * rdp**2 * (rdp / 2 - rdp * np.sin(2.0) / 4 + d.rp * (1 - np.cos(1.0)))
    assert m["Mdp"] == pytest.approx(expected, rel=ROUND_OFF, abs=0)
    # a pressure drop on the disk raises the wall force
    assert (
        wall_force(d, 3.0, E=E, nu=NU, mu=0.3, dp=1e4).fwall
        > wall_force(d, 3.0, E=E, nu=NU, mu=0.3).fwall
    )


def test_bad_input():
    d = get_disk("bh-53")
    with pytest.raises(InputError):
        wall_force(d, 3.0, E=-1.0, nu=NU, mu=0.3)
    with pytest.raises(InputError):
        wall_force(d, 3.0, E=E, nu=0.5, mu=0.3)
    with pytest.raises(InputError):
        wall_force(d, 3.0, E=E, nu=NU, mu=-0.1)
    with pytest.raises(InputError):
        wall_force(d, -1.0, E=E, nu=NU, mu=0.3)
    with pytest.raises(GeometryError):
        solve_beta(d.rp * 0.99, d)


# the thesis's design space: t/rs 3-15 %, clamping 30-80 %, chamfer up to t/3, mu >= 0.2 and
# oversize 1-10 %; below it the model has a known artifact (see test_small_oversize_artifact)
disks = st.builds(
    lambda rs, ri_f, clamp, t_f, c_f: SealingDisk(
        rs, ri_f * rs * clamp, t_f * rs, clamp, c_f * t_f * rs
    ),
    rs=st.floats(0.05, 0.6),
    ri_f=st.floats(0.1, 0.9),
    clamp=st.floats(0.3, 0.8),
    t_f=st.floats(0.03, 0.15),
    c_f=st.floats(0.0, 0.33),
)


@settings(max_examples=80, deadline=None)
@given(d=disks, r_f=st.floats(0.0, 1.0))
def test_beta_root_is_a_root(d, r_f):
    r = d.rp + (0.02 + 0.979 * r_f) * (d.rs - d.rp)
    b = solve_beta(np.array([r]), d)
    from pigfem.analytical.wall import beta_residual

    assert 0 < b[0] < np.pi
    assert abs(beta_residual(b, r, d)[0][0]) < 1e-13 * d.rs


@settings(max_examples=80, deadline=None)
@given(d=disks, lo=st.floats(1.0, 8.0), mu=st.floats(0.2, 0.9))
def test_fwall_increases_with_oversize_and_is_finite(d, lo, mu):
    ov = np.array([lo, lo * 1.1 + 0.05])
    assume(d.rs / (1 + ov[-1] / 100) > d.rp)
    w = wall_force(d, ov, E=E, nu=NU, mu=mu)
    assert np.all(np.isfinite(w.fwall)) and np.all(w.fwall > 0)
    assert w.fwall[1] > w.fwall[0]


@settings(max_examples=40, deadline=None)
@given(d=disks, ov=st.floats(1.0, 6.0), factor=st.floats(1.01, 3.0))
def test_fwall_increases_with_E(d, ov, factor):
    assume(d.rs / (1 + ov / 100) > d.rp)
    a = wall_force(d, ov, E=E, nu=NU, mu=0.3)
    b = wall_force(d, ov, E=factor * E, nu=NU, mu=0.3)
    assert b.fwall > a.fwall


@settings(max_examples=40, deadline=None)
@given(
    t=st.floats(0.005, 0.03),
    dt=st.floats(0.0005, 0.005),
    ov=st.floats(1.0, 6.0),
    clamping=st.sampled_from([0.5325, 0.6228, 0.76]),
)
def test_fwall_increases_with_thickness(t, dt, ov, clamping):
    base = get_disk("bh-53", clamping=clamping)
    a = wall_force(base.with_(t=t), ov, E=E, nu=NU, mu=0.3)
    b = wall_force(base.with_(t=t + dt), ov, E=E, nu=NU, mu=0.3)
    assert b.fwall > a.fwall


def test_small_oversize_artifact():
    """Regression pin of a model property, not a verification: as the oversize vanishes the
    rim corner term (t/2) sin(beta) keeps a bent root beta0 ~ 6 (t/2 - c) / l, so Fwall tends
    to a finite value instead of zero; the thesis uses the model only from 1 % oversize."""
    d = get_disk("bh-53")
    w = wall_force(d, np.array([1e-6, 1.0]), E=E, nu=NU, mu=0.3)
    beta0 = 6 * (d.t / 2) / d.free_length
    assert w.beta[0] == pytest.approx(beta0, rel=0.1)
    assert w.fwall[0] > 0.5 * w.fwall[1]


def test_a_rounded_edge_is_refused():
    with pytest.raises(GeometryError, match="rounded edge"):
        wall_force(get_disk("bh-53", edge_radius=0.005), 3.0, E=12.25e6, nu=0.45, mu=0.3)
