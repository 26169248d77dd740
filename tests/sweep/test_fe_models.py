"""The sweep models of the buckling scan and the lubricated FE disk (pigfem.sweep.fe_models)."""

import math

import pytest

pytest.importorskip("skfem")
pytest.importorskip("gmsh")

from pigfem.core.errors import InputError
from pigfem.sweep.models import get_model

#: the batch and the single point run the same continuation to the same speed: equal to
#: the Newton tolerance of the film solve
SAME_PATH_RTOL = 1e-6
#: coarse mesh of these tests [m]
SIZE = 0.0075


def test_buckling_point_finds_the_free_rim_wave_number():
    m = get_model("fe-buckling")
    p = m.complete(
        {
            "disk": "bh-53",
            "load": "tip",
            "max_oversize_pct": 0.5,
            "step_pct": 0.5,
            "harmonics": 4,
            "refinements": 0,
            "mesh_size": SIZE,
        }
    )
    out = m.fn(p)
    # the free rim under the dead tip load wrinkles early, into three waves (bh-53)
    assert out["buckled"] and out["n"] == 3
    assert 0 < out["buckling_oversize_pct"] <= 0.5
    assert out["hoop_stress"] < 0 and math.isfinite(out["hoop_over_radial"])


def test_buckling_model_checks_its_choices_before_running():
    with pytest.raises(InputError, match="load"):
        get_model("fe-buckling").complete({"disk": "bh-53", "load": "pipe"})


def test_ehl_batch_is_the_continuation_of_single_points():
    m = get_model("fe-ehl")
    base = {"disk": "bh-53", "oversize_pct": 3.0, "mesh_size": SIZE}
    ps = [m.complete({**base, "speed": u}) for u in (1.0, 0.1)]
    batch = m.batch_fn(ps)
    assert [type(o) for o, _ in batch] == [dict, dict]
    single = m.fn(ps[0])
    assert math.isclose(batch[0][0]["mu"], single["mu"], rel_tol=SAME_PATH_RTOL, abs_tol=0)
    assert math.isclose(batch[0][0]["fwall"], single["fwall"], rel_tol=SAME_PATH_RTOL, abs_tol=0)
    # the sharp corner: boundary lubrication, mu near mu_dry at both speeds
    assert all(0.85 < o["mu"] < 1.0 for o, _ in batch)
