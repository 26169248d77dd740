"""The friction tangent the pipe-contact stability check leaves out: how large it is."""

import numpy as np
import pytest
from scipy import sparse
from scipy.sparse.linalg import eigs

from pigfem.core import Hencky, get_disk
from pigfem.fem.buckling import StabilityCheck, mounted_disk
from pigfem.fem.buckling.disk import _wall
from pigfem.fem.buckling.friction import friction_row_map, smallest_with_friction
from pigfem.fem.buckling.supports import constraint_map
from pigfem.fem.disk import PipeContact, PipeContactModel

#: the solver's penalty eps = 100 E*/h leaves the held node a compliance of ~1 % of the
#: local stiffness: its eigenvalues reach the bilateral (held) limit to about that
PENALTY_RTOL = 1e-2
#: without friction the row map is the identity: the eigenvalues agree to ARPACK's tolerance
ROUNDOFF_RTOL = 1e-8
#: oversize of the checked pipe state [%]: past the frictionless disk's 1.8 % wrinkling
OVERSIZE_PCT = 2.0
MU = 0.3


@pytest.fixture(scope="module")
def state():
    disk = get_disk("bh-53")
    model = PipeContactModel(disk, Hencky(12.25e6, 0.45), PipeContact(MU), size=disk.t / 2)
    x = model.sweep([OVERSIZE_PCT / 2, OVERSIZE_PCT], keep_states=True).states[-1]
    check = StabilityCheck(model.problem, mounted_disk(), eigenvalues=3)
    held, extra = _wall(model, check, x)
    return model, check, x, held, extra


def _meridian_eigs(K, M, scale, k=3):
    v0 = np.random.default_rng(0).standard_normal(K.shape[0])
    vals = eigs(K.tocsc(), k=k, M=M.tocsc(), sigma=-1e-7 * scale, which="LM", v0=v0)[0]
    return np.sort(vals.real) / scale


def test_n0_held_friction_is_the_solver_tangent(state):
    """n = 0: the held form with the friction rows = the solver's penalty tangent's limit."""
    model, check, x, held, extra = state
    forms, p = check.forms, model.problem
    _, Kfull, _ = p.full_residual(x, 1.0)  # elasticity + penalty contact with friction
    s = p._selection
    solver = _meridian_eigs(p.reduce_matrix(Kfull), forms.mass[s][:, s], check.scale)
    T = constraint_map(forms, check.supports, 0, held)
    meridian = np.flatnonzero(np.asarray(abs(T[: forms.nd]).sum(axis=0)).ravel() > 0)
    T = T[:, meridian]
    rows = friction_row_map(forms, model.contact, held)
    K = T.T @ rows @ forms.at(x, extra=extra).matrix(0) @ T
    held_form = _meridian_eigs(K, T.T @ forms.mass @ T, check.scale)
    assert np.allclose(held_form, solver, rtol=PENALTY_RTOL, atol=0.0)
    # and the friction is not negligible at n = 0 either: the symmetric form is another one
    K0 = T.T @ forms.at(x, extra=extra).matrix(0) @ T
    sym = _meridian_eigs(K0, T.T @ forms.mass @ T, check.scale)
    assert abs(sym[0] - held_form[0]) > 10 * PENALTY_RTOL * held_form[0]


def test_no_friction_no_change(state):
    model, check, x, held, extra = state
    forms = check.forms
    model.contact.mu = 0.0
    try:
        rows = friction_row_map(forms, model.contact, held)
    finally:
        model.contact.mu = MU
    assert abs(rows - sparse.identity(forms.ndofs)).max() == 0.0
    (e,) = check.check(x, [3], held=held, extra=extra)
    lam = smallest_with_friction(check, x, 3, held, extra, rows)
    assert lam.real == pytest.approx(e.smallest, rel=ROUNDOFF_RTOL, abs=0.0)


def test_neglected_friction_tangent_is_conservative_here(state):
    """mu = 0.3: leaving the friction tangent out lowers the smallest eigenvalue.

    At 2 % oversize (bh-53, mesh t/2) the friction rows raise the smallest eigenvalue of
    n = 1..4 by 60-160 %: not small, so the check without them is a lower bound here (the
    friction couples the axial force to the normal force, which the bending modes change).
    """
    model, check, x, held, extra = state
    rows = friction_row_map(check.forms, model.contact, held)
    ns = (1, 2, 3, 4)
    sym = check.check(x, ns, held=held, extra=extra)
    for n, e in zip(ns, sym, strict=True):
        lam = smallest_with_friction(check, x, n, held, extra, rows)
        assert abs(lam.imag) <= 1e-9 * abs(lam.real)
        assert lam.real > e.smallest > 0.0
