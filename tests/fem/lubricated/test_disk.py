"""The lubricated disk in the pipe: dry limit and speed continuation."""

import numpy as np
import pytest

pytest.importorskip("gmsh")
pytest.importorskip("skfem")

from pigfem.core import Hencky, get_disk
from pigfem.core.errors import InputError
from pigfem.fem.lubricated.disk import LubricatedDisk


@pytest.fixture(scope="module")
def disk_model():
    return LubricatedDisk(get_disk("bh-53"), Hencky(12.25e6, 0.45), 3.0, size=0.0075)


def test_dry_limit_and_five_decades(disk_model):
    rs = disk_model.run([1e-4, 1e-2, 1.0, 10.0])
    dry = disk_model.dry_state()[0]
    assert rs[0].fwall == pytest.approx(dry.fwall, rel=0.01)
    assert rs[0].mu == pytest.approx(0.9, abs=1e-4)
    assert all(np.isfinite(r.mu) and r.fwall > 0 and r.h_min > 0 for r in rs)
    assert [r.speed for r in rs] == pytest.approx([1e-4, 1e-2, 1.0, 10.0])


def test_bad_inputs(disk_model):
    with pytest.raises(InputError):
        LubricatedDisk(get_disk("bh-53"), Hencky(12.25e6, 0.45), -1.0)
    with pytest.raises(InputError):
        disk_model.run([1.0, 0.1])


#: two Newton solves of one state from different starts agree to their tolerance
SAME_STATE = 1e-6


def test_mesh_sequencing_reaches_the_state_of_a_dry_start():
    from pigfem.fem.lubricated.disk import mesh_ladder

    disk, mat = get_disk("bh-53", edge_radius=0.005), Hencky(12.25e6, 0.45)
    coarse, fine = mesh_ladder(disk, mat, 3.0, 1.0, [(0.0075, 1), (0.0075, 2)])
    (direct,) = LubricatedDisk(disk, mat, 3.0, size=0.0075, refine=2).run([1.0])
    for key in ("fwall", "mu", "h_min"):
        got, want = getattr(fine.result, key), getattr(direct, key)
        assert got == pytest.approx(want, rel=SAME_STATE, abs=0)
    # the start's Newton iterations are counted, and fewer than from the dry contact
    assert 0 < fine.result.iterations < direct.iterations
    assert fine.h_rim == pytest.approx(0.0075 / 4, rel=0, abs=1e-15)
    other = LubricatedDisk(disk, mat, 4.0, size=0.0075, refine=2)
    with pytest.raises(InputError, match="same disk"):
        other.start_from(coarse.model)
    with pytest.raises(InputError, match="solved"):
        other.start_from(LubricatedDisk(disk, mat, 4.0, size=0.0075, refine=1))


def test_refined_disk_on_the_default_mesh_is_one_model():
    from pigfem.fem.lubricated.disk import refined_disk

    model, start = refined_disk(get_disk("bh-53"), Hencky(12.25e6, 0.45), 3.0, 2, size=0.0075)
    # nothing to sequence: the model holds its own dry contact, solved when it runs
    assert model is start and model.q is None and (model.size, model.refine) == (0.0075, 2)
