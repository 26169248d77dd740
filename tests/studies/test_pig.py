"""The pig balance (pigfem.studies.pig): wall force, friction, bypass speed, EHL friction."""

import json
import math
from types import SimpleNamespace

import numpy as np
import pytest

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.core.sealing_disk import get_disk, get_disk_spec
from pigfem.flow.balance import PigDesign
from pigfem.studies.pig import ehl_friction, pig_balance

SPEC = get_disk_spec("bh-53")
#: exact relations: round-off
TOL = 1e-12


def design(oversize=3.0, d=0.0, **kw):
    return PigDesign(
        SPEC.disk, kw.pop("n_disks", 4), oversize, E=SPEC.E_fit, bypass_diameter=d, **kw
    )


def fake_wall_force(fwall=2000.0, beta=0.9):
    """A wall force stand-in: fwall independent of mu, dp = 2 mu fwall / r (Eq. 3.17)."""

    def wf(des, mu, moving):
        r = des.pipe_radius
        return SimpleNamespace(
            fwall=fwall, beta=beta, ffriction=mu * fwall, dp=2 * mu * fwall / r if moving else 0.0
        )

    return wf


def test_balance_with_real_wall_force_in_motion_and_at_rest():
    from pigfem.analytical.wall import wall_force

    bal = pig_balance(design(), mu=0.3)
    D = bal.pipe_diameter
    assert bal.dp_drive * math.pi * D**2 / 4 == pytest.approx(
        4 * bal.ffriction_per_disk * math.pi * D, rel=TOL
    )
    rest = wall_force(SPEC.disk, 3.0, E=SPEC.E_fit, nu=0.45, mu=0.3)
    assert bal.fwall_unloaded == pytest.approx(rest.fwall, rel=TOL)
    assert bal.dp_drive_unloaded == pytest.approx(4 * 4 * 0.3 * rest.fwall / D, rel=TOL)
    assert bal.dp_drive > bal.dp_drive_unloaded  # the pressure loads the disks onto the wall
    assert bal.cordell_K == pytest.approx(bal.dp_drive * D, rel=TOL)
    assert bal.pig_velocity is None and bal.stuck is False
    row = json.loads(json.dumps(bal.to_dict(), allow_nan=False))
    assert row["dp_drive"] == bal.dp_drive and row["pig_velocity"] is None


def test_closed_bypass_runs_at_fluid_speed():
    bal = pig_balance(design(), mu=0.3, mixture_velocity=2.5)
    assert bal.pig_velocity == 2.5 and not bal.stuck and bal.dp_pig == bal.dp_drive
    assert bal.bypass is None


def test_speed_falls_with_bypass_and_stuck_limit():
    bal = pig_balance(design(d=0.05), mu=0.3, mixture_velocity=3.0)
    d_star = bal.stuck_bypass_diameter
    assert 0.05 < d_star < bal.pipe_diameter
    speeds = [
        pig_balance(design(d=x * d_star), mu=0.3, mixture_velocity=3.0).pig_velocity
        for x in (0.0, 0.3, 0.6, 0.9, 0.999)
    ]
    assert np.all(np.diff(speeds) < 0) and speeds[-1] > 0
    assert pig_balance(design(d=1.001 * d_star), mu=0.3, mixture_velocity=3.0).stuck


def test_bypass_extremes_are_finite():
    D = design().pipe_diameter
    # a smooth bore: a 1 um roughness is beyond the Moody chart in a bore this narrow
    tiny = pig_balance(design(d=1e-7 * D, roughness=0.0), mu=0.3, mixture_velocity=3.0)
    assert tiny.pig_velocity == pytest.approx(3.0, rel=1e-12) and not tiny.stuck
    tube = pig_balance(design(d=D), mu=0.3, mixture_velocity=3.0)
    assert tube.stuck and tube.pig_velocity == 0.0 and tube.dp_pig > 0
    assert json.loads(json.dumps(tube.to_dict(), allow_nan=False))["stuck"] is True


def test_disk_bypass_slows_more_than_plain():
    plain = pig_balance(design(d=0.1), mu=0.3, mixture_velocity=3.0)
    disk = pig_balance(
        design(d=0.1, deflector_diameter=0.11, deflector_gap=0.035), mu=0.3, mixture_velocity=3.0
    )
    assert disk.pig_velocity > plain.pig_velocity  # more loss: less flow through the pig


def test_ehl_fixed_point(monkeypatch):
    monkeypatch.setattr("pigfem.studies.pig._wall_force", fake_wall_force())

    def stribeck(fwall, beta, speed):
        return 0.05 + 0.1 / (1.0 + speed)

    bal = pig_balance(design(d=0.1), ehl=stribeck, mixture_velocity=3.0)
    assert bal.ehl_iterations >= 2
    assert bal.mu == pytest.approx(stribeck(0, 0, bal.pig_velocity), rel=1e-5)
    assert bal.dp_drive == pytest.approx(4 * 4 * bal.mu * 2000.0 / bal.pipe_diameter, rel=TOL)


def test_ehl_stuck_and_non_convergence(monkeypatch):
    monkeypatch.setattr("pigfem.studies.pig._wall_force", fake_wall_force())
    D = design().pipe_diameter
    stuck = pig_balance(design(d=0.95 * D), ehl=lambda f, b, u: 0.3, mixture_velocity=3.0)
    assert stuck.stuck and stuck.pig_velocity == 0.0
    flip = iter([0.05, 0.5] * 100)
    with pytest.raises(ConvergenceError):
        pig_balance(design(d=0.1), ehl=lambda f, b, u: next(flip), mixture_velocity=3.0)


def test_ehl_friction_is_the_ehl_model():
    from pigfem.lubrication import EHLParams, solve_ehl

    disk = get_disk("bh-53", chamfer=0.001)
    mu = ehl_friction(2e-3, disk=disk, E=2e7)
    ref = solve_ehl(EHLParams(fwall=400.0, beta=0.6, chamfer=0.001, eta=2e-3, E=2e7), 1.5).mu
    assert mu(400.0, 0.6, 1.5) == ref
    with pytest.raises(InputError, match="no option 'unknown'"):
        ehl_friction(2e-3, disk=disk, unknown=1.0)


@pytest.mark.parametrize(
    "make",
    [
        lambda: pig_balance(design(), mu=0.3, ehl=lambda f, b, u: 0.1),
        lambda: pig_balance(design()),
        lambda: pig_balance(design(), ehl=lambda f, b, u: 0.1),
        lambda: pig_balance(design(), mu=0.3, mixture_velocity=-1.0),
        lambda: pig_balance(design(), mu=-0.1),
        lambda: ehl_friction(0.0),
    ],
)
def test_bad_input_raises_input_error(make):
    with pytest.raises(InputError):
        make()


def test_fe_ehl_friction_reuses_the_dry_contact():
    pytest.importorskip("skfem")
    pytest.importorskip("gmsh")
    from pigfem.core.sealing_disk import get_disk
    from pigfem.studies.pig import fe_ehl_friction

    mu = fe_ehl_friction(1e-3, get_disk("bh-53"), 3.0, size=0.0075)
    slow, fast = mu(0.0, 0.0, 0.1), mu(0.0, 0.0, 10.0)
    # the sharp FE corner runs in boundary lubrication: near the asperity friction 0.9, and
    # the viscous shear of the film adds a little at speed
    assert 0.85 < slow < 0.95 and slow <= fast < 1.1
