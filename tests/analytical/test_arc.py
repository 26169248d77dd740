"""The analytical deflected mid-surface (pigfem.analytical.arc)."""

import numpy as np
import pytest

from pigfem.analytical.arc import analytical_arc
from pigfem.analytical.wall import solve_beta
from pigfem.core.sealing_disk import get_disk

E, NU = 12.25e6, 0.45


@pytest.fixture(scope="module")
def disk():
    return get_disk("bh-53")


def test_analytical_arc_geometry(disk):
    arc = analytical_arc(disk, 3.0, n=2001)
    beta = float(solve_beta(disk.pipe_radius(3.0), disk)[0])
    np.testing.assert_allclose(arc[:, 0], [disk.rp, 0.0], atol=1e-15)
    length = np.sum(np.linalg.norm(np.diff(arc, axis=1), axis=0))
    assert length == pytest.approx(disk.free_length, rel=1e-6)
    end = arc[:, -1] - arc[:, -2]
    assert np.arctan2(-end[1], end[0]) == pytest.approx(beta, abs=1e-3)
    # the front corner of the rim face touches the pipe (thesis Eq. 3.3 with c = 0)
    corner_r = arc[0, -1] + 0.5 * disk.t * np.sin(beta)
    assert corner_r == pytest.approx(disk.pipe_radius(3.0), rel=1e-12, abs=0)
