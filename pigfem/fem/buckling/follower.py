"""The load stiffness of a follower (hydrostatic) pressure for one Fourier harmonic.

A pressure that acts on the current surface, ``-p n da``, does work that depends on the
shape: its linearization is a stiffness (Bonet & Wood 2008, Sec. 8.6; Simo, Taylor &
Wriggers 1991), which for the harmonic perturbations of an axisymmetric surface integrates
over theta in closed form. This module gives its ``n^0`` and ``n^1`` parts (there is no
``n^2`` part) on the pattern of :class:`~pigfem.fem.buckling.harmonic.HarmonicForms`.
"""

from __future__ import annotations

import numpy as np

from pigfem.core.errors import InputError

__all__ = ["FollowerStiffness"]


class FollowerStiffness:
    """The harmonic load stiffness of the follower pressures of a problem.

    Parameters
    ----------
    forms : HarmonicForms
        Harmonic forms of the problem (DOF layout, pattern).

    Notes
    -----
    The loaded meridian curve is parametrized by the reference arc length ``s`` (along
    ``T = (-N_z, N_r)``) and ``theta``; the current point ``x(s, theta)`` has
    :math:`x_{,s} = a e_r + b e_z` (``(a, b) = F T``) and :math:`x_{,\\theta} = \\rho e_\\theta`
    (``rho = r + u_r``), and the current area vector is
    :math:`n\\, da = x_{,\\theta} \\times x_{,s}\\, ds\\, d\\theta`. The virtual work of the
    pressure, :math:`-p \\int \\delta v \\cdot (x_{,\\theta} \\times x_{,s})`, linearized in
    :math:`\\Delta u` (Bonet & Wood 2008, Eq. 8.61, with the surface parameters
    ``(s, theta)``), gives the load stiffness

    .. math:: K_L(\\delta v, \\Delta u) = -p \\int \\delta v \\cdot
              (\\Delta u_{,s} \\times x_{,\\theta} + x_{,s} \\times \\Delta u_{,\\theta})
              \\, ds \\, d\\theta .

    With ``dv = (dV_r c, dV_t s, dV_z c)`` and ``c = cos(n theta)``, ``s = sin(n theta)``
    (:math:`\\partial_\\theta e_r = e_\\theta`, :math:`\\partial_\\theta e_\\theta = -e_r`),
    normalized by :math:`\\int c^2 d\\theta` as the harmonic tangent:

    .. math:: K_L = -p \\int \\big[ \\delta V_r (-\\rho \\Delta U_z' - b (\\Delta U_r
              + n \\Delta U_t)) + \\delta V_t (a n \\Delta U_z - b (n \\Delta U_r
              + \\Delta U_t)) + \\delta V_z (\\rho \\Delta U_r' + a (\\Delta U_r
              + n \\Delta U_t)) \\big] ds

    (``'`` = d/ds). For ``n = 0`` its meridian block is the axisymmetric solver's follower
    tangent. The ``n`` part is symmetric; the rest is symmetric up to the end terms
    :math:`[\\rho (\\delta V_z \\Delta U_r - \\delta V_r \\Delta U_z)]` of the loaded
    curve (integration by parts), which vanish on a closed surface, at the axis, or where
    the amplitudes are held at the curve's ends: there the pressure is conservative (its
    potential is ``p`` times the enclosed volume; Bazant & Cedolin 1991, Sec. 2.9; Brush &
    Almroth 1975, Sec. 5.3) and the stiffness is symmetric. The stability check tests this on
    the free amplitudes and refuses a nonconservative pressure.

    Examples
    --------
    >>> import numpy as np
    >>> from skfem import MeshTri
    >>> from pigfem.core.materials import Hencky
    >>> from pigfem.fem.buckling import HarmonicForms
    >>> from pigfem.fem.solid import Pressure, SolidProblem
    >>> mesh = MeshTri.init_tensor([1.0, 1.1], [0.0, 0.1]).with_boundaries(
    ...     {"outer": lambda x: x[0] > 1.09})
    >>> problem = SolidProblem(mesh, Hencky(1e6, 0.3), conditions=[
    ...     Pressure("outer", 1e3, follower=True)])
    >>> forms = HarmonicForms(problem)
    >>> L0, L1 = forms.follower.data(np.zeros(forms.nd), 1.0)
    >>> L0.shape == forms.mass.data.shape, bool(np.abs(L1).max() > 0)
    (True, True)
    """

    def __init__(self, forms):
        from skfem import ElementTriP1, ElementTriP2

        problem = forms.problem
        self.forms = forms
        self.loads = []
        pattern = forms.mass
        N = pattern.shape[1]
        rows = np.repeat(np.arange(pattern.shape[0]), np.diff(pattern.indptr))
        keys = rows.astype(np.int64) * N + pattern.indices
        scalar = ElementTriP2() if problem.order == 2 else ElementTriP1()
        for ff, p in problem._followers:
            tfb = ff.fbasis.with_element(scalar)
            nbt = tfb.Nbfun
            vt = np.stack([np.asarray(tfb.basis[a][0]) for a in range(nbt)])  # (nbt, E, q)
            ldofs = np.vstack([ff.dofs, tfb.element_dofs + forms.nd])
            nl = ldofs.shape[0]
            lin = (
                np.broadcast_to(ldofs[:, None, :], (nl, nl, ldofs.shape[1])).astype(np.int64) * N
                + np.broadcast_to(ldofs[None, :, :], (nl, nl, ldofs.shape[1]))
            ).ravel()
            pos = np.searchsorted(keys, lin)
            if np.any(pos >= keys.size) or np.any(keys[np.minimum(pos, keys.size - 1)] != lin):
                raise InputError("internal: a follower-load entry is outside the pattern")
            self.loads.append((ff, float(p), vt, pos))

    def data(self, x, load_factor: float) -> tuple[np.ndarray, np.ndarray]:
        """``n^0`` and ``n^1`` parts [N/m per radian] on the pattern of the harmonic forms.

        Parameters
        ----------
        x : numpy.ndarray
            State (full DOF vector of the solver) [m, Pa].
        load_factor : float
            Load factor of the state (the pressure is ``load_factor * p``) [-].
        """
        nnz = self.forms.mass.data.size
        out0, out1 = np.zeros(nnz), np.zeros(nnz)
        for ff, p, vt, pos in self.loads:
            k0, k1 = _element_parts(ff, load_factor * p, vt, x)
            out0 += np.bincount(pos, weights=k0.ravel(), minlength=nnz)
            out1 += np.bincount(pos, weights=k1.ravel(), minlength=nnz)
        return out0, out1


