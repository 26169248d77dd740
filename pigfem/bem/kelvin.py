"""Kelvin's plane-strain fundamental solution and its 2D Stokes limit at nu = 0.5.

All kernels take the separation ``r = x - x0`` from the source point ``x0`` to the field
point ``x`` (last axis of length 2) and broadcast over any leading axes, so the assembly can
evaluate them on (collocation point x element x Gauss point) arrays in one call. They are
written per unit shear modulus: multiply ``U`` by ``1/G`` and ``S`` by ``G`` for a body of
shear modulus ``G``. Every kernel is regular in ``nu`` up to and including 0.5, where the
displacement kernel is the 2D Stokeslet and the traction kernel the 2D stresslet.
"""

from __future__ import annotations

import numpy as np

from pigfem.core.errors import InputError

__all__ = [
    "check_nu",
    "kelvin_D",
    "kelvin_S",
    "kelvin_T",
    "kelvin_U",
    "kelvin_UT",
    "kelvin_UT_components",
    "stokes_pressure",
    "stokeslet",
    "stresslet",
]


def check_nu(nu: float) -> float:
    """Validate a Poisson ratio for the plane-strain kernels (``-1 < nu <= 0.5``).

    Parameters
    ----------
    nu : float
        Poisson's ratio [-].

    Returns
    -------
    float
        ``nu`` as a float.
    """
    nu = float(nu)
    if not (np.isfinite(nu) and -1.0 < nu <= 0.5):
        raise InputError(f"Poisson ratio nu must lie in (-1, 0.5], got {nu}")
    return nu


