"""Harmonic tangents: n = 0 is the axisymmetric tangent, free-body zero modes, mounting."""

import numpy as np
import pytest

from pigfem.core.materials import Hencky, MooneyRivlin, StVenantKirchhoff
from pigfem.fem.buckling import HarmonicForms, StabilityCheck, mounted_disk
from pigfem.fem.solid import Fix, SolidProblem, Traction

#: the n = 0 block is assembled from the same element tangents: round-off of the sums
ROUNDOFF = 1e-13
#: a zero mode of the free body: round-off of K relative to its largest eigenvalues
ZERO_MODE = 1e-8


def _annulus(material, formulation="displacement"):
    from skfem import MeshTri

    mesh = MeshTri.init_tensor(np.linspace(1.0, 2.0, 7), np.linspace(-0.1, 0.1, 3))
    mesh = mesh.with_boundaries({"outer": lambda x: x[0] > 2 - 1e-9})
    cond = [Fix("z", 0.0, point=(1.0, 0.0)), Traction("outer", (-2e4, 3e3))]
    return SolidProblem(mesh, material, formulation=formulation, conditions=cond)


CASES = [
    (Hencky(1e6, 0.3), "displacement"),
    (Hencky(1e6, 0.49), "mixed"),
    (StVenantKirchhoff(1e6, 0.3), "displacement"),
    (MooneyRivlin(2e5, 5e4, 2.5e7), "mixed"),
]


@pytest.mark.parametrize(("material", "formulation"), CASES)
def test_n0_is_the_axisymmetric_tangent(material, formulation):
    prob = _annulus(material, formulation)
    x = prob.solve(1.0).x
    _, K, _ = prob.forms.assemble(prob.model, x)
    forms = HarmonicForms(prob)
    K0 = forms.at(x).matrix(0)
    nd = forms.nd
    assert abs(K0[:nd, :nd] - K).max() <= ROUNDOFF * abs(K).max()
    # the torsion field decouples from the meridian fields at n = 0
    assert abs(K0[:nd, nd:]).max() == 0.0
    for n in (1, 3, 10):
        Kn = forms.at(x).matrix(n)
        assert abs(Kn - Kn.T).max() <= ROUNDOFF * abs(Kn).max()


@pytest.mark.parametrize(("material", "formulation"), CASES[:2])
def test_free_body_zero_modes(material, formulation):
    prob = _annulus(material, formulation)
    check = StabilityCheck(prob, (), eigenvalues=4)
    eig = check.check(np.zeros(prob.ndofs), [0, 1, 2, 3])
    zeros = [int(np.sum(np.abs(e.eigenvalues) < ZERO_MODE)) for e in eig]
    # n = 0: axial translation and torsion; n = 1: lateral translation and tilt
    assert zeros == [2, 2, 0, 0]
    assert eig[2].smallest > 1e3 * ZERO_MODE


def test_zero_modes_are_the_rigid_motions():
    prob = _annulus(Hencky(1e6, 0.3))
    forms = HarmonicForms(prob)
    K1 = forms.at(np.zeros(prob.ndofs)).matrix(1)
    r, z = forms.tbasis.doflocs
    lateral = np.zeros(forms.ndofs)
    lateral[forms.ur_dofs], lateral[forms.ut_dofs] = 1.0, -1.0
    tilt = np.zeros(forms.ndofs)
    tilt[forms.ur_dofs], tilt[forms.ut_dofs], tilt[forms.uz_dofs] = z, -z, -r
    scale = abs(K1).max()
    for v in (lateral, tilt):
        assert np.abs(K1 @ v).max() <= ROUNDOFF * scale * np.abs(v).max() * 10


def test_mounted_unloaded_disk_is_positive_definite():
    from pigfem.core import get_disk
    from pigfem.fem.disk import DiskModel, TipLoad

    d = get_disk("bh-53")
    m = DiskModel(d, Hencky(12.25e6, 0.45), TipLoad(0.3), size=d.t / 2)
    eig = StabilityCheck(m.problem, mounted_disk()).check(np.zeros(m.dofs), range(0, 21))
    assert all(e.stable and e.smallest > 1e3 * ZERO_MODE for e in eig)
