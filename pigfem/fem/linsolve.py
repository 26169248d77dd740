"""Sparse direct solves of Newton systems: LDL^T for symmetric tangents, LU otherwise.

A hyperelastic body under dead loads has a symmetric tangent, in the displacement and in the
mixed u/p form (there it is quasi-definite: the pressure block is negative definite). Such a
matrix is factorized as :math:`P^T K P = L D L^T` by QDLDL (Stellato, Banjac, Goulart et al.,
the LDL^T of the OSQP solver) with an approximate minimum degree ordering, about three times
faster than a general sparse LU of the same matrix; and since the pattern of a tangent is
fixed per mesh, the ordering and the elimination tree are computed once and only the numeric
factorization is repeated. A matrix that is not symmetric (Coulomb friction, follower
loads), whose LDL^T breaks down (a zero pivot at a singular point) or whose solution does
not reproduce the right-hand side goes to SuperLU as before, so the result never depends on
the fast path being taken.
"""

from __future__ import annotations

import threading
import warnings

import numpy as np
from scipy import sparse
from scipy.sparse import linalg as spla

from pigfem.core.errors import ConvergenceError

__all__ = ["Factorization", "SymmetricPattern", "factorize", "ldl_refactor"]


def ldl_refactor(solver, upper):
    """The LDL^T of a matrix given by its upper triangle, reusing a solver's analysis.

    Parameters
    ----------
    solver : qdldl.Solver or None
        A solver of a matrix with the same pattern (its AMD ordering and elimination tree
        are kept, only the numeric factorization is repeated), or None to analyse anew.
    upper : scipy.sparse.csc_matrix
        Upper triangle of the symmetric matrix, diagonal included.

    Returns
    -------
    qdldl.Solver
        The solver holding the new factorization.

    Raises
    ------
    RuntimeError, ValueError
        On a zero pivot (QDLDL); ``solver`` is then unusable and must be replaced.
    """
    import qdldl

    if solver is None:
        return qdldl.Solver(upper, upper=True)
    solver.update(upper, upper=True)
    return solver


#: a matrix is symmetric when ``max |K - K^T| <= SYMMETRY_RTOL max |K|``: the element
#: matrices are summed in different orders on the two sides of the diagonal, so a
#: symmetric tangent agrees with its transpose to a few round-offs, while the friction
#: coupling of a Coulomb contact is of the order of ``mu`` times the contact stiffness
SYMMETRY_RTOL = 1e-11
#: an LDL^T solution is accepted when ``|K x - b| <= SOLVE_RTOL |b|``: without pivoting the
#: factorization of an indefinite matrix (past a limit point) can lose digits; the LU
#: takes over where it loses more than this
SOLVE_RTOL = 1e-8
#: the symbolic analyses kept (one per distinct pattern: the disk's tangent, its bordered
#: fallback, a second model in the same process)
_CACHE_SIZE = 4


class SymmetricPattern:
    """Index maps of one CSR pattern: its transpose and its upper triangle in CSC order.

    Parameters
    ----------
    K : scipy.sparse.csr_matrix
        A matrix with the pattern (sorted indices); only its structure is read.

    Attributes
    ----------
    transpose : numpy.ndarray or None
        Index of the transposed entry of every stored entry (None: the pattern is not
        structurally symmetric).
    has_diagonal : bool
        Every diagonal entry is stored.
    """

    def __init__(self, K: sparse.csr_matrix):
        n = K.shape[0]
        self.indptr = K.indptr.copy()
        self.indices = K.indices.copy()
        rows = np.repeat(np.arange(n), np.diff(K.indptr))
        cols = K.indices
        key = rows.astype(np.int64) * n + cols
        tkey = cols.astype(np.int64) * n + rows
        order = np.argsort(key)
        pos = np.searchsorted(key[order], tkey)
        pos = np.minimum(pos, key.size - 1)
        found = key[order][pos] == tkey
        # a structurally unsymmetric pattern is never taken as symmetric
        self.symmetric_pattern = bool(found.all())
        self.transpose = order[pos] if self.symmetric_pattern else None
        # the upper triangle of a symmetric matrix in CSC is its lower triangle in CSR,
        # read row by row: column j of triu(K) holds K[j, i] for i <= j
        lower = cols <= rows
        self.lower = np.flatnonzero(lower)
        counts = np.bincount(rows[lower], minlength=n)
        self.upper_indptr = np.concatenate([[0], np.cumsum(counts)]).astype(np.int32)
        self.upper_indices = cols[lower].astype(np.int32)
        self.has_diagonal = bool(np.count_nonzero(cols == rows) == n)
        self.shape = K.shape

    def matches(self, K) -> bool:
        return (
            K.shape == self.shape
            and K.indptr.size == self.indptr.size
            and K.indices.size == self.indices.size
            and np.array_equal(K.indptr, self.indptr)
            and np.array_equal(K.indices, self.indices)
        )

    def upper(self, data) -> sparse.csc_matrix:
        """Upper triangle (CSC) of the symmetric matrix with ``data`` on this pattern."""
        return sparse.csc_matrix(
            (data[self.lower], self.upper_indices, self.upper_indptr), shape=self.shape
        )


