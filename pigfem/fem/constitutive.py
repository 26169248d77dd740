"""Hyperelastic energies -> first Piola stress and consistent tangent at quadrature points.

Every model is written as a deviatoric part and a volumetric measure ``g(F)``,

.. math:: \\psi(F) = \\psi_d(F) + \\tfrac{K}{2} g(F)^2 ,

so that the displacement formulation uses ``psi`` directly and the mixed u/p formulation of
:mod:`pigfem.fem.forms` replaces ``K g`` by an independent pressure ``p``
(``psi_d + p g - p^2 / 2K``). All arrays carry the tensor indices first and any trailing
shape (elements, quadrature points) after them: ``F`` is ``(3, 3, ...)``, the tangent
``dP/dF`` is ``(3, 3, 3, 3, ...)`` with ``A[i, J, k, L] = dP[i, J] / dF[k, L]``. The third
direction is the hoop direction in axisymmetry and the out-of-plane direction in plane strain.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pigfem.core.errors import InputError

__all__ = [
    "HenckyModel",
    "LinearModel",
    "Model",
    "MooneyRivlinModel",
    "StVenantKirchhoffModel",
    "det_hessian",
    "invariant_hessians",
    "model_for",
    "restrict_tangent",
]

_EYE = np.eye(3)
#: fourth-order identity d F / d F, ``delta_ik delta_JL``
_II = np.einsum("ik,jl->ijkl", _EYE, _EYE)
#: symmetric fourth-order identity on symmetric second-order tensors
_ISYM = 0.5 * (_II + np.einsum("il,jk->ijkl", _EYE, _EYE))
#: active components (row, column) of F in axisymmetry and plane strain
_ACT_I = np.array([0, 0, 1, 1, 2])
_ACT_J = np.array([0, 1, 0, 1, 2])
#: volumetric projector ``I x I``
_IXI = np.einsum("ij,kl->ijkl", _EYE, _EYE)


def _bcast(t, shape):
    """Constant tensor ``t`` with trailing axes of ``shape`` for broadcasting."""
    return t.reshape(t.shape + (1,) * len(shape))


def _outer(a, b):
    """Dyadic product ``a_ij b_kl`` of two ``(3, 3, ...)`` arrays."""
    return a[:, :, None, None] * b[None, None]


def det3(F):
    """Determinant of ``(3, 3, ...)`` arrays."""
    return (
        F[0, 0] * (F[1, 1] * F[2, 2] - F[1, 2] * F[2, 1])
        - F[0, 1] * (F[1, 0] * F[2, 2] - F[1, 2] * F[2, 0])
        + F[0, 2] * (F[1, 0] * F[2, 1] - F[1, 1] * F[2, 0])
    )


def inv3(F):
    """Inverse of ``(3, 3, ...)`` arrays by cofactors, and the determinant."""
    J = det3(F)
    c = np.empty_like(F)
    for i in range(3):
        for j in range(3):
            i1, i2 = (i + 1) % 3, (i + 2) % 3
            j1, j2 = (j + 1) % 3, (j + 2) % 3
            c[j, i] = F[i1, j1] * F[i2, j2] - F[i1, j2] * F[i2, j1]
    return c / J, J


def det_hessian(Finv, J, i, j):
    """``d2J/dF2`` on the components ``(i[a], j[a])`` of ``F``: ``(m, m, ...)`` [-].

    .. math:: \frac{\\partial^2 J}{\\partial F_{iJ} \\partial F_{kL}}
              = J (F^{-1}_{Ji} F^{-1}_{Lk} - F^{-1}_{Jk} F^{-1}_{Li})

    (Holzapfel, Nonlinear Solid Mechanics, 2000, Sec. 2.5), with ``a = (i, J)``, ``b = (k, L)``.
    """
    ci, cj, ri, rj = i[:, None], j[:, None], i[None, :], j[None, :]
    v = Finv[j, i]
    return J * (v[:, None] * v[None, :] - Finv[cj, ri] * Finv[rj, ci])


def invariant_hessians(F, C, B, I1, i, j, second: bool = True):
    """The Kronecker factors and ``d2 I2/dF2`` on the components ``(i[a], j[a])`` of ``F``.

    Returns ``(dik, djl, d2I2)``, each ``(m, m, ...)`` (``d2I2`` is ``None`` without
    ``second``, for energies without ``I2``): ``d2 I1/dF2 = 2 dik djl`` and

    .. math:: \frac{\\partial^2 I_2}{\\partial F_{iJ} \\partial F_{kL}}
              = 2 (2 F_{iJ} F_{kL} + I_1 \\delta_{ik} \\delta_{JL} - \\delta_{ik} C_{LJ}
              - F_{iL} F_{kJ} - B_{ik} \\delta_{JL})

    (Holzapfel 2000, Sec. 6.4), with ``C = F^T F`` and ``B = F F^T``.
    """
    ci, cj, ri, rj = i[:, None], j[:, None], i[None, :], j[None, :]
    m = i.size
    tail1 = (1,) * (F.ndim - 2)
    Fm = F[i, j]
    dik = (ci == ri).astype(float).reshape((m, m, *tail1))
    djl = (cj == rj).astype(float).reshape((m, m, *tail1))
    if not second:
        return dik, djl, None
    d2I2 = 2.0 * (
        2.0 * Fm[:, None] * Fm[None, :]
        + I1 * dik * djl
        - dik * C[rj, cj]
        - F[ci, rj] * F[ri, cj]
        - B[ci, ri] * djl
    )
    return dik, djl, d2I2


def restrict_tangent(A):
    """Active 5 x 5 block ``(5, 5, ...)`` of a tangent ``(3, 3, 3, 3, ...)``, components
    ``(0,0), (0,1), (1,0), (1,1), (2,2)``."""
    return A[_ACT_I[:, None], _ACT_J[:, None], _ACT_I[None, :], _ACT_J[None, :]]


def _full_tangent(A5):
    """The ``(3, 3, 3, 3, ...)`` tangent with its active block ``A5`` filled (zero elsewhere)."""
    if A5 is None:
        return None
    i, j = _ACT_I, _ACT_J
    A = np.zeros((3, 3, 3, 3, *A5.shape[2:]))
    A[i[:, None], j[:, None], i[None, :], j[None, :]] = A5
    return A


def _tail_first(t):
    """Move the two leading (tensor) axes of ``t`` to the end."""
    return np.moveaxis(t, (0, 1), (-2, -1))


def _push_material_tangent(F, S, CC5):
    """Active entries of ``dP/dF`` from ``S`` and the material tangent ``CC = 2 dS/dC``.

    Parameters
    ----------
    F, S : numpy.ndarray
        Deformation gradient and second Piola stress [Pa], ``(3, 3, ...)``.
    CC5 : numpy.ndarray
        Material tangent on the active components, tail first: ``(..., 5, 5)`` [Pa].

    Returns
    -------
    numpy.ndarray
        ``(3, 3, 3, 3, ...)`` with the active (in-plane and hoop) entries filled.

    Notes
    -----
    With :math:`P = F S(C)`, :math:`A_{iJkL} = \\delta_{ik} S_{JL} + F_{iI} F_{kK} C_{IJKL}`
    (Holzapfel, Nonlinear Solid Mechanics, 2000, Sec. 6.6). For the block-structured
    ``F`` of axisymmetry and plane strain the sum runs over active ``(I, J)`` only, so
    :math:`A_5 = \\delta S + \\Phi C_5 \\Phi^T` with
    :math:`\\Phi_{ac} = F_{i_a I_c} \\delta_{J_a J_c}` (5 x 5 per quadrature point).
    """
    i, j = _ACT_I, _ACT_J
    Ft, St = _tail_first(F), _tail_first(S)
    phi = Ft[..., i[:, None], i[None, :]] * (j[:, None] == j[None, :])
    A5 = phi @ CC5 @ np.swapaxes(phi, -1, -2)
    A5 += (i[:, None] == i[None, :]) * St[..., j[:, None], j[None, :]]
    return _full_tangent(np.moveaxis(A5, (-2, -1), (0, 1)))


@dataclass(frozen=True)
class Model:
    """Base of the constitutive models (parameters in Pa).

    Subclasses implement :meth:`deviatoric` and :meth:`volumetric`; ``bulk`` may be ``inf``
    (then only the mixed u/p formulation can use the model).
    """

    def __post_init__(self):
        for name in self.__dataclass_fields__:
            v = getattr(self, name)
            # C01 may be negative as long as the shear modulus 2 (C10 + C01) stays positive
            positive = name == "C01" or (isinstance(v, (int, float)) and v > 0)
            finite = name == "bulk" or (isinstance(v, (int, float)) and math.isfinite(v))
            if not (positive and finite):
                raise InputError(f"{type(self).__name__}.{name} must be > 0 and finite, got {v!r}")
        if not self.shear_modulus > 0:
            raise InputError(f"{type(self).__name__}: shear modulus must be > 0")

    #: linearized kinematics: ``F`` enters only through the displacement gradient ``F - I``
    small_strain = False

    @property
    def shear_modulus(self) -> float:
        """Small-strain shear modulus [Pa]."""
        raise NotImplementedError

    @property
    def bulk_modulus(self) -> float:
        """Small-strain bulk modulus [Pa] (``inf`` when incompressible)."""
        return self.bulk

    def deviatoric(self, F, tangent: bool = True):
        """Deviatoric energy density [J/m^3], its stress ``dW/dF`` [Pa] and tangent [Pa]
        (``None`` with ``tangent=False``: a residual needs no tangent)."""
        raise NotImplementedError

    def volumetric(self, F, tangent: bool = True):
        """Volumetric measure ``g`` [-], ``dg/dF`` and ``d2g/dF2`` (``None`` without tangent)."""
        raise NotImplementedError

    def deviatoric_active(self, F, tangent: bool = True):
        """:meth:`deviatoric` with the tangent on the active components only, ``(5, 5, ...)``
        in the order ``(0,0), (0,1), (1,0), (1,1), (2,2)`` of ``(i, J)`` (the components
        the 2D assembly uses)."""
        W, P, A = self.deviatoric(F, tangent)
        return W, P, (None if A is None else restrict_tangent(A))

    def volumetric_active(self, F, tangent: bool = True):
        """:meth:`volumetric` with ``d2g/dF2`` on the active components only, ``(5, 5, ...)``."""
        g, G, dG = self.volumetric(F, tangent)
        return g, G, (None if dG is None else restrict_tangent(dG))

    def energy(self, F):
        """Total strain energy density [J/m^3] (displacement formulation)."""
        self._require_compressible()
        W, _, _ = self.deviatoric(F, tangent=False)
        g, _, _ = self.volumetric(F, tangent=False)
        return W + 0.5 * self.bulk * g**2

    def stress(self, F):
        """First Piola-Kirchhoff stress [Pa], shape ``(3, 3, ...)``."""
        self._require_compressible()
        _, P, _ = self.deviatoric(F, tangent=False)
        g, G, _ = self.volumetric(F, tangent=False)
        return P + self.bulk * g * G

    def stress_tangent(self, F):
        """First Piola stress [Pa] and its consistent tangent ``dP/dF`` [Pa]."""
        return self.energy_stress_tangent(F)[1:]

    def energy_stress_tangent(self, F):
        """Energy density [J/m^3], first Piola stress [Pa] and tangent [Pa] in one pass."""
        self._require_compressible()
        W, P, A = self.deviatoric(F)
        g, G, dG = self.volumetric(F)
        K = self.bulk
        P = P + K * g * G
        A = A + K * (_outer(G, G) + g * dG)
        return W + 0.5 * K * g**2, P, A

    def _require_compressible(self):
        if not math.isfinite(self.bulk):
            raise InputError(
                f"{type(self).__name__} with bulk = inf is incompressible: use the mixed u/p "
                "formulation"
            )


@dataclass(frozen=True)
class LinearModel(Model):
    """Small-strain Hooke material.

    Parameters
    ----------
    mu : float
        Shear modulus [Pa].
    bulk : float
        Bulk modulus [Pa].

    Notes
    -----
    .. math:: \\psi = \\mu \\, \\operatorname{dev}\\varepsilon : \\operatorname{dev}\\varepsilon
              + \\tfrac{K}{2} (\\operatorname{tr} \\varepsilon)^2,
              \\quad \\varepsilon = \\operatorname{sym}(F - I)
    """

    mu: float
    bulk: float
    small_strain = True

    @property
    def shear_modulus(self) -> float:
        return self.mu

    def deviatoric(self, F, tangent: bool = True):
        tail = F.shape[2:]
        H = F - _bcast(_EYE, tail)
        eps = 0.5 * (H + np.swapaxes(H, 0, 1))
        dev = eps - np.trace(eps) / 3.0 * _bcast(_EYE, tail)
        W = self.mu * np.einsum("ij...,ij...->...", dev, dev)
        P = 2.0 * self.mu * dev
        if not tangent:
            return W, P, None
        A = np.broadcast_to(_bcast(2.0 * self.mu * (_ISYM - _IXI / 3.0), tail), (3,) * 4 + tail)
        return W, P, A

    def volumetric(self, F, tangent: bool = True):
        tail = F.shape[2:]
        g = np.trace(F) - 3.0
        G = np.broadcast_to(_bcast(_EYE, tail), F.shape)
        return g, G, np.zeros((3,) * 4 + tail) if tangent else None


@dataclass(frozen=True)
class StVenantKirchhoffModel(Model):
    """St.Venant-Kirchhoff: Hooke's law between Green-Lagrange strain and 2nd Piola stress.

    Parameters
    ----------
    mu, bulk : float
        Shear and bulk modulus [Pa].

    Notes
    -----
    .. math:: \\psi = \\mu \\, \\operatorname{dev}E : \\operatorname{dev}E
              + \\tfrac{K}{2} (\\operatorname{tr} E)^2
              = \\tfrac{\\lambda}{2} (\\operatorname{tr} E)^2 + \\mu E : E,
              \\quad E = \\tfrac12 (F^T F - I)
    """

    mu: float
    bulk: float

    @property
    def shear_modulus(self) -> float:
        return self.mu

    def deviatoric(self, F, tangent: bool = True):
        tail = F.shape[2:]
        E = 0.5 * (np.einsum("kI...,kJ...->IJ...", F, F) - _bcast(_EYE, tail))
        dev = E - np.trace(E) / 3.0 * _bcast(_EYE, tail)
        W = self.mu * np.einsum("ij...,ij...->...", dev, dev)
        S = 2.0 * self.mu * dev
        P = np.einsum("iI...,IJ...->iJ...", F, S)
        if not tangent:
            return W, P, None
        CC = 2.0 * self.mu * (_ISYM - _IXI / 3.0)
        CC5 = CC[_ACT_I[:, None], _ACT_J[:, None], _ACT_I[None, :], _ACT_J[None, :]]
        return W, P, _push_material_tangent(F, S, CC5)

    def volumetric(self, F, tangent: bool = True):
        tail = F.shape[2:]
        g = 0.5 * (np.einsum("ij...,ij...->...", F, F) - 3.0)
        return g, F, np.broadcast_to(_bcast(_II, tail), (3,) * 4 + tail) if tangent else None


def _eigh2(a, b, d):
    """Eigenvalues (ascending) and unit eigenvectors of the symmetric 2 x 2 ``[[a, b], [b, d]]``.

    Closed form, for arrays of matrices (a batched LAPACK call costs more than the Hencky
    stress it serves): with :math:`m = (a + d)/2`, :math:`\\rho = \\sqrt{((a - d)/2)^2 + b^2}`
    and :math:`\\theta = \\tfrac12 \\operatorname{atan2}(2b, a - d)`, the eigenvalues are
    :math:`m \\mp \\rho` with eigenvectors :math:`(-\\sin\\theta, \\cos\\theta)` and
    :math:`(\\cos\\theta, \\sin\\theta)`; equal eigenvalues (:math:`\\rho = 0`) give the axes.
    The eigenvalues carry the same absolute error, a few round-offs of :math:`\\|C\\|`, as
    LAPACK's symmetric solver.
    """
    m = 0.5 * (a + d)
    h = 0.5 * (a - d)
    rho = np.hypot(h, b)
    theta = 0.5 * np.arctan2(b, h)
    cs, sn = np.cos(theta), np.sin(theta)
    return m - rho, m + rho, np.stack([-sn, cs]), np.stack([cs, sn])


def _log_volumetric(F, tangent: bool = True, active: bool = False):
    """``g = ln J`` with ``dg/dF = F^-T`` and ``d2g/dF2 = -F^-1_Jk F^-1_Li`` (on the active
    components only, ``(5, 5, ...)``, with ``active``)."""
    Finv, J = inv3(F)
    if np.any(J <= 0.0):
        raise _inverted()
    G = np.swapaxes(Finv, 0, 1)
    if not tangent:
        return np.log(J), G, None
    if active:
        i, j = _ACT_I, _ACT_J
        return np.log(J), G, -Finv[j[:, None], i[None, :]] * Finv[j[None, :], i[:, None]]
    dG = -np.einsum("Jk...,Li...->iJkL...", Finv, Finv)
    return np.log(J), G, dG


def _inverted():
    from pigfem.core.errors import ConvergenceError

    return ConvergenceError("an element inverted (J <= 0 at a quadrature point)")


@dataclass(frozen=True)
class HenckyModel(Model):
    """Hooke's law in logarithmic strain (Hencky material).

    Parameters
    ----------
    mu, bulk : float
        Shear and bulk modulus [Pa].

    Notes
    -----
    With principal stretches :math:`\\lambda_a` of :math:`C = \\sum_a c_a N_a \\otimes N_a`,
    :math:`c_a = \\lambda_a^2`, and :math:`e_a = \\ln \\lambda_a`:

    .. math:: \\psi = \\mu \\sum_a (e_a - \\bar e)^2 + \\tfrac{K}{2} (\\ln J)^2 ,
              \\quad S_a = \\frac{2 \\mu (e_a - \\bar e)}{c_a}

    The material tangent is the spectral form of Holzapfel (2000) Eq. 6.196; its
    off-diagonal divided difference :math:`(S_b - S_a)/(c_b - c_a)` is evaluated in closed
    form, :math:`(\\mu \\, d / \\operatorname{expm1}(d) - T_a) / (c_a c_b)` with
    :math:`d = \\ln(c_b / c_a)`, which is exact to round-off also for equal stretches.
    In axisymmetry and plane strain the hoop direction :math:`N_3` is principal, so only the
    in-plane pair contributes a divided difference, and the pushed-forward tangent on the
    active components is a sum of outer products of :math:`(F N_a) \\otimes N_b`:

    .. math:: A = \\sum_{a,b} D_{ab} \\, u_a \\otimes u_b + Q_{12} \\, t \\otimes t
              + \\delta_{ik} S_{JL}, \\quad u_a = (F N_a) \\otimes N_a, \\quad
              t = (F N_1) \\otimes N_2 + (F N_2) \\otimes N_1

    with :math:`D_{ab} = 2 \\partial S_a / \\partial c_b` and :math:`Q_{12}` the divided
    difference.
    """

    mu: float
    bulk: float

    @property
    def shear_modulus(self) -> float:
        return self.mu

    def deviatoric(self, F, tangent: bool = True):
        W, P, A5 = self.deviatoric_active(F, tangent)
        return W, P, _full_tangent(A5)

    def deviatoric_active(self, F, tangent: bool = True):
        tail = F.shape[2:]
        f = F[:2, :2]
        # the (r, z) block and the hoop direction decouple in C
        C00 = f[0, 0] ** 2 + f[1, 0] ** 2
        C01 = f[0, 0] * f[0, 1] + f[1, 0] * f[1, 1]
        C11 = f[0, 1] ** 2 + f[1, 1] ** 2
        c0, c1, n0, n1 = _eigh2(C00, C01, C11)
        F33 = F[2, 2]
        c = np.stack([c0, c1, F33**2])
        if np.any(c <= 0.0):
            raise _inverted()
        x = np.log(c)
        T = self.mu * (x - x.mean(axis=0))  # principal Kirchhoff-like stress, dev part
        W = 0.25 * np.einsum("a...,a...->...", T, T) / self.mu
        S_a = T / c
        # S = sum_a S_a N_a x N_a: the in-plane block and the hoop entry
        S2 = S_a[0] * n0[:, None] * n0[None, :] + S_a[1] * n1[:, None] * n1[None, :]
        P = np.zeros((3, 3, *tail))
        P[:2, :2] = np.einsum("iI...,IJ...->iJ...", f, S2)
        P[2, 2] = F33 * S_a[2]
        if not tangent:
            return W, P, None
        # 2 dS_a / dc_b (the principal part of the material tangent)
        cc = c[:, None] * c[None, :]
        D = 2.0 * self.mu * _bcast(_EYE - 1.0 / 3.0, tail) / cc
        D[[0, 1, 2], [0, 1, 2]] -= 2.0 * S_a / c
        # the in-plane divided difference (S_1 - S_0)/(c_1 - c_0), exact at c_0 = c_1; the
        # pairs with the hoop direction have no active components
        d = x[1] - x[0]
        with np.errstate(invalid="ignore", divide="ignore"):
            psi = np.where(d == 0.0, 1.0, d / np.where(d == 0.0, 1.0, np.expm1(d)))
        Q = (self.mu * psi - T[0]) / cc[0, 1]
        # pushed forward: N_a x N_b -> (F N_a) x N_b on the in-plane components (i, J)
        w0 = np.einsum("iI...,I...->i...", f, n0)
        w1 = np.einsum("iI...,I...->i...", f, n1)
        u0 = (w0[:, None] * n0[None, :]).reshape(4, *tail)
        u1 = (w1[:, None] * n1[None, :]).reshape(4, *tail)
        t = (w0[:, None] * n1[None, :] + w1[:, None] * n0[None, :]).reshape(4, *tail)
        X0 = D[0, 0] * u0 + D[0, 1] * u1
        X1 = D[1, 0] * u0 + D[1, 1] * u1
        A5 = np.empty((5, 5, *tail))
        A5[:4, :4] = u0[:, None] * X0[None, :] + u1[:, None] * X1[None, :]
        A5[:4, :4] += Q * (t[:, None] * t[None, :])
        # the geometric part delta_ik S_JL
        A5[:2, :2] += S2
        A5[2:4, 2:4] += S2
        A5[:4, 4] = F33 * (D[2, 0] * u0 + D[2, 1] * u1)
        A5[4, :4] = A5[:4, 4]
        A5[4, 4] = D[2, 2] * F33**2 + S_a[2]
        return W, P, A5

    def volumetric(self, F, tangent: bool = True):
        return _log_volumetric(F, tangent)

    def volumetric_active(self, F, tangent: bool = True):
        return _log_volumetric(F, tangent, active=True)


@dataclass(frozen=True)
class MooneyRivlinModel(Model):
    """Mooney-Rivlin (neo-Hooke for ``C01 = 0``) with the volumetric term ``K/2 (J-1)^2``.

    Parameters
    ----------
    C10, C01 : float
        Mooney-Rivlin constants [Pa] (``C01 >= 0``).
    bulk : float
        Bulk modulus [Pa], ``inf`` for the incompressible material (mixed only).

    Notes
    -----
    .. math:: \\psi = C_{10} (J^{-2/3} I_1 - 3) + C_{01} (J^{-4/3} I_2 - 3)
              + \\tfrac{K}{2} (J - 1)^2

    Only the tangent entries of the active components (in-plane and hoop, the ones the 2D
    kinematics of :mod:`pigfem.fem.forms` use) are filled. Stress and tangent by the chain
    rule through :math:`(I_1, I_2, J)` of
    :math:`C = F^T F` (Holzapfel 2000, Sec. 6.4), with
    :math:`\\partial I_1/\\partial F = 2F`, :math:`\\partial I_2/\\partial F = 2(I_1 F - F C)`,
    :math:`\\partial J/\\partial F = J F^{-T}`.
    """

    C10: float
    C01: float
    bulk: float

    @property
    def shear_modulus(self) -> float:
        return 2.0 * (self.C10 + self.C01)

    def deviatoric_active(self, F, tangent: bool = True):
        a, b = self.C10, self.C01
        # neo-Hooke (C01 = 0) has no I2 term: its invariant, stress and Hessian are skipped
        with_i2 = b != 0.0
        C = np.einsum("kI...,kJ...->IJ...", F, F)
        I1 = np.trace(C)
        Finv, J = inv3(F)
        if np.any(J <= 0.0):
            raise _inverted()
        j23 = J ** (-2.0 / 3.0)
        W = a * (j23 * I1 - 3.0)
        W1 = a * j23
        WJ = -2.0 / 3.0 * a * j23 * I1 / J
        W1J = -2.0 / 3.0 * a * j23 / J
        WJJ = 10.0 / 9.0 * a * j23 * I1 / J**2
        d1 = 2.0 * F
        dJ = J * np.swapaxes(Finv, 0, 1)
        P = W1 * d1 + WJ * dJ
        if with_i2:
            B = np.einsum("iK...,jK...->ij...", F, F)
            I2 = 0.5 * (I1**2 - np.einsum("ij...,ji...->...", C, C))
            j43 = J ** (-4.0 / 3.0)
            W = W + b * (j43 * I2 - 3.0)
            W2 = b * j43
            WJ2 = -4.0 / 3.0 * b * j43 * I2 / J
            W2J = -4.0 / 3.0 * b * j43 / J
            WJJ = WJJ + 28.0 / 9.0 * b * j43 * I2 / J**2
            d2 = 2.0 * (I1 * F - np.einsum("iK...,KJ...->iJ...", F, C))
            P = P + W2 * d2 + WJ2 * dJ
            WJ = WJ + WJ2
        if not tangent:
            return W, P, None
        # the tangent on the active (in-plane + hoop) components only: 25 of 81 entries
        i, j = _ACT_I, _ACT_J
        d15, dJ5 = d1[i, j], dJ[i, j]
        dik, djl, dd2 = invariant_hessians(F, C, B if with_i2 else None, I1, i, j, with_i2)
        A5 = W1 * 2.0 * dik * djl
        A5 = A5 + WJ * det_hessian(Finv, J, i, j)
        A5 += W1J * (d15[:, None] * dJ5[None, :] + dJ5[:, None] * d15[None, :])
        A5 += WJJ * dJ5[:, None] * dJ5[None, :]
        if with_i2:
            d25 = d2[i, j]
            A5 += W2 * dd2 + W2J * (d25[:, None] * dJ5[None, :] + dJ5[:, None] * d25[None, :])
        return W, P, A5

    def deviatoric(self, F, tangent: bool = True):
        W, P, A5 = self.deviatoric_active(F, tangent)
        return W, P, _full_tangent(A5)

    def volumetric(self, F, tangent: bool = True):
        g, G, dG5 = self.volumetric_active(F, tangent)
        return g, G, _full_tangent(dG5)

    def volumetric_active(self, F, tangent: bool = True):
        Finv, J = inv3(F)
        G = J * np.swapaxes(Finv, 0, 1)
        if not tangent:
            return J - 1.0, G, None
        # d2J/dF2 on the active components only (25 of 81 entries, as the deviatoric tangent)
        return J - 1.0, G, det_hessian(Finv, J, _ACT_I, _ACT_J)


def model_for(material) -> Model:
    """The constitutive model of a :mod:`pigfem.core.materials` object (or a :class:`Model`).

    Parameters
    ----------
    material : LinearElastic, StVenantKirchhoff, Hencky, NeoHooke, MooneyRivlin or Model
        Material parameters [Pa, -].

    Returns
    -------
    Model
        ``LinearModel`` for ``LinearElastic``, ``StVenantKirchhoffModel``, ``HenckyModel``,
        ``MooneyRivlinModel`` (neo-Hooke is Mooney-Rivlin with ``C01 = 0``, ``C10 = mu/2``).
    """
    if isinstance(material, Model):
        return material
    name = type(material).__name__
    if name in ("LinearElastic", "StVenantKirchhoff", "Hencky"):
        mu, k = float(material.shear_modulus), float(material.bulk_modulus)
        cls = {
            "LinearElastic": LinearModel,
            "StVenantKirchhoff": StVenantKirchhoffModel,
            "Hencky": HenckyModel,
        }[name]
        return cls(mu, k)
    if name == "NeoHooke":
        return MooneyRivlinModel(0.5 * float(material.mu), 0.0, float(material.bulk))
    if name == "MooneyRivlin":
        return MooneyRivlinModel(float(material.C10), float(material.C01), float(material.bulk))
    raise InputError(f"no constitutive model for material {material!r}")
