"""The one input layer: disks, moduli and materials mean the same on every front end."""

from __future__ import annotations

import pytest

from pigfem.core.constants import E_THESIS, NU_THESIS
from pigfem.core.errors import InputError
from pigfem.core.inputs import (
    DEFAULT_MATERIAL,
    MATERIAL_ALIASES,
    MATERIALS,
    PigfemDeprecationWarning,
    disk_from,
    material_from,
    material_name,
    young_modulus,
)
from pigfem.core.materials import (
    Hencky,
    LinearElastic,
    MooneyRivlin,
    NeoHooke,
    StVenantKirchhoff,
    shore_to_E_gent,
)
from pigfem.core.sealing_disk import get_disk, get_disk_spec


def test_one_default_material_and_one_spelling_each():
    assert DEFAULT_MATERIAL == "hencky"
    assert isinstance(material_from(), Hencky)
    assert len(set(MATERIALS)) == len(MATERIALS)
    assert set(MATERIAL_ALIASES.values()) <= set(MATERIALS)
    kinds = {
        "hencky": Hencky,
        "svk": StVenantKirchhoff,
        "neo-hooke": NeoHooke,
        "mooney-rivlin": MooneyRivlin,
        "linear": LinearElastic,
    }
    assert set(kinds) == set(MATERIALS)
    for name, cls in kinds.items():
        m = material_from(name, 10e6, 0.4)
        assert isinstance(m, cls)
        # every material has the small-strain moduli it was built from
        assert m.shear_modulus == pytest.approx(10e6 / 2.8, rel=1e-12)


def test_old_spelling_works_with_a_deprecation_message():
    with pytest.warns(PigfemDeprecationWarning, match="'stvk' is deprecated; use 'svk'"):
        assert material_name("stvk") == "svk"
    with pytest.warns(PigfemDeprecationWarning):
        assert isinstance(material_from("stvk"), StVenantKirchhoff)
    with pytest.raises(InputError, match="material must be one of"):
        material_name("steel")


def test_mooney_rivlin_constants_or_ratio():
    mr = material_from("mooney-rivlin", E_THESIS, NU_THESIS, C10=1e6, C01=0.3e6)
    assert (mr.C10, mr.C01) == (1e6, 0.3e6)
    assert mr.bulk == pytest.approx(LinearElastic(E_THESIS, NU_THESIS).bulk_modulus, rel=1e-12)
    ratio = material_from("mooney-rivlin", mr_ratio=0.5)
    assert ratio.C01 / ratio.C10 == pytest.approx(0.5, rel=1e-12)
    for bad in ({"C10": 1e6}, {"C01": 1e6}):
        with pytest.raises(InputError, match="go together"):
            material_from("mooney-rivlin", **bad)
    with pytest.raises(InputError, match="go together"):
        material_from("hencky", C10=1e6, C01=1e5)


def test_modulus_rule():
    spec = get_disk_spec("bh-53")
    # the analytical model of a named disk takes its corrected E_fit ...
    assert young_modulus(disk="bh-53") == spec.E_fit
    # ... a model of the material itself the thesis's material modulus
    assert young_modulus(disk="bh-53", model="fem") == E_THESIS
    assert young_modulus(disk="bh-53", model="ehl") == E_THESIS
    # explicit E wins, then Shore A
    assert young_modulus(E=5e6, disk="bh-53") == 5e6
    assert young_modulus(shore=70, model="fem") == pytest.approx(float(shore_to_E_gent(70)))
    with pytest.raises(InputError, match="not both"):
        young_modulus(E=5e6, shore=70)
    with pytest.raises(InputError, match="no named disk"):
        young_modulus()
    with pytest.raises(InputError, match="model family"):
        young_modulus(E=5e6, model="bem")


def test_disk_from_name_overrides_or_geometry():
    assert disk_from("bh-53") == get_disk("bh-53")
    assert disk_from("bh-53", chamfer=0.001).chamfer == 0.001
    geom = {"rs": 0.16, "ri": 0.06, "t": 0.015, "clamping": 0.6}
    assert disk_from(**geom) == get_disk("bh-53").with_(**geom)
    with pytest.raises(InputError, match="missing: t, clamping"):
        disk_from(rs=0.16, ri=0.06)
    with pytest.raises(InputError, match="unknown disk"):
        disk_from("bh-99")


def test_cli_and_sweep_build_the_same_fem_material(tmp_path):
    """``pigfem disk`` and the ``fem-tip`` sweep model give the same disk the same material."""
    from types import SimpleNamespace

    from pigfem.cli.fem import _disk_material
    from pigfem.sweep.models import MODELS, _fem_model

    args = SimpleNamespace(material=DEFAULT_MATERIAL, E=None, nu=NU_THESIS, C10=None, C01=None)
    cli = _disk_material(args)
    p = MODELS["fem-tip"].complete({"disk": "bh-53", "oversize_pct": 1.0})
    assert p["material"] == DEFAULT_MATERIAL
    sweep = _fem_model(p, "tip").material
    assert type(cli) is type(sweep)
    assert (cli.E, cli.nu) == (sweep.E, sweep.nu) == (E_THESIS, NU_THESIS)


def test_sweep_spec_with_the_old_spelling_warns_once_and_keeps_its_keys():
    from pigfem.sweep.models import MODELS

    with pytest.warns(PigfemDeprecationWarning, match="stvk"):
        p = MODELS["fem-tip"].complete({"disk": "bh-53", "oversize_pct": 1.0, "material": "stvk"})
    # the spec's value is kept so that a resumed sweep finds the rows it wrote before
    assert p["material"] == "stvk"
