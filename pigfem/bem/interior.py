"""Displacement and stress inside the body and boundary values between nodes.

Interior values come from Somigliana's identities with the solved boundary data. Points near
the boundary are integrated by the graded near rule of :mod:`pigfem.bem.quadrature`
(adaptive subdivision towards the foot point), which keeps the near-singular ``1/r`` and
``1/r^2`` kernels accurate down to ``NEAR_LIMIT`` element lengths from the boundary; closer
points raise :class:`~pigfem.core.errors.GeometryError` (evaluate boundary values there).

Near-boundary accuracy: within about one element length of the boundary the stress is set by
the tangential derivative of the linear boundary interpolant, which is first order and
depends on where the point faces its element (on the Table 6.1 beam at 1e-3 element lengths:
6 % on 196 nodes, 0.3 % on 388, 0.2 % on 776); displacements stay second order.
"""

from __future__ import annotations

import numpy as np

from pigfem.bem.assembly import BemSolution
from pigfem.bem.kelvin import kelvin_D, kelvin_S, kelvin_T, kelvin_U
from pigfem.bem.quadrature import classify, distance_to_elements, integrate_pairs, pair_rule
from pigfem.core.errors import GeometryError, InputError

__all__ = ["boundary_value", "interior_displacement", "interior_stress"]

_BLOCK_POINTS = 2**18


def _check_points(points) -> np.ndarray:
    p = np.atleast_2d(np.asarray(points, dtype=float))
    if p.shape[-1] != 2 or not np.all(np.isfinite(p)):
        raise InputError("points must be finite (x, y) pairs")
    return p


def _inside(mesh, p: np.ndarray) -> np.ndarray:
    """Even-odd ray test against the polygon."""
    v = mesh.vertices
    a, b = v, np.roll(v, -1, axis=0)
    px, py = p[:, None, 0], p[:, None, 1]
    cond = (a[None, :, 1] > py) != (b[None, :, 1] > py)
    with np.errstate(divide="ignore", invalid="ignore"):
        xc = a[None, :, 0] + (py - a[None, :, 1]) * (b[None, :, 0] - a[None, :, 0]) / (
            b[None, :, 1] - a[None, :, 1]
        )
    return (np.count_nonzero(cond & (px < xc), axis=1) % 2) == 1


def _somigliana(sol: BemSolution, points, stress: bool) -> np.ndarray:
    mesh = sol.mesh
    p = _check_points(points)
    if not np.all(_inside(mesh, p)):
        raise GeometryError("interior evaluation points must lie strictly inside the body")
    nu, ls = sol.nu, sol.length_scale
    n_el = mesh.n_elements
    t_el = sol.t[mesh.conn]  # (M, 2 local, 2 comp)
    u_el = sol.u[mesh.conn]
    if stress:

        def kernel(r, n):
            return np.stack([kelvin_D(r, nu), kelvin_S(r, n, nu)], axis=2)

    else:

        def kernel(r, n):
            return np.stack([kelvin_U(r, nu, ls), kelvin_T(r, n, nu)], axis=2)

    shape = (2, 2) if stress else (2,)
    out = np.zeros((len(p), *shape))
    block = max(1, _BLOCK_POINTS // (4 * n_el))
    for start in range(0, len(p), block):  # blocks of points, each one array expression
        rows = np.arange(start, min(start + block, len(p)))
        ii = np.repeat(rows, n_el)
        ee = np.tile(np.arange(n_el), len(rows))
        x0 = p[ii]
        dist, xf = distance_to_elements(mesh, x0, ee)
        cls = classify(dist, mesh.lengths[ee], allow_on_element=False)
        ks = (2, 2, *shape)  # (D|U, S|T), k, ...
        vals = np.empty((len(ii), 2, *ks))
        for c, kind in enumerate(("far", "mid", "near")):
            sel = np.flatnonzero(cls == c)
            if sel.size:
                xq, wq = pair_rule(kind, xf[sel] if kind == "near" else None)
                vals[sel] = integrate_pairs(mesh, x0[sel], ee[sel], xq, wq, kernel)
        if stress:
            # sigma_ij = int D_kij t_k - G int S_kij u_k
            single = np.einsum("pakij,pak->pij", vals[:, :, 0], t_el[ee])
            double = np.einsum("pakij,pak->pij", vals[:, :, 1], u_el[ee])
            contrib = single - sol.shear_modulus * double
        else:
            # u_l = int U_lk t_k / G - int T_lk u_k
            single = np.einsum("palk,pak->pl", vals[:, :, 0], t_el[ee])
            double = np.einsum("palk,pak->pl", vals[:, :, 1], u_el[ee])
            contrib = single / sol.shear_modulus - double
        out[rows] = contrib.reshape(len(rows), n_el, *shape).sum(axis=1)
    return out


def interior_displacement(sol: BemSolution, points) -> np.ndarray:
    """Displacement [m] at interior points, shape (P, 2).

    Parameters
    ----------
    sol : BemSolution
    points : array_like, shape (P, 2)
        Points strictly inside the body [m].

    Notes
    -----
    Somigliana's identity, Brebbia, Telles & Wrobel (1984), Eq. (11.33):

    .. math:: u_l(\\xi) = \\int U_{lk} t_k\\,dS - \\int T_{lk} u_k\\,dS
    """
    return _somigliana(sol, points, stress=False)


def interior_stress(sol: BemSolution, points) -> np.ndarray:
    """In-plane Cauchy stress [Pa] at interior points, shape (P, 2, 2).

    Parameters
    ----------
    sol : BemSolution
    points : array_like, shape (P, 2)
        Points strictly inside the body [m].

    Notes
    -----
    Brebbia, Telles & Wrobel (1984), Eq. (11.43):

    .. math:: \\sigma_{ij}(\\xi) = \\int D_{kij} t_k\\,dS - \\int S_{kij} u_k\\,dS
    """
    return _somigliana(sol, points, stress=True)


def boundary_value(sol_or_mesh, field: np.ndarray, points) -> np.ndarray:
    """Interpolate a nodal field (``sol.u`` or ``sol.t``) at points on the boundary.

    Parameters
    ----------
    sol_or_mesh : BemSolution or BoundaryMesh
    field : ndarray, shape (N, 2)
        Nodal values.
    points : array_like, shape (P, 2)
        Points on the boundary [m] (within 1e-9 of the body's diameter).

    Returns
    -------
    ndarray, shape (P, 2)
        Values from the linear shape functions of the element holding each point (at a
        corner: the element that follows it counter-clockwise).
    """
    mesh = getattr(sol_or_mesh, "mesh", sol_or_mesh)
    p = _check_points(points)
    n_el = mesh.n_elements
    ii = np.repeat(np.arange(len(p)), n_el)
    ee = np.tile(np.arange(n_el), len(p))
    dist, xf = distance_to_elements(mesh, p[ii], ee)
    dist = dist.reshape(len(p), n_el)
    best = np.argmin(dist, axis=1)
    if np.any(dist[np.arange(len(p)), best] > 1e-9 * mesh.diameter):
        raise GeometryError("boundary_value: a point is not on the boundary")
    xi = xf.reshape(len(p), n_el)[np.arange(len(p)), best]
    xk = mesh.xi[best]
    n2 = (xi - xk[:, 0]) / (xk[:, 1] - xk[:, 0])
    f = np.asarray(field)[mesh.conn[best]]
    return (1.0 - n2)[:, None] * f[:, 0] + n2[:, None] * f[:, 1]
