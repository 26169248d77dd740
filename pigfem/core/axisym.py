"""The one place that fixes the axisymmetric coordinate convention.

pigfem models the sealing disk in the meridian plane: coordinate 0 is the radius ``r``,
coordinate 1 is the axial position ``z`` (along the pipe). Axisymmetric integrals are taken
per radian (weight ``r``, no ``2 pi``), so a rim reaction integrates directly to Fcirc in N/rad.
"""

from __future__ import annotations

import numpy as np

__all__ = ["R", "Z", "hoop_stretch", "per_radian_weight", "radius", "revolved_volume"]

#: index of the radial coordinate
R = 0
#: index of the axial coordinate
Z = 1


def radius(x):
    """Radial coordinate of points.

    Parameters
    ----------
    x : array_like, shape (2, ...)
        Points in the meridian plane [m], coordinate 0 = r, 1 = z.

    Returns
    -------
    numpy.ndarray
        ``r`` [m], same trailing shape as ``x``.
    """
    return np.asarray(x)[R]


def per_radian_weight(x):
    """Integration weight of axisymmetric forms, per radian of circumference.

    Notes
    -----
    .. math:: \\int_V f \\, dV = \\int_0^{2\\pi} \\int_A f \\, r \\, dA \\, d\\theta,

    and pigfem drops the outer integral, so the weight is ``r`` [m].
    """
    return radius(x)


def hoop_stretch(x, u_r):
    """Hoop (circumferential) stretch ``1 + u_r / r`` [-].

    Parameters
    ----------
    x : array_like, shape (2, ...)
        Reference points [m].
    u_r : array_like
        Radial displacement at those points [m].

    Notes
    -----
    A ring of radius ``r`` moved to ``r + u_r`` is stretched by one plus the hoop strain
    ``u_r / r`` (Timoshenko & Goodier 1970, Theory of Elasticity, Ch. 4):

    .. math:: \\lambda_\\theta = F_{\\theta\\theta} = \\frac{r + u_r}{r}

    Examples
    --------
    The rim of the Baker Hughes disk pushed 3.2 mm inward:

    >>> from pigfem.core.axisym import hoop_stretch
    >>> round(float(hoop_stretch([[0.1615], [0.0]], -0.0032)[0]), 4)
    0.9802
    """
    return 1.0 + np.asarray(u_r) / radius(x)


def revolved_volume(area, centroid_r, angle=2.0 * np.pi):
    """Volume of a plane region revolved about the z axis (Pappus's second theorem).

    Parameters
    ----------
    area : float
        Area of the meridian region [m^2].
    centroid_r : float
        Radial coordinate of its centroid [m].
    angle : float, optional
        Revolution angle [rad]; ``2 pi`` for the full body.

    Notes
    -----
    .. math:: V = \\theta \\, \\bar r \\, A

    Examples
    --------
    The Baker Hughes disk's rectangular section revolved is an annulus:

    >>> import math
    >>> from pigfem.core.axisym import revolved_volume
    >>> rs, ri, t = 0.1615, 0.0585, 0.015
    >>> v = revolved_volume((rs - ri) * t, 0.5 * (rs + ri))
    >>> math.isclose(v, math.pi * (rs**2 - ri**2) * t)
    True
    """
    return angle * centroid_r * area
