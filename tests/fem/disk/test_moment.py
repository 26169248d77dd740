"""The clamped disk under a pure rim moment (pigfem.fem.disk.moment)."""

import numpy as np
import pytest

pytest.importorskip("skfem")
pytest.importorskip("gmsh")

from pigfem.core.errors import InputError
from pigfem.core.materials import LinearElastic, StVenantKirchhoff
from pigfem.core.sealing_disk import get_disk
from pigfem.fem.disk.moment import MomentModel

E, NU = 12.25e6, 0.45


@pytest.fixture(scope="module")
def disk():
    return get_disk("bh-53")


@pytest.fixture(scope="module")
def model(disk):
    return MomentModel(disk, StVenantKirchhoff(E, NU), size=disk.t / 2)


def test_load_pattern(disk, model):
    # a moment of 6e-6 N m per unit rim stress: abs=0, or 1e-12 would decide instead of rel
    assert model.unit_moment == pytest.approx(disk.rs * disk.t**2 / 6, rel=1e-12, abs=0)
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
