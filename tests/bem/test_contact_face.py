"""The rim face of the BEM lubrication model (pigfem.bem.contact_face): sensitivities."""

import numpy as np
import pytest

from pigfem.bem.contact_face import ContactFace, reynolds_sensitivity
from pigfem.bem.lubrication import _CLAMP, _CONTACT, TABLE_7_1, disk_section_mesh
from pigfem.lubrication.reynolds import reynolds_pressure


def test_reynolds_sensitivity_matches_finite_differences():
    x = np.linspace(0, 1e-2, 30)
    H = 1e-5 * (1 + 2 * x / x[-1]) + 3e-6 * np.sin(400 * x)
    p = reynolds_pressure(x, H, 1e-3, -1.0, 0.0, 0.0)
    S = reynolds_sensitivity(x, H, p, 1e-3, -1.0)
    j = 11
    e = np.zeros_like(H)
    e[j] = 1e-10
    fd = (
        reynolds_pressure(x, H + e, 1e-3, -1.0, 0, 0)
        - reynolds_pressure(x, H - e, 1e-3, -1.0, 0, 0)
    ) / 2e-10
    np.testing.assert_allclose(S[:, j], fd[1:-1], rtol=1e-5, atol=1e-6 * np.abs(fd).max())


@pytest.mark.parametrize("law", ["thesis", "coulomb"])
def test_jacobian_matches_finite_differences(law):
    inp = TABLE_7_1
    mesh = disk_section_mesh(inp, 29)
    face = ContactFace(mesh, inp.E, inp.nu, _CONTACT, _CLAMP, inp.r, (0.0, inp.t), law)
    face.set_params(inp)
    sig = inp.sigma
    h = sig * np.linspace(-0.5, 4.0, face.nc)
    _, st = face.residual(h)
    J = face.jacobian(h, st)
    Jfd = np.empty_like(J)
    for j in range(face.nc):
        e = np.zeros(face.nc)
        e[j] = 1e-6 * sig
        Jfd[:, j] = (face.residual(h + e)[0] - face.residual(h - e)[0]) / (2e-6 * sig)
    # the coulomb law leaves out the small lagged (h/2) dPf/dx shear in its Jacobian
    tol = 1e-6 if law == "thesis" else 0.05
    assert np.abs(J - Jfd).max() < tol * np.abs(Jfd).max()
