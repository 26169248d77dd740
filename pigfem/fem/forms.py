"""Total-Lagrangian kinematics and the residual/tangent of the solid, element by element.

Axisymmetric (coordinate 0 = r, 1 = z, hoop stretch ``1 + u_r / r``, per-radian weight ``r``,
see :mod:`pigfem.core.axisym`) and plane strain share one representation: the deformation gradient
has five active components ``F_rr, F_rz, F_zr, F_zz, F_tt`` (``F_tt`` is the hoop stretch, or
1 in plane strain). Element vectors and matrices are built with ``numpy.einsum`` over all
elements and quadrature points at once from the virtual deformation gradients of the local
basis functions, then scattered into ``scipy.sparse`` matrices.
"""

from __future__ import annotations

import numpy as np
from scipy import sparse

from pigfem.core import axisym
from pigfem.core.errors import ConvergenceError, InputError

__all__ = [
    "ACTIVE",
    "KINEMATICS",
    "CsrPattern",
    "FacetForms",
    "SolidForms",
    "deformation_gradient",
    "l2_error",
    "scatter_matrix",
    "scatter_vector",
]

#: the two kinematic assumptions of the meridian/cross-section models
KINEMATICS = ("axisymmetric", "plane_strain")
#: active (row, column) components of F, in the order of the 5-vectors used here
ACTIVE = ((0, 0), (0, 1), (1, 0), (1, 1), (2, 2))
_ROWS = np.array([a for a, _ in ACTIVE])
_COLS = np.array([b for _, b in ACTIVE])
_IDENTITY5 = np.array([1.0, 0.0, 0.0, 1.0, 1.0])


def _check_kinematics(kinematics: str) -> None:
    if kinematics not in KINEMATICS:
        raise InputError(f"kinematics must be one of {KINEMATICS}, got {kinematics!r}")


def deformation_gradient(f5):
    """Full ``(3, 3, ...)`` deformation gradient from its five active components."""
    F = np.zeros((3, 3, *f5.shape[1:]))
    F[_ROWS, _COLS] = f5
    return F


def _restrict(P, A=None):
    """Active components of a stress ``(3,3,...)`` and tangent ``(3,3,3,3,...)``."""
    P5 = P[_ROWS, _COLS]
    if A is None:
        return P5
    return P5, A[_ROWS, _COLS][:, _ROWS, _COLS]


def scatter_vector(dofs, values, n):
    """Sum element vectors ``values[a, e]`` at global indices ``dofs[a, e]`` into length n."""
    return np.bincount(dofs.ravel(), weights=values.ravel(), minlength=n)


def scatter_matrix(rows, cols, values, shape):
    """Sum element matrices ``values[a, b, e]`` into a CSR matrix of ``shape``."""
    na, ne = rows.shape
    nb = cols.shape[0]
    I = np.broadcast_to(rows[:, None, :], (na, nb, ne)).ravel()
    J = np.broadcast_to(cols[None, :, :], (na, nb, ne)).ravel()
    return sparse.coo_matrix((values.ravel(), (I, J)), shape=shape).tocsr()


