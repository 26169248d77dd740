"""The out-of-meridian block of the material tangent at an axisymmetric state.

The constitutive models of :mod:`pigfem.fem.constitutive` fill the tangent ``dP/dF`` on the
five components an axisymmetric state uses (the meridian block and the hoop stretch). A
non-axisymmetric perturbation also moves the four components that mix the hoop direction
with the meridian plane, ``F_r theta``, ``F_z theta``, ``F_theta r``, ``F_theta z``. At a state
whose deformation gradient has the axisymmetric block form, the reflection
``theta -> -theta`` leaves the energy unchanged, so the tangent couples these four only among
themselves: this module gives that 4 x 4 block, from the same energies and parameters.
"""

from __future__ import annotations

import numpy as np

from pigfem.core.errors import InputError

__all__ = ["SHEAR", "shear_tangent"]

#: the four (row, column) components of F that mix the hoop direction (index 2) with the
#: meridian plane (0 = r, 1 = z), in the order of the 4-vectors used here
SHEAR = ((0, 2), (1, 2), (2, 0), (2, 1))
_SI = np.array([a for a, _ in SHEAR])
_SJ = np.array([b for _, b in SHEAR])


def _from_material(F, S, G2):
    """Shear block of ``dP/dF`` from ``S`` and the material shear block ``G2``.

    ``G2[I, K] = CC[I, 2, K, 2]`` (``I, K`` in-plane) of ``CC = 2 dS/dC``; with ``P = F S``,
    ``A_iJkL = delta_ik S_JL + F_iI F_kK CC_IJKL`` and the block form of ``F``.
    """
    tail = F.shape[2:]
    F2, f33 = F[:2, :2], F[2, 2]
    A = np.zeros((4, 4, *tail))
    # (i, 2) x (k, 2): F_iI F_kK G_IK + delta_ik S_22
    A[:2, :2] = np.einsum("iI...,kK...,IK...->ik...", F2, F2, G2)
    A[0, 0] += S[2, 2]
    A[1, 1] += S[2, 2]
    # (i, 2) x (2, L): F_iI F_33 G_IL, and its transpose
    A[:2, 2:] = f33 * np.einsum("iI...,IL...->iL...", F2, G2)
    A[2:, :2] = np.swapaxes(A[:2, 2:], 0, 1)
    # (2, J) x (2, L): F_33^2 G_JL + S_JL
    A[2:, 2:] = f33**2 * G2 + S[:2, :2]
    return A


def _hencky(model, F):
    mu = model.mu
    C = np.einsum("kI...,kJ...->IJ...", F, F)
    c2, v2 = np.linalg.eigh(np.moveaxis(C[:2, :2], (0, 1), (-2, -1)))
    c = np.concatenate([np.moveaxis(c2, -1, 0), C[2, 2][None]], axis=0)
    x = np.log(c)
    T = mu * (x - x.mean(axis=0))
    N = np.moveaxis(v2, (-1, -2), (0, 1))  # N[a, I], in-plane principal directions
    S = np.zeros_like(F)
    S[:2, :2] = np.einsum("a...,aI...,aJ...->IJ...", T[:2] / c[:2], N, N)
    S[2, 2] = T[2] / c[2]
    # (S_a - S_3) / (c_a - c_3) in the closed form of the model (exact at c_a = c_3)
    d = x[2] - x[:2]
    with np.errstate(invalid="ignore", divide="ignore"):
        psi = np.where(d == 0.0, 1.0, d / np.where(d == 0.0, 1.0, np.expm1(d)))
    g = (mu * psi - T[:2]) / (c[:2] * c[2])
    G2 = np.einsum("a...,aI...,aK...->IK...", g, N, N)
    return _from_material(F, S, G2)


def _svk(model, F):
    tail = F.shape[2:]
    eye = np.eye(3).reshape((3, 3) + (1,) * len(tail))
    E = 0.5 * (np.einsum("kI...,kJ...->IJ...", F, F) - eye)
    S = 2.0 * model.mu * (E - np.trace(E) / 3.0 * eye)
    # CC_I2K2 of 2 mu (I_sym - I x I / 3) for in-plane I, K
    G2 = model.mu * np.broadcast_to(np.eye(2).reshape((2, 2) + (1,) * len(tail)), (2, 2, *tail))
    return _from_material(F, S, G2)