def _geometry(r: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    dist = np.sqrt(r[..., 0] ** 2 + r[..., 1] ** 2)
    return dist, r[..., 0] / dist, r[..., 1] / dist


def kelvin_U(r: np.ndarray, nu: float, length_scale: float = 1.0) -> np.ndarray:
    """Displacement kernel ``U_lk`` per unit shear modulus [1].

    Parameters
    ----------
    r : ndarray, shape (..., 2)
        Field point minus source point [m].
    nu : float
        Poisson's ratio [-], up to and including 0.5.
    length_scale : float
        Length [m] that makes the logarithm dimensionless; a constant shift of ``U`` that
        leaves the solution of an equilibrated closed body unchanged and keeps the discrete
        single-layer operator away from its degenerate scale.

    Returns
    -------
    ndarray, shape (..., 2, 2)
        ``U[..., l, k]``: displacement in direction ``k`` at ``x`` from a unit line force in
        direction ``l`` at ``x0``, times the shear modulus.

    Notes
    -----
    Brebbia, Telles & Wrobel (1984), Eq. (11.41); thesis Ch. 6 (there scaled by
    :math:`4\\pi`):

    .. math:: U_{lk} = \\frac{1}{8\\pi(1-\\nu)}\\left[-(3-4\\nu)\\,\\delta_{lk}\\ln\\frac{r}{\\ell}
              + r_{,l}\\,r_{,k}\\right]
    """
    dist, rx, ry = _geometry(np.asarray(r, dtype=float))
    c = 1.0 / (8.0 * np.pi * (1.0 - nu))
    lg = -(3.0 - 4.0 * nu) * np.log(dist / length_scale)
    out = np.empty((*dist.shape, 2, 2))
    out[..., 0, 0] = c * (lg + rx * rx)
    out[..., 1, 1] = c * (lg + ry * ry)
    out[..., 0, 1] = out[..., 1, 0] = c * rx * ry
    return out


def kelvin_T(r: np.ndarray, n: np.ndarray, nu: float) -> np.ndarray:
    """Traction kernel ``T_lk`` on a surface of outward unit normal ``n`` [1/m].

    Parameters
    ----------
    r : ndarray, shape (..., 2)
        Field point minus source point [m].
    n : ndarray, shape (..., 2)
        Outward unit normal at the field point [-].
    nu : float
        Poisson's ratio [-].

    Returns
    -------
    ndarray, shape (..., 2, 2)
        ``T[..., l, k]``: traction component ``k`` at ``x`` from a unit force ``l`` at ``x0``.

    Notes
    -----
    Brebbia, Telles & Wrobel (1984), Eq. (11.42):

    .. math:: T_{lk} = -\\frac{1}{4\\pi(1-\\nu) r}\\left\\{\\frac{\\partial r}{\\partial n}
              \\left[(1-2\\nu)\\delta_{lk} + 2 r_{,l} r_{,k}\\right]
              - (1-2\\nu)(r_{,l} n_k - r_{,k} n_l)\\right\\}
    """
    dist, rx, ry = _geometry(np.asarray(r, dtype=float))
    nx, ny = n[..., 0], n[..., 1]
    drdn = rx * nx + ry * ny
    c = -1.0 / (4.0 * np.pi * (1.0 - nu) * dist)
    a = 1.0 - 2.0 * nu
    out = np.empty((*dist.shape, 2, 2))
    out[..., 0, 0] = c * drdn * (a + 2.0 * rx * rx)
    out[..., 1, 1] = c * drdn * (a + 2.0 * ry * ry)
    skew = a * (rx * ny - ry * nx)
    out[..., 0, 1] = c * (drdn * 2.0 * rx * ry - skew)
    out[..., 1, 0] = c * (drdn * 2.0 * rx * ry + skew)
    return out


def kelvin_UT(
    r: np.ndarray,
    n: np.ndarray,
    nu: float,
    length_scale: float = 1.0,
    components_first: bool = False,
    scale=None,
) -> np.ndarray:
    """:func:`kelvin_U` and :func:`kelvin_T` together, sharing the geometry (assembly hot path).

    Parameters
    ----------
    r : ndarray, shape (..., 2)
        Field point minus source point [m].
    n : ndarray, shape (..., 2)
        Unit outward normal at the field point [-].
    nu : float
        Poisson's ratio [-].
    length_scale : float
        Length [m] in ``ln(r / length_scale)``.
    components_first : bool
        Return the components on the leading axes, ``(2, 2, 2, ...)``, contiguous per
        component (for sums over the points that follow), instead of a view with them last.
    scale : ndarray, optional
        Factor broadcastable to ``r.shape[:-1]`` multiplying every component (a quadrature
        weight), folded into the kernels' constants at no extra pass.

    Returns
    -------
    ndarray, shape (..., 2, 2, 2)
        ``[..., 0]`` is ``U`` (per unit shear modulus), ``[..., 1]`` is ``T``; with
        ``components_first`` the shape is ``(2, 2, 2, ...)`` with ``[0]`` ``U`` and ``[1]``
        ``T``.

    Notes
    -----
    Same formulas as :func:`kelvin_U` and :func:`kelvin_T` (Brebbia, Telles & Wrobel 1984,
    Eqs. 11.41-11.42); written into one preallocated array to halve the temporaries.
    """
    r = np.asarray(r, dtype=float)
    n = np.asarray(n, dtype=float)
    buf = kelvin_UT_components(r[..., 0], r[..., 1], n[..., 0], n[..., 1], nu, length_scale, scale)
    if components_first:
        return buf
    return np.moveaxis(buf, (0, 1, 2), (-3, -2, -1))


def kelvin_UT_components(dx, dy, nx, ny, nu: float, length_scale: float = 1.0, scale=None):
    """:func:`kelvin_UT` from the components of ``r`` and ``n``, components first.

    Parameters
    ----------
    dx, dy : ndarray
        Components of field point minus source point [m], one shape (contiguous arrays
        keep every operation on contiguous memory: the dense far field's hot path).
    nx, ny : ndarray
        Components of the unit outward normal at the field point [-], broadcastable to it.
    nu : float
        Poisson's ratio [-].
    length_scale : float
        Length [m] in ``ln(r / length_scale)``.
    scale : ndarray, optional
        Factor broadcastable to ``dx`` multiplying every component (a quadrature weight),
        folded into the kernels' constants.

    Returns
    -------
    ndarray, shape (2, 2, 2, *dx.shape)
        ``[0]`` is ``U`` (per unit shear modulus), ``[1]`` is ``T``.

    Notes
    -----
    The formulas of :func:`kelvin_U` and :func:`kelvin_T` (Brebbia, Telles & Wrobel 1984,
    Eqs. 11.41-11.42) written with :math:`r_{,l} r_{,k} = d_l d_k / r^2` and
    :math:`\\partial r/\\partial n / r = d \\cdot n / r^2`, so no square root is taken, and
    with :math:`r_{,1}^2 + r_{,2}^2 = 1` for the second diagonal entries:
    :math:`U_{11} + U_{22} = c_U [2 (3 - 4\\nu) \\ln(\\ell / r) + 1]` and
    :math:`T_{11} + T_{22} = 2 (2 - 2\\nu) c_T (\\partial r/\\partial n) / r`, with
    :math:`c_U = 1/(8\\pi(1-\\nu))`, :math:`c_T = -1/(4\\pi(1-\\nu))` and the length
    scale :math:`\\ell`.
    """
    dx2 = dx * dx
    d2 = dy * dy
    d2 += dx2
    id2 = np.divide(1.0, d2)
    rxx = dx2
    rxx *= id2  # r,x^2
    rxy = dx * dy
    rxy *= id2  # r,x r,y
    cu = 1.0 / (8.0 * np.pi * (1.0 - nu))
    ct = -1.0 / (4.0 * np.pi * (1.0 - nu))
    if scale is not None:
        cu, ct = cu * scale, ct * scale
    buf = np.empty((2, 2, 2, *d2.shape))
    # U: (3 - 4 nu) ln(1/r) delta + r,l r,k, times cu; ln r = ln(r^2) / 2
    lg = np.log(d2)
    lg -= 2.0 * np.log(length_scale)
    lg *= -0.5 * (3.0 - 4.0 * nu) * cu
    u00, u01, u10, u11 = buf[0, 0, 0], buf[0, 0, 1], buf[0, 1, 0], buf[0, 1, 1]
    np.multiply(rxx, cu, out=u00)
    u00 += lg
    # U_11 + U_00 = 2 lg + cu (r,x^2 + r,y^2 = 1)
    np.multiply(lg, 2.0, out=u11)
    u11 += cu
    u11 -= u00
    np.multiply(rxy, cu, out=u01)
    u10[...] = u01
    # T: ct / r [dr/dn ((1 - 2 nu) delta + 2 r,l r,k) - (1 - 2 nu)(r,l n_k - r,k n_l)]
    a = 1.0 - 2.0 * nu
    w = id2
    w *= ct  # ct / r^2 (id2 is no longer needed)
    cdr = dx * nx
    cdr += dy * ny
    cdr *= w  # ct dr/dn / r
    skew = dx * ny
    skew -= dy * nx
    skew *= w
    skew *= a
    t00, t01, t10, t11 = buf[1, 0, 0], buf[1, 0, 1], buf[1, 1, 0], buf[1, 1, 1]
    np.multiply(rxx, 2.0, out=t00)
    t00 += a
    t00 *= cdr
    # T_00 + T_11 = (2 a + 2) ct dr/dn / r
    np.multiply(cdr, 2.0 * a + 2.0, out=t11)
    t11 -= t00
    sym = cdr
    sym *= rxy
    sym *= 2.0
    np.subtract(sym, skew, out=t01)
    np.add(sym, skew, out=t10)
    return buf


def kelvin_D(r: np.ndarray, nu: float) -> np.ndarray:
    """Stress kernel ``D_kij`` acting on boundary tractions (Somigliana stress identity) [1/m].

    Parameters
    ----------
    r : ndarray, shape (..., 2)
        Boundary point minus interior point [m].
    nu : float
        Poisson's ratio [-].

    Returns
    -------
    ndarray, shape (..., 2, 2, 2)
        ``D[..., k, i, j]`` with ``sigma_ij = int D_kij t_k dS - int S_kij u_k dS``.

    Notes
    -----
    Brebbia, Telles & Wrobel (1984), Eq. (11.44) (sign for ``r = x - x0``):

    .. math:: D_{kij} = \\frac{1}{4\\pi(1-\\nu) r}\\left[(1-2\\nu)(\\delta_{ki} r_{,j}
              + \\delta_{kj} r_{,i} - \\delta_{ij} r_{,k}) + 2 r_{,i} r_{,j} r_{,k}\\right]
    """
    dist, rx, ry = _geometry(np.asarray(r, dtype=float))
    rv = (rx, ry)
    c = 1.0 / (4.0 * np.pi * (1.0 - nu) * dist)
    a = 1.0 - 2.0 * nu
    out = np.empty((*dist.shape, 2, 2, 2))
    for k in range(2):
        for i in range(2):
            for j in range(2):
                term = 2.0 * rv[i] * rv[j] * rv[k]
                term = term + a * ((k == i) * rv[j] + (k == j) * rv[i] - (i == j) * rv[k])
                out[..., k, i, j] = c * term
    return out


def kelvin_S(r: np.ndarray, n: np.ndarray, nu: float) -> np.ndarray:
    """Stress kernel ``S_kij`` acting on boundary displacements, per unit shear modulus [1/m^2].

    Parameters
    ----------
    r : ndarray, shape (..., 2)
        Boundary point minus interior point [m].
    n : ndarray, shape (..., 2)
        Outward unit normal at the boundary point [-].
    nu : float
        Poisson's ratio [-].

    Returns
    -------
    ndarray, shape (..., 2, 2, 2)
        ``S[..., k, i, j]`` (multiply by the shear modulus).

    Notes
    -----
    Brebbia, Telles & Wrobel (1984), Eq. (11.45):

    .. math:: S_{kij} = \\frac{1}{2\\pi(1-\\nu) r^2}\\Big\\{2\\frac{\\partial r}{\\partial n}
              \\left[(1-2\\nu)\\delta_{ij} r_{,k} + \\nu(\\delta_{ik} r_{,j} + \\delta_{jk} r_{,i})
              - 4 r_{,i} r_{,j} r_{,k}\\right] + 2\\nu(n_i r_{,j} r_{,k} + n_j r_{,i} r_{,k})
              + (1-2\\nu)(2 n_k r_{,i} r_{,j} + n_j\\delta_{ik} + n_i\\delta_{jk})
              - (1-4\\nu) n_k\\delta_{ij}\\Big\\}
    """
    dist, rx, ry = _geometry(np.asarray(r, dtype=float))
    rv = (rx, ry)
    nv = (n[..., 0], n[..., 1])
    drdn = rx * nv[0] + ry * nv[1]
    c = 1.0 / (2.0 * np.pi * (1.0 - nu) * dist**2)
    a = 1.0 - 2.0 * nu
    out = np.empty((*dist.shape, 2, 2, 2))
    for k in range(2):
        for i in range(2):
            for j in range(2):
                t1 = a * (i == j) * rv[k] + nu * ((i == k) * rv[j] + (j == k) * rv[i])
                t1 = 2.0 * drdn * (t1 - 4.0 * rv[i] * rv[j] * rv[k])
                t2 = 2.0 * nu * (nv[i] * rv[j] * rv[k] + nv[j] * rv[i] * rv[k])
                t3 = a * (2.0 * nv[k] * rv[i] * rv[j] + nv[j] * (i == k) + nv[i] * (j == k))
                t4 = -(1.0 - 4.0 * nu) * nv[k] * (i == j)
                out[..., k, i, j] = c * (t1 + t2 + t3 + t4)
    return out


def stokeslet(r: np.ndarray) -> np.ndarray:
    """2D Stokeslet ``G_lk / (4 pi)``: velocity from a unit line force at unit viscosity.

    Parameters
    ----------
    r : ndarray, shape (..., 2)
        Field point minus source point [m].

    Returns
    -------
    ndarray, shape (..., 2, 2)

    Notes
    -----
    Pozrikidis (1992), *Boundary Integral and Singularity Methods*, Eq. (2.6.19):

    .. math:: u_k = \\frac{1}{4\\pi\\eta}
              \\left(-\\delta_{lk}\\ln r + \\frac{r_l r_k}{r^2}\\right) f_l
    """
    r = np.asarray(r, dtype=float)
    r2 = r[..., 0] ** 2 + r[..., 1] ** 2
    eye = np.eye(2)
    out = (
        -0.5 * np.log(r2)[..., None, None] * eye
        + r[..., :, None] * r[..., None, :] / r2[..., None, None]
    )
    return out / (4.0 * np.pi)


def stresslet(r: np.ndarray, n: np.ndarray) -> np.ndarray:
    """Traction of the 2D Stokeslet flow on a surface of normal ``n`` [1/m].

    Parameters
    ----------
    r : ndarray, shape (..., 2)
        Field point minus source point [m].
    n : ndarray, shape (..., 2)
        Unit normal [-].

    Returns
    -------
    ndarray, shape (..., 2, 2)
        ``T[..., l, k] = -(1/pi) r_l r_k (r . n) / r^4``.

    Notes
    -----
    Pozrikidis (1992), Eq. (2.6.20), :math:`T_{ijk} = -4 r_i r_j r_k / r^4` scaled by
    :math:`1/(4\\pi)`.
    """
    r = np.asarray(r, dtype=float)
    r2 = r[..., 0] ** 2 + r[..., 1] ** 2
    rn = r[..., 0] * n[..., 0] + r[..., 1] * n[..., 1]
    return -(r[..., :, None] * r[..., None, :]) * (rn / r2**2)[..., None, None] / np.pi


def stokes_pressure(r: np.ndarray) -> np.ndarray:
    """Pressure of the 2D Stokeslet ``p_l = r_l / (2 pi r^2)`` [1/m].

    Parameters
    ----------
    r : ndarray, shape (..., 2)
        Field point minus source point [m].

    Returns
    -------
    ndarray, shape (..., 2)
        Pressure from a unit force in direction ``l``.

    Notes
    -----
    Pozrikidis (1992), Eq. (2.6.19).
    """
    r = np.asarray(r, dtype=float)
    r2 = r[..., 0] ** 2 + r[..., 1] ** 2
    return r / (2.0 * np.pi * r2[..., None])
