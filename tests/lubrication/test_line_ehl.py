"""The Winkler soft-EHL line contact (pigfem.lubrication.line_ehl): rigid limit against
Martin, dry limit against the closed form, soft-limit scaling, cavitation, errors."""

import numpy as np
import pytest

from pigfem.core.errors import InputError
from pigfem.fem.lubricated.film import martin_load
from pigfem.lubrication.line_contact import WinklerCylinder, winkler_stiffness
from pigfem.lubrication.line_ehl import solve_line_ehl
from pigfem.verify import observed_order

R, W, ETA, E_STAR = 0.01, 1000.0, 0.1, 12.25e6 / (1 - 0.45**2)
K = winkler_stiffness(W, R, E_STAR)
SOFT = WinklerCylinder(R, K, W, eta=ETA, inlet=-0.003, outlet=0.003)
#: the load is a row of the Newton system, solved to 1e-10
LOAD_TOL = 1e-9


def test_rigid_limit_carries_martins_load_at_second_order():
    # k 1e6 times the matched one: the elastic approach is 1e-5 of the film
    stiff = WinklerCylinder(R, 1e6 * K, W, eta=ETA, inlet=-0.003, outlet=0.003)
    errs = []
    nodes = (401, 801, 1601)
    for n in nodes:
        s = solve_line_ehl(stiff, 1.0, n_nodes=n)
        assert s.load == pytest.approx(W, rel=LOAD_TOL)
        ref = martin_load(R, -s.approach, ETA, 1.0, inlet=stiff.inlet)
        errs.append(abs(W / ref - 1))
    # finite volumes, second order; the rupture node moves with the grid (ragged)
    assert observed_order([1 / n for n in nodes], errs) > 1.7
    assert errs[-1] < 1e-4


def test_dry_limit_tends_to_the_closed_form_contact():
    dry = SOFT.dry
    s = solve_line_ehl(SOFT, 1e-4, n_nodes=1601)
    # the film (7e-8 m) is 1.6e-3 of the approach: pressures and approach within 0.5 %
    assert s.p.max() == pytest.approx(dry.peak_pressure, rel=5e-3)
    assert s.approach == pytest.approx(dry.approach, rel=5e-3)
    half = s.z[s.p >= 0.5 * s.p.max()]
    # the dry pressure is p0 / 2 at +-a / sqrt 2; one grid cell (3.75e-6 m) of slack
    dz = s.z[1] - s.z[0]
    assert half[0] == pytest.approx(-dry.half_width / np.sqrt(2), abs=dz + 5e-3 * dry.half_width)
    assert half[-1] == pytest.approx(dry.half_width / np.sqrt(2), abs=dz + 5e-3 * dry.half_width)


def test_soft_limit_film_scales_with_the_square_root_of_speed():
    # h_s = sqrt(6 eta U R / (k a)); the central film's local exponent tends to 1/2 from
    # above (0.504 at these speeds, the finite-regime correction decaying)
    hc = [solve_line_ehl(SOFT, u, n_nodes=3201).h_central for u in (1e-3, 1e-4)]
    assert np.log10(hc[0] / hc[1]) == pytest.approx(0.5, abs=0.02)


def test_film_is_grid_converged_and_cavitates_downstream():
    a, b = (solve_line_ehl(SOFT, 0.1, n_nodes=n) for n in (1601, 3201))
    # second order: the 1601-node film is within 1e-3 of the 3201-node one
    assert a.h_min == pytest.approx(b.h_min, rel=1e-3)
    assert a.h_central == pytest.approx(b.h_central, rel=1e-3)
    assert b.load == pytest.approx(W, rel=LOAD_TOL)
    assert b.p.min() >= -1e-9 * b.p.max()
    cav = np.flatnonzero(b.cavitated)
    assert cav.size > 0 and np.all(np.diff(cav) == 1) and b.z[cav[0]] > 0.0
    assert cav[-1] == b.z.size - 2  # one rupture, ambient at the outlet node
    # the constriction of soft EHL lies at the outlet edge, the pressure peak near the centre
    assert b.z[np.argmin(b.h)] > 0.9 * SOFT.dry.half_width
    assert abs(b.z[np.argmax(b.p)]) < 0.2 * SOFT.dry.half_width


def test_bad_inputs_are_named_errors():
    with pytest.raises(InputError):
        solve_line_ehl(SOFT, 0.0)
    with pytest.raises(InputError):
        solve_line_ehl(SOFT, 1.0, z=np.linspace(0.003, -0.003, 101))
    with pytest.raises(InputError):
        solve_line_ehl(SOFT, 1.0, n_nodes=5)
