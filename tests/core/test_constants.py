"""The thesis's constants reach every default that stands for them."""

import dataclasses
import inspect

import numpy as np
import pytest

from pigfem.core import constants as c
from pigfem.core.materials import MooneyRivlin, default_mooney_rivlin
from pigfem.core.sealing_disk import disk_names, get_disk_spec

#: products and quotients of a few floats: the last bits only
ROUND_OFF = 1e-14
#: E and nu recomputed from C10, C01 and the bulk modulus (divisions with cancellation)
ROUND_TRIP = 1e-12


def _default(obj, name):
    if dataclasses.is_dataclass(obj):
        return {f.name: f.default for f in dataclasses.fields(obj)}[name]
    return inspect.signature(obj).parameters[name].default


def test_values_are_the_thesis_material_and_correction():
    # Table 5.1 (E, nu) and Ch. 3.3 (Cor)
    assert (c.E_THESIS, c.NU_THESIS, c.CORRECTION_THESIS) == (12.25e6, 0.45, 1.45)
    assert set(c.__all__) == {"E_THESIS", "NU_THESIS", "CORRECTION_THESIS"}


def test_default_mooney_rivlin_is_the_thesis_material_at_small_strain():
    assert _default(default_mooney_rivlin, "E") == c.E_THESIS
    assert _default(default_mooney_rivlin, "nu") == c.NU_THESIS
    mr = default_mooney_rivlin()
    # E and nu recomputed from C10, C01 and the bulk modulus
    assert mr.E == pytest.approx(c.E_THESIS, rel=ROUND_TRIP)
    assert mr.nu == pytest.approx(c.NU_THESIS, rel=ROUND_TRIP, abs=0)
    assert mr == MooneyRivlin.from_small_strain(c.E_THESIS, c.NU_THESIS, mr.C01 / mr.C10)


def test_baker_hughes_e_fit_is_the_corrected_thesis_modulus():
    bh = [n for n in disk_names() if n.startswith("bh-")]
    assert bh
    for name in bh:
        assert get_disk_spec(name).E_fit == pytest.approx(
            c.CORRECTION_THESIS * c.E_THESIS, rel=ROUND_OFF
        )


def test_correction_on_the_thesis_modulus_is_the_fitted_modulus():
    from pigfem.analytical.wall import wall_force

    spec = get_disk_spec("bh-53")
    ov = np.array([1.0, 3.0, 6.0])
    corrected = wall_force(
        spec.disk, ov, E=c.E_THESIS, nu=c.NU_THESIS, mu=0.3, correction=c.CORRECTION_THESIS
    )
    fitted = wall_force(spec.disk, ov, E=spec.E_fit, nu=c.NU_THESIS, mu=0.3)
    np.testing.assert_allclose(corrected.fwall, fitted.fwall, rtol=ROUND_OFF, atol=0)


def _defaults():
    from pigfem.flow.balance import PigDesign
    from pigfem.lubrication.footprint import EHLParams
    from pigfem.studies.efit import fit_linear_E
    from pigfem.studies.pig import pig_from_inputs

    return [
        ("PigDesign.nu", _default(PigDesign, "nu"), c.NU_THESIS),
        ("EHLParams.E", _default(EHLParams, "E"), c.E_THESIS),
        ("EHLParams.nu", _default(EHLParams, "nu"), c.NU_THESIS),
        ("fit_linear_E.E_trial", _default(fit_linear_E, "E_trial"), c.E_THESIS),
        ("fit_linear_E.nu", _default(fit_linear_E, "nu"), c.NU_THESIS),
        ("pig_from_inputs.nu", _default(pig_from_inputs, "nu"), c.NU_THESIS),
    ]


@pytest.mark.parametrize(("where", "value", "constant"), _defaults(), ids=lambda v: str(v))
def test_model_defaults_are_the_thesis_material(where, value, constant):
    assert value == constant, where


def test_hertz_check_and_correction_study_use_the_thesis_material():
    from pigfem.fem.hertz import HERTZ_E, HERTZ_NU
    from pigfem.studies.correction import E_LINEAR, NU_LINEAR

    assert (HERTZ_E, HERTZ_NU) == (c.E_THESIS, c.NU_THESIS)
    assert (E_LINEAR, NU_LINEAR) == (c.E_THESIS, c.NU_THESIS)
