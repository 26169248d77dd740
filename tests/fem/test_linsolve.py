"""LDL^T of symmetric tangents with reused orderings, LU for everything else."""

import numpy as np
import pytest
from scipy import sparse

from pigfem.core.errors import ConvergenceError
from pigfem.fem.linsolve import SOLVE_RTOL, Factorization, factorize

#: a direct solve of a well-conditioned system of this size reproduces b to round-off
ROUNDOFF = 1e-10


def _laplacian(n, shift=0.0):
    main = np.full(n, 2.0 + shift)
    off = -np.ones(n - 1)
    return sparse.diags([off, main, off], [-1, 0, 1], format="csr")


def _residual(K, x, b):
    return np.linalg.norm(K @ x - b) / np.linalg.norm(b)


def test_symmetric_positive_definite_uses_ldl():
    K = _laplacian(200, 0.1)
    b = np.linspace(1.0, 2.0, 200)
    f = factorize(K)
    assert f.method == "ldl"
    assert _residual(K, f.solve(b), b) < ROUNDOFF


def test_quasi_definite_saddle_point_uses_ldl():
    # the mixed u/p structure: [[A, B^T], [B, -C]] with A, C positive definite
    A = _laplacian(60, 0.5)
    B = sparse.random(20, 60, density=0.2, random_state=1, format="csr")
    C = sparse.identity(20, format="csr") * 1e-3
    K = sparse.bmat([[A, B.T], [B, -C]], format="csr")
    b = np.ones(80)
    f = Factorization(K)
    assert f.method == "ldl"
    assert _residual(K, f.solve(b), b) < ROUNDOFF


def test_unsymmetric_goes_to_lu():
    K = _laplacian(50).tolil()
    K[3, 4] += 0.3  # a friction-like coupling on one side only
    K = K.tocsr()
    b = np.ones(50)
    f = factorize(K)
    assert f.method == "lu"
    assert _residual(K, f.solve(b), b) < ROUNDOFF


def test_forced_lu_matches_ldl():
    K = _laplacian(100, 0.2)
    b = np.arange(100.0)
    x_ldl = factorize(K).solve(b)
    x_lu = factorize(K, symmetric=False).solve(b)
    assert np.allclose(x_ldl, x_lu, rtol=1e-10, atol=ROUNDOFF * np.abs(x_lu).max())


def test_zero_pivot_falls_back_to_lu():
    # symmetric and nonsingular, but its stored diagonal is zero: no LDL^T without pivoting
    K = sparse.csr_matrix((np.array([0.0, 1.0, 1.0, 0.0]), ([0, 0, 1, 1], [0, 1, 0, 1])))
    f = factorize(K)
    assert f.method == "lu"
    assert np.allclose(f.solve(np.array([1.0, 2.0])), [2.0, 1.0], atol=ROUNDOFF)


def test_singular_matrix_is_a_convergence_error():
    K = sparse.csr_matrix(np.array([[1.0, 1.0], [1.0, 1.0]]))
    with pytest.raises(ConvergenceError, match="singular"):
        factorize(K).solve(np.array([1.0, 0.0]))


def test_reused_ordering_keeps_each_factorization_its_own_matrix():
    # the second matrix of the same pattern refactorizes the shared symbolic solver; the
    # first factorization must still solve its own matrix
    K1, K2 = _laplacian(80, 0.1), _laplacian(80, 3.0)
    b = np.ones(80)
    f1 = factorize(K1)
    f2 = factorize(K2)
    assert f1.method == f2.method == "ldl"
    assert _residual(K2, f2.solve(b), b) < ROUNDOFF
    assert _residual(K1, f1.solve(b), b) < ROUNDOFF
    assert _residual(K2, f2.solve(b), b) < ROUNDOFF


def test_solve_tolerance_is_far_above_roundoff():
    assert ROUNDOFF < SOLVE_RTOL < 1e-6


def test_threads_sharing_one_pattern_each_solve_their_own_matrix():
    from concurrent.futures import ThreadPoolExecutor

    b = np.ones(300)

    def work(shift):
        K = _laplacian(300, shift)
        worst = 0.0
        for _ in range(20):
            worst = max(worst, _residual(K, factorize(K).solve(b), b))
        return worst

    with ThreadPoolExecutor(4) as pool:
        worst = list(pool.map(work, [0.1, 0.5, 1.0, 2.0]))
    assert max(worst) < ROUNDOFF
