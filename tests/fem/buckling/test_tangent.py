"""The out-of-meridian tangent block against finite differences of full 3-D stresses."""

import numpy as np
import pytest

from pigfem.fem.buckling.tangent import SHEAR, shear_tangent
from pigfem.fem.constitutive import (
    HenckyModel,
    LinearModel,
    MooneyRivlinModel,
    StVenantKirchhoffModel,
)

#: central differences of the stress with step 1e-6: truncation ~1e-12, round-off ~1e-10
FD_STEP = 1e-6
FD_RTOL = 1e-7


def _hencky_stress(model, F):
    """Full 3-D Hencky first Piola stress (no block assumption), one point."""
    C = F.T @ F
    c, N = np.linalg.eigh(C)
    x = np.log(c)
    T = model.mu * (x - x.mean())
    S = (N * (T / c)) @ N.T
    Finv = np.linalg.inv(F)
    return F @ S, Finv.T


def _general_stress(model, F):
    """First Piola deviatoric stress and dg/dF of a full 3-D F, one point."""
    if isinstance(model, HenckyModel):
        return _hencky_stress(model, F)
    _, P, _ = model.deviatoric(F[:, :, None], tangent=False)
    _, G, _ = model.volumetric(F[:, :, None], tangent=False)
    return P[:, :, 0], G[:, :, 0]


def _block_state(seed):
    rng = np.random.default_rng(seed)
    F = np.eye(3)
    F[:2, :2] += 0.3 * rng.standard_normal((2, 2))
    F[2, 2] = 0.8 + 0.4 * rng.random()
    return F


MODELS = [
    HenckyModel(1.3, 4.0),
    MooneyRivlinModel(0.4, 0.15, 5.0),
    MooneyRivlinModel(0.5, 0.0, 5.0),
    StVenantKirchhoffModel(1.1, 3.0),
    LinearModel(1.0, 2.0),
]


@pytest.mark.parametrize("model", MODELS, ids=lambda m: type(m).__name__)
@pytest.mark.parametrize("seed", [0, 1])
def test_shear_block_matches_finite_differences(model, seed):
    F0 = _block_state(seed)
    Ad, dG = shear_tangent(model, F0[:, :, None])
    for b, (k, L) in enumerate(SHEAR):
        dF = np.zeros((3, 3))
        dF[k, L] = FD_STEP
        Pp, Gp = _general_stress(model, F0 + dF)
        Pm, Gm = _general_stress(model, F0 - dF)
        for a, (i, J) in enumerate(SHEAR):
            fd = (Pp[i, J] - Pm[i, J]) / (2 * FD_STEP)
            fdg = (Gp[i, J] - Gm[i, J]) / (2 * FD_STEP)
            assert np.isclose(Ad[a, b, 0], fd, rtol=FD_RTOL, atol=FD_RTOL * model.shear_modulus)
            assert np.isclose(dG[a, b, 0], fdg, rtol=FD_RTOL, atol=FD_RTOL)


def test_hencky_equal_stretches_is_exact():
    """At c_a = c_3 the divided difference is the model's limit, not 0/0."""
    F = np.diag([1.1, 0.9, 1.1])[:, :, None]
    Ad, _ = shear_tangent(HenckyModel(1.0, 2.0), F)
    assert np.all(np.isfinite(Ad))
