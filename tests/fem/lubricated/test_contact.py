"""The lubricated contact force: exact tangent of the coupled system, film momentum."""

import numpy as np
import pytest

pytest.importorskip("gmsh")
pytest.importorskip("skfem")

from pigfem.fem.lubricated.cylinder import LubricatedCylinder
from pigfem.fem.lubricated.solver import coupled_system

#: the neglected area and grid terms of the shear keep the tangent this close (measured 2e-5)
TANGENT_TOL = 1e-4


@pytest.fixture(scope="module", params=["surface", "wall"])
def cylinder(request):
    cyl = LubricatedCylinder(
        0.01,
        12.25e6,
        0.45,
        1000.0,
        eta=0.1,
        refine=3,
        Ks=0.0115,
        sigma=1e-6,
        mu_dry=0.5,
        traction=request.param,
    )
    cyl.run([10.0])
    return cyl


def test_coupled_tangent_matches_finite_differences(cylinder):
    fun = coupled_system(cylinder.problem, cylinder.contact)
    q = cylinder.q
    v = np.random.default_rng(0).standard_normal(q.size) * 1e-7
    _, J, _ = fun(q)
    rp, _, _ = fun(q + v, tangent=False)
    rm, _, _ = fun(q - v, tangent=False)
    fd = 0.5 * (rp - rm)
    assert np.linalg.norm(J.tocsc() @ v - fd) <= TANGENT_TOL * np.linalg.norm(fd)


def test_extended_solve_is_the_exact_tangent_inverse(cylinder):
    fun = coupled_system(cylinder.problem, cylinder.contact)
    r, J, _ = fun(cylinder.q)
    x = J.solve(r)
    assert np.linalg.norm(J.tocsc() @ x - r) <= 1e-10 * np.linalg.norm(r)


def test_film_carries_the_load(cylinder):
    st = cylinder.contact.film(cylinder.problem.expand(cylinder.q, 1.0))
    assert st.normal_force == pytest.approx(1000.0, rel=1e-8)
    assert np.all(st.h > 0) and st.fluid_force > 0.5 * st.normal_force


def test_surface_and_wall_tractions_give_one_friction():
    mus = [
        LubricatedCylinder(0.01, 12.25e6, 0.45, 1000.0, eta=0.1, refine=3, traction=t)
        .run([10.0])[0]
        .mu
        for t in ("surface", "wall")
    ]
    assert mus[0] == pytest.approx(mus[1], rel=0.02)
