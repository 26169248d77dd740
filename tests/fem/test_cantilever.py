"""BEM vs FEM cantilever: exact-data adapters, FEM materials, cross-method agreement."""

import math

import numpy as np
import pytest

pytest.importorskip("skfem")

from pigfem_verification.bem_vs_fem import BEM_ENVELOPE, FEM_TIP_ENVELOPE

from pigfem.bem.beam import (
    TABLE_6_1,
    CantileverProblem,
    exact_displacement,
    solve_cantilever,
    tip_deflection,
)
from pigfem.core.errors import InputError
from pigfem.fem.cantilever import exact_field, exact_traction, fem_cantilever, fem_material

#: traction components the exact solution leaves at zero, per unit end load: round-off
ZERO_TRACTION = 1e-9


def test_adapters_use_the_fem_point_layout_and_carry_the_end_load():
    pb = CantileverProblem(nu=0.3)
    rng = np.random.default_rng(1)
    x = np.stack([rng.uniform(0, pb.L, (3, 4)), rng.uniform(-0.5, 0.5, (3, 4))])
    u = exact_field(pb)(x)
    assert u.shape == (2, 3, 4)
    np.testing.assert_allclose(u[:, 1, 2], exact_displacement(pb, x[:, 1, 2]))
    y = np.linspace(-0.5, 0.5, 4001)
    t = exact_traction(pb, (1.0, 0.0))(np.stack([np.full_like(y, pb.L), y]))
    assert np.trapezoid(t[1], y) == pytest.approx(-pb.P, rel=1e-6)
    np.testing.assert_allclose(t[0], 0.0, atol=ZERO_TRACTION * pb.P)
    top = exact_traction(pb, (0.0, 1.0))(np.stack([np.linspace(0, pb.L, 7), np.full(7, 0.5)]))
    np.testing.assert_allclose(top, 0.0, atol=ZERO_TRACTION * pb.P)


def test_fem_and_bem_tips_agree_to_the_coarser_ones_error_bound():
    pb = TABLE_6_1
    fem = fem_cantilever(pb, 0.25, "mixed")
    bem = solve_cantilever(192, "exact", pb)
    # no exact value used: two independent discretizations of the same data
    diff = abs(fem.tip_deflection - bem.tip_deflection) / fem.tip_deflection
    assert diff <= BEM_ENVELOPE / bem.nodes**2 + FEM_TIP_ENVELOPE * fem.size**3
    # and the FEM rung is the finer one by far: its error is below 1 % of the BEM's
    assert fem.rel_error < 0.01 * bem.rel_error
    assert bem.rel_error < 0.01


def test_incompressible_limit_matches_nearly_incompressible_linear_elastic():
    exact_half = fem_cantilever(TABLE_6_1, 0.5, "mixed")
    near = CantileverProblem(nu=0.4999999)
    le = fem_cantilever(near, 0.5, "mixed")
    # the two materials differ by O(1 - 2 nu) = 2e-7 in the tip deflection
    assert le.tip_deflection == pytest.approx(exact_half.tip_deflection, rel=1e-5)
    assert exact_half.tip_deflection == pytest.approx(tip_deflection(TABLE_6_1), rel=1e-3)
    # the cubic exact field: P2 is third order, so halving h cuts the L2 error by > 5
    finer = fem_cantilever(TABLE_6_1, 0.25, "mixed")
    assert exact_half.l2_rel_error / finer.l2_rel_error > 5.0


def test_nu_half_needs_the_mixed_form():
    from pigfem.core.materials import LinearElastic
    from pigfem.fem.constitutive import LinearModel

    with pytest.raises(InputError, match="mixed"):
        fem_material(TABLE_6_1, "displacement")
    mat = fem_material(TABLE_6_1, "mixed")
    assert math.isinf(mat.bulk) and mat.mu == pytest.approx(TABLE_6_1.E / 3.0)
    assert isinstance(fem_material(CantileverProblem(nu=0.3), "displacement"), LinearElastic)
    with pytest.raises(InputError, match="mixed"):
        fem_cantilever(TABLE_6_1, 0.5, "displacement", LinearModel(1e9 / 3.0, math.inf))
    with pytest.raises(InputError):
        fem_cantilever(TABLE_6_1, 0.5, "mixed", LinearElastic(1e9, 0.5))
