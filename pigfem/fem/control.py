"""Displacement control: the bordered Newton system with the load factor as unknown.

A prescribed displacement of one unknown ``q_k`` replaces the load factor ``lambda`` as the
path parameter, so the path passes load limit points (Crisfield, Non-linear Finite Element
Analysis of Solids and Structures, Vol. 1, 1991, Sec. 9.2). :func:`bordered` turns a system
``(q, lambda) -> (r, K, dr/dlambda)`` into the system of :func:`pigfem.fem.newton.newton`;
:class:`BorderedMatrix` keeps its Jacobian in blocks and solves it with one factorization of
``K``; :func:`secant_predictor` starts each step on the secant of the last two states.
"""

from __future__ import annotations

import numpy as np
from scipy import sparse

from pigfem.core.errors import ConvergenceError
from pigfem.fem.newton import _takes_tangent

__all__ = ["BorderedMatrix", "bordered", "secant_predictor"]


class BorderedMatrix:
    """The bordered Jacobian ``[[K, b], [e_k^T, 0]]`` of displacement control, kept in blocks.

    Parameters
    ----------
    K : scipy.sparse matrix
        Tangent stiffness on the reduced unknowns.
    b : numpy.ndarray
        ``dr/dlambda``, the load pattern's column.
    k : int
        Index of the controlled unknown.

    Notes
    -----
    :meth:`solve` eliminates the border with one LU factorization of ``K`` and two
    back-substitutions, ``K a = r``, ``K v = b``:

    .. math:: \\Delta\\lambda = \frac{a_k - c}{v_k}, \\qquad \\Delta q = a - v \\Delta\\lambda

    for the right-hand side ``(r, c)``. Where ``K`` is singular or ``v_k`` vanishes (at a
    limit point of the controlled displacement itself) it solves the assembled bordered
    matrix instead, which stays regular at load limit points.
    """

    def __init__(self, K, b, k: int):
        self.K, self.b, self.k = K, np.asarray(b, dtype=float), int(k)
        self.shape = (K.shape[0] + 1, K.shape[1] + 1)

    def tocsc(self):
        """The assembled bordered matrix (CSC)."""
        n = self.K.shape[0]
        ek = sparse.csr_matrix(([1.0], ([0], [self.k])), shape=(1, n))
        return sparse.bmat([[self.K, self.b[:, None]], [ek, None]], format="csc")

    def solve(self, rhs):
        """``x`` of ``J x = rhs`` (see the class notes)."""
        from pigfem.fem.linsolve import factorize

        r, c = rhs[:-1], float(rhs[-1])
        try:
            lu = factorize(self.K)
            a = lu.solve(r)
            v = lu.solve(self.b)
        except ConvergenceError:
            return None
        vk = v[self.k]
        if not (np.all(np.isfinite(a)) and np.all(np.isfinite(v))):
            return None
        if abs(vk) <= _BORDER_PIVOT * np.max(np.abs(v)):
            return None
        dlam = (a[self.k] - c) / vk
        return np.append(a - v * dlam, dlam)


#: a border pivot ``v_k`` below this fraction of ``max |v|``: the controlled displacement does
#: not respond to the load, so the block elimination would divide by round-off
_BORDER_PIVOT = 1e-12


def bordered(system, k: int, length: float):
    """Displacement control of unknown ``k``: ``make(target)`` for :func:`continuation`.

    Parameters
    ----------
    system : callable
        ``system(q, lam) -> (r, K, dr/dlam, rnorm)`` at unknowns ``q`` and load factor; if it
        takes a third argument ``tangent`` it may return ``None`` for ``K`` and ``dr/dlam``
        when that is False (a residual-only evaluation).
    k : int
        Index of the controlled unknown in ``q``.
    length : float
        Length scale of the constraint residual ``q_k - target`` [m].

    Returns
    -------
    callable
        ``make(target) -> fun(z)`` on ``z = (q, lam)``.

    Notes
    -----
    Bordered Newton system (Crisfield, Non-linear FE Analysis of Solids and Structures,
    Vol. 1, 1991, Sec. 9.2), nonsingular at load limit points:

    .. math:: \\begin{bmatrix} K & \\partial_\\lambda r \\\\ e_k^T & 0 \\end{bmatrix}
              \\begin{bmatrix} \\Delta q \\\\ \\Delta\\lambda \\end{bmatrix}
              = -\\begin{bmatrix} r \\\\ q_k - \\bar u \\end{bmatrix}
    """

    lazy = _takes_tangent(system)

    def make(target):
        def fun(z, tangent=True):
            q, lam = z[:-1], z[-1]
            r, K, dr, rn = system(q, lam, tangent) if lazy else system(q, lam)
            c = q[k] - target
            J = BorderedMatrix(K, dr, k) if tangent else None
            return np.append(r, c), J, max(rn, abs(c) / length)

        return fun

    return make


def secant_predictor(k: int):
    """Predictor along the secant of the last two converged states of the control ``q_k``.

    Without two distinct states it returns the last state unchanged: the first bordered
    Newton iteration from there is the tangent predictor (the constraint ``q_k = target``
    is met by a linearized step of the whole body, not by moving one unknown alone, which
    would kink the mesh around it).
    """

    def predict(z, t_old, t_new, history):
        if len(history) < 2 or history[-1][0] == history[-2][0]:
            return z
        (ta, za), (tb, zb) = history[-2], history[-1]
        return zb + (zb - za) * (t_new - tb) / (tb - ta)

    return predict
