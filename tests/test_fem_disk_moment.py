"""The pure rim moment model and the geometry helpers of the shape and moment cases."""

import numpy as np
import pytest

pytest.importorskip("skfem")
pytest.importorskip("gmsh")

from pigfem.core.disk import get_disk
from pigfem.core.errors import InputError
from pigfem.core.materials import LinearElastic, StVenantKirchhoff
from pigfem.fem.disk.moment import MomentModel

E, NU = 12.25e6, 0.45


@pytest.fixture(scope="module")
def disk():
    return get_disk("bh-53")


@pytest.fixture(scope="module")
def model(disk):
    return MomentModel(disk, StVenantKirchhoff(E, NU), size=disk.t / 2)


def test_load_pattern(disk, model):
    assert model.unit_moment == pytest.approx(disk.rs * disk.t**2 / 6, rel=1e-12)
    assert abs(model.net_force) < 1e-12 * disk.rs * disk.t


def test_bends_back_and_moment_grows(disk, model):
    sw = model.solve([0.5, 2.0, 6.0], keep_states=True)
    beta = sw.column("beta")
    assert np.all(beta > 0) and np.all(np.diff(beta) > 0)
    assert np.all(sw.column("rim_dz") < 0)
    # a dead couple loses lever arm as the rim rotates: deformed couple below the reference
    m, m_ref = sw.column("moment"), sw.column("moment_ref")
    assert np.all(m < m_ref) and m[0] == pytest.approx(m_ref[0], rel=0.01)
    # the mid-surface end slope follows the rim face rotation
    np.testing.assert_allclose(sw.column("beta_tangent"), beta, rtol=0.1)
    mid = model.midsurface(sw.states[-1], 21)
    assert mid.shape == (2, 21) and mid[1, -1] < 0


def test_small_moment_near_kirchhoff_plate(disk):
    from pigfem.analytical.plate import plate_rotation

    lin = MomentModel(disk, LinearElastic(E, NU), size=disk.t / 2)
    sw = lin.solve([1e-3 * E * lin.unit_moment])
    ref = plate_rotation(disk, sw.points[0].moment, E, NU)
    # transverse shear and clamp flexibility soften the thick disk by O(t/l)
    assert 0 < sw.points[0].beta / ref - 1 < disk.t / disk.free_length


def test_bad_inputs(disk, model):
    with pytest.raises(InputError):
        MomentModel("bh-53", StVenantKirchhoff(E, NU))
    for bad in ([], [-1.0], [2.0, 1.0], [float("nan")]):
        with pytest.raises(InputError):
            model.solve(bad)


def test_plate_rotation_thin_limit(disk):
    from pigfem.analytical.plate import plate_rotation

    # a very narrow annulus (rp -> rs) behaves as a clamped beam strip: theta = M l / (D rs)
    narrow = get_disk("bh-53").with_(clamping=0.999)
    l = narrow.free_length
    D = E * narrow.t**3 / (12 * (1 - NU**2))
    assert plate_rotation(narrow, 1.0, E, NU) == pytest.approx(l / (D * narrow.rs), rel=2e-3)


def test_analytical_arc_geometry(disk):
    from pigfem.analytical.arc import analytical_arc
    from pigfem.analytical.wall import solve_beta

    arc = analytical_arc(disk, 3.0, n=2001)
    beta = float(solve_beta(disk.pipe_radius(3.0), disk)[0])
    np.testing.assert_allclose(arc[:, 0], [disk.rp, 0.0], atol=1e-15)
    length = np.sum(np.linalg.norm(np.diff(arc, axis=1), axis=0))
    assert length == pytest.approx(disk.free_length, rel=1e-6)
    end = arc[:, -1] - arc[:, -2]
    assert np.arctan2(-end[1], end[0]) == pytest.approx(beta, abs=1e-3)
    # the front corner of the rim face touches the pipe (thesis Eq. 3.3 with c = 0)
    corner_r = arc[0, -1] + 0.5 * disk.t * np.sin(beta)
    assert corner_r == pytest.approx(disk.pipe_radius(3.0), rel=1e-12)


def test_hausdorff():
    from pigfem.studies.shape import hausdorff

    x = np.linspace(0, 1, 11)
    c1 = np.vstack([x, 0 * x])
    assert hausdorff(c1, c1) == 0.0
    assert hausdorff(c1, c1 + np.array([[0.0], [0.3]])) == pytest.approx(0.3)
    # a shorter curve: the distance is the uncovered end
    assert hausdorff(c1, c1[:, :6]) == pytest.approx(0.5)


def test_analytical_beta_inverts_the_moment(disk):
    from pigfem.analytical.plate import analytical_beta, analytical_moment

    beta = np.array([0.05, 0.4, 1.2, 2.0])
    np.testing.assert_allclose(
        analytical_beta(disk, analytical_moment(disk, beta, E, NU), E, NU), beta, atol=1e-6
    )
    with pytest.raises(InputError):
        analytical_beta(disk, [-1.0], E, NU)
