"""The BEM lubrication model (pigfem.bem.lubrication): mesh, solve, trends, bad input."""

from dataclasses import replace

import numpy as np
import pytest

from pigfem.bem.lubrication import (
    TABLE_7_1,
    LubricationInput,
    disk_section_mesh,
    solve_lubrication,
    solve_lubrication_fixed_point,
)
from pigfem.core.errors import GeometryError, InputError

#: the clamp reaction carries the contact load to the BEM's error at 29 nodes (0.3 % here)
BALANCE_TOL = 5e-3


def test_mesh_node_counts_match_the_thesis_ladder():
    for n in (29, 65, 137):
        assert disk_section_mesh(TABLE_7_1, n).n_nodes == n
    with pytest.raises(InputError):
        disk_section_mesh(TABLE_7_1, 10)


def test_solve_converges_with_equilibrium():
    r = solve_lubrication(TABLE_7_1, 29)
    assert r.history[-1] < 1e-3
    assert r.reaction_balance < BALANCE_TOL
    assert 500 < r.fwall < 2000  # 0.5 mm interference on a 61.5 mm free length, E* 8.7 MPa
    assert 0 <= r.mu < 0.1 and 0 <= r.fluid_fraction <= 1
    dry = solve_lubrication(replace(TABLE_7_1, u=0.0), 29)
    assert dry.fluid_fraction == pytest.approx(0.0, abs=1e-6)


def test_load_grows_with_interference_and_the_fluid_share_with_speed():
    fwall = [solve_lubrication(replace(TABLE_7_1, r=r), 29).fwall for r in (0.1612, 0.161, 0.1605)]
    assert np.all(np.diff(fwall) > 0)
    # a linear BEM body on stiff asperities: the wall load is nearly proportional to the
    # interference rs - r (0.3, 0.5 and 1.0 mm; within 2 % here)
    interference = TABLE_7_1.rs - np.array([0.1612, 0.161, 0.1605])
    np.testing.assert_allclose(fwall / interference, fwall[-1] / interference[-1], rtol=0.05)
    runs = [solve_lubrication(replace(TABLE_7_1, u=u), 29) for u in (0.0, 0.3, 1.0, 3.0)]
    share = [r.fluid_fraction for r in runs]
    # at rest no fluid pressure at all; the lubricating film takes more of the load with speed
    assert share[0] == 0.0 and np.all(np.diff(share) > 0)
    for r in runs:
        assert r.mu == pytest.approx(r.faxial / r.fwall, rel=1e-14, abs=0)
        assert r.reaction_balance < BALANCE_TOL


def test_bad_input_raises():
    with pytest.raises(GeometryError):
        LubricationInput(rp=0.2)
    with pytest.raises(InputError):
        LubricationInput(sigma=-1.0)
    with pytest.raises(InputError):
        solve_lubrication(TABLE_7_1, 29, law="nope")
    with pytest.raises(InputError):
        solve_lubrication_fixed_point(TABLE_7_1, 29, relax=0.5)
