"""The tip-loaded disk FEM (pigfem.fem.disk.tip): input checks, sweep physics, bookkeeping,
partial sweeps, fields."""

import numpy as np
import pytest

pytest.importorskip("skfem")
pytest.importorskip("gmsh")

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.core.materials import LinearElastic, StVenantKirchhoff
from pigfem.core.sealing_disk import get_disk
from pigfem.fem.disk.tip import DiskModel, TipLoad

E, NU, MU = 12.25e6, 0.45, 0.3
#: force conversions of a converged point (products of a few floats): round-off
BOOKKEEPING = 1e-12
#: the sweep matches the outermost radius to 1e-7 rs, i.e. the oversize to 1e-5 %
OVERSIZE_PCT_TOL = 1e-5
#: radii checked against the pipe with a 10x margin over that 1e-7 rs matching (times rs)
RADIUS_TOL = 1e-6
#: the load-point measure prescribes that point's displacement: exact to Newton's tolerance
LOAD_POINT_TOL = 1e-6


@pytest.fixture(scope="module")
def disk():
    return get_disk("bh-53")


@pytest.fixture(scope="module")
def model(disk):
    # coarse mesh: the behaviours tested here do not depend on the resolution
    return DiskModel(disk, StVenantKirchhoff(E, NU), TipLoad(MU), size=disk.t)


@pytest.fixture(scope="module")
def sweep(model):
    return model.sweep([1.0, 2.0, 3.0], keep_states=True)


def test_bad_inputs(disk, model):
    with pytest.raises(InputError):
        DiskModel("bh-53", StVenantKirchhoff(E, NU))
    with pytest.raises(InputError):
        DiskModel(disk, StVenantKirchhoff(E, NU), load=0.3)
    with pytest.raises(InputError):
        TipLoad(mu=-0.1)
    with pytest.raises(InputError):
        TipLoad(mu=float("nan"))
    with pytest.raises(InputError):
        TipLoad(patch="edge")
    with pytest.raises(InputError):
        TipLoad(corner_fraction=0.0)
    for bad in ([], [2.0, 1.0], [0.0, 1.0], [1.0, float("inf")], [[1.0]]):
        with pytest.raises(InputError):
            model.sweep(bad)
    with pytest.raises(InputError):
        model.sweep([1.0], measure="rim")


def test_fcirc_increases_and_reaches_oversize(sweep):
    fc = sweep.column("fcirc")
    assert np.all(fc > 0)
    assert np.all(np.diff(fc) > 0)
    np.testing.assert_allclose(
        sweep.column("oversize_pct"), [1.0, 2.0, 3.0], atol=OVERSIZE_PCT_TOL
    )
    assert sweep.failure is None
    assert len(sweep.states) == 3


def test_force_bookkeeping(disk, sweep):
    for p in sweep.points:
        assert p.fcirc == pytest.approx(p.fwall * p.pipe_radius, rel=BOOKKEEPING)
        assert p.pipe_radius == pytest.approx(
            disk.pipe_radius(p.oversize_pct), rel=BOOKKEEPING, abs=0
        )
        assert p.ffriction == pytest.approx(MU * p.fwall, rel=BOOKKEEPING)
        assert p.faxial == pytest.approx(2 * np.pi * MU * p.fcirc, rel=BOOKKEEPING)
    rows = sweep.rows()
    assert rows[0]["fcirc"] == sweep.points[0].fcirc
    assert isinstance(rows[0]["tracked_is_outermost"], bool)


def test_outermost_point_on_the_pipe(disk, model, sweep):
    for p, x in zip(sweep.points, sweep.states, strict=True):
        assert p.tracked_is_outermost
        r_max = model.outermost_radius(x)
        assert abs(r_max - disk.pipe_radius(p.oversize_pct)) <= RADIUS_TOL * disk.rs
        # the front rim corner is that outermost point
        ur, _ = model.rim_probe(x)
        assert disk.rs + ur[2] == pytest.approx(r_max, abs=RADIUS_TOL * disk.rs)
        # the rim centre is pushed in less than the pipe would need (the corner leads)
        assert p.oversize_load_point_pct > p.oversize_pct
        assert p.rim_dr > 0 and p.rim_dz < 0 and p.rim_rotation > 0


