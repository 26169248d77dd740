"""Supports, constraint maps, the eigenvalue check and the critical load factor."""

import numpy as np
import pytest
from scipy import sparse

from pigfem.core.errors import InputError
from pigfem.core.materials import Hencky
from pigfem.fem.buckling import (
    AxisRegularity,
    HarmonicForms,
    StabilityCheck,
    Support,
    constraint_map,
)
from pigfem.fem.buckling.load import critical_load_factor
from pigfem.fem.solid import Fix, SolidProblem, Traction


def _plate(nr=4):
    from skfem import MeshTri

    mesh = MeshTri.init_tensor(np.linspace(0.0, 1.0, nr + 1), np.array([-0.05, 0.0, 0.05]))
    mesh = mesh.with_boundaries(
        {"axis": lambda x: x[0] < 1e-12, "edge": lambda x: x[0] > 1 - 1e-12}
    )
    return SolidProblem(mesh, Hencky(1e6, 0.3), conditions=[Fix("r", 0.0, boundary="axis")])


def test_support_validation():
    with pytest.raises(InputError):
        Support("x", "edge")
    with pytest.raises(InputError):
        Support("r")
    with pytest.raises(InputError):
        Support("r", "edge", harmonics="some")
    assert Support("r", "edge", harmonics="waves").applies(1)
    assert not Support("r", "edge", harmonics="waves").applies(0)
    assert Support("r", "edge", harmonics="axisymmetric").applies(0)


def test_axis_regularity_per_harmonic():
    forms = HarmonicForms(_plate())
    axis = forms.problem.boundary_dofs("axis", "r")
    js = np.flatnonzero(np.isin(forms.ur_dofs, axis))
    t_axis = forms.nd + js
    uz_axis = forms.problem.boundary_dofs("axis", "z")
    counts = {}
    for n in (0, 1, 2):
        T = constraint_map(forms, [AxisRegularity("axis")], n)
        counts[n] = forms.ndofs - T.shape[1]
        free_rows = np.flatnonzero(np.asarray(abs(T).sum(axis=1)).ravel() > 0)
        if n == 1:
            # U_t = -U_r on the axis, U_z = 0
            v = T @ np.ones(T.shape[1])
            assert np.allclose(v[t_axis], -v[axis], atol=0.0)
            assert not np.isin(uz_axis, free_rows).any()
    k = axis.size
    assert counts == {0: 2 * k, 1: 2 * k, 2: 3 * k}


def test_supports_holding_everything_is_an_error():
    forms = HarmonicForms(_plate(1))
    every = [Support(f, b) for f in "rzt" for b in ("axis", "edge")]
    with pytest.raises(InputError):
        constraint_map(forms, every, 2, held=np.arange(forms.ndofs))


@pytest.mark.parametrize("ldl", [True, False])
def test_far_negative_eigenvalue_is_counted(ldl, monkeypatch):
    import pigfem.fem.buckling.stability as st

    if not ldl:  # the LU path: only the parity of the negative count
        monkeypatch.setattr(st, "LDL_RTOL", -1.0)
    check = StabilityCheck(_plate(1), eigenvalues=2)
    size = 12
    K = sparse.diags(np.r_[-1e3, np.arange(1.0, size)]).tocsc()
    M = sparse.identity(size, format="csc")
    T = sparse.identity(size, format="csr")
    e = check._eigen(3, K * check.scale, M, T, False, "test")
    assert e.smallest > 0  # the far negative one is not among the two nearest zero
    assert e.odd_negative and not e.stable
    assert e.negative_count == (1 if ldl else None)


def test_critical_load_of_a_dead_loaded_ring():
    """n = 2 of a thin cylinder under dead pressure: q R^3 / (4 D) (R_o / R)^2 near 1."""
    from skfem import MeshTri

    R, h, E, nu = 1.0, 0.02, 1e6, 0.3
    D = E * h**3 / (12 * (1 - nu**2))
    mesh = MeshTri.init_tensor(np.linspace(R - h / 2, R + h / 2, 3), np.array([0.0, h]))
    mesh = mesh.with_boundaries(
        {
            "outer": lambda x: x[0] > R + h / 2 - 1e-12,
            "ends": lambda x: (x[1] < 1e-12) | (x[1] > h - 1e-12),
        }
    )
    prob = SolidProblem(
        mesh,
        Hencky(E, nu),
        conditions=[Fix("z", 0.0, boundary="ends"), Traction("outer", (-4 * D / R**3, 0.0))],
    )
    check = StabilityCheck(prob, [Support("z", "ends")])
    crit = critical_load_factor(prob, check, 2, 0.5)
    # thin-ring remainder n^2 (h/R)^2 = 1.6e-3
    assert crit.load_factor * (1 + h / 2) ** 2 == pytest.approx(1.0, abs=1.6e-3)
    with pytest.raises(InputError):
        critical_load_factor(prob, check, 2, -1.0)


