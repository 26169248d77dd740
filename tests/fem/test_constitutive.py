"""Unit tests of pigfem.fem.constitutive: stresses, tangents, limits, bad input."""

import math

import numpy as np
import pytest

from pigfem.core import materials as mat
from pigfem.core.errors import ConvergenceError, InputError
from pigfem.fem.constitutive import (
    HenckyModel,
    LinearModel,
    MooneyRivlinModel,
    StVenantKirchhoffModel,
    model_for,
    restrict_tangent,
)
from pigfem.fem.forms import ACTIVE

#: central differences with step 1e-6 on O(1) data: truncation 1e-12, round-off 1e-10
FD_TOL = 1e-7
#: round-off of closed-form stress comparisons
ROUND_OFF = 1e-12

MODELS = [
    LinearModel(1.0, 3.0),
    StVenantKirchhoffModel(1.0, 3.0),
    HenckyModel(1.0, 3.0),
    MooneyRivlinModel(0.5, 0.0, 3.0),  # neo-Hooke
    MooneyRivlinModel(0.4, 0.1, 3.0),
]
IDS = ["linear", "svk", "hencky", "neohooke", "mooney"]


def random_F(plane, seed=0, amp=0.15, n=5):
    rng = np.random.default_rng(seed)
    F = np.zeros((3, 3, n))
    F[:2, :2] = np.eye(2)[:, :, None] + amp * rng.standard_normal((2, 2, n))
    F[2, 2] = 1.0 if plane else 1.0 + amp * rng.standard_normal(n)
    return F


def fd_check(model, F, h=1e-6):
    P, A = model.stress_tangent(F)
    err_p = err_a = 0.0
    for k, l in ACTIVE:
        dF = np.zeros_like(F)
        dF[k, l] = h
        p_fd = (model.energy(F + dF) - model.energy(F - dF)) / (2 * h)
        a_fd = (model.stress(F + dF) - model.stress(F - dF)) / (2 * h)
        err_p = max(err_p, np.abs(P[k, l] - p_fd).max())
        for i, j in ACTIVE:
            err_a = max(err_a, np.abs(A[i, j, k, l] - a_fd[i, j]).max())
    return err_p / np.abs(P).max(), err_a / np.abs(A).max()


@pytest.mark.parametrize("model", MODELS, ids=IDS)
@pytest.mark.parametrize("plane", [False, True], ids=["axisymmetric", "plane_strain"])
def test_stress_and_tangent_match_finite_differences(model, plane):
    ep, ea = fd_check(model, random_F(plane))
    assert ep < FD_TOL and ea < FD_TOL


@pytest.mark.parametrize("model", MODELS, ids=IDS)
@pytest.mark.parametrize("plane", [False, True], ids=["axisymmetric", "plane_strain"])
def test_active_tangents_are_the_active_block_of_the_full_ones(model, plane):
    # the assembly uses the active entry points; everything else the full tangent
    F = random_F(plane, seed=3)
    W, P, A = model.deviatoric(F)
    W5, P5, A5 = model.deviatoric_active(F)
    g, G, dG = model.volumetric(F)
    g5, G5, dG5 = model.volumetric_active(F)
    scale = np.abs(A).max()
    assert np.allclose(W5, W, rtol=0.0, atol=ROUND_OFF * np.abs(W).max())
    assert np.allclose(P5, P, rtol=0.0, atol=ROUND_OFF * np.abs(P).max())
    assert np.allclose(A5, restrict_tangent(A), rtol=0.0, atol=ROUND_OFF * scale)
    assert np.allclose(g5, g, rtol=0.0, atol=ROUND_OFF) and np.allclose(G5, G, atol=ROUND_OFF)
    assert np.allclose(dG5, restrict_tangent(dG), rtol=0.0, atol=ROUND_OFF)
    # a residual evaluation builds no tangent
    assert model.deviatoric_active(F, tangent=False)[2] is None


@pytest.mark.parametrize("model", MODELS, ids=IDS)
def test_reference_state_is_stress_free_and_isotropic(model):
    F = np.broadcast_to(np.eye(3)[:, :, None], (3, 3, 2)).copy()
    P, A = model.stress_tangent(F)
    assert np.abs(P).max() < ROUND_OFF
    mu, K = 1.0, 3.0
    lam = K - 2 * mu / 3
    assert A[0, 0, 0, 0, 0] == pytest.approx(lam + 2 * mu)
    assert A[0, 0, 1, 1, 0] == pytest.approx(lam)
    assert A[0, 1, 0, 1, 0] == pytest.approx(mu)
    assert A[0, 0, 2, 2, 0] == pytest.approx(lam)


