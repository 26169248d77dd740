"""Derived fields of a solved problem: the transfer of a state between meshes."""

import numpy as np
import pytest

skfem = pytest.importorskip("skfem")

from pigfem.core import Hencky  # noqa: E402
from pigfem.core.errors import InputError  # noqa: E402
from pigfem.fem.fields import transfer  # noqa: E402
from pigfem.fem.solid import SolidProblem  # noqa: E402

#: a P2 field is quadratic, so a quadratic state carries over to round-off (the boundary
#: points are pulled 1e-12 of an element inside, which moves them by 1e-12 h)
QUADRATIC_TOL = 1e-10


#: the circles are centred on the origin: plane strain, not axisymmetry
PLANE = "plane_strain"


def _quadratic(problem):
    x, y = problem.ubasis.doflocs
    return 1e-3 * (x * x - 2.0 * x * y + 0.5 * y) + 1e-4


def test_quadratic_state_carries_over_between_unrelated_meshes():
    coarse = SolidProblem(
        skfem.MeshTri.init_tensor(np.linspace(0, 1, 4), np.linspace(0, 1, 3)), Hencky(1e6, 0.3)
    )
    # the same square, graded: its nodes are not the coarse nodes
    fine = SolidProblem(
        skfem.MeshTri.init_tensor(np.linspace(0, 1, 9) ** 1.5, np.linspace(0, 1, 7) ** 2),
        Hencky(1e6, 0.3),
    )
    y = transfer(coarse, _quadratic(coarse), fine)
    assert np.allclose(y, _quadratic(fine), rtol=0, atol=QUADRATIC_TOL)


def test_mixed_pressure_carries_over():
    mat = Hencky(1e6, 0.49)
    a = SolidProblem(skfem.MeshTri().refined(1), mat, formulation="mixed")
    b = SolidProblem(skfem.MeshTri().refined(3), mat, formulation="mixed")
    x = np.zeros(a.ndofs)
    px, py = a.pbasis.doflocs
    x[a.forms.nu :] = 3.0 * px - py + 2.0  # a linear P1 pressure [Pa]
    y = transfer(a, x, b)
    qx, qy = b.pbasis.doflocs
    assert np.allclose(y[b.forms.nu :], 3.0 * qx - qy + 2.0, rtol=0, atol=QUADRATIC_TOL)
    assert np.allclose(y[: b.forms.nu], 0.0, rtol=0, atol=0)


def test_points_outside_a_curved_source_take_the_nearest_value():
    # the unit circle as a polygon of 16 chords: the fine mesh's boundary nodes lie outside
    coarse = SolidProblem(skfem.MeshTri.init_circle(2), Hencky(1e6, 0.3), kinematics=PLANE)
    fine = SolidProblem(skfem.MeshTri.init_circle(4), Hencky(1e6, 0.3), kinematics=PLANE)
    y, exact = transfer(coarse, _quadratic(coarse), fine), _quadratic(fine)
    inside = np.hypot(*fine.ubasis.doflocs) < np.cos(np.pi / 16)
    assert np.allclose(y[inside], exact[inside], rtol=0, atol=QUADRATIC_TOL)
    # outside: off by at most the sagitta times the largest gradient of the field
    sagitta, gradient = 1.0 - np.cos(np.pi / 16), 1e-3 * (2.0 * np.sqrt(2.0) + 2.5)
    assert np.abs(y - exact).max() <= sagitta * gradient


def test_bad_input():
    a = SolidProblem(skfem.MeshTri(), Hencky(1e6, 0.3))
    b = SolidProblem(skfem.MeshTri(), Hencky(1e6, 0.49), formulation="mixed")
    with pytest.raises(InputError, match="formulation"):
        transfer(a, np.zeros(a.ndofs), b)
    with pytest.raises(InputError, match="DOFs"):
        transfer(a, np.zeros(3), a)
