"""Plate and moment formulas the FE disk is checked against under a pure rim moment.

Kirchhoff's annular plate clamped at the spacer edge and loaded by an edge moment
(Timoshenko & Woinowsky-Krieger), and the bending moment of the analytical wall force model
(thesis Ch. 3.1) as a function of the arc angle, with its inverse.
"""

from __future__ import annotations

import numpy as np

from pigfem.analytical.wall import moments
from pigfem.core.errors import InputError

__all__ = ["BETA_TABLE", "analytical_beta", "analytical_moment", "plate_rotation"]

#: points of the beta table that inverts the analytical moment
BETA_TABLE = 20001


def plate_rotation(disk, moment: float, E: float, nu: float) -> float:
    """Rim rotation [rad] of a Kirchhoff annular plate under an edge moment per radian.

    Parameters
    ----------
    disk : SealingDisk
        Inner edge ``a = rp`` [m] clamped, outer edge ``b = rs`` [m] free, thickness ``t`` [m].
    moment : float
        Edge moment per radian [N m/rad] (``m_b b``).
    E, nu : float
        Young's modulus [Pa] and Poisson's ratio [-].

    Notes
    -----
    Timoshenko & Woinowsky-Krieger, Theory of Plates and Shells, Sec. 17: with no lateral
    load the slope is :math:`\\theta = C_1 r + C_2 / r`; :math:`\\theta(a) = 0` and
    :math:`m_r(b) = D (\\theta' + \\nu \\theta / r) = m_b` give

    .. math:: \\theta(b) = \\frac{m_b (b - a^2/b)}{D [(1 + \\nu) + (1 - \\nu) a^2 / b^2]},
              \\quad D = \\frac{E t^3}{12 (1 - \\nu^2)}

    Examples
    --------
    >>> from pigfem.analytical.plate import plate_rotation
    >>> from pigfem.core import get_disk
    >>> round(plate_rotation(get_disk("bh-53"), 1.0, E=12.25e6, nu=0.45), 4)  # [rad]
    0.1033
    """
    a, b, t = disk.rp, disk.rs, disk.t
    D = E * t**3 / (12.0 * (1.0 - nu**2))
    c1 = moment / b / (D * ((1.0 + nu) + (1.0 - nu) * a**2 / b**2))
    return float(c1 * (b - a**2 / b))


def analytical_moment(disk, beta, E: float, nu: float):
    """``Mc + Mt + Mtheta`` [N m/rad] of the analytical model at arc angles ``beta`` [rad].

    Parameters
    ----------
    disk : SealingDisk
        Geometry [m].
    beta : float or array
        Arc angles [rad].
    E, nu : float
        Young's modulus [Pa] and Poisson's ratio [-].

    Notes
    -----
    The internal moments of thesis Eq. 3.9-3.14 (:func:`pigfem.analytical.wall.moments`), the
    right-hand side of the moment balance without the pressure term.

    Examples
    --------
    >>> from pigfem.analytical.plate import analytical_moment
    >>> from pigfem.core import get_disk
    >>> round(float(analytical_moment(get_disk("bh-53"), 0.5, E=12.25e6, nu=0.45)), 3)
    3.081
    """
    m = moments(np.asarray(beta, dtype=float), disk, E, nu)
    return m["Mc"] + m["Mt"] + m["Mtheta"]


def analytical_beta(disk, moment, E: float, nu: float):
    """Arc angle [rad] at which ``Mc + Mt + Mtheta`` equals ``moment`` [N m/rad].

    Parameters
    ----------
    disk : SealingDisk
        Geometry [m].
    moment : float or array_like
        Internal moment per radian [N m/rad].
    E, nu : float
        Young's modulus [Pa] and Poisson's ratio [-], as in :func:`analytical_moment`.

    Notes
    -----
    The inverse of thesis Eq. 3.12-3.14 summed. The internal moment increases monotonically
    with ``beta`` on (0, pi), so a dense table and linear interpolation (error below 1e-6
    rad) invert it.

    Examples
    --------
    >>> from pigfem.analytical.plate import analytical_beta, analytical_moment
    >>> from pigfem.core import get_disk
    >>> disk = get_disk("bh-53")
    >>> m = analytical_moment(disk, 0.5, E=12.25e6, nu=0.45)
    >>> round(float(analytical_beta(disk, m, E=12.25e6, nu=0.45)), 5)
    0.5
    """
    grid = np.linspace(1e-4, np.pi - 1e-4, BETA_TABLE)
    table = analytical_moment(disk, grid, E, nu)
    m = np.asarray(moment, dtype=float)
    if np.any(m <= table[0]) or np.any(m >= table[-1]):
        raise InputError("moment outside the analytical model's range (0, pi)")
    return np.interp(m, table, grid)
