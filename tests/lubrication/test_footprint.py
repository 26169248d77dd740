"""The contact footprint of the EHL model (pigfem.lubrication.footprint): geometry, mesh,
dry film, parameters."""

from types import SimpleNamespace

import numpy as np
import pytest

from pigfem.core.errors import InputError
from pigfem.lubrication.footprint import (
    WINKLER_CONSTANT,
    EHLParams,
    contact_geometry,
    dry_film_height,
    geometry_of,
    graded_mesh,
)

P = EHLParams()


def test_geometry_root_is_positive_and_carries_the_wall_force():
    g = contact_geometry(P.fwall, P.beta, chamfer=P.chamfer, E=P.E, nu=P.nu)
    assert g.delta_o > 0
    assert g.m == pytest.approx(1.0 / np.tan(P.beta))
    assert g.a_minus == pytest.approx(-g.delta_o / g.m)
    assert g.a_plus == pytest.approx(P.chamfer + g.delta_o * g.m)
    assert 2 * g.a == pytest.approx(g.a_plus - g.a_minus)
    x = np.linspace(g.a_minus, g.a_plus, 200001)
    x = np.union1d(x, [0.0, P.chamfer])
    load = np.trapezoid(g.stiffness * (g.delta_o - g.ho(x)), x)
    assert load == pytest.approx(P.fwall, rel=1e-9)
    assert g.ho(g.a_minus) == pytest.approx(g.delta_o)
    assert g.ho(g.a_plus) == pytest.approx(g.delta_o)


def test_geometry_without_chamfer_is_c1_and_accepts_wall_force_objects():
    wf = SimpleNamespace(fwall=300.0, beta=0.9)
    g = contact_geometry(wf, chamfer=0.0, E=P.E, nu=P.nu)
    c1 = 300.0 * (1 - P.nu**2) / (WINKLER_CONSTANT * P.E)
    # an indentation of 2e-5 m: abs=0, or 1e-12 would decide instead of rel
    assert g.delta_o == pytest.approx(c1, rel=1e-14, abs=0)
    p = EHLParams.from_wall_force(
        SimpleNamespace(fwall=300.0, beta=0.9, E=1e7, nu=0.4), chamfer=0.002
    )
    assert (p.fwall, p.beta, p.E, p.nu, p.chamfer) == (300.0, 0.9, 1e7, 0.4, 0.002)


def test_from_real_wall_force():
    analytical = pytest.importorskip("pigfem.analytical.wall")
    disk = pytest.importorskip("pigfem.core.sealing_disk").get_disk("bh-53", chamfer=0.001)
    wf = analytical.wall_force(disk, 1.0, E=12.25e6, nu=0.45, mu=0.9)
    p = EHLParams.from_wall_force(wf, chamfer=0.001)
    assert p.fwall == pytest.approx(410.0, abs=0.5)
    assert p.beta == pytest.approx(0.6929, abs=1e-4)


@pytest.mark.parametrize(
    "kw",
    [
        {"fwall": -1.0},
        {"beta": 0.0},
        {"beta": 2.0},
        {"chamfer": -1e-3},
        {"nu": 0.5},
        {"sigma": 0.0},
        {"eta": float("nan")},
        {"Ks": 0.0},
        {"mu_dry": -0.1},
    ],
)
def test_bad_parameters_raise_input_error(kw):
    with pytest.raises(InputError):
        EHLParams(**kw)


def test_graded_mesh_has_nodes_on_the_kinks():
    g = geometry_of(P)
    x = graded_mesh(g, 200)
    assert x.size == 200 and np.all(np.diff(x) > 0)
    for f in (g.a_minus, 0.0, P.chamfer, g.a_plus):
        assert np.min(np.abs(x - f)) < 1e-15
    # graded: the smallest cell is at a corner, far smaller than the largest
    dx = np.diff(x)
    assert dx.min() < 1e-2 * dx.max()


def test_dry_film_solves_the_local_balance():
    g = geometry_of(P)
    x = graded_mesh(g, 100)
    h = dry_film_height(P, x)
    pt = g.stiffness * (g.delta_o - g.ho(x) + h)
    pa = P.asperity_pressure0 * np.exp(-h / P.sigma)
    np.testing.assert_allclose(pt, pa, rtol=1e-12)


def test_wall_force_without_beta_is_refused():
    with pytest.raises(InputError):
        contact_geometry(410.0, chamfer=0.0, E=P.E, nu=P.nu)
