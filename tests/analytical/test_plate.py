"""The annular plate under a rim moment (pigfem.analytical.plate)."""

import numpy as np
import pytest

from pigfem.analytical.plate import analytical_beta, analytical_moment, plate_rotation
from pigfem.core.errors import InputError
from pigfem.core.sealing_disk import get_disk

E, NU = 12.25e6, 0.45


@pytest.fixture(scope="module")
def disk():
    return get_disk("bh-53")


def test_plate_rotation_thin_limit(disk):
    # a very narrow annulus (rp -> rs) behaves as a clamped beam strip: theta = M l / (D rs)
    narrow = get_disk("bh-53").with_(clamping=0.999)
    l = narrow.free_length
    D = E * narrow.t**3 / (12 * (1 - NU**2))
    assert plate_rotation(narrow, 1.0, E, NU) == pytest.approx(l / (D * narrow.rs), rel=2e-3)


def test_analytical_beta_inverts_the_moment(disk):
    beta = np.array([0.05, 0.4, 1.2, 2.0])
    np.testing.assert_allclose(
        analytical_beta(disk, analytical_moment(disk, beta, E, NU), E, NU), beta, atol=1e-6
    )
    with pytest.raises(InputError):
        analytical_beta(disk, [-1.0], E, NU)
