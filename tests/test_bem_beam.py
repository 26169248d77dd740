"""The BEM cantilever: exact elasticity solution, boundary data, solves, CLI."""

import json

import numpy as np
import pytest

from pigfem.bem.beam import (
    TABLE_6_1,
    CantileverProblem,
    cantilever_mesh,
    exact_displacement,
    exact_stress,
    solve_cantilever,
    tip_deflection,
)
from pigfem.cli import main
from pigfem.core.errors import InputError


@pytest.mark.parametrize("nu", [0.3, 0.45])
def test_exact_solution_satisfies_hooke_and_equilibrium(nu):
    pb = CantileverProblem(nu=nu)
    lam = pb.E * nu / ((1 + nu) * (1 - 2 * nu))
    G = pb.shear_modulus
    x = np.array([1.3, 0.2])
    h = 1e-5
    g = np.zeros((2, 2))
    for m in range(2):
        e = np.zeros(2)
        e[m] = h
        g[:, m] = (exact_displacement(pb, x + e) - exact_displacement(pb, x - e)) / (2 * h)
    eps = 0.5 * (g + g.T)
    sig = lam * np.trace(eps) * np.eye(2) + 2 * G * eps
    np.testing.assert_allclose(sig, exact_stress(pb, x), atol=1e-6 * pb.P)
    # traction free top and bottom, resultant P at the loaded end
    y = np.linspace(-0.5, 0.5, 2001)
    s_end = exact_stress(pb, np.stack([np.full_like(y, pb.L), y], axis=1))
    assert np.trapezoid(s_end[:, 0, 1], y) == pytest.approx(-pb.P, rel=1e-6)
    np.testing.assert_allclose(exact_stress(pb, [[2.0, 0.5]])[0, :, 1], 0.0, atol=1e-9)


def test_clamp_conventions_and_bernoulli():
    pb = TABLE_6_1
    assert tip_deflection(pb, "exact", "axis") == pytest.approx(tip_deflection(pb, "bernoulli"))
    shear = 3 * pb.E_plane_strain * 0.25 / (2 * pb.shear_modulus * pb.L**2)
    assert tip_deflection(pb) / tip_deflection(pb, "bernoulli") - 1 == pytest.approx(shear)
    np.testing.assert_allclose(exact_displacement(pb, [0.0, 0.0]), 0.0, atol=1e-20)


def test_exact_data_second_order_and_thesis_bcs():
    errs = [solve_cantilever(n).rel_error for n in (96, 192)]
    assert errs[1] < 0.01
    assert np.log2(errs[0] / errs[1]) > 1.7  # second order (expected 2)
    r = solve_cantilever(96, "thesis")
    assert r.reference_name == "bernoulli"
    assert 0.03 < r.rel_error < 0.08  # shear deflection that Bernoulli leaves out


def test_mesh_has_a_mid_node_on_the_clamp_and_bad_input():
    mesh = cantilever_mesh(TABLE_6_1, 60)
    clamp = mesh.nodes[mesh.nodes_on(3)]
    assert np.abs(clamp[:, 1]).min() < 1e-12
    with pytest.raises(InputError):
        cantilever_mesh(TABLE_6_1, 8)
    with pytest.raises(InputError):
        CantileverProblem(h=-1.0)
    with pytest.raises(InputError):
        solve_cantilever(50, "nonsense")


def test_cli_bem_beam_json(capsys):
    assert main(["bem", "beam", "--nodes", "60", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert {"nodes", "tip_deflection", "reference", "rel_error", "runtime_s"} <= set(out)
    assert main(["bem", "beam", "--nodes", "60", "--reference", "bernoulli", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["reference"] == pytest.approx(tip_deflection(TABLE_6_1, "bernoulli"))
    assert main(["bem", "beam", "--nodes", "4"]) == 2


def test_bench_reports_timings():
    from pigfem.bench.bem import bench

    out = bench(nodes=(40, 80, 160))
    assert len(out["assembly_s"]) == 3 and all(t > 0 for t in out["total_s"])
    assert {"assembly_exponent", "solve_exponent", "crossover_nodes"} <= set(out)