class _Symbolic:
    """A pattern and the QDLDL solver whose ordering belongs to it."""

    def __init__(self, pattern: SymmetricPattern):
        self.pattern = pattern
        self.solver = None
        # bumped at every numeric factorization: a Factorization holding an older one
        # refactorizes its own matrix before it solves
        self.version = 0


_symbolic: list[_Symbolic] = []
#: the cached solvers are shared: threads of one process (a threaded Dask worker) take
#: turns to factorize and solve with them
_LOCK = threading.RLock()


def _cached(K) -> _Symbolic | None:
    for entry in _symbolic:
        if entry.pattern.matches(K):
            return entry
    return None


def _lookup(K) -> _Symbolic:
    entry = _cached(K)
    if entry is not None:
        return entry
    entry = _Symbolic(SymmetricPattern(K))
    _symbolic.insert(0, entry)
    del _symbolic[_CACHE_SIZE:]
    return entry


class Factorization:
    """A factorized sparse matrix: ``solve(b)`` for one or more right-hand sides.

    Parameters
    ----------
    K : scipy.sparse matrix
        Square, nonsingular (any unit).
    symmetric : bool or None
        ``None`` (default) tests the values; ``False`` goes straight to the LU.

    Attributes
    ----------
    method : str
        ``"ldl"`` (QDLDL, reused ordering) or ``"lu"`` (SuperLU, COLAMD ordering).

    Notes
    -----
    For a symmetric ``K`` with every diagonal entry stored,

    .. math:: P^T K P = L D L^T, \\qquad x = P L^{-T} D^{-1} L^{-1} P^T b ,

    with the permutation ``P`` (approximate minimum degree) and the elimination tree
    computed at the first matrix of a pattern and reused (Davis, Direct Methods for Sparse
    Linear Systems, SIAM 2006, Ch. 4 and 7), and one step of iterative refinement with the
    residual ``b - K x`` (Higham, Accuracy and Stability of Numerical Algorithms, 2002,
    Ch. 12), since the factorization does not pivot. Otherwise ``K = P_r^T L U P_c^T`` by SuperLU.

    Examples
    --------
    >>> import numpy as np
    >>> from scipy import sparse
    >>> from pigfem.fem.linsolve import Factorization
    >>> K = sparse.csr_matrix(np.array([[4.0, 1.0], [1.0, 3.0]]))
    >>> f = Factorization(K)
    >>> f.method, np.round(f.solve(np.array([1.0, 2.0])), 6).tolist()
    ('ldl', [0.090909, 0.636364])
    """

    def __init__(self, K, symmetric: bool | None = None):
        K = sparse.csr_matrix(K) if not sparse.isspmatrix_csr(K) else K
        if not K.has_sorted_indices:
            K = K.sorted_indices()
        if K.shape[0] != K.shape[1]:
            raise ValueError(f"a square matrix is needed, got shape {K.shape}")
        self.K = K
        self.method = "lu"
        self._ldl = None
        self._lu = None
        if symmetric is not False:
            with _LOCK:
                self._ldl = self._try_ldl(K, symmetric)
            if self._ldl is not None:
                self.method = "ldl"
                self._version = self._ldl.version
        if self._ldl is None:
            self._lu = self._factor_lu(K)

    @staticmethod
    def _try_ldl(K, symmetric, entry=None):
        try:
            import qdldl  # noqa: F401
        except ImportError:  # a broken install: the LU still solves everything
            return None

        if entry is None and symmetric is None and _cached(K) is None:
            # a pattern not seen before (a contact active set): test the values directly, so
            # that a matrix that is not symmetric (friction) builds no index maps
            scale = float(np.max(np.abs(K.data))) if K.data.size else 0.0
            if not (scale > 0.0 and np.isfinite(scale)):
                return None
            skew = abs(K - K.T)
            if skew.nnz and float(skew.max()) > SYMMETRY_RTOL * scale:
                return None
            symmetric = True
        entry = _lookup(K) if entry is None else entry
        pat = entry.pattern
        if not (pat.symmetric_pattern and pat.has_diagonal):
            return None
        data = K.data
        if symmetric is None:
            scale = float(np.max(np.abs(data))) if data.size else 0.0
            if scale == 0.0 or not np.isfinite(scale):
                return None
            if float(np.max(np.abs(data - data[pat.transpose]))) > SYMMETRY_RTOL * scale:
                return None
        upper = pat.upper(data)
        try:
            entry.solver = ldl_refactor(entry.solver, upper)
        except (RuntimeError, ValueError):
            # a zero pivot: the solver object is left unusable, rebuild it next time
            entry.solver = None
            entry.version += 1
            return None
        entry.version += 1
        return entry

    @staticmethod
    def _factor_lu(K):
        with warnings.catch_warnings():
            warnings.simplefilter("error", spla.MatrixRankWarning)
            try:
                return spla.splu(K.tocsc())
            except (RuntimeError, spla.MatrixRankWarning) as exc:
                raise ConvergenceError(f"singular tangent matrix ({exc})") from None

    def solve(self, b) -> np.ndarray:
        """``x`` of ``K x = b``; ``b`` of shape ``(n,)`` [units of ``K x``]."""
        b = np.asarray(b, dtype=float)
        with _LOCK:
            x = self._solve_ldl(b)
        if x is not None:
            return x
        x = self._lu.solve(b)
        if not np.all(np.isfinite(x)):
            raise ConvergenceError("singular tangent matrix (non-finite correction)")
        return x

    def _solve_ldl(self, b):
        """The LDL^T solution, or None (and the LU made) where there is none to trust."""
        if self._ldl is not None and self._ldl.version != self._version:
            # another matrix of this pattern was factorized since: factorize this one again
            entry = self._try_ldl(self.K, True, self._ldl)
            self._ldl = entry
            if entry is None:
                self.method = "lu"
                self._lu = self._factor_lu(self.K)
            else:
                self._version = entry.version
        if self._ldl is not None:
            solver = self._ldl.solver
            x = solver.solve(b)
            # one step of iterative refinement: without pivoting the LDL^T of an
            # ill-conditioned (nearly incompressible) tangent loses digits a partially
            # pivoted LU keeps; a residual and one more back-substitution win them back
            x += solver.solve(b - self.K @ x)
            rb = float(np.linalg.norm(b))
            if np.all(np.isfinite(x)) and np.linalg.norm(self.K @ x - b) <= SOLVE_RTOL * rb:
                return x
            # the LDL^T lost accuracy (an indefinite matrix near a singular point)
            self._ldl = None
            self.method = "lu"
            self._lu = self._factor_lu(self.K)
        return None


def factorize(K, symmetric: bool | None = None) -> Factorization:
    """Factorize ``K`` once for several solves (see :class:`Factorization`).

    Parameters
    ----------
    K : scipy.sparse matrix
        Square, nonsingular (any unit).
    symmetric : bool or None
        ``None`` tests the values; ``False`` skips the LDL^T.

    Returns
    -------
    Factorization

    Examples
    --------
    >>> import numpy as np
    >>> from scipy import sparse
    >>> from pigfem.fem.linsolve import factorize
    >>> f = factorize(sparse.csr_matrix(np.array([[2.0, 1.0], [0.0, 1.0]])))
    >>> f.method, f.solve(np.array([3.0, 1.0])).tolist()
    ('lu', [1.0, 1.0])
    """
    return Factorization(K, symmetric)
