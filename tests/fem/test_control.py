"""Displacement control (pigfem.fem.control): the bordered system, its solve, the predictor."""

import numpy as np
from scipy import sparse

from pigfem.fem.control import BorderedMatrix, secant_predictor
from pigfem.fem.newton import continuation, sparse_solve

#: the bordered block elimination and the assembled solve differ only by round-off
BORDER_RTOL = 1e-10


def _spd(n, seed=0):
    rng = np.random.default_rng(seed)
    a = rng.standard_normal((n, n))
    return sparse.csr_matrix(a @ a.T + n * np.eye(n)), rng


def test_bordered_block_elimination_equals_the_assembled_solve():
    K, rng = _spd(6)
    b, rhs = rng.standard_normal(6), rng.standard_normal(7)
    J = BorderedMatrix(K, b, 2)
    x = J.solve(rhs)
    ref = np.linalg.solve(J.tocsc().toarray(), rhs)
    np.testing.assert_allclose(x, ref, rtol=BORDER_RTOL, atol=BORDER_RTOL * np.abs(ref).max())
    np.testing.assert_allclose(sparse_solve(J, rhs), ref, rtol=BORDER_RTOL, atol=0)


def test_bordered_falls_back_where_the_block_elimination_is_ill_posed():
    # a singular K (a load limit point) with a regular bordered matrix
    K = sparse.csr_matrix(np.diag([2.0, 0.0, 1.0]))
    b = np.array([0.0, 1.0, 0.0])
    J = BorderedMatrix(K, b, 1)
    rhs = np.array([1.0, 2.0, 3.0, 4.0])
    assert J.solve(rhs) is None
    ref = np.linalg.solve(J.tocsc().toarray(), rhs)
    np.testing.assert_allclose(sparse_solve(J, rhs), ref, rtol=BORDER_RTOL, atol=0)


def test_continuation_predicts_across_paths_from_given_history():
    """With two earlier states of a linear path the secant predictor is exact."""

    def make(t):
        def fun(z):
            r = np.array([z[0] - t, z[1] - 2.0 * z[0]])
            return r, sparse.csr_matrix([[1.0, 0.0], [-2.0, 1.0]]), float(np.abs(r).max())

        return fun

    hist = [(1.0, np.array([1.0, 2.0])), (2.0, np.array([2.0, 4.0]))]
    path = continuation(
        make, hist[-1][1], 2.0, 3.0, predictor=secant_predictor(0), history=hist[:-1]
    )
    assert path.parameter == 3.0
    np.testing.assert_allclose(path.z, [3.0, 6.0], rtol=0, atol=1e-15)
    # the prediction was the solution: Newton needed no correction
    assert [s.iterations for s in path.steps] == [0]
    # without two states the predictor keeps the last one (the bordered Newton's first
    # iteration is then the tangent step)
    z = np.array([1.0, 2.0])
    assert secant_predictor(0)(z, 1.0, 5.0, [(1.0, z)]) is z
