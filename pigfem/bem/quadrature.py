"""Element integrals of kernel x shape function for (source point, element) pairs.

Every integral in the BEM is ``int_e N_k(xi) K(x(xi) - x0) dS`` over a straight linear
element ``e`` for a source point ``x0``. The rule is chosen per pair from the distance ratio
``d / L`` (distance from ``x0`` to the element over the element's length):

- far pairs: a low-order Gauss-Legendre rule (the integrand is smooth);
- middle pairs: a high-order Gauss-Legendre rule;
- near and singular pairs: the element is split at the foot point of ``x0`` and each part is
  integrated by a composite Gauss rule on sub-intervals shrinking geometrically towards the
  foot point ("adaptive subdivision"), which resolves the peak of width ``d`` of a
  near-singular kernel down to ``d / L = NEAR_LIMIT``.

Pairs are processed as flat arrays (one numpy expression per rule class), never in a Python
loop over pairs.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import cache

import numpy as np

from pigfem.bem.geometry import BoundaryMesh
from pigfem.core.errors import GeometryError, InputError

__all__ = [
    "DISTANT_RATIO",
    "FAR_RATIO",
    "MID_RATIO",
    "NEAR_LIMIT",
    "classify",
    "distance_to_elements",
    "gauss_legendre",
    "integrate_dense_far",
    "integrate_pairs",
    "pair_rule",
]

#: d/L above which 4 Gauss points integrate the ln r and 1/r kernels to below 1e-7 of each
#: pair's largest entry (measured against 16 points; the error falls as (L / 2d)^8)
FAR_RATIO = 2.5
#: d/L above which 3 Gauss points do as well (below 2e-8 of the largest entry, falling as
#: (L / 2d)^6): the dense rule of the assembly, the 4-point rule kept for the closer pairs
DISTANT_RATIO = 10.0
#: d/L above which 12 Gauss points do (Bernstein-ellipse bound 2.4^-24); below: subdivision
MID_RATIO = 0.5
#: ratio of successive sub-intervals of the graded near rule
_GRADE = 0.2
#: number of graded sub-intervals per side; the smallest is _GRADE**_LEVELS of the side
_LEVELS = 12
#: smallest d/L the graded rule resolves (its smallest sub-interval); closer points are refused
NEAR_LIMIT = _GRADE**_LEVELS
_Q_DISTANT, _Q_FAR, _Q_MID, _Q_SUB = 3, 4, 12, 12


@cache
def gauss_legendre(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre nodes and weights on [-1, 1] (cached, read-only)."""
    x, w = np.polynomial.legendre.leggauss(n)
    x.flags.writeable = False
    w.flags.writeable = False
    return x, w


@cache
def _graded_unit_rule() -> tuple[np.ndarray, np.ndarray]:
    """Composite rule on [0, 1] with break points 0, g^L, ..., g, 1."""
    br = np.concatenate([[0.0], _GRADE ** np.arange(_LEVELS, -1, -1.0)])
    x, w = gauss_legendre(_Q_SUB)
    a, b = br[:-1, None], br[1:, None]
    t = (0.5 * (a + b) + 0.5 * (b - a) * x).ravel()
    wt = (0.5 * (b - a) * w).ravel()
    return t, wt


def distance_to_elements(mesh: BoundaryMesh, x0: np.ndarray, elems: np.ndarray):
    """Distance from points to elements and the local coordinate of the foot point.

    Parameters
    ----------
    mesh : BoundaryMesh
    x0 : ndarray, shape (P, 2)
        Source points [m].
    elems : ndarray of int, shape (P,)
        Element of each pair.

    Returns
    -------
    dist : ndarray, shape (P,)
        Distance to the element [m].
    xi_foot : ndarray, shape (P,)
        Local coordinate in [-1, 1] of the nearest point of the element.
    """
    a = mesh.ends[elems, 0]
    d = mesh.ends[elems, 1] - a
    s = np.einsum("pi,pi->p", x0 - a, d) / np.einsum("pi,pi->p", d, d)
    s = np.clip(s, 0.0, 1.0)
    foot = a + s[:, None] * d
    return np.hypot(*(x0 - foot).T), 2.0 * s - 1.0


def pair_rule(kind: str, xi_split: np.ndarray | None = None):
    """Quadrature points and weights in local coordinates for a class of pairs.

    Parameters
    ----------
    kind : {"distant", "far", "mid", "near"}
        Rule class (``"distant"``: the far pairs beyond :data:`DISTANT_RATIO`).
    xi_split : ndarray, shape (P,), optional
        Foot point of each near pair, where the element is split.

    Returns
    -------
    xq, wq : ndarray, shape (Q,) or (P, Q)
        Local coordinates and weights (weights sum to 2 over [-1, 1]).
    """
    if kind == "distant":
        return gauss_legendre(_Q_DISTANT)
    if kind == "far":
        return gauss_legendre(_Q_FAR)
    if kind == "mid":
        return gauss_legendre(_Q_MID)
    t, wt = _graded_unit_rule()
    xs = np.asarray(xi_split, dtype=float)[:, None]
    # towards -1 from the split point, and towards +1
    xq = np.concatenate([xs - (1.0 + xs) * t, xs + (1.0 - xs) * t], axis=1)
    wq = np.concatenate([(1.0 + xs) * wt, (1.0 - xs) * wt], axis=1)
    return xq, wq


