"""The BEM lubrication model: mesh, Reynolds sensitivity, Jacobian, solve, CLI."""

import json
from dataclasses import replace

import numpy as np
import pytest

from pigfem.bem.contact_face import ContactFace, reynolds_sensitivity
from pigfem.bem.lubrication import (
    _CLAMP,
    _CONTACT,
    TABLE_7_1,
    LubricationInput,
    disk_section_mesh,
    solve_lubrication,
    solve_lubrication_fixed_point,
)
from pigfem.cli import main
from pigfem.core.errors import GeometryError, InputError
from pigfem.lubrication.reynolds import reynolds_pressure


def test_mesh_node_counts_match_the_thesis_ladder():
    for n in (29, 65, 137):
        assert disk_section_mesh(TABLE_7_1, n).n_nodes == n
    with pytest.raises(InputError):
        disk_section_mesh(TABLE_7_1, 10)


def test_reynolds_sensitivity_matches_finite_differences():
    x = np.linspace(0, 1e-2, 30)
    H = 1e-5 * (1 + 2 * x / x[-1]) + 3e-6 * np.sin(400 * x)
    p = reynolds_pressure(x, H, 1e-3, -1.0, 0.0, 0.0)
    S = reynolds_sensitivity(x, H, p, 1e-3, -1.0)
    j = 11
    e = np.zeros_like(H)
    e[j] = 1e-10
    fd = (
        reynolds_pressure(x, H + e, 1e-3, -1.0, 0, 0)
        - reynolds_pressure(x, H - e, 1e-3, -1.0, 0, 0)
    ) / 2e-10
    np.testing.assert_allclose(S[:, j], fd[1:-1], rtol=1e-5, atol=1e-6 * np.abs(fd).max())


@pytest.mark.parametrize("law", ["thesis", "coulomb"])
def test_jacobian_matches_finite_differences(law):
    inp = TABLE_7_1
    mesh = disk_section_mesh(inp, 29)
    face = ContactFace(mesh, inp.E, inp.nu, _CONTACT, _CLAMP, inp.r, (0.0, inp.t), law)
    face.set_params(inp)
    sig = inp.sigma
    h = sig * np.linspace(-0.5, 4.0, face.nc)
    _, st = face.residual(h)
    J = face.jacobian(h, st)
    Jfd = np.empty_like(J)
    for j in range(face.nc):
        e = np.zeros(face.nc)
        e[j] = 1e-6 * sig
        Jfd[:, j] = (face.residual(h + e)[0] - face.residual(h - e)[0]) / (2e-6 * sig)
    # the coulomb law leaves out the small lagged (h/2) dPf/dx shear in its Jacobian
    tol = 1e-6 if law == "thesis" else 0.05
    assert np.abs(J - Jfd).max() < tol * np.abs(Jfd).max()


def test_solve_converges_with_equilibrium():
    r = solve_lubrication(TABLE_7_1, 29)
    assert r.history[-1] < 1e-3
    assert r.reaction_balance < 5e-3
    assert 500 < r.fwall < 2000  # 0.5 mm interference on a 61.5 mm free length, E* 8.7 MPa
    assert 0 <= r.mu < 0.1 and 0 <= r.fluid_fraction <= 1
    dry = solve_lubrication(replace(TABLE_7_1, u=0.0), 29)
    assert dry.fluid_fraction == pytest.approx(0.0, abs=1e-6)


def test_bad_input_raises():
    with pytest.raises(GeometryError):
        LubricationInput(rp=0.2)
    with pytest.raises(InputError):
        LubricationInput(sigma=-1.0)
    with pytest.raises(InputError):
        solve_lubrication(TABLE_7_1, 29, law="nope")
    with pytest.raises(InputError):
        solve_lubrication_fixed_point(TABLE_7_1, 29, relax=0.5)


def test_cli_bem_lubrication_json(capsys):
    assert main(["bem", "lubrication", "--nodes", "29", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["nodes"] == 29 and out["thesis_film_height_sigma"] == 5.2
    assert out["fwall"] > 0
