"""Winkler line contact: an elastic cylinder on a rigid flat as a Winkler foundation.

The cylinder (radius ``R``) deflects by ``p / k`` under the local pressure only (the
foundation of the thesis's rim Winkler-EHL model, App. D.2, Ch. 5), over the undeformed
gap ``z^2 / (2R)``. This module holds the stiffness matched to Hertz, the dry contact in
closed form, the lubricated contact's inputs and its result;
:mod:`pigfem.lubrication.line_ehl` solves the film.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from pigfem.core.errors import InputError
from pigfem.lubrication.footprint import WINKLER_CONSTANT

__all__ = [
    "DryLineContact",
    "LineEHLSolution",
    "WinklerCylinder",
    "dry_line_contact",
    "winkler_stiffness",
]


def winkler_stiffness(
    load: float, radius: float, E_star: float, constant: float = WINKLER_CONSTANT
) -> float:
    """Winkler stiffness of an elastic cylinder on a rigid flat, matched to Hertz [Pa/m].

    Parameters
    ----------
    load : float
        Load per unit length ``w`` [N/m], > 0.
    radius : float
        Cylinder radius ``R`` [m], > 0.
    E_star : float
        Plane-strain modulus ``E / (1 - nu^2)`` of the cylinder [Pa] (the flat is rigid).
    constant : float
        ``K2 / E*`` [-]: matching Hertz's half-width gives ``3 pi / 8`` (1.178), matching his
        peak pressure ``8 / (3 pi)`` (0.849); the thesis takes the mean 1.013
        (:data:`~pigfem.lubrication.footprint.WINKLER_CONSTANT`).

    Returns
    -------
    float
        ``k = K2 / a`` with ``a`` the dry Winkler half-width at ``load``.

    Notes
    -----
    Thesis App. D.2: the foundation :math:`P = (K_2/a)(\\delta - z^2/2R)` on
    :math:`|z| \\le a = \\sqrt{2R\\delta}` carries :math:`w = 2K_2a^2/(3R)`. With Hertz's
    :math:`a_H = \\sqrt{4wR/(\\pi E^*)}` and :math:`p_{0,H} = \\sqrt{wE^*/(\\pi R)}`
    (Johnson, Contact Mechanics, 1985, Eq. 4.45), :math:`a = a_H` gives
    :math:`K_2 = 3\\pi E^*/8` and :math:`p_0 = K_2 a/(2R) = p_{0,H}` gives
    :math:`K_2 = 8E^*/(3\\pi)`. Here

    .. math:: a = \\sqrt{\\frac{3wR}{2K_2}},\\qquad k = \\frac{K_2}{a},\\qquad
              K_2 = 1.013\\,E^*

    the rule by which pigfem's rim Winkler-EHL model takes its stiffness from the footprint
    (:func:`~pigfem.lubrication.footprint.contact_geometry`).

    Examples
    --------
    The soft cylinder of the lubricated FE check (R = 10 mm, E = 12.25 MPa, nu = 0.45,
    1000 N/m), in GPa/m:

    >>> from pigfem.lubrication.line_contact import winkler_stiffness
    >>> round(winkler_stiffness(1000.0, 0.01, 12.25e6 / (1 - 0.45**2)) / 1e9, 2)
    15.85
    """
    for name, v in (("load", load), ("radius", radius), ("E_star", E_star)):
        if not (np.isfinite(v) and v > 0):
            raise InputError(f"{name} must be finite and > 0, got {v}")
    if not (np.isfinite(constant) and constant > 0):
        raise InputError(f"constant must be finite and > 0, got {constant}")
    k2 = constant * E_star
    return float(k2 / np.sqrt(1.5 * load * radius / k2))


@dataclass(frozen=True)
class DryLineContact:
    """Dry Winkler cylinder on a flat: half-width, peak pressure, approach [m], [Pa], [m]."""

    half_width: float
    peak_pressure: float
    approach: float
    stiffness: float
    radius: float

    def pressure(self, z):
        """Contact pressure ``k (delta - z^2 / 2R)`` inside, 0 outside [Pa]."""
        z = np.asarray(z, dtype=float)
        return self.stiffness * np.maximum(self.approach - z * z / (2.0 * self.radius), 0.0)


def dry_line_contact(load: float, radius: float, stiffness: float) -> DryLineContact:
    """The dry Winkler cylinder in closed form.

    Parameters
    ----------
    load : float
        Load per unit length ``w`` [N/m].
    radius : float
        Cylinder radius ``R`` [m].
    stiffness : float
        Winkler stiffness ``k`` [Pa/m].

    Returns
    -------
    DryLineContact

    Notes
    -----
    :math:`p = k(\\delta - z^2/2R)` on :math:`|z| \\le a`, :math:`\\delta = a^2/2R`;
    :math:`w = \\int p\\,dz = k(2a\\delta - a^3/3R) = 2ka^3/(3R)`, so

    .. math:: a = \\Big(\\frac{3wR}{2k}\\Big)^{1/3},\\qquad
              p_0 = k\\delta = \\frac{k a^2}{2R} = \\frac{3w}{4a}

    Examples
    --------
    >>> from pigfem.lubrication.line_contact import dry_line_contact
    >>> d = dry_line_contact(1000.0, 0.01, 1.5e10)
    >>> round(d.half_width * 1e3, 4), round(d.peak_pressure / 1e6, 4)
    (1.0, 0.75)
    """
    for name, v in (("load", load), ("radius", radius), ("stiffness", stiffness)):
        if not (np.isfinite(v) and v > 0):
            raise InputError(f"{name} must be finite and > 0, got {v}")
    a = (1.5 * load * radius / stiffness) ** (1.0 / 3.0)
    delta = a * a / (2.0 * radius)
    return DryLineContact(float(a), float(stiffness * delta), float(delta), stiffness, radius)


@dataclass(frozen=True)
class WinklerCylinder:
    """A Winkler cylinder pressed on a rigid flat through an isoviscous film.

    Parameters
    ----------
    radius : float
        Cylinder radius ``R`` [m].
    stiffness : float
        Winkler stiffness ``k`` [Pa/m] (:func:`winkler_stiffness`).
    load : float
        Load per unit length ``w`` [N/m].
    eta : float
        Viscosity [Pa s].
    inlet, outlet : float, optional
        Film ends along the flat [m] (``inlet < -a``, ``outlet > a``, flooded at the inlet,
        ambient at both); default ``-3 a`` and ``+3 a`` of the dry contact.
    """

    radius: float
    stiffness: float
    load: float
    eta: float
    inlet: float | None = None
    outlet: float | None = None

    def __post_init__(self):
        for name in ("radius", "stiffness", "load", "eta"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise InputError(f"{name} must be finite and > 0, got {v}")
        a = self.dry.half_width
        zi = -3.0 * a if self.inlet is None else float(self.inlet)
        zo = 3.0 * a if self.outlet is None else float(self.outlet)
        if not (np.isfinite(zi) and np.isfinite(zo) and zi < -a and zo > a):
            raise InputError(
                f"the film must span the dry contact [-{a:.4g}, {a:.4g}] m, got [{zi}, {zo}]"
            )
        object.__setattr__(self, "inlet", zi)
        object.__setattr__(self, "outlet", zo)

    @property
    def dry(self) -> DryLineContact:
        """The dry contact at the same load (:func:`dry_line_contact`)."""
        return dry_line_contact(self.load, self.radius, self.stiffness)

    def gap(self, z):
        """Undeformed gap ``z^2 / (2R)`` [m]."""
        z = np.asarray(z, dtype=float)
        return z * z / (2.0 * self.radius)

    def film_scale(self, speed: float) -> float:
        """Soft-regime film scale ``sqrt(6 eta U R / (k a))`` [m] at ``speed`` [m/s] (Notes
        of :func:`pigfem.lubrication.line_ehl.solve_line_ehl`)."""
        a = self.dry.half_width
        return float(np.sqrt(6.0 * self.eta * speed * self.radius / (self.stiffness * a)))


@dataclass(frozen=True)
class LineEHLSolution:
    """One converged speed: profiles over ``z`` [m] and the film's scalars (SI units).

    ``h_central`` is the film at the pressure peak; ``approach`` the rigid approach
    ``delta`` [m] (negative: the cylinder stands off the flat); ``residual`` the largest
    scaled row of the final state.
    """

    speed: float
    h_min: float
    h_central: float
    approach: float
    load: float
    iterations: int
    runtime_s: float
    residual: float
    z: np.ndarray = field(repr=False)
    h: np.ndarray = field(repr=False)
    p: np.ndarray = field(repr=False)
    cavitated: np.ndarray = field(repr=False)

    def summary(self) -> dict:
        """JSON-ready scalars."""
        keys = ("speed", "h_min", "h_central", "approach", "load", "residual", "runtime_s")
        out = {k: float(getattr(self, k)) for k in keys}
        out.update(iterations=int(self.iterations), nodes=int(self.z.size))
        return out