#: the oversize control's budget on the thesis's curve (0.25 % steps to 7 %): Newton
#: iterations per target at most, and on average
MAX_TARGET_ITERATIONS, MEAN_TARGET_ITERATIONS = 15, 6


@pytest.mark.parametrize("material", ["hencky", "mooney-rivlin"])
def test_thesis_curve_needs_few_newton_iterations_per_target(disk, material):
    # the default mesh and the 28 targets of the Fcirc curve: the first target (where the
    # rim corner first moves outward) is the hardest
    from pigfem.core.inputs import material_from

    model = DiskModel(disk, material_from(material), TipLoad(MU))
    its = model.sweep(0.25 * np.arange(1, 29)).column("newton_iterations")
    assert its.max() <= MAX_TARGET_ITERATIONS
    assert its.mean() <= MEAN_TARGET_ITERATIONS


def test_load_point_measure(disk, model):
    sw = model.sweep([1.0], measure="load_point")
    p = sw.points[0]
    assert p.oversize_load_point_pct == pytest.approx(1.0, abs=LOAD_POINT_TOL)
    assert p.rim_dr == pytest.approx(disk.rs - disk.pipe_radius(1.0), rel=LOAD_POINT_TOL)


def test_partial_sweep_keeps_points_and_failure(model):
    from pigfem.fem.newton import NewtonOptions

    done = []

    def fail_after_first(info):
        if done:
            raise ConvergenceError("injected failure")

    opts = NewtonOptions(callback=fail_after_first)
    sw = model.sweep([1.0, 2.0], partial=True, options=opts, progress=lambda i, p: done.append(i))
    assert len(sw.points) == 1
    assert sw.points[0].oversize_pct == pytest.approx(1.0, abs=OVERSIZE_PCT_TOL)
    assert sw.failure is not None and "2 % oversize" in sw.failure
    assert "last converged: 1" in sw.failure
    done.clear()
    with pytest.raises(ConvergenceError) as exc:
        model.sweep([1.0, 2.0], options=opts, progress=lambda i, p: done.append(i))
    assert exc.value.last_converged == pytest.approx(1.0)


def test_small_strain_cannot_reach_outermost_oversize(disk):
    lin = DiskModel(disk, LinearElastic(E, NU), TipLoad(MU), size=disk.t)
    sw = lin.sweep([1.0], partial=True)
    assert sw.points == () and "outward" in sw.failure
    assert lin.sweep([1.0], measure="load_point").points[0].fcirc > 0


def test_fields_finite(disk, model, sweep):
    x = sweep.states[-1]
    vm = model.von_mises(x)
    assert vm.shape == (model.problem.mesh.p.shape[1],)
    assert np.all(np.isfinite(vm))
    # L2 projection may undershoot slightly near zero; the stress scale is E
    assert vm.min() >= -1e-3 * E and vm.max() > 1e-3 * E
    u = model.vertex_displacement(x)
    assert u.shape == model.problem.mesh.p.shape and np.all(np.isfinite(u))
    mid = model.midsurface(x, 11)
    assert mid.shape == (2, 11)
    # the mid-surface starts near the spacer edge and bends back toward -z
    assert abs(mid[1, 0]) < 0.1 * disk.t and mid[1, -1] < -disk.t
    ur, uz = model.rim_probe(x)
    assert ur.shape == (3,) and uz.shape == (3,)


def test_zero_state_has_zero_stress(model):
    vm = model.von_mises(np.zeros(model.dofs))
    np.testing.assert_allclose(vm, 0.0, atol=1e-9)
