"""The tangent stiffness of a converged axisymmetric state for one Fourier harmonic.

A perturbation of the axisymmetric state with ``n`` waves around the circumference,

    u_r = U_r(r, z) cos(n theta), u_theta = U_t(r, z) sin(n theta), u_z = U_z(r, z) cos(n theta)

(for ``n = 0`` the torsion ``u_theta = U_t(r, z)``), changes the deformation gradient of the
axisymmetric solver by a field that is linear in the amplitudes and whose theta-dependence
integrates in closed form. The second variation of the same total-Lagrangian energy is then a
stiffness ``K_n`` on the (r, z) mesh of the solver with three displacement fields (and the
pressure of the mixed u/p form).
"""

from __future__ import annotations

import numpy as np
from scipy import sparse

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.fem.buckling.tangent import shear_tangent
from pigfem.fem.forms import CsrPattern

__all__ = ["HarmonicForms", "HarmonicTangent"]


class HarmonicTangent:
    """``K_n = K_a + n K_b + n^2 K_c`` of one state on one sparsity pattern.

    Built by :meth:`HarmonicForms.at`; :meth:`matrix` gives ``K_n`` for any ``n >= 0`` in one
    sum of three data arrays. ``extra`` holds a state-dependent diagonal stiffness (the pipe
    wall's curvature term) added to every harmonic.
    """

    def __init__(self, forms, data, indices, indptr, x, extra=None, follower=None):
        self.forms, self.x = forms, x
        self._data, self._indices, self._indptr = data, indices, indptr
        self.extra = extra
        #: the follower pressures' ``n^0`` and ``n^1`` data (already in ``data``), or None
        self.follower = follower

    def parts(self) -> tuple[sparse.csr_matrix, sparse.csr_matrix, sparse.csr_matrix]:
        """``(K_a + extra, K_b, K_c)``: ``K_n = K_a + n K_b + n^2 K_c``."""
        shape = (self.forms.ndofs, self.forms.ndofs)
        out = [
            sparse.csr_matrix((d, self._indices, self._indptr), shape=shape) for d in self._data
        ]
        if self.extra is not None:
            out[0] = out[0] + sparse.diags(self.extra, shape=shape, format="csr")
        return tuple(out)

    def matrix(self, n: int) -> sparse.csr_matrix:
        """``K_n`` [N/m per radian of the wave amplitude] on all harmonic DOFs."""
        n = int(n)
        if n < 0:
            raise InputError(f"harmonic n must be >= 0, got {n}")
        a, b, c = self._data
        shape = (self.forms.ndofs, self.forms.ndofs)
        K = sparse.csr_matrix((a + n * b + n * n * c, self._indices, self._indptr), shape=shape)
        if self.extra is not None:
            K = K + sparse.diags(self.extra, shape=shape, format="csr")
        return K


