"""Derived fields of a solved :class:`~pigfem.fem.solid.SolidProblem`: Cauchy stress,
von Mises stress and vertex values, for reports and renders."""

from __future__ import annotations

import numpy as np

__all__ = ["cauchy_stress", "transfer", "vertex_displacement", "vertex_field", "von_mises"]


def cauchy_stress(problem, x) -> np.ndarray:
    """Cauchy stress [Pa] at the quadrature points, shape ``(3, 3, ne, nq)``.

    Notes
    -----
    :math:`\\sigma = J^{-1} P F^T`; for the small-strain model ``P`` is already the (linear)
    stress and is only symmetrized. The mixed form adds its pressure field ``p dg/dF``.
    """
    from pigfem.fem.constitutive import det3

    F = problem.forms.deformation_gradient(x)
    model = problem.model
    if problem.forms.mixed:
        _, P, _ = model.deviatoric(F, tangent=False)
        _, G, _ = model.volumetric(F, tangent=False)
        P = P + problem.forms.pressure_qp(x) * G
    else:
        P = model.stress(F)
    if getattr(model, "small_strain", False):
        return 0.5 * (P + np.swapaxes(P, 0, 1))
    return np.einsum("iJ...,kJ...->ik...", P, F) / det3(F)


def von_mises(sigma) -> np.ndarray:
    """Von Mises equivalent stress [Pa] of stresses ``(3, 3, ...)``."""
    dev = sigma - np.trace(sigma)[None, None] / 3.0 * np.eye(3).reshape(
        (3, 3) + (1,) * (sigma.ndim - 2)
    )
    return np.sqrt(1.5 * np.einsum("ij...,ij...->...", dev, dev))


def vertex_field(problem, values_qp) -> np.ndarray:
    """A quadrature-point field ``(ne, nq)`` as P1 values at the mesh vertices (L2 projection)."""
    from skfem import ElementTriP1

    b1 = problem.ubasis.with_element(ElementTriP1())
    return b1.project(values_qp)


def vertex_displacement(problem, x) -> np.ndarray:
    """Displacement ``(2, n_vertices)`` [m] at the mesh vertices."""
    from skfem import ElementTriP2

    split = problem.ubasis.split_indices()
    nodal = problem.ubasis.with_element(ElementTriP2()).nodal_dofs[0]
    return np.vstack([x[split[0]][nodal], x[split[1]][nodal]])


#: candidate elements (nearest centroids) searched for each point of a transfer
_CANDIDATES = 8
#: barycentric margin that keeps a clipped point strictly inside its element (round-off)
_INSIDE = 1e-12


def _locate(mesh, pts):
    """Element of each point (2, n) and the point moved into it where it lies outside.

    The candidates are the elements of the nearest centroids; a point inside none of them
    (a curved boundary bulging out of the straight mesh, by its sagitta) goes to the
    candidate it is closest to in barycentric terms, clipped onto that element.
    """
    from scipy.spatial import cKDTree

    xy = mesh.p[:, mesh.t]  # (2, 3, ne)
    centroid = xy.mean(axis=1)
    k = min(_CANDIDATES, mesh.t.shape[1])
    _, cand = cKDTree(centroid.T).query(pts.T, k=k)
    cand = np.asarray(cand).reshape(pts.shape[1], k)
    a, b, c = xy[:, 0, cand], xy[:, 1, cand], xy[:, 2, cand]  # (2, n, k)
    e1, e2, d = b - a, c - a, pts[:, :, None] - a
    det = e1[0] * e2[1] - e1[1] * e2[0]
    l1 = (d[0] * e2[1] - d[1] * e2[0]) / det
    l2 = (e1[0] * d[1] - e1[1] * d[0]) / det
    lam = np.stack([1.0 - l1 - l2, l1, l2])  # (3, n, k)
    best = np.argmax(lam.min(axis=0), axis=1)
    rows = np.arange(pts.shape[1])
    lam = lam[:, rows, best]
    out = lam.min(axis=0) < _INSIDE
    lam[:, out] = np.clip(lam[:, out], _INSIDE, None)
    lam[:, out] /= lam[:, out].sum(axis=0)
    elem = cand[rows, best]
    moved = np.einsum("ian,an->in", xy[:, :, elem], lam)
    return elem, moved


def transfer(source, x, target) -> np.ndarray:
    """A state of one :class:`~pigfem.fem.solid.SolidProblem` interpolated onto another.

    Mesh sequencing: the converged state of a coarse mesh as the start of a fine one of
    the same body (same kinematics and formulation). The displacement (and the pressure of
    the mixed form) of ``source`` is evaluated at the DOF locations of ``target``.

    Parameters
    ----------
    source : SolidProblem
        The problem ``x`` belongs to.
    x : numpy.ndarray
        Its full DOF vector [m, Pa].
    target : SolidProblem
        The problem to start.

    Returns
    -------
    numpy.ndarray
        The full DOF vector of ``target``.

    Notes
    -----
    A curved (``MeshTri2``) source is interpolated on the straight mesh of its vertices
    (:func:`pigfem.mesh.data.straight_mesh`), whose P2 DOFs are numbered alike. Target
    points outside the source mesh (the sagitta of its curved boundary) take the value at
    the nearest point of their element.

    Examples
    --------
    A displacement linear in the coordinates is carried over exactly (up to the pull of
    the boundary points ``1e-12`` of an element into it):

    >>> import numpy as np
    >>> from skfem import MeshTri
    >>> from pigfem.core import Hencky
    >>> from pigfem.fem.fields import transfer
    >>> from pigfem.fem.solid import SolidProblem
    >>> coarse = SolidProblem(MeshTri().refined(1), Hencky(1e6, 0.3))
    >>> fine = SolidProblem(MeshTri().refined(3), Hencky(1e6, 0.3))
    >>> x = 1e-3 * coarse.ubasis.doflocs.sum(axis=0)
    >>> y = transfer(coarse, x, fine)
    >>> bool(np.allclose(y, 1e-3 * fine.ubasis.doflocs.sum(axis=0), rtol=0, atol=1e-13))
    True
    """
    from skfem import Basis

    from pigfem.core.errors import InputError
    from pigfem.mesh.data import straight_mesh

    if (source.kinematics, source.formulation) != (target.kinematics, target.formulation):
        raise InputError("transfer needs the same kinematics and formulation on both meshes")
    x = np.asarray(x, dtype=float)
    if x.shape != (source.ndofs,):
        raise InputError(f"x must have the {source.ndofs} DOFs of the source problem")
    straight = straight_mesh(source.mesh)
    out = np.zeros(target.ndofs)
    fields = [(source.ubasis, target.ubasis, 0, 0)]
    if source.pbasis is not None:
        fields.append((source.pbasis, target.pbasis, source.forms.nu, target.forms.nu))
    for sb, tb, s0, t0 in fields:
        # a vector basis holds its scalar element and splits into components
        vector = hasattr(sb.elem, "elem")
        basis = Basis(straight, sb.elem.elem if vector else sb.elem)
        split_s = sb.split_indices() if vector else [np.arange(sb.N)]
        split_t = tb.split_indices() if vector else [np.arange(tb.N)]
        for ds, dt in zip(split_s, split_t, strict=True):
            _, pts = _locate(straight, tb.doflocs[:, dt])
            out[t0 + dt] = basis.probes(pts) @ x[s0 + ds]
    return out
