"""The buckling oversize of the disk models along their sweep."""

import numpy as np
import pytest

from pigfem.core import Hencky, get_disk
from pigfem.core.errors import InputError
from pigfem.fem.buckling import disk_buckling

#: the sweep puts the outermost point on the pipe to 1e-7 rs, so an achieved oversize is
#: its target to about 1e-5 %: the bracket width carries that twice
OVERSIZE_ATOL_PCT = 2e-5


@pytest.fixture(scope="module")
def tip_model():
    from pigfem.fem.disk import DiskModel, TipLoad

    d = get_disk("bh-53")
    return DiskModel(d, Hencky(12.25e6, 0.45), TipLoad(0.3), size=d.t / 2)


def test_free_rim_under_dead_tip_load_wrinkles(tip_model):
    res = disk_buckling(tip_model, 1.0, harmonics=range(6), refinements=1)
    assert res.n == 3 and res.load == "tip"
    a, b = res.bracket_pct
    assert a <= res.buckling_oversize_pct <= b and b - a <= 0.2 + OVERSIZE_ATOL_PCT
    # the eigenvalue of n = 3 changes sign across the bracket
    i = res.harmonics.index(3)
    ov = np.asarray(res.oversizes_pct)
    assert res.eigenvalues[ov == a, i][0] > 0 > res.eigenvalues[ov == b, i][0]
    assert res.mode is not None and np.all(np.isfinite(res.mode))
    assert res.hoop_stress < 0 and res.radial_stress < 0


def test_inputs(tip_model):
    with pytest.raises(InputError):
        disk_buckling(tip_model, -1.0)
    with pytest.raises(InputError):
        disk_buckling(tip_model, 1.0, harmonics=[])
    with pytest.raises(InputError):
        disk_buckling(object(), 1.0)


def test_pipe_wall_holds_the_rim():
    """With the wall holding the contact nodes, the frictionless disk wrinkles later than
    the free rim under the dead load, and mu = 0 bounds the friction-free stability check."""
    from pigfem.fem.disk import PipeContact, PipeContactModel

    d = get_disk("bh-53")
    m = PipeContactModel(d, Hencky(12.25e6, 0.45), PipeContact(0.0), size=d.t / 2)
    res = disk_buckling(m, 1.0, harmonics=[0, 3], refinements=0)
    assert res.buckling_oversize_pct is None and res.load == "contact"
    assert np.all(res.eigenvalues > 0)


def test_supports_that_leave_a_zero_mode_are_an_input_error(tip_model):
    from pigfem.fem.buckling import Support

    clamp_only = (Support("z", "clamp_front"), Support("z", "clamp_back"))
    with pytest.raises(InputError, match="unstable for n"):
        disk_buckling(tip_model, 1.0, harmonics=[0, 1], supports=clamp_only)