class HarmonicForms:
    """Harmonic tangents ``K_n`` on the mesh, elements and energy of a solid problem.

    Parameters
    ----------
    problem : pigfem.fem.solid.SolidProblem
        Axisymmetric problem (displacement or mixed u/p) whose states are checked.

    Notes
    -----
    With reference cylindrical coordinates and the components of ``F`` in the local basis
    ``(e_r, e_z, e_theta)`` (indices 0, 1, 2 of :mod:`pigfem.fem.forms`), the perturbation
    changes ``F`` by ``c = cos(n theta)`` times the five meridian components

    .. math:: (\\partial_r U_r, \\partial_z U_r, \\partial_r U_z, \\partial_z U_z,
              (U_r + n U_t) / r)

    and ``s = sin(n theta)`` times the four out-of-meridian ones

    .. math:: F_{r\\theta} = -(n U_r + U_t) / r, \\; F_{z\\theta} = -n U_z / r, \\;
              F_{\\theta r} = \\partial_r U_t, \\; F_{\\theta z} = \\partial_z U_t .

    At an axisymmetric state the tangent ``A = dP/dF`` couples the two groups not at all
    (reflection ``theta -> -theta``), and :math:`\\int c^2 = \\int s^2`, so
    :math:`\\int_0^{2\\pi} \\delta F : A : \\Delta F \\, d\\theta / \\int_0^{2\\pi} c^2 d\\theta`
    is the meridian integrand plus the out-of-meridian one: with the per-radian weight
    ``r dA``,

    .. math:: K_n = \\int_{\\Omega} B_n^T \\, \\mathrm{diag}(A_5, A_4) \\, B_n \\, r \\, dA,
              \\qquad B_n = B_0 + n B_1 ,

    normalized by :math:`\\int c^2 d\\theta`, so ``K_0`` is the axisymmetric tangent of the
    solver (and a decoupled torsion block). ``F`` is affine in the displacement, so the
    geometric stiffness is inside ``A`` (Bonet & Wood 2008, Sec. 8.4: the consistent
    tangent of the total-Lagrangian form). Dead loads have no stiffness; follower pressures
    add their load stiffness (:class:`~pigfem.fem.buckling.follower.FollowerStiffness`, an
    ``n^0`` and an ``n^1`` part), and state forces (contact) enter only through what the
    caller holds or adds (:meth:`at`, ``extra``). The mixed u/p form adds
    :math:`\\int (B_n^{(5)} : \\partial_F g) \\, q \\, r dA` and
    :math:`-\\int p q / K \\, r dA` with ``p = P(r, z) cos(n theta)``. DOFs: the solver's
    ``(U_r, U_z)`` and pressure DOFs, then the ``U_t`` DOFs (scalar elements of the same
    order).

    Examples
    --------
    >>> from skfem import MeshTri
    >>> from pigfem.core.materials import Hencky
    >>> from pigfem.fem.solid import SolidProblem
    >>> mesh = MeshTri.init_tensor([1.0, 1.5, 2.0], [0.0, 0.5])
    >>> forms = HarmonicForms(SolidProblem(mesh, Hencky(1e6, 0.3)))
    >>> K2 = forms.at(np.zeros(forms.problem.ndofs)).matrix(2)
    >>> K2.shape == (forms.ndofs, forms.ndofs), bool(abs(K2 - K2.T).max() < 1e-9 * abs(K2).max())
    (True, True)
    """

    def __init__(self, problem):
        from skfem import ElementTriP1, ElementTriP2

        if problem.kinematics != "axisymmetric":
            raise InputError("harmonic stability needs an axisymmetric problem")
        self.problem = problem
        f = problem.forms
        self.sforms = f
        self.tbasis = problem.ubasis.with_element(
            ElementTriP2() if problem.order == 2 else ElementTriP1()
        )
        self.nd = f.ndofs  # axisymmetric DOFs (u then p)
        self.nt = self.tbasis.N
        self.ndofs = self.nd + self.nt
        r = f.x[0]
        ub, tb = problem.ubasis, self.tbasis
        nbu, nbt = ub.Nbfun, tb.Nbfun
        ne, nq = r.shape
        phu = np.stack([np.asarray(ub.basis[a][0]) for a in range(nbu)])  # (nbu, 2, E, q)
        pht = np.stack([np.asarray(tb.basis[a][0]) for a in range(nbt)])  # (nbt, E, q)
        grt = np.stack([tb.basis[a][0].grad for a in range(nbt)])  # (nbt, 2, E, q)
        nloc = nbu + nbt
        B0 = np.zeros((nloc, 9, ne, nq))
        B1 = np.zeros((nloc, 9, ne, nq))
        B0[:nbu, :5] = f.B
        B1[:nbu, 5] = -phu[:, 0] / r
        B1[:nbu, 6] = -phu[:, 1] / r
        B1[nbu:, 4] = pht / r
        B0[nbu:, 5] = -pht / r
        B0[nbu:, 7] = grt[:, 0]
        B0[nbu:, 8] = grt[:, 1]
        # (E, q, a, c) layouts for batched products
        self._B0 = np.ascontiguousarray(B0.transpose(2, 3, 0, 1))
        self._B1 = np.ascontiguousarray(B1.transpose(2, 3, 0, 1))
        # the nonzero blocks of B_0, B_1 (see _products): meridian rows of U_r, U_z, hoop of
        # U_t, out-of-meridian rows of U_t and of U_r, U_z
        self._Bm = self._B0[:, :, :nbu, :5].copy()
        self._bt = self._B1[:, :, nbu:, 4].copy()
        self._St = self._B0[:, :, nbu:, 5:].copy()
        self._Su = self._B1[:, :, :nbu, 5:7].copy()
        self._nbu = nbu
        self._nloc = nloc
        self.tdofs = tb.element_dofs + self.nd
        self.ldofs = np.vstack([f.udofs, self.tdofs])
        blocks = [(self.ldofs, self.ldofs)]
        if f.mixed:
            blocks += [(self.ldofs, f.pdofs), (f.pdofs, self.ldofs), (f.pdofs, f.pdofs)]
        self._pattern = CsrPattern(blocks, (self.ndofs, self.ndofs))
        # scalar index of every (U_r, U_z) DOF pair: U_t DOF j sits where U_r DOF split[0][j]
        split = ub.split_indices()
        self.ur_dofs, self.uz_dofs = split[0], split[1]
        self.ut_dofs = np.arange(self.nt) + self.nd
        self._mass = self._mass_matrix(phu, pht)
        self.follower = None
        if problem._followers:
            from pigfem.fem.buckling.follower import FollowerStiffness

            self.follower = FollowerStiffness(self)

    # ------------------------------------------------------------------ matrices
    def _mass_matrix(self, phu, pht):
        w = self.sforms.wdx
        muu = np.einsum("aiEq,biEq,Eq->abE", phu, phu, w)
        mtt = np.einsum("aEq,bEq,Eq->abE", pht, pht, w)
        nbu = phu.shape[0]
        m = np.zeros((self._nloc, self._nloc, w.shape[0]))
        m[:nbu, :nbu], m[nbu:, nbu:] = muu, mtt
        values = [m]
        if self.sforms.mixed:
            npb = self.sforms.Np.shape[0]
            z = np.zeros((self._nloc, npb, w.shape[0]))
            values += [z, z.transpose(1, 0, 2), np.zeros((npb, npb, w.shape[0]))]
        return self._pattern.matrix(values)

    def components(self, v) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(U_r, U_z, U_t)`` of a harmonic DOF vector at the scalar DOFs of ``tbasis``."""
        v = np.asarray(v)
        if v.shape != (self.ndofs,):
            raise InputError(f"a harmonic vector has {self.ndofs} entries, got {v.shape}")
        return v[self.ur_dofs], v[self.uz_dofs], v[self.ut_dofs]

    @property
    def mass(self) -> sparse.csr_matrix:
        """``int (U . U) r dA`` [m^3/rad] on the three displacement fields (0 on pressures)."""
        return self._mass

    def _qp_tangent(self, x):
        """Meridian (5 x 5) and out-of-meridian (4 x 4) tangents and ``dg/dF`` at x."""
        f, model = self.sforms, self.problem.model
        F = f.deformation_gradient(x)
        if not np.all(np.isfinite(F)):
            raise ConvergenceError("non-finite displacement in the state to check")
        with np.errstate(all="ignore"):
            _, A5, _, G5, p, _ = f._material(model, F, x, True)
            Ad4, dG4 = shear_tangent(model, F)
            g = model.volumetric(F, tangent=False)[0]
        if f.mixed:
            A4 = Ad4 + p * dG4
        else:
            A4 = Ad4 + model.bulk * g * dG4
        if not (np.all(np.isfinite(A5)) and np.all(np.isfinite(A4))):
            raise ConvergenceError("non-finite tangent at a quadrature point of the state")
        return A5, A4, G5

    def _products(self, A5w, A4w):
        """Element matrices ``(nl, nl, E)`` of ``B_0^T A B_0``, ``B_0^T A B_1 + B_1^T A B_0``
        and ``B_1^T A B_1`` summed over the quadrature points (``A`` weighted).

        ``A`` is block diagonal (meridian 5 x 5, out-of-meridian 4 x 4) and the rows of
        ``B_0``, ``B_1`` each fill one block only: ``B_0`` the meridian one for
        ``U_r, U_z`` and the out-of-meridian one for ``U_t``, ``B_1`` the reverse (with the
        single hoop entry ``U_t / r``). So ``K_a`` and ``K_c`` are block diagonal in
        ``(U_r, U_z | U_t)`` and ``K_b`` couples the two groups only.
        """
        nbu, nl = self._nbu, self._nloc
        A5 = np.ascontiguousarray(A5w.transpose(2, 3, 0, 1))  # (E, q, 5, 5)
        A4 = np.ascontiguousarray(A4w.transpose(2, 3, 0, 1))  # (E, q, 4, 4)
        Bm, bt, St, Su = self._Bm, self._bt, self._St, self._Su
        ne = Bm.shape[0]
        X = np.matmul(Bm, A5)  # (E, q, nbu, 5)
        Y = np.matmul(St, A4)  # (E, q, nbt, 4)
        swap = (0, 1, 3, 2)
        k0 = np.zeros((ne, nl, nl))
        k1 = np.zeros_like(k0)
        k2 = np.zeros_like(k0)
        k0[:, :nbu, :nbu] = np.matmul(X, Bm.transpose(swap)).sum(axis=1)
        k0[:, nbu:, nbu:] = np.matmul(Y, St.transpose(swap)).sum(axis=1)
        ut = np.matmul(X[..., 4].transpose(0, 2, 1), bt)  # (E, nbu, nbt)
        tu = np.matmul(Y[..., :2], Su.transpose(swap)).sum(axis=1)  # (E, nbt, nbu)
        k1[:, :nbu, nbu:] = ut + tu.transpose(0, 2, 1)
        k1[:, nbu:, :nbu] = k1[:, :nbu, nbu:].transpose(0, 2, 1)
        Z = np.matmul(Su, A4[..., :2, :2])
        k2[:, :nbu, :nbu] = np.matmul(Z, Su.transpose(swap)).sum(axis=1)
        k2[:, nbu:, nbu:] = np.einsum("Eq,Eqa,Eqb->Eab", A5[..., 4, 4], bt, bt)
        return tuple(k.transpose(1, 2, 0) for k in (k0, k1, k2))

    def at(self, x, extra=None, load_factor=None) -> HarmonicTangent:
        """The harmonic tangents of the state ``x`` (full DOF vector of the solver).

        Parameters
        ----------
        x : numpy.ndarray
            Converged state: displacements [m] (and pressures [Pa]) of the problem.
        extra : numpy.ndarray, optional
            Diagonal stiffness [N/m] on all harmonic DOFs, added to every harmonic.
        load_factor : float, optional
            Load factor of the state [-]; needed when the problem has follower pressures
            (their load stiffness scales with it).

        Returns
        -------
        HarmonicTangent
        """
        x = np.asarray(x, dtype=float)
        if x.shape != (self.nd,):
            raise InputError(f"state must have {self.nd} DOFs, got shape {x.shape}")
        if self.follower is not None and load_factor is None:
            raise InputError("the problem has follower pressures: give the state's load_factor")
        A5, A4, G5 = self._qp_tangent(x)
        w = self.sforms.wdx
        ne = w.shape[0]
        parts = [[v] for v in self._products(A5 * w, A4 * w)]
        f = self.sforms
        B0, B1 = self._B0, self._B1
        if f.mixed:
            npb = f.Np.shape[0]
            gw = G5 * w  # (5, E, q)
            kup0 = np.einsum("EqAc,cEq,bEq->AbE", B0[..., :5], gw, f.Np)
            kup1 = np.einsum("EqAc,cEq,bEq->AbE", B1[..., :5], gw, f.Np)
            K = float(f.model_bulk(self.problem.model))
            kpp = np.zeros((npb, npb, ne))
            if np.isfinite(K):
                kpp = -np.einsum("aEq,bEq,Eq->abE", f.Np, f.Np, w) / K
            zpp = np.zeros_like(kpp)
            parts[0] += [kup0, kup0.transpose(1, 0, 2), kpp]
            parts[1] += [kup1, kup1.transpose(1, 0, 2), zpp]
            zup = np.zeros_like(kup0)
            parts[2] += [zup, zup.transpose(1, 0, 2), zpp]
        mats = [self._pattern.matrix(v) for v in parts]
        data = tuple(m.data for m in mats)
        follower = None
        if self.follower is not None:
            follower = self.follower.data(x, float(load_factor))
            data = (data[0] + follower[0], data[1] + follower[1], data[2])
        return HarmonicTangent(self, data, mats[0].indices, mats[0].indptr, x, extra, follower)
