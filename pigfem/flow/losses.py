"""Loss coefficients of the parts of a bypass (thesis Ch. 8): wall friction, contraction,
expansion and the deflector disk.

Churchill's friction factor (Eqs. 8.1-8.3, in the Fanning and the Darcy form), Idelchik's
sharp-contraction entry, the Borda-Carnot expansion and the deflector-disk term of Eq. 8.5;
:func:`pigfem.flow.pressure_drop.bypass_cd` sums them into the bypass's ``Cd``.
"""

from __future__ import annotations

import math

import numpy as np

from pigfem.core.errors import InputError

__all__ = [
    "churchill_darcy",
    "churchill_fanning",
    "contraction_idelchik",
    "deflector_disk_loss",
    "expansion_borda_carnot",
]


def _area_ratio(area_ratio):
    a = np.asarray(area_ratio, dtype=float)
    if np.any(~np.isfinite(a)) or np.any(a < 0.0) or np.any(a > 1.0):
        raise InputError(f"area ratio A1/A0 must lie in [0, 1], got {area_ratio}")
    return float(a) if a.ndim == 0 else a


def _check_positive(name: str, value) -> None:
    if value is None or not (math.isfinite(value) and value > 0.0):
        raise InputError(f"{name} must be finite and > 0, got {value}")


def churchill_fanning(re, rel_roughness):
    """Churchill's Fanning friction factor, all flow regimes.

    Parameters
    ----------
    re : float or array_like
        Reynolds number (> 0) [-].
    rel_roughness : float or array_like
        Relative roughness ``eps/d`` (>= 0) [-].

    Returns
    -------
    float or ndarray
        Fanning friction factor (laminar limit ``16/Re``) [-].

    Notes
    -----
    Thesis Eqs. 8.1-8.3 (Churchill, Chem. Eng. 84 (1977) 91):

    .. math::
        f = 2\\left[\\left(\\frac{8}{Re}\\right)^{12} + (A + B)^{-3/2}\\right]^{1/12},\\quad
        A = \\left[2.457 \\ln\\frac{1}{(7/Re)^{0.9} + 0.27\\,\\varepsilon/d}\\right]^{16},\\quad
        B = \\left(\\frac{37530}{Re}\\right)^{16}

    Evaluated in logarithms (``logaddexp``) so that neither ``(8/Re)**12`` at tiny ``Re``
    nor ``B`` overflows; the result is the same expression to round-off.

    Examples
    --------
    The laminar limit ``16/Re`` and a smooth turbulent bore:

    >>> from pigfem.flow import churchill_fanning
    >>> round(churchill_fanning(100.0, 0.0), 6), round(churchill_fanning(1e5, 0.0), 5)
    (0.16, 0.00447)
    """
    re = np.asarray(re, dtype=float)
    eps = np.asarray(rel_roughness, dtype=float)
    if np.any(~np.isfinite(re)) or np.any(re <= 0.0):
        raise InputError("Reynolds number must be finite and > 0")
    if np.any(~np.isfinite(eps)) or np.any(eps < 0.0):
        raise InputError("relative roughness must be finite and >= 0")
    ln_arg = np.abs(np.log((7.0 / re) ** 0.9 + 0.27 * eps))
    with np.errstate(divide="ignore"):  # ln_arg = 0 gives log A = -inf, handled by logaddexp
        log_a = 16.0 * np.log(2.457 * ln_arg)
    log_b = 16.0 * np.log(37530.0 / re)
    log_sum = np.logaddexp(12.0 * np.log(8.0 / re), -1.5 * np.logaddexp(log_a, log_b))
    f = 2.0 * np.exp(log_sum / 12.0)
    return float(f) if f.ndim == 0 else f


def churchill_darcy(re, rel_roughness):
    """Churchill's Darcy friction factor ``4 f_Fanning`` (laminar ``64/Re``) [-].

    Parameters
    ----------
    re : float or array_like
        Reynolds number (> 0) [-].
    rel_roughness : float or array_like
        Relative roughness ``eps/d`` [-].

    Notes
    -----
    .. math:: f_D = 4 f_F  \\quad \\text{(thesis Eq. 8.1 gives } f_F\\text{)}

    Examples
    --------
    >>> from pigfem.flow import churchill_darcy
    >>> round(churchill_darcy(100.0, 0.0), 6), round(churchill_darcy(1e5, 0.0), 5)
    (0.64, 0.01787)
    """
    return 4.0 * churchill_fanning(re, rel_roughness)


def contraction_idelchik(area_ratio):
    """Idelchik's loss of the sharp entry from the pipe into the bypass [-].

    Parameters
    ----------
    area_ratio : float or array_like
        ``A1/A0`` in [0, 1] [-].

    Notes
    -----
    First term of thesis Eqs. 8.4-8.5 (Idelchik, sharp-edged sudden contraction, turbulent),
    on the bypass velocity; it tends to the sharp-entrance value 0.5 as ``A1/A0 -> 0``:

    .. math:: \\zeta_c = 0.5\\,(1 - A_1/A_0)^{0.75}

    Examples
    --------
    >>> from pigfem.flow import TABLE_8_1, contraction_idelchik
    >>> contraction_idelchik(0.0), round(contraction_idelchik(TABLE_8_1.area_ratio), 4)
    (0.5, 0.4568)
    """
    a = _area_ratio(area_ratio)
    return 0.5 * (1.0 - a) ** 0.75


def expansion_borda_carnot(area_ratio):
    """Borda-Carnot loss of the sudden expansion from the bypass into the pipe [-].

    Parameters
    ----------
    area_ratio : float or array_like
        ``A1/A0`` in [0, 1] [-].

    Notes
    -----
    Last term of thesis Eq. 8.4, on the bypass velocity:

    .. math:: \\zeta_e = (1 - A_1/A_0)^2

    Examples
    --------
    >>> from pigfem.flow import TABLE_8_1, expansion_borda_carnot
    >>> expansion_borda_carnot(0.0), round(expansion_borda_carnot(TABLE_8_1.area_ratio), 4)
    (1.0, 0.7859)
    """
    a = _area_ratio(area_ratio)
    return (1.0 - a) ** 2


def deflector_disk_loss(d: float, dplate: float, wplate: float) -> float:
    """Loss of the deflector disk in front of the bypass exit [-].

    Parameters
    ----------
    d : float
        Bypass diameter [m].
    dplate : float
        Deflector disk diameter [m].
    wplate : float
        Gap between bore exit and disk [m].

    Notes
    -----
    Last two terms of thesis Eq. 8.5 (Idelchik [52] in the thesis):

    .. math:: \\zeta_d = \\frac{2 d_{plate}}{d} + 0.155\\frac{d^2}{w_{plate}^2} - 1.85

    which is identically ``0.55 + 4 (b/d - 0.1) + 0.155 / (w/d)**2`` with the disk overlap
    ``b = (dplate - d)/2``, the form of Idelchik's disk-valve resistance. The thesis does not
    give a range of validity; Table 8.1 has ``b/d = 0.056``, ``w/d = 0.35``. It replaces the
    expansion term (the jet turns at the disk instead of expanding straight on).

    Examples
    --------
    Thesis Table 8.1's deflector disk:

    >>> from pigfem.flow import deflector_disk_loss
    >>> round(deflector_disk_loss(0.032, dplate=0.0356, wplate=0.0112), 4)
    1.6403
    """
    _check_positive("bypass diameter d", d)
    _check_positive("deflector disk diameter dplate", dplate)
    _check_positive("deflector disk distance wplate", wplate)
    return 2.0 * dplate / d + 0.155 * d**2 / wplate**2 - 1.85
