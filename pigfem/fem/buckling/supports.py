"""Which harmonic amplitudes are held: the disk's mounting, the axis, the pipe wall.

A support holds one field (``"r"``: ``U_r``, ``"z"``: ``U_z``, ``"t"``: ``U_t``) at zero on a
boundary or a node, for every harmonic or only for ``n = 0`` or ``n >= 1``. The axis
``r = 0`` of a solid body needs each harmonic's regularity conditions instead
(:class:`AxisRegularity`). :func:`constraint_map` turns them into the sparse map ``U = T q``
onto the free amplitudes of one harmonic.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import sparse

from pigfem.core.errors import InputError

__all__ = ["AxisRegularity", "Support", "constraint_map", "mounted_disk"]

_FIELDS = ("r", "z", "t")
_HARMONICS = ("all", "axisymmetric", "waves")


@dataclass(frozen=True)
class Support:
    """One harmonic amplitude held at zero.

    Parameters
    ----------
    field : {"r", "z", "t"}
        ``U_r``, ``U_z`` or the circumferential ``U_t``.
    boundary : str or array_like, optional
        Boundary name (or facet indices) of the mesh.
    point : tuple of float, optional
        (r, z) of a mesh node [m] (instead of ``boundary``).
    harmonics : {"all", "axisymmetric", "waves"}
        Every ``n``, only ``n = 0``, or only ``n >= 1``.
    """

    field: str
    boundary: Any = None
    point: tuple[float, float] | None = None
    harmonics: str = "all"

    def __post_init__(self):
        if self.field not in _FIELDS:
            raise InputError(f"support field must be one of {_FIELDS}, got {self.field!r}")
        if self.harmonics not in _HARMONICS:
            raise InputError(f"harmonics must be one of {_HARMONICS}, got {self.harmonics!r}")
        if (self.boundary is None) == (self.point is None):
            raise InputError("a support needs exactly one of boundary, point")

    def applies(self, n: int) -> bool:
        return self.harmonics == "all" or (self.harmonics == "axisymmetric") == (n == 0)


@dataclass(frozen=True)
class AxisRegularity:
    """Regularity of a harmonic at the axis ``r = 0`` (a solid plate or cylinder).

    Notes
    -----
    A smooth field at the axis has, per harmonic (Cartesian components continuous):
    ``n = 0``: ``U_r = U_t = 0``; ``n = 1``: ``U_z = 0`` and ``U_r + U_t = 0`` (a lateral
    translation ``u_x``: ``u_r = u_x cos(theta)``, ``u_theta = -u_x sin(theta)``);
    ``n >= 2``: all zero.
    """

    boundary: Any = "axis"


def mounted_disk() -> tuple[Support, ...]:
    """The seated, clamped sealing disk: clamp faces axially, bore on the pig body.

    The clamp (both faces, ``ri`` to ``rp``) holds ``U_z`` as in the axisymmetric solver; it
    does not stop the ``n = 1`` lateral translation, so the bore ``ri`` is seated on the pig
    body: ``U_r = 0`` there for ``n >= 1`` (``n = 0`` keeps the solver's free radial motion)
    and ``U_t = 0`` for all ``n`` (the clamp holds the disk in torsion).
    """
    return (
        Support("z", "clamp_front"),
        Support("z", "clamp_back"),
        Support("t", "bore"),
        Support("r", "bore", harmonics="waves"),
    )


def _field_dofs(forms, field, boundary=None, point=None) -> np.ndarray:
    problem = forms.problem
    if field in ("r", "z"):
        if point is not None:
            return np.array([problem.point_dof(point, field)])
        return problem.boundary_dofs(boundary, field)
    if point is not None:
        j = int(np.flatnonzero(forms.ur_dofs == problem.point_dof(point, "r"))[0])
        return np.array([forms.nd + j])
    return forms.tbasis.get_dofs(problem._facets(boundary)).all() + forms.nd


def constraint_map(forms, supports: Sequence, n: int, held=None) -> sparse.csr_matrix:
    """``T``: the harmonic DOFs of harmonic ``n`` from the free amplitudes, ``U = T q``.

    Parameters
    ----------
    forms : HarmonicForms
        The harmonic forms (DOF layout).
    supports : sequence of Support or AxisRegularity
        Held amplitudes.
    n : int
        Harmonic.
    held : array_like of int, optional
        Further DOFs held at zero (e.g. the wall's contact nodes).

    Returns
    -------
    scipy.sparse.csr_matrix
        ``(ndofs, nfree)`` selection (with ``U_t = -U_r`` ties on the axis for ``n = 1``).
    """
    N = forms.ndofs
    fixed = np.zeros(N, dtype=bool)
    slave, master, factor = [], [], []
    for s in supports:
        if isinstance(s, Support):
            if s.applies(n):
                fixed[_field_dofs(forms, s.field, s.boundary, s.point)] = True
        elif isinstance(s, AxisRegularity):
            ur = _field_dofs(forms, "r", s.boundary)
            uz = _field_dofs(forms, "z", s.boundary)
            ut = _field_dofs(forms, "t", s.boundary)
            if n == 0:
                fixed[ur] = fixed[ut] = True
            elif n == 1:
                fixed[uz] = True
                inv = np.empty(forms.ndofs, dtype=np.int64)
                inv[np.asarray(forms.ur_dofs)] = np.arange(forms.nt)
                js = inv[ur]
                slave.append(forms.nd + js)
                master.append(np.asarray(forms.ur_dofs)[js])
                factor.append(-np.ones(js.size))
            else:
                fixed[ur] = fixed[uz] = fixed[ut] = True
        else:
            raise InputError(f"unknown support {s!r}")
    if held is not None:
        fixed[np.asarray(held, dtype=np.int64)] = True
    owner = np.arange(N)
    weight = np.ones(N)
    if slave:
        sl, ma, fa = np.concatenate(slave), np.concatenate(master), np.concatenate(factor)
        keep = ~fixed[sl] & ~fixed[ma]
        fixed[sl[~keep]] = True
        owner[sl[keep]], weight[sl[keep]] = ma[keep], fa[keep]
    free = np.flatnonzero((owner == np.arange(N)) & ~fixed)
    if free.size == 0:
        raise InputError("the supports hold every harmonic DOF")
    col = -np.ones(N, dtype=np.int64)
    col[free] = np.arange(free.size)
    rows = np.flatnonzero(~fixed & (col[owner] >= 0))
    return sparse.csr_matrix(
        (weight[rows], (rows, col[owner[rows]])), shape=(N, free.size)
    ).tocsr()
