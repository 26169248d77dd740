"""The E-fit (pigfem.studies.efit) and the proportionality of Fcirc to E it relies on."""

import pytest

pytest.importorskip("skfem")
pytest.importorskip("gmsh")

from pigfem.core.errors import InputError
from pigfem.core.materials import Hencky, StVenantKirchhoff, default_mooney_rivlin
from pigfem.core.sealing_disk import get_disk
from pigfem.fem.disk.tip import DiskModel, TipLoad
from pigfem.studies.efit import EFit, fit_linear_E, linear_material

NU = 0.45
#: Fcirc is exactly proportional to E along a fixed displacement path; what is left is
#: Newton's tolerance
NEWTON_TOL = 1e-6


@pytest.fixture(scope="module")
def disk():
    return get_disk("bh-53")


@pytest.mark.parametrize("cls", [StVenantKirchhoff, Hencky])
def test_fcirc_proportional_to_E(disk, cls):
    fc = []
    for E in (10e6, 25e6):
        sw = DiskModel(disk, cls(E, NU), TipLoad(0.3), size=disk.t).sweep([2.0])
        fc.append(sw.points[0].fcirc)
    # same displacement path for every E: Fcirc scales exactly (Newton tolerance)
    assert fc[1] / fc[0] == pytest.approx(2.5, rel=NEWTON_TOL)


def test_fit_recovers_a_linear_reference(disk):
    # a "non-linear" reference that is itself SVK with E = 20 MPa must give 20 MPa back
    fit = fit_linear_E(disk, StVenantKirchhoff(20e6, NU), 2.0, "svk", size=disk.t)
    assert isinstance(fit, EFit)
    assert fit.E == pytest.approx(20e6, rel=NEWTON_TOL)
    assert fit.fcirc_target / fit.fcirc_trial == pytest.approx(20e6 / fit.E_trial, rel=NEWTON_TOL)
    assert fit.row()["form"] == "svk" and fit.dofs > 0


def test_fit_mooney_rivlin_is_sane(disk):
    fit = fit_linear_E(disk, default_mooney_rivlin(), 2.0, "hencky", size=disk.t)
    # same small-strain modulus: the fit stays near it (the large-strain curves differ)
    assert 0.8 * 12.25e6 < fit.E < 1.25 * 12.25e6
    assert fit.form == "hencky" and fit.oversize_pct == 2.0


def test_bad_inputs(disk):
    mr = default_mooney_rivlin()
    with pytest.raises(InputError):
        fit_linear_E(disk, mr, 3.0, form="linear")
    with pytest.raises(InputError):
        fit_linear_E(disk, mr, -1.0)
    with pytest.raises(InputError):
        fit_linear_E(disk, mr, 3.0, E_trial=0.0)
    with pytest.raises(InputError):
        linear_material("neo", 1e6, 0.3)
    assert isinstance(linear_material("svk", 1e6, 0.3), StVenantKirchhoff)