class CsrPattern:
    """The CSR structure of summed element matrices, computed once per mesh and reused.

    Parameters
    ----------
    blocks : sequence of (rows, cols)
        Global row indices ``(na, ne)`` and column indices ``(nb, ne)`` of each block of
        element matrices, in the order their values will be given.
    shape : tuple of int
        Shape of the global matrix.

    Notes
    -----
    Assembly is then one ``bincount`` of the element values into the nonzeros: no
    coordinate-to-CSR conversion or index sort per assembly. Duplicates are summed in the
    order the element values come, as the COO conversion does.
    """

    def __init__(self, blocks, shape):
        I, J = [], []
        for rows, cols in blocks:
            na, ne = rows.shape
            nb = cols.shape[0]
            I.append(np.broadcast_to(rows[:, None, :], (na, nb, ne)).ravel())
            J.append(np.broadcast_to(cols[None, :, :], (na, nb, ne)).ravel())
        lin = np.concatenate(I).astype(np.int64) * shape[1] + np.concatenate(J)
        nonzeros, self._slot = np.unique(lin, return_inverse=True)
        self.shape = tuple(shape)
        self.nnz = int(nonzeros.size)
        self._indices = (nonzeros % shape[1]).astype(np.int32)
        counts = np.bincount(nonzeros // shape[1], minlength=shape[0])
        self._indptr = np.concatenate([[0], np.cumsum(counts)]).astype(np.int32)

    def matrix(self, values) -> sparse.csr_matrix:
        """The summed matrix of element values ``[v_0 (na, nb, ne), v_1, ...]`` (block order)."""
        w = np.concatenate([np.asarray(v).ravel() for v in values])
        data = np.bincount(self._slot, weights=w, minlength=self.nnz)
        return sparse.csr_matrix((data, self._indices, self._indptr), shape=self.shape)


def l2_error(mesh, element, u, exact, kinematics: str, intorder: int = 8):
    """L2 norm of ``u_h - exact`` and of ``exact`` over a mesh.

    Parameters
    ----------
    mesh : skfem.Mesh
        Mesh [m].
    element : skfem.Element
        Vector element of ``u``.
    u : numpy.ndarray
        Displacement DOFs [m].
    exact : callable
        ``exact(x) -> (2, ...)`` displacement [m] at points ``x`` (2, ...) [m].
    kinematics : {"axisymmetric", "plane_strain"}
        Weight ``r`` (per radian) or 1.
    intorder : int
        Quadrature order of the error integral.

    Returns
    -------
    (float, float)
        :math:`\\|u_h - u\\|` and :math:`\\|u\\|`,
        :math:`\\|v\\|^2 = \\int |v|^2 r \\, dA` (axisymmetric) or :math:`\\int |v|^2 dA`.
    """
    from skfem import Basis

    _check_kinematics(kinematics)
    b = Basis(mesh, element, intorder=intorder)
    uh = np.asarray(b.interpolate(u))
    x = np.asarray(b.global_coordinates())
    w = b.dx * (axisym.per_radian_weight(x) if kinematics == "axisymmetric" else 1.0)
    ue = np.asarray(exact(x))
    err = np.sqrt(np.sum(np.sum((uh - ue) ** 2, axis=0) * w))
    return float(err), float(np.sqrt(np.sum(np.sum(ue**2, axis=0) * w)))


def _virtual_gradients(basis, r, kinematics):
    """``B[a, c, e, q]``: active components of the virtual F of local basis function a."""
    nb = basis.Nbfun
    ne, nq = r.shape
    B = np.zeros((nb, 5, ne, nq))
    for a in range(nb):
        phi = basis.basis[a][0]
        for c, (i, j) in enumerate(ACTIVE[:4]):
            B[a, c] = phi.grad[i, j]
        if kinematics == "axisymmetric":
            B[a, 4] = np.asarray(phi)[axisym.R] / r
    return B


class SolidForms:
    """Residual and tangent of the internal forces on one mesh.

    Parameters
    ----------
    ubasis : skfem.CellBasis
        Basis of the displacement, ``ElementVector`` of a scalar element.
    kinematics : {"axisymmetric", "plane_strain"}
        Kinematic assumption; axisymmetric integrals are per radian (weight ``r`` [m]).
    pbasis : skfem.CellBasis, optional
        Scalar pressure basis on the same mesh and quadrature (mixed u/p); ``None`` for the
        displacement formulation.

    Notes
    -----
    Total-Lagrangian weak form (Bonet & Wood, Nonlinear Continuum Mechanics for FEA, 2nd ed.,
    Ch. 8 and Sec. 8.6.5 for the mixed form) with :math:`\\psi = \\psi_d + p g - p^2 / 2K`:

    .. math:: \\int_{\\Omega_0} (P_d + p \\, \\partial_F g) : \\delta F \\, dV = W_{ext},
              \\qquad \\int_{\\Omega_0} (g - p / K) \\, \\delta p \\, dV = 0 ,

    with :math:`dV = r \\, dA` per radian in axisymmetry and :math:`dV = dA` per metre in
    plane strain.
    """

    def __init__(self, ubasis, kinematics: str, pbasis=None):
        _check_kinematics(kinematics)
        self.ubasis, self.pbasis, self.kinematics = ubasis, pbasis, kinematics
        x = np.asarray(ubasis.global_coordinates())
        if kinematics == "axisymmetric":
            r = axisym.radius(x)
            if np.any(r <= 0.0):
                raise InputError("axisymmetric mesh has quadrature points at r <= 0")
            self.wdx = ubasis.dx * axisym.per_radian_weight(x)
        else:
            r = np.ones_like(x[0])
            self.wdx = ubasis.dx
        self.x = x
        self.B = _virtual_gradients(ubasis, r, kinematics)
        # batched-matmul layouts of B: (E, q, c, a) and (E, a, q*c)
        nb, _, ne, nq = self.B.shape
        self._BqT = np.ascontiguousarray(self.B.transpose(2, 3, 1, 0))
        self._Bflat = np.ascontiguousarray(self.B.transpose(2, 0, 3, 1)).reshape(ne, nb, nq * 5)
        self.udofs = ubasis.element_dofs
        self.nu = ubasis.N
        if pbasis is not None:
            self.Np = np.stack([np.asarray(pbasis.basis[a][0]) for a in range(pbasis.Nbfun)])
            self.pdofs = pbasis.element_dofs + self.nu
            self.np = pbasis.N
        else:
            self.Np, self.pdofs, self.np = None, None, 0
        self.ndofs = self.nu + self.np
        self._patterns: dict[int, CsrPattern] = {}

    @property
    def mixed(self) -> bool:
        return self.pbasis is not None

    def f5(self, x):
        """Active components of F at all quadrature points, ``(5, ne, nq)``."""
        ue = x[: self.nu][self.udofs]
        return _IDENTITY5[:, None, None] + np.einsum("aE,acEq->cEq", ue, self.B)

    def deformation_gradient(self, x):
        """Deformation gradient ``(3, 3, ne, nq)`` of the DOF vector ``x``."""
        return deformation_gradient(self.f5(x))

    def pressure_qp(self, x):
        """Pressure at the quadrature points [Pa] (mixed only)."""
        return np.einsum("aE,aEq->Eq", x[self.nu :][self.pdofs - self.nu], self.Np)

    def volume(self):
        """Reference volume [m^3/rad in axisymmetry, m^2 in plane strain]."""
        return float(self.wdx.sum())

    def assemble(self, model, x, tangent=True):
        """Internal force vector and (optionally) its tangent.

        Parameters
        ----------
        model : pigfem.fem.constitutive.Model
            Constitutive model.
        x : numpy.ndarray
            DOF vector: displacements [m], then pressures [Pa] when mixed.
        tangent : bool
            Also assemble the tangent matrix.

        Returns
        -------
        f : numpy.ndarray
            Internal forces [N/rad or N/m]; the pressure rows hold the constraint
            residual ``int (g - p/K) q dV``.
        K : scipy.sparse.csr_matrix or None
            ``df/dx``.
        energy : float
            Stored energy [J/rad or J/m] (displacement formulation; with the mixed form the
            deviatoric energy plus ``p g - p^2/2K``).
        """
        F = self.deformation_gradient(x)
        if not np.all(np.isfinite(F)):
            raise ConvergenceError("non-finite displacement in the Newton iterate")
        with np.errstate(all="ignore"):
            out = self._material(model, F, x, tangent)
        P5, A55, g, G5, p, W = out
        bad = not (np.all(np.isfinite(P5)) and np.all(np.isfinite(W)))
        if bad or (tangent and not np.all(np.isfinite(A55))):
            raise ConvergenceError("non-finite stress at a quadrature point")
        w = self.wdx
        fu = np.einsum("acEq,cEq,Eq->aE", self.B, P5, w)
        f = scatter_vector(self.udofs, fu, self.ndofs)
        energy = float(np.sum(W * w))
        if self.mixed:
            K = self.model_bulk(model)
            cons = g - (p / K if np.isfinite(K) else 0.0)
            fp = np.einsum("aEq,Eq,Eq->aE", self.Np, cons, w)
            f += scatter_vector(self.pdofs, fp, self.ndofs)
        if not tangent:
            return f, None, energy
        # K_e = sum_q B^T (w A) B as batched matrix products (much faster than einsum)
        # ((w A) B)[E, q, c, b] stacks over (q, c) without a copy, so the sum over the
        # quadrature points is the second product with B flattened the same way
        Aw = np.ascontiguousarray((A55 * w).transpose(2, 3, 0, 1))  # (E, q, c, d)
        AB = np.matmul(Aw, self._BqT)  # (E, q, c, b)
        ne, nq, _, nb = AB.shape
        kuu = np.matmul(self._Bflat, AB.reshape(ne, nq * 5, nb)).transpose(1, 2, 0)
        values = [kuu]
        if self.mixed:
            kup = np.einsum("acEq,cEq,bEq,Eq->abE", self.B, G5, self.Np, w)
            values += [kup, kup.transpose(1, 0, 2)]
            Kb = self.model_bulk(model)
            if np.isfinite(Kb):
                values.append(-np.einsum("aEq,bEq,Eq->abE", self.Np, self.Np, w) / Kb)
        return f, self._pattern(len(values)).matrix(values), energy

    def _pattern(self, nblocks: int) -> CsrPattern:
        """The tangent's sparsity pattern (with or without the pressure-pressure block)."""
        if nblocks not in self._patterns:
            u, p = self.udofs, self.pdofs
            blocks = [(u, u), (u, p), (p, u), (p, p)][:nblocks]
            self._patterns[nblocks] = CsrPattern(blocks, (self.ndofs, self.ndofs))
        return self._patterns[nblocks]

    @staticmethod
    def model_bulk(model):
        return float(model.bulk)

    def _material(self, model, F, x, tangent):
        # restrict to the active components before summing: the tangent sums then touch
        # 25 instead of 81 entries per quadrature point
        W, Pd, Ad = model.deviatoric_active(F, tangent)
        g, G, dG = model.volumetric_active(F, tangent)
        G5 = _restrict(G)
        if not self.mixed:
            model._require_compressible()
            K = model.bulk
            P5 = _restrict(Pd) + K * g * G5
            A55 = None
            if tangent:
                A55 = Ad + K * (G5[:, None] * G5[None, :] + g * dG)
            return P5, A55, None, None, None, W + 0.5 * K * g**2
        p = self.pressure_qp(x)
        K = self.model_bulk(model)
        P5 = _restrict(Pd) + p * G5
        A55 = Ad + p * dG if tangent else None
        W = W + p * g - (0.5 * p**2 / K if np.isfinite(K) else 0.0)
        return P5, A55, g, G5, p, W


class FacetForms:
    """Surface loads on a set of boundary facets: dead tractions and follower pressure.

    Parameters
    ----------
    fbasis : skfem.FacetBasis
        Displacement basis on the loaded facets.
    kinematics : {"axisymmetric", "plane_strain"}
        Kinematic assumption (per-radian weight ``r`` in axisymmetry).
    ndofs : int
        Length of the global DOF vector (the displacement DOFs come first).

    Notes
    -----
    A follower pressure ``p`` acts on the current area vector
    :math:`n \\, da = J F^{-T} N \\, dA`; in the meridian plane this is
    :math:`r_c \\, \\operatorname{cof}(F_2) N \\, dS` with the current radius
    :math:`r_c = r + u_r` (axisymmetry) or 1 (plane strain), where :math:`F_2` is the in-plane
    block (Bonet & Wood 2008, Sec. 8.3.1).
    """

    def __init__(self, fbasis, kinematics: str, ndofs: int):
        _check_kinematics(kinematics)
        self.fbasis, self.kinematics, self.ndofs = fbasis, kinematics, ndofs
        self.x = np.asarray(fbasis.global_coordinates())
        self.N = np.asarray(fbasis.normals)
        self.r = axisym.radius(self.x) if kinematics == "axisymmetric" else 1.0
        self.ds = fbasis.dx
        nb = fbasis.Nbfun
        self.V = np.stack([np.asarray(fbasis.basis[a][0]) for a in range(nb)])  # (nb, 2, nf, nq)
        self.G = np.stack([fbasis.basis[a][0].grad for a in range(nb)])  # (nb, 2, 2, nf, nq)
        self.dofs = fbasis.element_dofs

    def traction(self, t):
        """Work-equivalent forces of a dead traction ``t`` [Pa], array ``(2, nf, nq)``."""
        fe = np.einsum("aiEq,iEq,Eq->aE", self.V, t, self.ds * self.r)
        return scatter_vector(self.dofs, fe, self.ndofs)

    def dead_pressure(self, p):
        """Forces of a pressure ``p`` [Pa] on the reference normal (pushing inwards)."""
        return self.traction(-p * self.N)

    def follower_pressure(self, p, x, tangent=True):
        """Forces of a follower pressure ``p`` [Pa] on the deformed surface and ``d f/d x``."""
        ue = x[self.dofs]
        H = np.einsum("aE,aijEq->ijEq", ue, self.G)
        u = np.einsum("aE,aiEq->iEq", ue, self.V)
        F = np.eye(2)[:, :, None, None] + H
        N = self.N
        cofN = np.stack([F[1, 1] * N[0] - F[1, 0] * N[1], -F[0, 1] * N[0] + F[0, 0] * N[1]])
        axi = self.kinematics == "axisymmetric"
        rc = self.r + u[axisym.R] if axi else 1.0
        fe = -p * np.einsum("aiEq,iEq,Eq->aE", self.V, rc * cofN, self.ds)
        f = scatter_vector(self.dofs, fe, self.ndofs)
        if not tangent:
            return f, None
        Gb = self.G
        # d(cof(F) N)[grad v_b] for every local basis function b
        dcof = np.stack(
            [
                Gb[:, 1, 1] * N[0] - Gb[:, 1, 0] * N[1],
                -Gb[:, 0, 1] * N[0] + Gb[:, 0, 0] * N[1],
            ],
            axis=1,
        )
        d = rc * dcof
        if axi:
            d = d + self.V[:, axisym.R][:, None] * cofN[None]
        ke = -p * np.einsum("aiEq,biEq,Eq->abE", self.V, d, self.ds)
        shape = (self.ndofs, self.ndofs)
        return f, scatter_matrix(self.dofs, self.dofs, ke, shape)
