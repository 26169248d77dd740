"""The harmonic tangents on the free amplitudes of one support class, on one pattern.

``K_n = K_a + n K_b + n^2 K_c`` and the mass ``M`` of :class:`HarmonicForms` share one CSR
pattern. A constraint map ``U = T q`` whose rows hold at most one entry (a selection, or
the ties ``U_t = -U_r`` of the axis) sends every stored entry of that pattern to at most one
entry of ``T^T K T``, so the reduction is a gather (or a weighted ``bincount``) of the data
arrays, computed once per map; ``K_n - sigma M`` of every harmonic is then one vectorized
sum of four reduced data arrays, and its upper triangle (for the LDL^T) a fixed index
selection. The LDL^T keeps its ordering and elimination tree per map (the pattern does not
change with ``n`` or the state), so each harmonic costs one numeric factorization.
"""

from __future__ import annotations

import numpy as np
from scipy import sparse

from pigfem.fem.linsolve import SymmetricPattern, ldl_refactor

__all__ = ["ReducedPattern"]


class ReducedPattern:
    """``T^T (.) T`` of data arrays on the pattern of the harmonic forms, and their LDL^T.

    Parameters
    ----------
    indptr, indices : numpy.ndarray
        CSR structure of the harmonic forms (sorted, symmetric, every diagonal stored).
    T : scipy.sparse.csr_matrix
        Constraint map ``(ndofs, nfree)`` with at most one entry per row.

    Notes
    -----
    For a row ``i`` of ``T`` with its one entry ``T_{iI} = w_i``, the stored entry
    :math:`K_{ij}` adds :math:`w_i w_j K_{ij}` to :math:`(T^T K T)_{IJ}`; entries of held
    rows (no entry) drop out. The upper triangle in CSC order is the lower triangle in CSR
    order of the symmetric reduced pattern (Davis, Direct Methods for Sparse Linear
    Systems, SIAM 2006, Sec. 2.2), so it needs no transpose or sort per harmonic.

    Examples
    --------
    >>> import numpy as np
    >>> from scipy import sparse
    >>> K = sparse.csr_matrix(np.array([[2.0, 1.0, 0.0], [1.0, 3.0, 1.0], [0.0, 1.0, 4.0]]))
    >>> T = sparse.csr_matrix(np.array([[1.0, 0.0], [0.0, 0.0], [0.0, 1.0]]))
    >>> red = ReducedPattern(K.indptr, K.indices, T)
    >>> red.matrix(red.reduce(K.data)).toarray().tolist()
    [[2.0, 0.0], [0.0, 4.0]]
    """

    def __init__(self, indptr, indices, T):
        T = sparse.csr_matrix(T)
        n_full, m = T.shape
        if np.any(np.diff(T.indptr) > 1):
            raise ValueError("the constraint map has a row with more than one entry")
        owner = -np.ones(n_full, dtype=np.int64)
        weight = np.zeros(n_full)
        has = np.diff(T.indptr) == 1
        owner[has] = T.indices[T.indptr[:-1][has]]
        weight[has] = T.data[T.indptr[:-1][has]]
        rows = np.repeat(np.arange(n_full), np.diff(indptr))
        I, J = owner[rows], owner[indices]
        valid = (I >= 0) & (J >= 0)
        self._entries = np.flatnonzero(valid)
        lin = I[valid] * m + J[valid]
        nonzeros, slot = np.unique(lin, return_inverse=True)
        w = weight[rows[valid]] * weight[indices[valid]]
        self.shape = (m, m)
        self.nnz = int(nonzeros.size)
        self.indices = (nonzeros % m).astype(np.int32)
        self.indptr = np.concatenate(
            [[0], np.cumsum(np.bincount(nonzeros // m, minlength=m))]
        ).astype(np.int32)
        # a pure selection (each reduced entry from one stored entry, weight 1): a gather
        self._gather = self.nnz == slot.size and bool(np.all(w == 1.0))
        if self._gather:
            self._entries = self._entries[np.argsort(slot)]
        self._slot, self._w = slot, w
        # the transpose and upper-triangle index maps of the reduced pattern, as the solver's
        self._pattern = SymmetricPattern(self.matrix(np.zeros(self.nnz)))
        self.solver = None

    @property
    def transpose(self) -> np.ndarray:
        """Index of the transposed entry of every reduced entry (the pattern is symmetric)."""
        return self._pattern.transpose

    def reduce(self, data) -> np.ndarray:
        """Reduced data of a matrix given by its data on the full pattern."""
        data = np.asarray(data)
        if self._gather:
            return data[self._entries]
        return np.bincount(self._slot, weights=self._w * data[self._entries], minlength=self.nnz)

    def matrix(self, data) -> sparse.csr_matrix:
        """The reduced matrix of reduced ``data`` (CSR)."""
        return sparse.csr_matrix((data, self.indices, self.indptr), shape=self.shape)

    def upper(self, data) -> sparse.csc_matrix:
        """Upper triangle (CSC) of the symmetric reduced matrix of ``data``."""
        return self._pattern.upper(data)

    def factor(self, data):
        """LDL^T of the reduced matrix of ``data`` with the kept ordering: ``(solve, d)``.

        Raises ``RuntimeError`` or ``ValueError`` (QDLDL) on a zero pivot; the solver is then
        rebuilt at the next call.
        """
        upper = self.upper(data)
        try:
            self.solver = ldl_refactor(self.solver, upper)
        except (RuntimeError, ValueError):
            self.solver = None
            raise
        return self.solver.solve, self.solver.factors()[1]
