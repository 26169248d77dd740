"""Tests of the disk pressed into a rigid pipe (pigfem.fem.disk.pipe)."""

from __future__ import annotations

import math

import numpy as np
import pytest

pytest.importorskip("skfem")
pytest.importorskip("gmsh")

from pigfem.core.errors import InputError
from pigfem.core.materials import Hencky
from pigfem.core.sealing_disk import get_disk
from pigfem.fem.disk.pipe import PipeContact, PipeContactModel
from pigfem.fem.disk.tip import DiskSweep

MATERIAL = Hencky(12.25e6, 0.45)
#: contact and tip load bend the same free length; the load patch differs (a corner
#: contact vs a prescribed ramp over 30 % of the rim face): a few percent
TIPLOAD_TOL = 0.05


@pytest.fixture(scope="module")
def sweep53():
    d = get_disk("bh-53")
    m = PipeContactModel(d, MATERIAL, PipeContact(0.3), size=d.t / 2)
    return m, m.sweep([1.0, 3.0], keep_states=True)


def test_sweep_forces_and_oversize(sweep53):
    m, sw = sweep53
    assert isinstance(sw, DiskSweep) and sw.failure is None and len(sw.states) == 2
    fc = sw.column("fcirc")
    assert np.all(fc > 0) and np.all(np.diff(fc) > 0)
    d = m.disk
    for p, target in zip(sw.points, (1.0, 3.0), strict=True):
        assert p.oversize_pct == pytest.approx(target, rel=1e-12, abs=0)
        assert p.pipe_radius == pytest.approx(d.pipe_radius(target))
        assert p.fwall == pytest.approx(p.fcirc / p.pipe_radius)
        assert p.faxial == pytest.approx(2 * math.pi * 0.3 * p.fcirc)
        assert p.rim_rotation > 0  # friction backward bends the rim back
        # the outermost point sits on the pipe to the penalty's penetration
        assert p.oversize_outermost_pct == pytest.approx(target, abs=1e-3)


def test_contact_on_the_front_corner(sweep53):
    m, sw = sweep53
    p = sw.points[-1]
    st = m.contact_state(sw.states[-1], p.pipe_radius)
    active = st.position[st.pressure > 0]
    # the front corner (z = +t/2 moved back with the rim) carries the contact
    _, uz = m.rim_probe(sw.states[-1])
    assert active.size >= 1
    assert np.all(np.abs(active - (0.5 * m.disk.t + uz[2])) <= 2 * m.contact.h)
    assert st.length <= 2 * m.contact.h


def test_close_to_tip_load(sweep53):
    from pigfem.fem.disk.tip import DiskModel, TipLoad

    m, sw = sweep53
    tip = DiskModel(m.disk, MATERIAL, TipLoad(0.3), size=m.disk.t / 2).sweep([1.0, 3.0])
    assert np.allclose(sw.column("fcirc"), tip.column("fcirc"), rtol=TIPLOAD_TOL)


def test_bad_input(sweep53):
    m, _ = sweep53
    with pytest.raises(InputError):
        PipeContact(-0.1)
    with pytest.raises(InputError):
        PipeContact(float("nan"))
    with pytest.raises(InputError):
        PipeContactModel("bh-53", MATERIAL)
    with pytest.raises(InputError):
        PipeContactModel(m.disk, MATERIAL, load=0.3)
    for bad in ([], [3.0, 1.0], [0.0], [float("inf")]):
        with pytest.raises(InputError):
            m.sweep(bad)


def test_chamfered_disk_probes_the_ends_of_its_rim_face():
    # the chamfer cuts the front corner off: the rim probes sit where the rim face ends
    d = get_disk("bh-53", chamfer=0.002)
    m = PipeContactModel(d, MATERIAL, PipeContact(0.3), size=d.t / 2)
    sw = m.sweep([1.0])
    along = 0.002 * math.cos(math.pi / 4)
    assert math.isclose(m._rim_span, d.t - along, rel_tol=0, abs_tol=1e-12)
    p = sw.points[-1]
    assert p.fcirc > 0 and 0 < p.rim_rotation < 1.0
