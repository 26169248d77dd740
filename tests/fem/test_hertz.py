"""Tests of the Hertz cylinder FEM (pigfem.fem.hertz)."""

from __future__ import annotations

import pytest

pytest.importorskip("skfem")
pytest.importorskip("gmsh")

from pigfem.core.errors import InputError
from pigfem.fem.hertz import HertzFEM, hertz_material

#: a coarse mesh (about 6 elements across the half-width) at a / R = 0.075
COARSE_TOL = 0.05


def test_hertz_fem_near_hertz_at_small_indentation():
    m = HertzFEM("linear", size=0.2, refine=2, contact_width=0.25, max_indentation=0.02)
    (p,) = m.run([0.02])
    assert p.half_width == pytest.approx(p.half_width_hertz, rel=COARSE_TOL)
    assert p.peak_pressure == pytest.approx(p.peak_pressure_hertz, rel=COARSE_TOL)
    reaction = -2 * m.problem.reaction(m.solution, boundary="flat", component="y")
    assert p.force == pytest.approx(reaction, rel=1e-8)
    _, pr = m.profile()
    assert pr.max() == pytest.approx(p.peak_pressure)


def test_bad_input():
    with pytest.raises(InputError):
        hertz_material("steel")
    with pytest.raises(InputError):
        HertzFEM("linear", max_indentation=1.5)
    m = HertzFEM("linear", size=0.4, refine=1, contact_width=0.25, max_indentation=0.02)
    with pytest.raises(InputError):
        m.profile()
    for bad in ([], [0.02, 0.01], [-0.1]):
        with pytest.raises(InputError):
            m.run(bad)
