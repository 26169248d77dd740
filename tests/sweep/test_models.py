"""The sweep models (pigfem.sweep.models): points of the FEM, EHL and pig models."""

from concurrent.futures import ThreadPoolExecutor

import pytest

from pigfem.core.errors import InputError
from pigfem.sweep.run import run_sweep
from pigfem.sweep.spec import parse_spec


def threads(n=2):
    return ThreadPoolExecutor(max_workers=n)


def test_fem_contact_bad_point_is_recorded(tmp_path):
    s = parse_spec(
        {
            "model": "fem-contact",
            "fixed": {"disk": "bh-53", "mu": 0.3},
            "grid": {"oversize_pct": [90.0]},
        }
    )
    with threads() as ex:
        res = run_sweep(s, executor=ex, out=tmp_path / "f.csv", progress=False)
    assert res.rows[0]["status"] == "GeometryError"
    assert "spacer" in res.rows[0]["error"]


@pytest.mark.parametrize("mu", [-1.0, 50.0, 1e300])
def test_friction_outside_its_physical_range_is_refused_before_running(mu):
    with pytest.raises(InputError, match=r"friction coefficient\) must lie in \[0, 2\]"):
        parse_spec(
            {
                "model": "fem-contact",
                "fixed": {"disk": "bh-53", "mu": mu},
                "grid": {"oversize_pct": [1]},
            }
        )


def test_a_tensile_wall_force_is_a_failed_point_not_a_result(tmp_path):
    s = parse_spec(
        {
            "model": "analytical",
            "fixed": {"disk": "bh-53", "mu": 0.9, "dp": -1e5},
            "grid": {"oversize_pct": [2.0]},
        }
    )
    with threads() as ex:
        res = run_sweep(s, executor=ex, out=tmp_path / "a.csv", progress=False)
    assert res.rows[0]["status"] == "NotCompressiveError" and res.rows[0]["fwall"] is None


def test_ehl_and_pig_points(tmp_path):
    s_ehl = parse_spec({"model": "ehl", "grid": {"speed": [0.1, 1.0]}})
    s_pig = parse_spec(
        {
            "model": "pig",
            "fixed": {"disk": "bh-53", "E": 12.25e6, "n_disks": 4, "mu": 0.3},
            "grid": {"oversize_pct": [1.0, 3.0]},
        }
    )
    with threads() as ex:
        ehl = run_sweep(s_ehl, executor=ex, out=tmp_path / "e.csv", progress=False)
        pig = run_sweep(s_pig, executor=ex, out=tmp_path / "p.csv", progress=False)
    assert [r["status"] for r in ehl.rows] == ["ok", "ok"], ehl.rows
    # the viscous share of the friction grows with the speed
    assert ehl.rows[1]["friction_fluid"] > ehl.rows[0]["friction_fluid"] > 0
    assert pig.failed == 0 and pig.rows[1]["dp_drive"] > pig.rows[0]["dp_drive"] > 0
