"""The smallest eigenvalues of the harmonic tangents of one state: is it stable, in which n.

For each harmonic ``n`` the generalized eigenproblem ``K_n phi = lambda M phi`` on the free
amplitudes, with ``M`` the displacement mass matrix ``int U . U r dA`` (zero on the pressure
of the mixed form), is solved for its eigenvalues nearest zero by sparse shift-invert
(``scipy.sparse.linalg.eigsh``) around a small negative shift; one factorization of
``K_n - sigma M`` serves the Lanczos iteration and counts the negative eigenvalues (LDL^T,
Sylvester's law of inertia; or their parity from the sign of an LU's determinant), so a
negative eigenvalue far from zero is not missed.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import qdldl
from scipy import sparse
from scipy.sparse.csgraph import connected_components
from scipy.sparse.linalg import LinearOperator, eigsh, splu

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.fem.buckling.harmonic import HarmonicForms
from pigfem.fem.buckling.supports import constraint_map

__all__ = ["HarmonicEigen", "StabilityCheck"]

#: shift sigma = -SHIFT mu / L^2: far below the smallest physical eigenvalue of a disk or a
#: plate with t/L >= 1e-3 (bending, ~ mu (t/L)^2 / L^2), large enough that K - sigma M of a
#: free body (exact zero modes) factorizes
SHIFT = 1e-7
#: eigenvalues computed per harmonic: the smallest (a far negative one is counted by the
#: inertia of the factorization)
EIGENVALUES = 1
#: ARPACK relative tolerance: the eigenvalues are tracked to sign changes and interpolated
#: to their zero, 1e-9 is far below the oversize resolution
ARPACK_TOL = 1e-9
#: an LDL^T is used when it solves a probe to this relative residual (no pivoting: an
#: indefinite matrix near a singular point can lose digits; SuperLU takes over then)
LDL_RTOL = 1e-6
#: constraint maps and LDL^T orderings kept (three support classes x a few contact sets)
_CACHE_SIZE = 9


@dataclass(frozen=True)
class HarmonicEigen:
    """Smallest eigenvalues of ``K_n`` at one state.

    ``eigenvalues`` are dimensionless, :math:`\\hat\\lambda = \\lambda L^2 / \\mu` (``L`` the
    largest radius of the mesh, ``mu`` the shear modulus), ascending. ``odd_negative`` is
    True when ``K_n`` has an odd number of negative eigenvalues; ``negative_count`` is their
    number (from the LDL^T factors by Sylvester's law of inertia; None where only the sign
    of the determinant of an LU is known). ``mode`` is the eigenvector of the smallest (all
    harmonic DOFs).
    """

    n: int
    eigenvalues: np.ndarray
    odd_negative: bool
    mode: np.ndarray | None = field(default=None, repr=False)
    negative_count: int | None = None

    @property
    def smallest(self) -> float:
        return float(self.eigenvalues[0])

    @property
    def stable(self) -> bool:
        """No negative eigenvalue among those computed, none (or an even count) overall."""
        if self.negative_count is not None:
            return self.smallest > 0.0 and self.negative_count == 0
        return self.smallest > 0.0 and not self.odd_negative


def _permutation_sign(perm) -> int:
    n = perm.size
    graph = sparse.csr_matrix((np.ones(n), (np.arange(n), perm)), shape=(n, n))
    cycles = connected_components(graph, directed=True, connection="weak")[0]
    return -1 if (n - cycles) % 2 else 1


class StabilityCheck:
    """Smallest eigenvalues of the harmonic tangents of states of one problem.

    Parameters
    ----------
    problem : pigfem.fem.solid.SolidProblem
        Axisymmetric problem.
    supports : sequence of Support or AxisRegularity
        Held harmonic amplitudes (:mod:`pigfem.fem.buckling.supports`).
    eigenvalues : int
        Eigenvalues per harmonic.

    Examples
    --------
    The free, unloaded annulus has two zero modes for n = 1 (lateral translation, tilt):

    >>> import numpy as np
    >>> from skfem import MeshTri
    >>> from pigfem.core.materials import Hencky
    >>> from pigfem.fem.solid import SolidProblem
    >>> mesh = MeshTri.init_tensor(np.linspace(1.0, 2.0, 5), [-0.1, 0.0, 0.1])
    >>> check = StabilityCheck(SolidProblem(mesh, Hencky(1e6, 0.3)), eigenvalues=3)
    >>> (e,) = check.check(np.zeros(check.forms.nd), [1])
    >>> int(np.sum(np.abs(e.eigenvalues) < 1e-8))
    2
    """

    def __init__(self, problem, supports: Sequence = (), *, eigenvalues: int = EIGENVALUES):
        if int(eigenvalues) < 1:
            raise InputError("eigenvalues must be >= 1")
        self.forms = HarmonicForms(problem)
        self.supports = tuple(supports)
        self.k = int(eigenvalues)
        self.length = float(problem.mesh.p[0].max())
        self.scale = float(problem.model.shear_modulus) / self.length**2
        self._np = problem.forms.np
        self._maps: dict = {}
        self._ldl: dict = {}

    def check(
        self,
        x,
        harmonics: Sequence[int],
        *,
        held=None,
        extra=None,
        modes: bool = False,
    ) -> tuple[HarmonicEigen, ...]:
        """Smallest eigenvalues of ``K_n`` at state ``x`` for each ``n`` in ``harmonics``.

        Parameters
        ----------
        x : numpy.ndarray
            Converged state of the problem (full DOF vector) [m, Pa].
        harmonics : sequence of int
            Harmonics ``n >= 0``.
        held : array_like of int, optional
            Further harmonic DOFs held at zero at this state (contact nodes).
        extra : numpy.ndarray, optional
            Diagonal stiffness [N/m] on the harmonic DOFs (the wall's curvature term).
        modes : bool
            Keep the eigenvector of the smallest eigenvalue.

        Raises
        ------
        ConvergenceError
            When the Lanczos iteration or the factorization fails.
        """
        tangent = self.forms.at(x, extra=extra)
        reduced: dict = {}
        out = []
        for n in harmonics:
            n = int(n)
            if n < 0:
                raise InputError(f"harmonic n must be >= 0, got {n}")
            key = self._map_key(n, held)
            if key not in reduced:
                # K_n = K_a + n K_b + n^2 K_c: reduce the three parts once per support class
                T, sel = self._map(n, held)
                parts = [self._reduce(P, T, sel).tocsc() for P in tangent.parts()]
                reduced[key] = (T, parts, self._reduce(self.forms.mass, T, sel).tocsc())
            T, (a, b, c), Mr = reduced[key]
            out.append(self._eigen(n, a + n * b + (n * n) * c, Mr, T, modes, key))
        return tuple(out)

    @staticmethod
    def _reduce(K, T, sel):
        if sel is not None:
            return K[sel][:, sel].tocsr()
        return (T.T @ K @ T).tocsr()

    @staticmethod
    def _map_key(n, held):
        # the supports distinguish n = 0, 1 and >= 2 only; the held DOFs change per state
        return (min(n, 2), None if held is None else np.asarray(held).tobytes())

    def _map(self, n, held):
        key = self._map_key(n, held)
        if key not in self._maps:
            if len(self._maps) > _CACHE_SIZE:
                self._maps.clear()
                self._ldl.clear()
            T = constraint_map(self.forms, self.supports, n, held)
            # a pure selection (no ties) reduces by slicing
            rows, cols = T.nonzero()
            order = np.argsort(cols)
            sel = rows[order] if np.all(T.data == 1.0) and rows.size == T.shape[1] else None
            self._maps[key] = (T, sel)
        return self._maps[key]

    def _factor(self, A, key):
        """Solve and the number of negative eigenvalues of ``A`` (None: only the parity).

        LDL^T (QDLDL, the ordering kept per constraint map) gives the inertia exactly by
        Sylvester's law; where it breaks down or loses accuracy, SuperLU gives the parity of
        the negative count from the sign of the determinant.
        """
        upper = sparse.triu(A, format="csc")
        solver = self._ldl.get(key)
        try:
            if solver is None or solver[1] != upper.nnz:
                solver = (qdldl.Solver(upper, upper=True), upper.nnz)
            else:
                solver[0].update(upper, upper=True)
            self._ldl[key] = solver
            d = solver[0].factors()[1]
            probe = np.random.default_rng(1).standard_normal(A.shape[0])
            y = solver[0].solve(probe)
            if np.all(np.isfinite(y)) and np.linalg.norm(
                A @ y - probe
            ) <= LDL_RTOL * np.linalg.norm(probe):
                return solver[0].solve, int(np.sum(d < 0)) - self._np, None
        except (RuntimeError, ValueError):
            self._ldl.pop(key, None)
        try:
            lu = splu(A.tocsc())
        except RuntimeError as exc:
            raise ConvergenceError(f"K_n - sigma M is singular ({exc})") from None
        sign = _permutation_sign(lu.perm_r) * _permutation_sign(lu.perm_c)
        sign *= int(np.prod(np.sign(lu.U.diagonal())))
        # the mixed form's pressure block adds one negative eigenvalue per pressure DOF
        return lu.solve, None, (sign < 0) != (self._np % 2 == 1)

    def _eigen(self, n, K, M, T, modes, key):
        sigma = -SHIFT * self.scale
        try:
            solve, negatives, odd = self._factor(K - sigma * M, key)
        except ConvergenceError as exc:
            raise ConvergenceError(f"harmonic n={n}: {exc.reason}") from None
        if negatives is not None:
            odd = negatives % 2 == 1
        size = K.shape[0]
        k = min(self.k, size - self._np - 1)
        op = LinearOperator(K.shape, matvec=solve, dtype=float)
        # a fixed start vector: the same state gives the same eigenvalues, run after run
        v0 = np.random.default_rng(0).standard_normal(size)
        try:
            vals, vecs = eigsh(
                K,
                k=max(k, 1),
                M=M,
                sigma=sigma,
                OPinv=op,
                tol=ARPACK_TOL,
                v0=v0,
                ncv=min(size - 1, 2 * max(k, 1) + 4),
            )
        except Exception as exc:  # ARPACK raises its own error types
            raise ConvergenceError(
                f"harmonic n={n}: eigenvalue iteration failed ({exc})"
            ) from None
        order = np.argsort(vals)
        vals, vecs = vals[order], vecs[:, order]
        mode = np.asarray(T @ vecs[:, 0]) if modes else None
        return HarmonicEigen(n, vals / self.scale, bool(odd), mode, negatives)