def _element_parts(ff, p, vt, x):
    """Facet matrices ``(nl, nl, nf)`` of the two parts, local DOFs ``[u..., t...]``."""
    ue = x[ff.dofs]
    H = np.einsum("aE,aijEq->ijEq", ue, ff.G)
    u = np.einsum("aE,aiEq->iEq", ue, ff.V)
    T = np.stack([-ff.N[1], ff.N[0]])
    a, b = T + np.einsum("ijEq,jEq->iEq", H, T)  # current tangent per reference length
    rho = ff.r + u[0]
    V = ff.V  # (nbu, 2, E, q)
    dV = np.einsum("aijEq,jEq->aiEq", ff.G, T)  # d/ds of the basis
    nbu, nbt = V.shape[0], vt.shape[0]
    nl = nbu + nbt
    w = -p * ff.ds
    Vr, Vz, dVr, dVz = V[:, 0], V[:, 1], dV[:, 0], dV[:, 1]

    def outer(left, right, weight):
        return np.einsum("aEq,bEq,Eq->abE", left, right, weight * w)

    k0 = np.zeros((nl, nl, V.shape[2]))
    k1 = np.zeros_like(k0)
    u_, t_ = slice(0, nbu), slice(nbu, nl)
    # n^0: dV_r (-rho dU_z' - b dU_r) + dV_z (rho dU_r' + a dU_r) - b dV_t dU_t
    k0[u_, u_] = -outer(Vr, dVz, rho) - outer(Vr, Vr, b) + outer(Vz, dVr, rho) + outer(Vz, Vr, a)
    k0[t_, t_] = -outer(vt, vt, b)
    # n^1: -b (dV_r dU_t + dV_t dU_r) + a (dV_t dU_z + dV_z dU_t)
    k1[u_, t_] = -outer(Vr, vt, b) + outer(Vz, vt, a)
    k1[t_, u_] = k1[u_, t_].transpose(1, 0, 2)
    return k0, k1
