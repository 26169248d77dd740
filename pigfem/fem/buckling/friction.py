"""The friction tangent of the pipe wall for the harmonic perturbations (full slip).

In the pipe the stability check holds the contact nodes radially (bilateral on the active
set) and leaves the friction out, which keeps ``K_n`` symmetric. With full slip in the fixed
direction ``s`` (the pig in motion) the friction force is ``mu N s``, so a perturbation that
changes the normal force ``N`` (the reaction of the held radial amplitude) changes the
friction force with it. This module gives that nonsymmetric tangent, the same for every
harmonic, and the eigenvalue nearest zero of the resulting ``K_n``, to bound the neglect.
"""

from __future__ import annotations

import numpy as np
from scipy import sparse

from pigfem.core.errors import ConvergenceError, InputError

__all__ = ["friction_row_map", "smallest_with_friction"]


def friction_row_map(forms, contact, held) -> sparse.csr_matrix:
    """``R = I + S``: the friction tangent as a row operation, ``K_n^mu = R K_n``.

    Parameters
    ----------
    forms : HarmonicForms
        Harmonic forms of the problem.
    contact : pigfem.fem.contact.RigidContact
        The wall contact (friction coefficient ``mu`` [-], slip direction, obstacle).
    held : array_like of int
        Radial DOFs of the active contact nodes (held by the stability check).

    Returns
    -------
    scipy.sparse.csr_matrix
        ``(ndofs, ndofs)`` [-].

    Notes
    -----
    A contact node carries :math:`f = N (n + \\mu s)` (``n`` the wall normal into the body,
    ``n = -e_r``; ``s = -e_z``). Held radially, the change of ``N`` is the reaction of the
    radial equation, :math:`\\delta N = (K_n \\delta U)_r / n_r`, and the axial equation
    becomes :math:`(K_n \\delta U)_z - \\mu (s_z / n_r) (K_n \\delta U)_r = 0`: the limit of
    the solver's penalty tangent :math:`\\epsilon W (n + \\mu s) \\otimes n` (Wriggers,
    Computational Contact Mechanics, 2006, Sec. 6.3) as :math:`\\epsilon \\to \\infty`, by
    static condensation of the radial amplitude. The harmonic ``cos(n theta)`` of ``N``
    drives the same harmonic of the axial force (``s`` does not turn with the perturbation:
    the wall's tangent plane holds ``e_z``), so the row operation is the same for every
    ``n``; the normal's rotation is the wall's curvature term of the check.

    Examples
    --------
    >>> from pigfem.core import Hencky, get_disk
    >>> from pigfem.fem.buckling import HarmonicForms
    >>> from pigfem.fem.disk import PipeContact, PipeContactModel
    >>> model = PipeContactModel(get_disk("bh-53"), Hencky(12.25e6, 0.45), PipeContact(0.3),
    ...                          size=0.015)
    >>> forms = HarmonicForms(model.problem)
    >>> R = friction_row_map(forms, model.contact, model.contact.dofs[0][:1])
    >>> round(float(R.sum() - forms.ndofs), 12)  # one axial row takes -mu times its radial row
    -0.3
    """
    held = np.asarray(held, dtype=np.int64)
    where = {int(d): i for i, d in enumerate(contact.dofs[0])}
    if not all(int(d) in where for d in held):
        raise InputError("held DOFs must be radial DOFs of the contact nodes")
    normal = contact.obstacle.line(1.0)[0]
    if abs(normal[0]) == 0.0:
        raise InputError("the wall normal has no radial part: no radial hold to react")
    coef = -contact.mu * contact.slip[1] / normal[0]
    z = contact.dofs[1][[where[int(d)] for d in held]]
    N = forms.ndofs
    S = sparse.csr_matrix((np.full(held.size, coef), (z, held)), shape=(N, N))
    return (sparse.identity(N, format="csr") + S).tocsr()


def smallest_with_friction(check, x, n: int, held, extra, rows) -> complex:
    """Eigenvalue nearest zero of ``R K_n`` on the free amplitudes (dimensionless).

    Parameters
    ----------
    check : StabilityCheck
        The check (supports, scale ``mu / L^2`` of the eigenvalues).
    x : numpy.ndarray
        State [m, Pa].
    n : int
        Harmonic.
    held, extra : numpy.ndarray
        Held contact DOFs and the wall's curvature stiffness [N/m] (as in the check).
    rows : scipy.sparse.csr_matrix
        :func:`friction_row_map`.

    Returns
    -------
    complex
        :math:`\\lambda L^2 / \\mu` of ``R K_n phi = lambda M phi`` nearest zero (ARPACK
        shift-invert on the nonsymmetric pencil).
    """
    from scipy.sparse.linalg import eigs

    from pigfem.fem.buckling.supports import constraint_map

    forms = check.forms
    T = constraint_map(forms, check.supports, n, held)
    K = (T.T @ rows @ forms.at(x, extra=extra).matrix(n) @ T).tocsc()
    M = (T.T @ forms.mass @ T).tocsc()
    v0 = np.random.default_rng(0).standard_normal(K.shape[0])
    try:
        vals = eigs(K, k=3, M=M, sigma=-1e-7 * check.scale, which="LM", v0=v0, tol=1e-10)[0]
    except Exception as exc:  # ARPACK raises its own error types
        raise ConvergenceError(f"harmonic n={n}: eigenvalue iteration failed ({exc})") from None
    return complex(vals[np.argmin(np.abs(vals))] / check.scale)
