"""Force balance of a pig in the pipe: the pig design, the driving pressure of its disks'
friction (thesis Eq. 2.8), Cordell's K, and the bypass at which a bypass pig sticks (Eq. 2.7).

The friction per disk is an input here; :mod:`pigfem.studies.pig` takes it from the wall
force model and a fixed or lubricated friction coefficient.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pigfem.core.constants import NU_THESIS
from pigfem.core.errors import InputError
from pigfem.core.sealing_disk import SealingDisk
from pigfem.flow.pressure_drop import TABLE_8_1, WATER, BypassGeometry, Fluid, bypass_dp

__all__ = [
    "BYPASS_LENGTH_RATIO",
    "PIPE_DIAMETER_RTOL",
    "PigDesign",
    "cordell_K",
    "driving_pressure",
    "oversize_for_pipe_diameter",
    "resolve_oversize",
    "stuck_bypass_diameter",
]

#: default bypass length over pipe diameter: thesis Table 8.1, L / D = 0.1752 / 0.095
BYPASS_LENGTH_RATIO = TABLE_8_1.L / TABLE_8_1.D
#: a pipe diameter and an oversize given together must agree to this (relative): both are
#: typed to about four significant digits
PIPE_DIAMETER_RTOL = 1e-3


@dataclass(frozen=True)
class PigDesign:
    """A pig: N equal sealing disks in a pipe, with an optional bypass.

    Parameters
    ----------
    disk : SealingDisk
        Sealing disk geometry [m].
    n_disks : int
        Number of sealing disks N (>= 1).
    oversize_pct : float
        Disk oversize in the pipe [%]; the pipe diameter is ``D = 2 rs / (1 + delta)``.
    E : float
        Young's modulus of the disk [Pa].
    nu : float
        Poisson's ratio [-].
    correction : float
        Wall force correction ``Cor`` [-] (``E_fit = Cor E``, thesis Ch. 3.3).
    bypass_diameter : float
        Bypass bore diameter d [m]; 0 is a closed bypass (a normal pig).
    bypass_length : float or None
        Bypass length L [m]; ``None`` takes Table 8.1's ``L/D`` times ``D``.
    roughness : float
        Bore roughness [m] (Table 8.1: 1e-6).
    deflector_diameter, deflector_gap : float or None
        Deflector disk diameter and gap [m] of a disk bypass pig (both or neither).

    Notes
    -----
    The pipe follows from the oversize (thesis Eq. 2.1), :math:`D = 2 r_s / (1 + \\delta)`;
    the bypass is scaled from thesis Table 8.1 unless given.

    Examples
    --------
    Four Baker Hughes disks at 2 % oversize with a 20 mm bypass:

    >>> from pigfem.core import get_disk
    >>> from pigfem.flow.balance import PigDesign
    >>> pig = PigDesign(get_disk("bh-53"), 4, 2.0, E=17.76e6, bypass_diameter=0.02)
    >>> round(pig.pipe_diameter, 4), round(pig.bypass.L, 4), pig.bypass_kind
    (0.3167, 0.584, 'plain')
    """

    disk: SealingDisk
    n_disks: int
    oversize_pct: float
    E: float
    nu: float = NU_THESIS
    correction: float = 1.0
    bypass_diameter: float = 0.0
    bypass_length: float | None = None
    roughness: float = 1e-6
    deflector_diameter: float | None = None
    deflector_gap: float | None = None

    def __post_init__(self) -> None:
        if isinstance(self.n_disks, bool) or int(self.n_disks) != self.n_disks:
            raise InputError(f"number of disks must be an integer, got {self.n_disks!r}")
        if self.n_disks < 1:
            raise InputError(f"number of disks must be >= 1, got {self.n_disks}")
        if not (math.isfinite(self.oversize_pct) and self.oversize_pct > 0.0):
            raise InputError(f"oversize must be finite and > 0 %, got {self.oversize_pct}")
        self.bypass  # noqa: B018 - validates the bypass geometry at construction

    @property
    def pipe_radius(self) -> float:
        """Pipe inner radius r [m]."""
        return float(self.disk.pipe_radius(self.oversize_pct))

    @property
    def pipe_diameter(self) -> float:
        """Pipe inner diameter D = 2 r [m]."""
        return 2.0 * self.pipe_radius

    @property
    def bypass(self) -> BypassGeometry:
        """The bypass geometry in this pipe."""
        D = self.pipe_diameter
        L = BYPASS_LENGTH_RATIO * D if self.bypass_length is None else self.bypass_length
        return BypassGeometry(
            D=D,
            d=self.bypass_diameter,
            L=L,
            roughness=self.roughness,
            dplate=self.deflector_diameter,
            wplate=self.deflector_gap,
        )

    @property
    def bypass_kind(self) -> str:
        """``"disk"`` with a deflector disk, else ``"plain"``."""
        return "disk" if self.deflector_diameter is not None else "plain"


def driving_pressure(n_disks: int, ffriction, pipe_diameter: float):
    """Pressure that balances the friction of N disks [Pa].

    Parameters
    ----------
    n_disks : int
        Number of sealing disks [-].
    ffriction : float or array_like
        Friction per disk [N/m of circumference].
    pipe_diameter : float
        Pipe inner diameter D [m].

    Notes
    -----
    Thesis Eq. 2.8:

    .. math:: \\Delta P \\frac{\\pi D^2}{4} = N F_{friction} \\pi D
              \\;\\Rightarrow\\; \\Delta P = \\frac{4 N F_{friction}}{D}

    Examples
    --------
    Four disks with 300 N/m friction each in a 0.3 m pipe, and Cordell's K of that pig:

    >>> from pigfem.flow.balance import cordell_K, driving_pressure
    >>> dp = driving_pressure(4, 300.0, 0.3)
    >>> round(float(dp)), round(float(cordell_K(dp, 0.3)))
    (16000, 4800)
    """
    return 4.0 * n_disks * np.asarray(ffriction, dtype=float) / pipe_diameter


def cordell_K(dp, pipe_diameter: float):
    """Cordell's factor ``K = dP D`` [N/m] (``dP = K / D``, thesis Eq. 2.8).

    Parameters
    ----------
    dp : float or array_like
        Driving pressure [Pa].
    pipe_diameter : float
        Pipe inner diameter D [m].

    Notes
    -----
    .. math:: K = \\Delta P D = 4 N F_{friction}

    A constant K is a constant friction per metre of circumference.

    Examples
    --------
    >>> from pigfem.flow.balance import cordell_K
    >>> round(float(cordell_K(16000.0, 0.3)))  # = 4 N Ffriction for 4 disks at 300 N/m
    4800
    """
    return np.asarray(dp, dtype=float) * pipe_diameter


def oversize_for_pipe_diameter(disk: SealingDisk, pipe_diameter: float) -> float:
    """Oversize [%] of ``disk`` in a pipe of inner diameter ``pipe_diameter`` [m].

    Parameters
    ----------
    disk : SealingDisk
        Geometry [m].
    pipe_diameter : float
        Pipe inner diameter D [m].

    Notes
    -----
    Thesis Eq. 2.1 with ``r = D/2``: :math:`\\delta = (r_s - r) / r`.

    Examples
    --------
    The Baker Hughes disk in a 12 in (0.3048 m) pipe:

    >>> from pigfem.core import get_disk
    >>> from pigfem.flow.balance import oversize_for_pipe_diameter
    >>> round(oversize_for_pipe_diameter(get_disk("bh-53"), 0.3048), 3)
    5.971
    """
    if not (math.isfinite(pipe_diameter) and pipe_diameter > 0.0):
        raise InputError(f"pipe diameter must be finite and > 0 m, got {pipe_diameter}")
    if not 0.5 * pipe_diameter < disk.rs:
        raise InputError(
            f"the pipe (D = {pipe_diameter:g} m) is not narrower than the disk (2 rs = "
            f"{2.0 * disk.rs:g} m): a sealing disk needs an oversize > 0"
        )
    if not 0.5 * pipe_diameter > disk.rp:
        raise InputError(
            f"the pipe (D = {pipe_diameter:g} m) is narrower than the spacer (2 rp = "
            f"{2.0 * disk.rp:.4g} m): the disk cannot bend into it"
        )
    return float(disk.oversize_pct(0.5 * pipe_diameter))


def resolve_oversize(
    disk: SealingDisk, oversize_pct: float | None = None, pipe_diameter: float | None = None
) -> float:
    """The oversize [%] from an oversize, a pipe diameter [m], or both (then they must agree).

    Parameters
    ----------
    disk : SealingDisk
        Geometry [m].
    oversize_pct : float, optional
        Oversize [%].
    pipe_diameter : float, optional
        Pipe inner diameter D [m].

    Raises
    ------
    InputError
        If neither is given, or both and ``D`` differs from ``2 rs / (1 + delta)`` by more
        than ``PIPE_DIAMETER_RTOL``.

    Examples
    --------
    A 6 % oversize and a 12 in pipe agree for the Baker Hughes disk (to 1e-3 in ``D``):

    >>> from pigfem.core import get_disk
    >>> from pigfem.flow.balance import resolve_oversize
    >>> resolve_oversize(get_disk("bh-53"), 6.0, pipe_diameter=0.3048)
    6.0
    """
    if oversize_pct is None and pipe_diameter is None:
        raise InputError("give the oversize or the pipe diameter")
    if pipe_diameter is None:
        return float(oversize_pct)
    from_d = oversize_for_pipe_diameter(disk, pipe_diameter)
    if oversize_pct is None:
        return from_d
    implied = 2.0 * float(disk.pipe_radius(oversize_pct))
    if abs(implied - pipe_diameter) > PIPE_DIAMETER_RTOL * pipe_diameter:
        raise InputError(
            f"oversize {oversize_pct:g} % puts this disk in a {implied:.5g} m pipe, not "
            f"{pipe_diameter:g} m (that pipe is {from_d:.4g} % oversize); give one of them"
        )
    return float(oversize_pct)


def stuck_bypass_diameter(
    design: PigDesign,
    dp_drive: float,
    mixture_velocity: float,
    fluid: Fluid = WATER,
    *,
    friction_on: str = "bypass",
) -> float | None:
    """Smallest bypass diameter at which the pig sticks [m] (``None``: it never does).

    Parameters
    ----------
    design : PigDesign
        Pig and pipe; its bypass length, roughness and deflector are kept, ``d`` varies.
    dp_drive : float
        Pressure the pig needs to move [Pa], > 0.
    mixture_velocity : float
        Fluid mixture velocity umix [m/s], > 0.
    fluid : Fluid
        Density [kg/m^3], viscosity [Pa s].
    friction_on : str
        See :func:`pigfem.flow.pressure_drop.bypass_cd`.

    Notes
    -----
    The pig sticks where the whole flow through the bypass just builds the driving
    pressure, Eq. 2.7 at ``upig = 0``:

    .. math:: \\tfrac12 \\rho C_d(d) \\frac{A_0^2}{A_1(d)^2} u_{mix}^2 = \\Delta P_{drive}

    The left side falls monotonically with ``d`` (for a fixed deflector), so Brent's
    method on ``(0, D]`` (below the deflector's diameter for a disk bypass) finds the one root.

    Examples
    --------
    A pig that needs 5 kPa sticks in a 1 m/s flow from a 174 mm bypass on; at 10 Pa never:

    >>> from pigfem.core import get_disk
    >>> from pigfem.flow.balance import PigDesign, stuck_bypass_diameter
    >>> pig = PigDesign(get_disk("bh-53"), 4, 2.0, E=17.76e6, bypass_diameter=0.02)
    >>> round(stuck_bypass_diameter(pig, 5000.0, 1.0), 3), stuck_bypass_diameter(pig, 10.0, 1.0)
    (0.174, None)
    """
    from dataclasses import replace

    from scipy.optimize import brentq

    if not (math.isfinite(dp_drive) and dp_drive > 0.0):
        raise InputError(f"driving pressure must be finite and > 0 Pa, got {dp_drive}")
    if not (math.isfinite(mixture_velocity) and mixture_velocity > 0.0):
        raise InputError(f"mixture velocity must be finite and > 0 m/s, got {mixture_velocity}")
    D = design.pipe_diameter
    L = design.bypass.L

    def excess(d: float) -> float:
        g = replace(design, bypass_diameter=d, bypass_length=L).bypass
        return (
            bypass_dp(g, mixture_velocity, fluid, kind=design.bypass_kind, friction_on=friction_on)
            - dp_drive
        )

    # a disk bypass stays narrower than its deflector disk (the deflector covers the bore)
    hi = D if design.deflector_diameter is None else design.deflector_diameter * (1.0 - 1e-9)
    if excess(hi) >= 0.0:
        return None
    lo = hi
    while excess(lo) < 0.0:  # a loss without flow area grows without bound as d -> 0
        lo *= 0.5
    return float(brentq(excess, lo, hi, xtol=1e-15 * D, rtol=4.0 * np.finfo(float).eps))