def _mooney(model, F):
    from pigfem.fem.constitutive import det_hessian, inv3, invariant_hessians

    a, b = model.C10, model.C01
    C = np.einsum("kI...,kJ...->IJ...", F, F)
    B = np.einsum("iK...,jK...->ij...", F, F)
    I1 = np.trace(C)
    I2 = 0.5 * (I1**2 - np.einsum("ij...,ji...->...", C, C))
    Finv, J = inv3(F)
    j23, j43 = J ** (-2.0 / 3.0), J ** (-4.0 / 3.0)
    W1, W2 = a * j23, b * j43
    WJ = -2.0 / 3.0 * a * j23 * I1 / J - 4.0 / 3.0 * b * j43 * I2 / J
    # second derivatives of I1, I2, J on the shear components; the first derivatives
    # dI/dF vanish there at the block-form state, so their outer products drop out
    dik, djl, dd2 = invariant_hessians(F, C, B, I1, _SI, _SJ)
    ddJ = det_hessian(Finv, J, _SI, _SJ)
    return W1 * 2.0 * dik * djl + W2 * dd2 + WJ * ddJ


def _volumetric_shear(model, F):
    """Shear block of ``d2g/dF2`` of the model's volumetric measure ``g``."""
    from pigfem.fem.constitutive import HenckyModel, MooneyRivlinModel, det_hessian, inv3

    i, j = _SI, _SJ
    ci, cj, ri, rj = i[:, None], j[:, None], i[None, :], j[None, :]
    if isinstance(model, MooneyRivlinModel):
        # g = J - 1
        Finv, J = inv3(F)
        return det_hessian(Finv, J, i, j)
    if isinstance(model, HenckyModel):
        # g = ln J: d2g/dF2 = -F^-1_Jk F^-1_Li
        Finv, _ = inv3(F)
        return -Finv[cj, ri] * Finv[rj, ci]
    # St.Venant-Kirchhoff g = (F:F - 3)/2 has d2g/dF2 = identity; the linear g is linear
    _, _, dG = model.volumetric(F, tangent=True)
    return dG[ci, cj, ri, rj]


def shear_tangent(model, F):
    """Deviatoric tangent and volumetric Hessian on the four out-of-meridian components.

    Parameters
    ----------
    model : pigfem.fem.constitutive.Model
        ``HenckyModel``, ``MooneyRivlinModel``, ``StVenantKirchhoffModel`` or ``LinearModel``
        [Pa].
    F : numpy.ndarray
        Deformation gradient ``(3, 3, ...)`` [-] of block form (``F_{r theta} = F_{z theta}
        = F_{theta r} = F_{theta z} = 0``), as at every axisymmetric state.

    Returns
    -------
    Ad : numpy.ndarray
        ``dP_d/dF`` [Pa] on the components :data:`SHEAR`, shape ``(4, 4, ...)``.
    dG : numpy.ndarray
        ``d2g/dF2`` [-] of the volumetric measure on the same components.

    Notes
    -----
    For an isotropic energy with ``S = sum_a S_a N_a x N_a`` the material tangent
    :math:`\\mathbb{C} = 2 \\partial S / \\partial C` has, between an in-plane principal
    direction ``a`` and the hoop direction 3, the entry (Holzapfel 2000, Eq. 6.196)

    .. math:: \\mathbb{C}_{a3a3} = \\frac{S_a - S_3}{c_a - c_3}, \\qquad
              A_{iJkL} = \\delta_{ik} S_{JL} + F_{iI} F_{kK} \\mathbb{C}_{IJKL}

    (Hencky: in the model's own closed form, exact at ``c_a = c_3``). Mooney-Rivlin uses the
    chain rule through :math:`(I_1, I_2, J)` on these components, as the model does on the
    others.

    Examples
    --------
    >>> import numpy as np
    >>> from pigfem.fem.constitutive import HenckyModel
    >>> Ad, dG = shear_tangent(HenckyModel(1.0, 3.0), np.eye(3))
    >>> np.round(Ad[:, :, ...], 12).tolist()  # mu (I_sym) on (r t, z t, t r, t z)
    [[1.0, 0.0, 1.0, 0.0], [0.0, 1.0, 0.0, 1.0], [1.0, 0.0, 1.0, 0.0], [0.0, 1.0, 0.0, 1.0]]
    """
    from pigfem.fem.constitutive import (
        HenckyModel,
        LinearModel,
        MooneyRivlinModel,
        StVenantKirchhoffModel,
    )

    F = np.asarray(F, dtype=float)
    if isinstance(model, HenckyModel):
        Ad = _hencky(model, F)
    elif isinstance(model, MooneyRivlinModel):
        Ad = _mooney(model, F)
    elif isinstance(model, StVenantKirchhoffModel):
        Ad = _svk(model, F)
    elif isinstance(model, LinearModel):
        _, _, A = model.deviatoric(F, tangent=True)
        Ad = A[_SI[:, None], _SJ[:, None], _SI[None, :], _SJ[None, :]]
    else:
        raise InputError(f"no out-of-meridian tangent for the model {type(model).__name__}")
    return np.asarray(Ad), np.asarray(_volumetric_shear(model, F))
