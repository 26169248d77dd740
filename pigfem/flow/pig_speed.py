"""How fast a bypass pig runs: the speed at which the bypass flow's pressure drop equals the
pressure that drives the pig (thesis Eq. 2.7, Ch. 8), or a stuck pig."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.flow.pressure_drop import (
    WATER,
    BypassGeometry,
    Fluid,
    bypass_cd,
    bypass_dp,
    reynolds_number,
)

__all__ = ["BypassState", "bypass_pig_velocity"]

#: relative closure of the bypass pig's speed balance: Brent's root is at round-off, so
#: anything above ~1e-14 flags a broken bracket, not an inaccurate root
_BALANCE_RTOL = 1e-9


@dataclass(frozen=True)
class BypassState:
    """Speed of a bypass pig and the flow through its bypass.

    Attributes
    ----------
    pig_velocity : float
        Pig speed upig [m/s] (0 when stuck).
    stuck : bool
        The whole flow through the bypass cannot build the driving pressure.
    dp : float
        Pressure over the pig [Pa]: the driving pressure when moving, the bypass loss of the
        whole flow when stuck.
    relative_velocity : float
        ``umix - upig`` [m/s].
    bypass_velocity : float
        Bulk velocity in the bypass relative to the pig [m/s].
    re : float
        Bypass Reynolds number [-] (0 without flow).
    cd : float or None
        Bypass loss coefficient on the bypass velocity [-] (``None`` without bypass flow).
    cd_pipe : float or None
        The loss coefficient of Eq. 2.7 on ``umix - upig``, ``cd (A0/A1)**2`` [-].
    """

    pig_velocity: float
    stuck: bool
    dp: float
    relative_velocity: float
    bypass_velocity: float
    re: float
    cd: float | None
    cd_pipe: float | None


def bypass_pig_velocity(
    dp_drive: float,
    mixture_velocity: float,
    bypass: BypassGeometry,
    fluid: Fluid = WATER,
    *,
    kind: str = "plain",
    friction_on: str = "bypass",
) -> BypassState:
    """Speed of a bypass pig that needs ``dp_drive`` to move.

    Parameters
    ----------
    dp_drive : float
        Pressure that balances the pig's friction [Pa], >= 0.
    mixture_velocity : float
        Fluid mixture velocity umix in the pipe [m/s], >= 0.
    bypass : BypassGeometry
        Pipe and bypass [m]; ``d = 0`` is a closed bypass.
    fluid : Fluid
        Density [kg/m^3], viscosity [Pa s].
    kind, friction_on : str
        See :func:`pigfem.flow.pressure_drop.bypass_cd`.

    Returns
    -------
    BypassState

    Notes
    -----
    Solves thesis Eq. 2.7 for ``upig`` in ``[0, umix]``:

    .. math:: \\Delta P_{drive} = \\tfrac12 C_d \\rho (u_{mix} - u_{pig})^2

    The bypass loss grows monotonically with the relative velocity, so the root is unique
    (Brent's method). A closed bypass gives ``upig = umix``; if even the whole flow through
    the bypass (``upig = 0``) gives less than ``dp_drive``, the pig is stuck.

    Examples
    --------
    The Table 8.1 pig in a 2 m/s water flow, needing 500 Pa, or 300 kPa, to move:

    >>> from pigfem.flow import TABLE_8_1, bypass_pig_velocity
    >>> s = bypass_pig_velocity(500.0, 2.0, TABLE_8_1)
    >>> s.stuck, round(s.pig_velocity, 3), s.dp
    (False, 1.903, 500.0)
    >>> s = bypass_pig_velocity(3e5, 2.0, TABLE_8_1)
    >>> s.stuck, s.pig_velocity, round(s.dp / 1e3)
    (True, 0.0, 204)
    """
    from scipy.optimize import brentq

    if not (math.isfinite(dp_drive) and dp_drive >= 0.0):
        raise InputError(f"driving pressure must be finite and >= 0 Pa, got {dp_drive}")
    if not (math.isfinite(mixture_velocity) and mixture_velocity >= 0.0):
        raise InputError(f"mixture velocity must be finite and >= 0 m/s, got {mixture_velocity}")
    umix = float(mixture_velocity)
    a = bypass.area_ratio
    if a == 0.0:  # a normal pig: the pressure builds up until the pig moves with the fluid
        return BypassState(umix, False, dp_drive, 0.0, 0.0, 0.0, None, None)

    def state(w: float, dp: float, upig: float, stuck: bool) -> BypassState:
        u = w / a
        re = float(reynolds_number(u, bypass.d, fluid))
        if w == 0.0:  # no flow through the bypass: no loss coefficient to speak of
            return BypassState(upig, stuck, dp, 0.0, 0.0, 0.0, None, None)
        cd = float(bypass_cd(bypass, re, kind=kind, friction_on=friction_on))
        return BypassState(upig, stuck, dp, w, u, re, cd, cd / a**2)

    def residual(w: float) -> float:
        return bypass_dp(bypass, w, fluid, kind=kind, friction_on=friction_on) - dp_drive

    if dp_drive == 0.0 or umix == 0.0:  # frictionless pig, or no flow to drive it
        return state(0.0, 0.0, umix, False)
    dp_full = bypass_dp(bypass, umix, fluid, kind=kind, friction_on=friction_on)
    if dp_full < dp_drive:
        return state(umix, dp_full, 0.0, True)
    w = brentq(residual, 0.0, umix, xtol=1e-300, rtol=4.0 * np.finfo(float).eps, maxiter=400)
    dp = residual(w) + dp_drive
    if not abs(dp - dp_drive) <= _BALANCE_RTOL * dp_drive:
        raise ConvergenceError(
            f"bypass speed balance not closed: dP {dp:.6g} Pa against {dp_drive:.6g} Pa"
        )
    return state(w, dp_drive, max(umix - w, 0.0), False)