def test_harmonic_input_errors():
    forms = HarmonicForms(_plate(1))
    with pytest.raises(InputError):
        forms.at(np.zeros(3))
    with pytest.raises(InputError):
        forms.at(np.zeros(forms.nd)).matrix(-1)
    with pytest.raises(InputError):
        StabilityCheck(forms.problem, eigenvalues=0)


@pytest.mark.parametrize("n", [1, 2])
def test_reduced_pattern_is_the_constraint_reduction(n):
    """n = 1 of a solid plate ties U_t = -U_r on the axis (weights -1), n = 2 only selects."""
    from pigfem.fem.buckling import ReducedPattern

    forms = HarmonicForms(_plate())
    prob = forms.problem
    x = prob.solve(1.0).x
    K = forms.at(x).matrix(n)
    T = constraint_map(forms, [AxisRegularity("axis")], n)
    red = ReducedPattern(K.indptr, K.indices, T)
    ref = (T.T @ K @ T).toarray()
    got = red.matrix(red.reduce(K.data)).toarray()
    assert np.allclose(got, ref, rtol=0.0, atol=1e-12 * np.abs(ref).max())
    # the upper triangle (read from the lower one: equal to the round-off of the symmetric
    # sums) and the transpose map of the symmetric pattern
    up = red.upper(red.reduce(K.data)).toarray()
    assert np.allclose(up, np.triu(got), rtol=0.0, atol=1e-12 * np.abs(got).max())
    d = red.reduce(K.data)
    assert np.allclose(d[red.transpose], d, rtol=0.0, atol=1e-12 * np.abs(d).max())


def test_inertia_only_agrees_with_the_eigenvalues():
    """Past the n = 2 critical load of the dead-loaded ring: unstable in 2, stable in 3, 4."""
    from skfem import MeshTri

    R, h, E, nu = 1.0, 0.02, 1e6, 0.3
    D = E * h**3 / (12 * (1 - nu**2))
    mesh = MeshTri.init_tensor(np.linspace(R - h / 2, R + h / 2, 3), np.array([0.0, h]))
    mesh = mesh.with_boundaries(
        {
            "outer": lambda x: x[0] > R + h / 2 - 1e-12,
            "ends": lambda x: (x[1] < 1e-12) | (x[1] > h - 1e-12),
        }
    )
    cond = [Fix("z", 0.0, boundary="ends"), Traction("outer", (-4 * D / R**3, 0.0))]
    prob = SolidProblem(mesh, Hencky(E, nu), conditions=cond)
    check = StabilityCheck(prob, [Support("z", "ends")])
    x = prob.solve(1.2).x
    ns = [2, 3, 4]
    assert check.stable(x, ns) == tuple(e.stable for e in check.check(x, ns))
    assert check.stable(x, ns) == (False, True, True)


def test_lanczos_finds_the_eigenvalues_nearest_the_shift():
    """Diagonal pencil: the k eigenvalues nearest sigma, with M-orthonormal vectors."""
    from scipy.sparse.linalg import splu

    from pigfem.fem.buckling.stability import _lanczos

    lam = np.r_[-50.0, 0.5, 0.7, np.linspace(3.0, 40.0, 60)]
    m = np.linspace(1.0, 2.0, lam.size)
    K, M = sparse.diags(lam * m).tocsc(), sparse.diags(m).tocsc()
    sigma = -1e-3
    lu = splu((K - sigma * M).tocsc())
    nu, vecs = _lanczos(lu.solve, M, np.random.default_rng(0).standard_normal(lam.size), 2)
    got = np.sort(sigma + 1.0 / nu)
    assert np.allclose(got, [0.5, 0.7], rtol=1e-10, atol=0.0)
    assert np.allclose(vecs.T @ (M @ vecs), np.eye(2), rtol=0.0, atol=1e-10)