@pytest.mark.parametrize("model", MODELS[1:], ids=IDS[1:])
def test_small_strain_limit_is_hooke(model):
    H = 1e-7 * random_F(False, seed=4, amp=1.0)
    H[:2, :2] -= 1e-7 * np.eye(2)[:, :, None]
    H[2, 2] -= 1e-7
    F = np.eye(3)[:, :, None] + H
    P = model.stress(F)
    P_lin = LinearModel(1.0, 3.0).stress(F)
    assert np.abs(P - P_lin).max() < 1e-5 * np.abs(P_lin).max()


def test_hencky_closed_form_and_degenerate_stretches():
    mu, K = 0.7, 2.2
    m = HenckyModel(mu, K)
    stretches = np.array([1.3, 0.8, 1.1])
    F = np.diag(stretches)[:, :, None]
    e = np.log(stretches)
    lam = K - 2 * mu / 3
    tau = lam * e.sum() + 2 * mu * e  # Kirchhoff stress, principal
    assert np.allclose(np.diag(m.stress(F)[:, :, 0]), tau / stretches, rtol=ROUND_OFF, atol=0)
    # equal stretches (all eigenvalues degenerate) and nearly equal ones
    for s in ([1.2, 1.2, 1.2], [1.2, 1.2 + 1e-9, 1.2 - 3e-12]):
        Fd = np.diag(s)[:, :, None]
        Fd[0, 1] = 1e-10
        _ep, ea = fd_check(m, Fd)
        assert ea < FD_TOL


def test_mooney_rivlin_incompressible_uniaxial_matches_materials():
    m = MooneyRivlinModel(0.3, 0.08, math.inf)
    lam = np.array([0.7, 1.5, 3.0])
    F = np.zeros((3, 3, 3))
    F[0, 0] = lam
    F[1, 1] = F[2, 2] = lam**-0.5
    _, P, _ = m.deviatoric(F)
    _, G, _ = m.volumetric(F)
    p = -P[1, 1] / G[1, 1]  # lateral faces traction-free
    P11 = P[0, 0] + p * G[0, 0]
    ref = mat.mooney_rivlin_uniaxial(lam, 0.3, 0.08)
    assert np.allclose(P11, ref, rtol=1e-12, atol=0)


def test_model_for_maps_every_material():
    assert isinstance(model_for(mat.LinearElastic(1e6, 0.3)), LinearModel)
    assert isinstance(model_for(mat.StVenantKirchhoff(1e6, 0.3)), StVenantKirchhoffModel)
    assert isinstance(model_for(mat.Hencky(1e6, 0.3)), HenckyModel)
    nh = model_for(mat.NeoHooke(2e5, 1e7))
    assert isinstance(nh, MooneyRivlinModel) and nh.shear_modulus == pytest.approx(2e5)
    mr = model_for(mat.MooneyRivlin.from_small_strain(12.25e6, 0.45, 0.25))
    assert mr.shear_modulus == pytest.approx(12.25e6 / 2.9)
    assert mr.bulk == pytest.approx(mat.LinearElastic(12.25e6, 0.45).bulk_modulus)


def test_bad_input_and_inverted_elements():
    with pytest.raises(InputError):
        model_for("rubber")
    with pytest.raises(InputError):
        LinearModel(-1.0, 3.0)
    with pytest.raises(InputError):
        HenckyModel(1.0, math.nan)
    with pytest.raises(InputError, match="mixed"):
        MooneyRivlinModel(0.3, 0.1, math.inf).stress(random_F(True))
    F = random_F(True)
    F[0, 0] *= -1.0  # a reflection: J < 0
    F[0, 1] = F[1, 0] = 0.0
    for m in MODELS[2:]:
        with pytest.raises(ConvergenceError, match="inverted"):
            m.stress(F)


def test_closed_form_2x2_eigen_decomposition_matches_lapack():
    from pigfem.fem.constitutive import _eigh2

    rng = np.random.default_rng(3)
    M = rng.normal(size=(500, 2, 2))
    M = M @ np.swapaxes(M, -1, -2) + 1e-3 * np.eye(2)
    M[:5] = 2.0 * np.eye(2)  # equal eigenvalues: the axes
    M[5:10] = np.diag([1e-3, 1e3])  # far apart
    lo, hi, v_lo, v_hi = _eigh2(M[:, 0, 0], M[:, 0, 1], M[:, 1, 1])
    w = np.linalg.eigvalsh(M)
    scale = np.abs(w).max(axis=1)
    assert np.all(np.abs(lo - w[:, 0]) <= ROUND_OFF * scale)
    assert np.all(np.abs(hi - w[:, 1]) <= ROUND_OFF * scale)
    for val, vec in ((lo, v_lo), (hi, v_hi)):
        res = np.einsum("pij,jp->ip", M, vec) - val * vec
        assert np.all(np.abs(res) <= ROUND_OFF * scale)
        assert np.allclose(np.linalg.norm(vec, axis=0), 1.0, rtol=0, atol=ROUND_OFF)
