"""Hertz line contact, the Winkler contact stiffness K2, and Johnson's approach of a cylinder.

Thesis App. D.1-D.2: plane strain, force per unit length ``F`` [N/m].
All functions take scalars or arrays (broadcast) and return floats for scalar input.

Hertz: half-width ``a = sqrt(4 F R / (pi E*))``, peak pressure ``p0 = sqrt(F E* / (pi R))``
and the elliptical profile ``p = p0 sqrt(1 - x^2 / a^2)``. Winkler (thesis Eq. D.7-D.16):
``p = (K2 / a)(delta - x^2 / (2 R))``, ``a = sqrt(2 R delta)``, ``F = 4 K2 delta / 3``.
Hertz's 2D theory leaves the approach (indentation) undetermined up to a reference point;
:func:`cylinder_approach` and :func:`cylinder_on_flat` give Johnson's forms with a stated
reference so an FEM force-indentation curve can be compared.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pigfem.core.errors import InputError

__all__ = [
    "WINKLER_FACTORS",
    "HertzLineContact",
    "JohnsonCylinder",
    "WinklerLineContact",
    "cylinder_approach",
    "cylinder_on_flat",
    "effective_modulus",
    "effective_radius",
    "hertz_line_contact",
    "winkler_line_contact",
    "winkler_stiffness",
]

#: K2 / E* for each way of matching Winkler to Hertz (thesis Eq. D.14-D.16); "mean" is the
#: exact mean 1.01346 of the two, "thesis" the rounded 1.013 the thesis uses
WINKLER_FACTORS = {
    "half_width": 3.0 * math.pi / 8.0,
    "peak": 8.0 / (3.0 * math.pi),
    "mean": 0.5 * (3.0 * math.pi / 8.0 + 8.0 / (3.0 * math.pi)),
    "thesis": 1.013,
}


@dataclass(frozen=True)
class HertzLineContact:
    """Hertz solution of a line contact.

    Parameters
    ----------
    force : float or numpy.ndarray
        Load per unit length ``F`` [N/m].
    radius : float
        Effective radius ``R`` [m].
    E_star : float
        Effective plane-strain modulus ``E*`` [Pa].
    half_width : float or numpy.ndarray
        Contact half-width ``a`` [m].
    peak_pressure : float or numpy.ndarray
        ``p0`` [Pa].
    mean_pressure : float or numpy.ndarray
        ``F / (2 a) = pi p0 / 4`` [Pa].
    """

    force: float | np.ndarray
    radius: float
    E_star: float
    half_width: float | np.ndarray
    peak_pressure: float | np.ndarray
    mean_pressure: float | np.ndarray

    def pressure(self, x):
        """Contact pressure ``p0 sqrt(1 - x^2/a^2)`` at ``x`` [m] (0 outside), in Pa.

        Needs a scalar ``force``.
        """
        if np.ndim(self.half_width):
            raise InputError("pressure(x) needs a contact of one load")
        s = np.clip(1.0 - (np.asarray(x, dtype=float) / self.half_width) ** 2, 0.0, None)
        return self.peak_pressure * np.sqrt(s)


@dataclass(frozen=True)
class WinklerLineContact:
    """Winkler (elastic foundation) line contact of thesis App. D.1.

    Parameters
    ----------
    indentation : float or numpy.ndarray
        Approach at the centre ``delta_o`` [m].
    radius : float
        Effective radius ``R`` [m].
    K2 : float
        Foundation constant [Pa] (``K = K2 / a``).
    force : float or numpy.ndarray
        ``F = 4 K2 delta_o / 3`` [N/m].
    half_width : float or numpy.ndarray
        ``a = sqrt(2 R delta_o)`` [m].
    peak_pressure : float or numpy.ndarray
        ``K2 delta_o / a`` [Pa].
    """

    indentation: float | np.ndarray
    radius: float
    K2: float
    force: float | np.ndarray
    half_width: float | np.ndarray
    peak_pressure: float | np.ndarray

    def pressure(self, x):
        """``(K2/a)(delta_o - x^2/(2R))`` at ``x`` [m] (0 outside the contact), in Pa."""
        if np.ndim(self.half_width):
            raise InputError("pressure(x) needs a contact of one indentation")
        x = np.asarray(x, dtype=float)
        p = self.K2 / self.half_width * (self.indentation - x**2 / (2.0 * self.radius))
        return np.clip(p, 0.0, None)


@dataclass(frozen=True)
class JohnsonCylinder:
    """Force-approach relation of an elastic cylinder pressed on a rigid flat.

    Parameters
    ----------
    indentation : float or numpy.ndarray
        Approach of the reference point (see ``reference``) towards the flat [m].
    force : float or numpy.ndarray
        Load per unit length [N/m].
    half_width, peak_pressure : float or numpy.ndarray
        Hertz ``a`` [m] and ``p0`` [Pa] at that load.
    reference : str
        ``"centre"`` (the cylinder axis) or ``"depth"`` (a point at ``depth`` on the axis).
    depth : float or None
        Reference depth below the contact [m] for ``reference="depth"``.
    """

    indentation: float | np.ndarray
    force: float | np.ndarray
    half_width: float | np.ndarray
    peak_pressure: float | np.ndarray
    reference: str
    depth: float | None


# ---------------------------------------------------------------- input checks
def _arr(name, v, *, allow_inf=False, allow_zero=False):
    a = np.asarray(v, dtype=float)
    bad = np.isnan(a) | (np.isinf(a) if not allow_inf else np.zeros(a.shape, dtype=bool))
    bad |= (a < 0) if allow_zero else (a <= 0)
    if a.size == 0 or np.any(bad):
        kind = ">= 0" if allow_zero else "> 0"
        raise InputError(f"{name} must be finite and {kind}, got {v!r}")
    return a


def _nu(name, v):
    a = np.asarray(v, dtype=float)
    if a.size == 0 or np.any(~np.isfinite(a)) or np.any((a <= -1.0) | (a > 0.5)):
        raise InputError(f"{name} must lie in (-1, 0.5], got {v!r}")
    return a


def _out(*values):
    """Floats for scalar results, arrays otherwise."""
    res = [float(v) if np.ndim(v) == 0 else np.asarray(v, dtype=float) for v in values]
    return res if len(res) > 1 else res[0]


# ---------------------------------------------------------------- Hertz
def effective_modulus(E1, nu1, E2=math.inf, nu2=0.0):
    """Plane-strain contact modulus ``E*`` of two bodies [Pa].

    Parameters
    ----------
    E1, nu1 : float
        Young's modulus [Pa] and Poisson's ratio [-] of body 1.
    E2, nu2 : float, optional
        The same for body 2; the default ``E2 = inf`` is a rigid body.

    Notes
    -----
    Thesis Eq. D.17; Johnson (1985), Contact Mechanics, Sec. 4.2 (pp. 99-104):

    .. math:: \\frac{1}{E^*} = \\frac{1 - \\nu_1^2}{E_1} + \\frac{1 - \\nu_2^2}{E_2}

    (the thesis text calls ``E/(1 - nu^2)`` a plane *stress* modulus; it is the plane-strain
    one).

    Examples
    --------
    The thesis's rubber on a rigid flat, and two equal rubber cylinders (App. D.2):

    >>> from pigfem.analytical import effective_modulus
    >>> round(effective_modulus(12.25e6, 0.45) / 1e6, 4)
    15.3605
    >>> round(effective_modulus(12.25e6, 0.45, 12.25e6, 0.45) / 1e6, 4)
    7.6803
    """
    E1 = _arr("E1", E1)
    E2 = _arr("E2", E2, allow_inf=True)
    inv = (1.0 - _nu("nu1", nu1) ** 2) / E1 + (1.0 - _nu("nu2", nu2) ** 2) / E2
    return _out(1.0 / inv)


def effective_radius(R1, R2=math.inf):
    """Effective radius ``R`` [m] of two cylinders (``R2 = inf``: a flat).

    Notes
    -----
    Thesis Eq. D.18: :math:`1/R = 1/R_1 + 1/R_2`.

    Parameters
    ----------
    R1 : float
        Radius of body 1 [m].
    R2 : float, optional
        Radius of body 2 [m]; the default ``inf`` is a flat.

    Examples
    --------
    >>> from pigfem.analytical import effective_radius
    >>> effective_radius(2.0, 2.0), effective_radius(2.0)
    (1.0, 2.0)
    """
    inv = 1.0 / _arr("R1", R1, allow_inf=True) + 1.0 / _arr("R2", R2, allow_inf=True)
    if np.any(inv == 0):
        raise InputError("two flats have no effective radius")
    return _out(1.0 / inv)


def hertz_line_contact(F, R, E_star) -> HertzLineContact:
    """Hertz line contact: half-width, peak and mean pressure.

    Parameters
    ----------
    F : float or array_like
        Load per unit length [N/m], > 0.
    R : float
        Effective radius [m].
    E_star : float
        Effective plane-strain modulus [Pa] (:func:`effective_modulus`).

    Notes
    -----
    Thesis Eq. D.12-D.13 (Johnson 1985, Sec. 4.3):

    .. math:: a = \\sqrt{\\frac{4 F R}{\\pi E^*}}, \\qquad
              p_0 = \\sqrt{\\frac{F E^*}{\\pi R}} = \\frac{2 F}{\\pi a}

    Examples
    --------
    The thesis's cylinder (App. D.2: R = 2 m, E = 12.25 MPa, nu = 0.45) under 10 kN/m:

    >>> from pigfem.analytical import effective_modulus, hertz_line_contact
    >>> h = hertz_line_contact(1e4, 2.0, effective_modulus(12.25e6, 0.45))
    >>> round(h.half_width * 1e3, 2), round(h.peak_pressure / 1e3, 1)
    (40.72, 156.4)
    >>> round(h.mean_pressure / h.peak_pressure, 4)  # pi / 4
    0.7854
    """
    F = _arr("force F", F)
    R = float(_arr("radius R", R))
    Es = float(_arr("E_star", E_star))
    a = np.sqrt(4.0 * F * R / (math.pi * Es))
    p0 = np.sqrt(F * Es / (math.pi * R))
    pm = F / (2.0 * a)
    a, p0, pm, F = _out(a, p0, pm, F)
    return HertzLineContact(F, R, Es, a, p0, pm)


# ---------------------------------------------------------------- Winkler
def winkler_stiffness(E_star, match="mean"):
    """Winkler foundation constant ``K2`` [Pa] matched to Hertz.

    Parameters
    ----------
    E_star : float
        Effective plane-strain modulus [Pa].
    match : {"half_width", "peak", "mean", "thesis"}
        Match Hertz's half-width (``3 pi / 8 = 1.178``), its peak pressure
        (``8 / (3 pi) = 0.848``), the exact mean of the two (1.01346), or the thesis's
        rounded mean 1.013 (Eq. D.16).

    Notes
    -----
    Equating the Winkler half-width :math:`a^2 = 3 R F / (2 K_2)` (Eq. D.10) with Hertz's
    :math:`4 F R / (\\pi E^*)` and the Winkler peak :math:`\\sqrt{3 F K_2 / (8 R)}` (Eq. D.11)
    with Hertz's :math:`\\sqrt{F E^* / (\\pi R)}`:

    .. math:: K_2 = \\frac{3\\pi}{8} E^* \\quad\\text{or}\\quad K_2 = \\frac{8}{3\\pi} E^*

    Examples
    --------
    >>> from pigfem.analytical import winkler_stiffness
    >>> round(winkler_stiffness(1.0), 5), winkler_stiffness(1.0, "thesis")
    (1.01346, 1.013)
    """
    if match not in WINKLER_FACTORS:
        raise InputError(f"match must be one of {sorted(WINKLER_FACTORS)}, got {match!r}")
    return _out(WINKLER_FACTORS[match] * _arr("E_star", E_star))


def winkler_line_contact(indentation, R, K2) -> WinklerLineContact:
    """Winkler line contact of a cylinder indented by ``delta_o``.

    Parameters
    ----------
    indentation : float or array_like
        Centre approach ``delta_o`` [m], > 0.
    R : float
        Effective radius [m].
    K2 : float
        Foundation constant [Pa] (:func:`winkler_stiffness`).

    Notes
    -----
    Thesis Eq. D.5, D.7-D.9:

    .. math:: a = \\sqrt{2 R \\delta_o}, \\qquad
              F = \\frac{2 K_2 a^2}{3 R} = \\frac{4 K_2 \\delta_o}{3}, \\qquad
              p_{max} = \\frac{K_2 \\delta_o}{a}

    The parabolic profile stands for the cylinder only while ``a < R`` (``delta_o < R/2``);
    beyond that an ``InputError``.

    Examples
    --------
    Matched to Hertz's half-width (Eq. D.14), Winkler gives Hertz's ``a`` at the same force:

    >>> from pigfem.analytical import (
    ...     effective_modulus, hertz_line_contact, winkler_line_contact, winkler_stiffness)
    >>> Es = effective_modulus(12.25e6, 0.45)
    >>> w = winkler_line_contact(0.01, 2.0, winkler_stiffness(Es, "half_width"))
    >>> round(w.force / 1e3, 1), round(w.half_width, 4)
    (241.3, 0.2)
    >>> round(hertz_line_contact(w.force, 2.0, Es).half_width / w.half_width, 6)
    1.0
    """
    d = _arr("indentation", indentation)
    R = float(_arr("radius R", R))
    K2 = float(_arr("K2", K2))
    a = np.sqrt(2.0 * R * d)
    if np.any(a >= R):
        # the profile x^2/(2R) stands for the cylinder only while the contact is narrower
        raise InputError(f"indentation {np.max(d):.4g} m gives a Winkler half-width >= R")
    F = 4.0 * K2 * d / 3.0
    p0 = K2 * d / a
    d, F, a, p0 = _out(d, F, a, p0)
    return WinklerLineContact(d, R, K2, F, a, p0)


# ---------------------------------------------------------------- Johnson's approach
def _reference(R, reference, depth, nu):
    """``(A, k)`` of the approach ``delta = c F (ln(A / (c F)) - k)``, ``c = (1-nu^2)/(pi E)``."""
    if reference == "centre":
        return 4.0 * R, np.ones_like(nu)
    if reference == "depth":
        d = float(_arr("depth", depth))
        return d * d / R, nu / (1.0 - nu)
    raise InputError(f"reference must be 'centre' or 'depth', got {reference!r}")


def cylinder_approach(F, R, E, nu, *, reference="centre", depth=None):
    """Approach [m] of an elastic cylinder on a rigid flat under ``F`` [N/m].

    Parameters
    ----------
    F : float or array_like
        Load per unit length [N/m].
    R : float
        Cylinder radius [m].
    E, nu : float
        Young's modulus [Pa] and Poisson's ratio [-] of the cylinder.
    reference : {"centre", "depth"}
        ``"centre"``: approach of the cylinder axis, the cylinder loaded by a diametrically
        opposite line load (Johnson's compressed disc); ``"depth"``: approach of the point at
        ``depth`` below the contact on the axis of a half-space (needs ``depth >> a``).
    depth : float, optional
        Reference depth [m] for ``reference="depth"``.

    Notes
    -----
    With :math:`c = (1 - \\nu^2)/(\\pi E)` and the Hertz half-width :math:`a^2 = 4 c F R`
    (rigid flat), Johnson (1985), Contact Mechanics (two-dimensional contact of cylinders,
    pp. 99-104, and the compression of a cylinder, the relation cited as Eq. 5.36) gives

    .. math:: \\delta_{centre} = c F \\left(2 \\ln\\frac{4R}{a} - 1\\right), \\qquad
              \\delta_{depth} = c F \\left(2 \\ln\\frac{2d}{a}
                                - \\frac{\\nu}{1 - \\nu}\\right).

    pigfem checks both by integrating the strain along the axis: McEwen's Hertz stresses for
    the depth form, plus the Flamant field of the opposite load and the disc's uniform
    stress ``F / (pi R)`` for the centre form (pigfem's tests). A half cylinder loaded
    through its flat cut face (the FEM check) lies between the two references.

    Examples
    --------
    >>> from pigfem.analytical import cylinder_approach
    >>> round(cylinder_approach(1e4, 2.0, 12.25e6, 0.45) * 1e3, 3)  # [mm]
    1.981
    """
    F = _arr("force F", F)
    R = float(_arr("radius R", R))
    E = float(_arr("E", E))
    nu = float(_nu("nu", nu))
    A, k = _reference(R, reference, depth, np.float64(nu))
    c = (1.0 - nu**2) / (math.pi * E)
    return _out(c * F * (np.log(A / (c * F)) - k))


def cylinder_on_flat(indentation, R, E, nu, *, reference="centre", depth=None) -> JohnsonCylinder:
    """Force for a given approach of a cylinder on a rigid flat (inverse of the approach).

    Parameters
    ----------
    indentation : float or array_like
        Approach [m], > 0, of the reference point of :func:`cylinder_approach`.
    R, E, nu, reference, depth
        As in :func:`cylinder_approach`.

    Notes
    -----
    With :math:`y = c F / A`, the approach reads :math:`\\delta / A = -y (\\ln y + k)`;
    :math:`s = \\ln y + k` solves :math:`s e^s = -e^k \\delta / A`, so on the small-load
    branch of the Lambert W function

    .. math:: F = \\frac{A}{c} e^{W_{-1}(-e^k \\delta / A) - k},

    defined while :math:`e^k \\delta / A \\le 1/e` (beyond that no force gives this approach;
    an ``InputError``). The half-width and peak pressure are Hertz's at that force.

    Examples
    --------
    The inverse of :func:`cylinder_approach`:

    >>> from pigfem.analytical import cylinder_approach, cylinder_on_flat
    >>> d = cylinder_approach(1e4, 2.0, 12.25e6, 0.45)
    >>> round(cylinder_on_flat(d, 2.0, 12.25e6, 0.45).force, 6)
    10000.0
    """
    from scipy.special import lambertw

    d = _arr("indentation", indentation)
    R = float(_arr("radius R", R))
    E = float(_arr("E", E))
    nu = float(_nu("nu", nu))
    A, k = _reference(R, reference, depth, np.float64(nu))
    arg = -np.exp(k) * d / A
    if np.any(arg < -1.0 / math.e):
        raise InputError(
            f"indentation {np.max(d):.4g} m exceeds the largest approach "
            f"{A * math.exp(-1.0 - float(k)):.4g} m of Johnson's relation (reference {reference})"
        )
    s = np.real(lambertw(arg, -1))
    c = (1.0 - nu**2) / (math.pi * E)
    F = A / c * np.exp(s - k)
    h = hertz_line_contact(F, R, E / (1.0 - nu**2))
    d, F = _out(d, F)
    return JohnsonCylinder(
        d,
        F,
        h.half_width,
        h.peak_pressure,
        reference,
        None if reference == "centre" else float(depth),
    )
