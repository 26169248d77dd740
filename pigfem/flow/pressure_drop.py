"""Pressure drop over a bypass pig (thesis Ch. 8).

The bypass of a pig is a short bore of diameter ``d`` and length ``L`` through a pig in a
pipe (flow tube) of diameter ``D``; a disk bypass pig has a deflector disk of diameter
``dplate`` at a distance ``wplate`` in front of the bore. The pressure drop is
``dP = 1/2 rho Cd u**2`` with ``u`` the bulk velocity *in the bypass* (Eq. 8.6) and ``Cd``
Idelchik's sum of losses (Eqs. 8.4-8.5) with Churchill's friction factor (Eqs. 8.1-8.3).

Fanning or Darcy: the thesis's Eq. 8.1 has the leading factor 2, which makes it the
*Fanning* factor (laminar limit ``16/Re``); Churchill's Darcy factor has the factor 8 (laminar
``64/Re``). The thesis's friction term ``4 f L/d`` is then the Darcy-Weisbach loss
``f_D L/d``, consistent. :func:`churchill_fanning` and :func:`churchill_darcy` give both; the
``fluids`` package's ``Churchill_1977`` returns the Darcy factor and is the cross-check.

What ``fluids`` covers is used from it in the cross-checks (Churchill, the Borda-Carnot
expansion ``diffuser_sharp``, ``K_from_f``); written here by hand is only what it lacks:
Idelchik's sharp-contraction entry ``0.5 (1 - A1/A0)**0.75`` and the deflector-disk term.

A bypass pig moving at ``upig`` in a flow ``umix`` sees the relative flow through its
bypass; :func:`bypass_pig_velocity` solves Eq. 2.7 for the speed at which that flow builds
the driving pressure, or reports the pig stuck.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pigfem.core.errors import InputError
from pigfem.flow.losses import (
    _check_positive,
    churchill_fanning,
    contraction_idelchik,
    deflector_disk_loss,
    expansion_borda_carnot,
)

__all__ = [
    "TABLE_8_1",
    "WATER",
    "BypassDrop",
    "BypassGeometry",
    "Fluid",
    "bypass_cd",
    "bypass_dp",
    "bypass_pressure_drop",
    "reynolds_number",
]

#: the two bypass kinds of thesis Ch. 8
KINDS = ("plain", "disk")
#: which diameter divides L in the friction term: "bypass" (d, the bore's own; default) or
#: "pipe" (D, as Eq. 8.4 is printed in the thesis)
FRICTION_BASES = ("bypass", "pipe")
#: largest relative roughness eps/d of the bore: the range of the Moody chart (Moody, Trans.
#: ASME 66, 1944) that Churchill's correlation fits
MAX_REL_ROUGHNESS = 0.05
#: densest fluid accepted [kg/m^3]: above mercury (13 534), the densest liquid
MAX_DENSITY = 2.0e4
#: most viscous fluid accepted [Pa s]: above heavy bitumen (about 1e5)
MAX_VISCOSITY = 1.0e6


@dataclass(frozen=True)
class Fluid:
    """A Newtonian fluid.

    Parameters
    ----------
    rho : float
        Density [kg/m^3].
    viscosity : float
        Dynamic viscosity [Pa s] (called ``mu`` in the thesis's Ch. 8; ``mu`` is the friction
        coefficient in pigfem).
    """

    rho: float
    viscosity: float

    def __post_init__(self) -> None:
        _check_positive("density rho", self.rho)
        _check_positive("viscosity", self.viscosity)
        if self.rho > MAX_DENSITY:
            raise InputError(
                f"density {self.rho:g} kg/m^3 is above {MAX_DENSITY:g}, denser than any "
                "pipeline fluid"
            )
        if self.viscosity > MAX_VISCOSITY:
            raise InputError(
                f"viscosity {self.viscosity:g} Pa s is above {MAX_VISCOSITY:g} Pa s, more "
                "viscous than any fluid a pig is driven through"
            )


@dataclass(frozen=True)
class BypassGeometry:
    """Geometry of a bypass pig (thesis Fig. 8.1, Table 8.1).

    Parameters
    ----------
    D : float
        Pipe (flow tube) inner diameter [m].
    d : float
        Bypass bore diameter [m], ``0 <= d <= D``; ``d = 0`` is a closed bypass.
    L : float
        Bypass length [m].
    roughness : float
        Absolute wall roughness of the bore [m].
    dplate : float or None
        Deflector disk diameter [m] (disk bypass pig only).
    wplate : float or None
        Distance of the deflector disk from the bore exit [m] (disk bypass pig only).
    """

    D: float
    d: float
    L: float
    roughness: float = 0.0
    dplate: float | None = None
    wplate: float | None = None

    def __post_init__(self) -> None:
        _check_positive("pipe diameter D", self.D)
        _check_positive("bypass length L", self.L)
        if not (math.isfinite(self.d) and 0.0 <= self.d <= self.D):
            raise InputError(f"bypass diameter d must lie in [0, D = {self.D}] m, got {self.d}")
        if not (math.isfinite(self.roughness) and self.roughness >= 0.0):
            raise InputError(f"roughness must be >= 0 m, got {self.roughness}")
        if self.d > 0 and self.roughness > MAX_REL_ROUGHNESS * self.d:
            raise InputError(
                f"roughness {self.roughness:g} m is more than {MAX_REL_ROUGHNESS:g} of the "
                f"bypass diameter d = {self.d:g} m, beyond the range of Churchill's friction "
                "factor (the Moody chart)"
            )
        if (self.dplate is None) != (self.wplate is None):
            raise InputError("give both dplate and wplate for a disk bypass, or neither")
        if self.dplate is not None:
            _check_positive("deflector disk diameter dplate", self.dplate)
            _check_positive("deflector disk distance wplate", self.wplate)
            if not self.d < self.dplate < self.D:
                raise InputError(
                    f"the deflector disk (diameter {self.dplate:g} m) must be wider than the "
                    f"bypass (d = {self.d:g} m) and fit in the pipe (D = {self.D:g} m)"
                )
            if not self.wplate < self.D:
                raise InputError(
                    f"the deflector disk distance {self.wplate:g} m must be smaller than the "
                    f"pipe diameter D = {self.D:g} m: farther away the disk no longer turns "
                    "the bypass jet, which Eq. 8.5 assumes"
                )

    @property
    def area_ratio(self) -> float:
        """Bypass over pipe area ``A1/A0 = (d/D)**2`` [-]."""
        return (self.d / self.D) ** 2

    @property
    def has_disk(self) -> bool:
        """True for a disk bypass pig."""
        return self.dplate is not None


#: thesis Table 8.1 (disk bypass model pig in the flow loop; roughness from Ch. 8.2)
TABLE_8_1 = BypassGeometry(
    D=0.095, d=0.032, L=0.1752, roughness=1e-6, dplate=0.0356, wplate=0.0112
)
#: water as in thesis Ch. 8.3
WATER = Fluid(rho=998.0, viscosity=1e-3)


@dataclass(frozen=True)
class BypassDrop:
    """Pressure drop over a bypass at given Reynolds numbers (arrays of one shape).

    Attributes
    ----------
    kind : str
        ``"plain"`` or ``"disk"``.
    re : ndarray
        Reynolds number on the bypass diameter and bypass velocity [-].
    velocity : ndarray
        Bulk velocity in the bypass [m/s].
    fanning, darcy : ndarray
        Churchill friction factors, ``darcy = 4 fanning`` [-].
    cd : ndarray
        Loss coefficient on the bypass velocity [-].
    dp : ndarray
        Pressure drop [Pa].
    """

    kind: str
    re: np.ndarray
    velocity: np.ndarray
    fanning: np.ndarray
    darcy: np.ndarray
    cd: np.ndarray
    dp: np.ndarray


def reynolds_number(velocity, diameter: float, fluid: Fluid):
    """Reynolds number ``Re = rho u d / eta`` [-].

    Parameters
    ----------
    velocity : float or array_like
        Bulk velocity [m/s].
    diameter : float
        Bore diameter [m].
    fluid : Fluid
        Density [kg/m^3] and viscosity [Pa s].

    Notes
    -----
    .. math:: Re = \\frac{\\rho u d}{\\eta}

    Examples
    --------
    Water at 1 m/s in the 32 mm bypass of thesis Table 8.1:

    >>> from pigfem.flow import WATER, reynolds_number
    >>> round(float(reynolds_number(1.0, 0.032, WATER)))
    31936
    """
    return fluid.rho * np.asarray(velocity, dtype=float) * diameter / fluid.viscosity


def bypass_cd(geometry: BypassGeometry, re, *, kind: str = "plain", friction_on: str = "bypass"):
    """Idelchik's loss coefficient of a bypass on the bypass velocity [-].

    Parameters
    ----------
    geometry : BypassGeometry
        Pipe and bypass dimensions [m].
    re : float or array_like
        Reynolds number on the bypass diameter and bypass velocity [-].
    kind : {"plain", "disk"}
        Standard bypass pig (Eq. 8.4) or disk bypass pig (Eq. 8.5).
    friction_on : {"bypass", "pipe"}
        Diameter under ``L`` in the friction term: the bore's ``d`` (default, as Eq. 8.5 and
        the Reynolds number) or the pipe's ``D`` (Eq. 8.4 as printed).

    Returns
    -------
    float or ndarray
        ``Cd`` [-].

    Notes
    -----
    Thesis Eqs. 8.4-8.5 with the Fanning ``f`` of Eq. 8.1 and ``a = A1/A0``:

    .. math::
        C_d = 0.5(1 - a)^{0.75} + 4 f \\frac{L}{d} + (1 - a)^2 \\quad\\text{(plain)}

    .. math::
        C_d = 0.5(1 - a)^{0.75} + 4 f \\frac{L}{d} + \\frac{2 d_{plate}}{d}
        + 0.155\\frac{d^2}{w_{plate}^2} - 1.85 \\quad\\text{(disk)}

    Eq. 8.4 is printed with ``L/D``. The friction is that of the flow in the bore, whose
    Reynolds number and roughness are on ``d``, so pigfem uses ``L/d`` for both kinds;
    ``friction_on="pipe"`` reproduces the printed Eq. 8.4 (4-7 % lower ``Cd`` for
    Table 8.1).

    Examples
    --------
    Thesis Table 8.1 at a bypass Reynolds number of 1e5:

    >>> from pigfem.flow import TABLE_8_1, bypass_cd
    >>> plain, disk = bypass_cd(TABLE_8_1, 1e5), bypass_cd(TABLE_8_1, 1e5, kind="disk")
    >>> round(float(plain), 3), round(float(disk), 3)
    (1.342, 2.196)
    """
    if kind not in KINDS:
        raise InputError(f"bypass kind must be one of {KINDS}, got {kind!r}")
    if friction_on not in FRICTION_BASES:
        raise InputError(f"friction_on must be one of {FRICTION_BASES}, got {friction_on!r}")
    g = geometry
    if g.d == 0.0:
        raise InputError("a closed bypass (d = 0) has no loss coefficient")
    a = g.area_ratio
    f = churchill_fanning(re, g.roughness / g.d)
    length_ratio = g.L / (g.d if friction_on == "bypass" else g.D)
    cd = contraction_idelchik(a) + 4.0 * f * length_ratio
    if kind == "plain":
        return cd + expansion_borda_carnot(a)
    if not g.has_disk:
        raise InputError("a disk bypass needs dplate and wplate in the geometry")
    return cd + deflector_disk_loss(g.d, g.dplate, g.wplate)


def bypass_pressure_drop(
    geometry: BypassGeometry,
    fluid: Fluid = WATER,
    *,
    re=None,
    velocity=None,
    kind: str = "plain",
    friction_on: str = "bypass",
) -> BypassDrop:
    """Pressure drop over a bypass at given Reynolds numbers or bypass velocities.

    Parameters
    ----------
    geometry : BypassGeometry
        Pipe and bypass dimensions [m].
    fluid : Fluid
        Density [kg/m^3] and viscosity [Pa s]; water (998, 1e-3) by default.
    re, velocity : float or array_like
        Exactly one of: Reynolds number on the bypass [-], bulk bypass velocity [m/s] (> 0).
    kind : {"plain", "disk"}
        Bypass kind, see :func:`bypass_cd`.
    friction_on : {"bypass", "pipe"}
        See :func:`bypass_cd`.

    Returns
    -------
    BypassDrop

    Notes
    -----
    Thesis Eq. 8.6:

    .. math:: \\Delta P = \\tfrac12 \\rho C_d u^2

    Examples
    --------
    The disk bypass pig of thesis Table 8.1 in water at 1 and 2 m/s in the bypass:

    >>> from pigfem.flow import TABLE_8_1, bypass_pressure_drop
    >>> drop = bypass_pressure_drop(TABLE_8_1, velocity=[1.0, 2.0], kind="disk")
    >>> [round(c, 3) for c in drop.cd.tolist()], [round(p) for p in drop.dp.tolist()]
    ([2.224, 2.206], [1110, 4402])
    """
    if (re is None) == (velocity is None):
        raise InputError("give exactly one of re and velocity")
    if geometry.d == 0.0:
        raise InputError("a closed bypass (d = 0) carries no flow")
    if re is not None:
        re = np.atleast_1d(np.asarray(re, dtype=float))
        velocity = re * fluid.viscosity / (fluid.rho * geometry.d)
    else:
        velocity = np.atleast_1d(np.asarray(velocity, dtype=float))
        re = reynolds_number(velocity, geometry.d, fluid)
    if np.any(~np.isfinite(velocity)) or np.any(~np.isfinite(re)):
        raise InputError(
            "the bypass velocity or Reynolds number is not finite: density, viscosity, "
            "velocity or Re too large"
        )
    fan = np.atleast_1d(churchill_fanning(re, geometry.roughness / geometry.d))
    cd = np.atleast_1d(bypass_cd(geometry, re, kind=kind, friction_on=friction_on))
    with np.errstate(over="ignore"):  # an overflow is reported below, in the user's terms
        dp = 0.5 * fluid.rho * cd * velocity**2
    if np.any(~np.isfinite(dp)):
        i = int(np.argmax(~np.isfinite(dp)))
        raise InputError(
            f"the bypass pressure drop overflows at a bypass velocity of {velocity[i]:g} m/s "
            f"(Re = {re[i]:g}): that flow is far outside the model's range"
        )
    return BypassDrop(kind, re, velocity, fan, 4.0 * fan, cd, dp)


def bypass_dp(
    bypass: BypassGeometry,
    relative_velocity,
    fluid: Fluid = WATER,
    *,
    kind: str = "plain",
    friction_on: str = "bypass",
) -> float:
    """Pressure over a bypass pig for the fluid's speed relative to it [Pa].

    Parameters
    ----------
    bypass : BypassGeometry
        Pipe and bypass dimensions [m] (``d > 0``).
    relative_velocity : float
        ``umix - upig`` [m/s], >= 0.
    fluid : Fluid
        Density [kg/m^3], viscosity [Pa s].
    kind, friction_on : str
        See :func:`pigfem.flow.pressure_drop.bypass_cd`.

    Notes
    -----
    Continuity through the pig gives the bypass velocity ``u = (umix - upig) A0/A1``, so
    Eq. 2.7 and Eq. 8.6 are one law with ``Cd_2.7 = Cd_8.6 (A0/A1)**2``:

    .. math:: \\Delta P = \\tfrac12 \\rho C_d u^2
              = \\tfrac12 \\rho C_d \\frac{A_0^2}{A_1^2} (u_{mix} - u_{pig})^2

    Examples
    --------
    0.5 m/s relative to the Table 8.1 pig is 4.4 m/s in its bypass (``A1/A0 = 0.1135``):

    >>> from pigfem.flow import TABLE_8_1, bypass_dp
    >>> round(bypass_dp(TABLE_8_1, 0.5)), round(TABLE_8_1.area_ratio, 4)
    (12939, 0.1135)
    """
    w = float(relative_velocity)
    if w == 0.0:
        return 0.0  # the exact limit: every term of Cd u**2 vanishes with u
    u = w / bypass.area_ratio
    re = float(reynolds_number(u, bypass.d, fluid))
    cd = float(bypass_cd(bypass, re, kind=kind, friction_on=friction_on))
    return 0.5 * fluid.rho * cd * u * u
