"""The lubricated cylinder: rigid limit (Martin) and soft limit (regime fits)."""

import pytest

pytest.importorskip("gmsh")
pytest.importorskip("skfem")

from pigfem.core.errors import InputError
from pigfem.fem.lubricated.cylinder import LubricatedCylinder, ehl_line_film


def test_stiff_cylinder_carries_martins_load():
    cyl = LubricatedCylinder(0.01, 1.225e11, 0.45, 100.0, eta=0.1, refine=3)
    r = cyl.run([1.0])[0]
    assert r.load == pytest.approx(100.0, rel=1e-6)
    # the arc is a circle, Martin's gap a parabola: 0.65 % apart
    assert cyl.martin(r.h_min, 1.0) == pytest.approx(100.0, rel=0.02)
    assert r.iterations <= 10


def test_soft_cylinder_follows_the_isoviscous_elastic_fit():
    cyl = LubricatedCylinder(0.01, 12.25e6, 0.45, 1000.0, eta=0.1, refine=3)
    (r,) = cyl.run([1.0])
    fit = ehl_line_film(0.01, 12.25e6, 0.45, 1000.0, 1.0, 0.1)
    assert fit["g_E"] > 5  # the soft regime
    assert r.h_min == pytest.approx(fit["h_min_soft"], rel=0.1)
    assert r.h_central > r.h_min and 0 < r.mu < 0.1


def test_bad_inputs():
    with pytest.raises(InputError):
        LubricatedCylinder(0.01, -1.0, 0.45, 100.0)
    cyl = LubricatedCylinder(0.01, 1.225e11, 0.45, 100.0, eta=0.1, refine=2)
    with pytest.raises(InputError):
        cyl.run([-1.0])