def integrate_pairs(
    mesh: BoundaryMesh,
    x0: np.ndarray,
    elems: np.ndarray,
    xq: np.ndarray,
    wq: np.ndarray,
    kernel: Callable[[np.ndarray, np.ndarray], np.ndarray],
) -> np.ndarray:
    """``int_e N_k K dS`` for every (source point, element) pair.

    Parameters
    ----------
    mesh : BoundaryMesh
    x0 : ndarray, shape (P, 2)
        Source points [m].
    elems : ndarray of int, shape (P,)
        Element of each pair.
    xq, wq : ndarray, shape (Q,) or (P, Q)
        Local quadrature coordinates and weights.
    kernel : callable
        ``kernel(r, n)`` with ``r`` of shape (P, Q, 2) and the element normal ``n`` of shape
        (P, 1, 2) returning shape (P, Q, *K).

    Returns
    -------
    ndarray, shape (P, 2, *K)
        Integral for each of the element's two nodes.

    Notes
    -----
    .. math:: I_k = \\sum_q w_q\\,\\frac{L}{2}\\,N_k(\\xi_q)\\,K(x(\\xi_q) - x_0)
    """
    xq = np.broadcast_to(xq, (len(elems), np.shape(xq)[-1]))
    wq = np.broadcast_to(wq, xq.shape)
    # points of a zero-length side of a split element carry no weight; move them off x0
    xq = np.where(wq == 0.0, 0.0, xq)
    a = mesh.ends[elems, 0][:, None, :]
    b = mesh.ends[elems, 1][:, None, :]
    x = a + (b - a) * (0.5 * (1.0 + xq))[..., None]
    jac = 0.5 * mesh.lengths[elems]
    n = mesh.element_normals[elems][:, None, :]
    xk = mesh.xi[elems]
    n2 = (xq - xk[:, :1]) / (xk[:, 1:] - xk[:, :1])
    wj = wq * jac[:, None]
    w2 = n2 * wj
    kv = kernel(x - x0[:, None, :], n)
    # int N_2 K and int (N_1 + N_2) K, since N_1 + N_2 = 1 (einsum reads strided views)
    i2 = np.einsum("pq,pq...->p...", w2, kv)
    i12 = np.einsum("pq,pq...->p...", wj, kv)
    return np.stack([i12 - i2, i2], axis=1)


def integrate_dense_far(
    mesh: BoundaryMesh, x0: np.ndarray, kernel, kind: str = "far"
) -> np.ndarray:
    """The far rule for every (point, element) pair of a block, sharing element geometry.

    Parameters
    ----------
    mesh : BoundaryMesh
    x0 : ndarray, shape (C, 2)
        Source points [m].
    kernel : callable
        ``kernel(dx, dy, nx, ny, w)`` with the components ``dx, dy`` (C, M) of field point
        minus source point, those of the element normal ``nx, ny`` (M,) and the quadrature
        weight ``w`` (M,) to multiply it by, called once per Gauss point, returning its
        components first, ``(*K, C, M)`` (as
        :func:`pigfem.bem.kelvin.kelvin_UT_components`): every operation then runs on
        contiguous arrays (the assembly's hot path).
    kind : {"far", "distant"}
        The Gauss rule of :func:`pair_rule` (``"distant"``: 3 points, for the pairs beyond
        :data:`DISTANT_RATIO`).

    Returns
    -------
    ndarray, shape (2, *K, C, M)
        Integral for each of the element's two nodes, as :func:`integrate_pairs` with the
        component axes first.
    """
    if kind not in ("far", "distant"):
        raise InputError(f"integrate_dense_far: kind must be 'far' or 'distant', got {kind!r}")
    xq, wq = pair_rule(kind)
    a, b = mesh.ends[:, 0], mesh.ends[:, 1]
    xk = mesh.xi
    n2 = (xq[:, None] - xk[None, :, 0]) / (xk[None, :, 1] - xk[None, :, 0])  # (Q, M)
    wj = wq[:, None] * (0.5 * mesh.lengths)[None, :]
    nx, ny = np.ascontiguousarray(mesh.element_normals.T)
    out = None
    for q in range(xq.size):  # a few Gauss points: each one array expression over all pairs
        x = a + (b - a) * (0.5 * (1.0 + xq[q]))
        dx = x[None, :, 0] - x0[:, None, 0]
        dy = x[None, :, 1] - x0[:, None, 1]
        kv = kernel(dx, dy, nx, ny, wj[q])  # already times w_j
        if out is None:
            out = np.zeros((2, *kv.shape))
        i12, i2 = out
        # then (kv w_j) N_2 = kv w_2, in place: no temporaries of the pair size
        i12 += kv
        kv *= n2[q]
        i2 += kv
    out[0] -= out[1]
    return out


def classify(dist: np.ndarray, lengths: np.ndarray, allow_on_element: bool) -> np.ndarray:
    """Rule class per pair: 0 far, 1 mid, 2 near (ratio ``d / L``).

    Raises
    ------
    GeometryError
        If a point is closer than ``NEAR_LIMIT`` element lengths to an element without lying
        on it (``allow_on_element`` False: interior points).
    """
    ratio = dist / lengths
    cls = np.where(ratio >= FAR_RATIO, 0, np.where(ratio >= MID_RATIO, 1, 2))
    if not allow_on_element and np.any(ratio < NEAR_LIMIT):
        worst = float(ratio.min())
        raise GeometryError(
            f"an evaluation point lies {worst:.2e} element lengths from the boundary, closer "
            f"than the graded rule resolves ({NEAR_LIMIT:.1e}); use boundary values there"
        )
    return cls
