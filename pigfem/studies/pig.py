"""The pig balance: from a disk design to driving pressure, pig speed and Cordell K.

This study combines the wall force model, a fixed or lubricated friction coefficient and the
flow past the pig (:mod:`pigfem.flow.balance`). A pig with ``N`` sealing disks in a pipe of
diameter ``D`` moves when the pressure over it balances the wall friction of its disks
(thesis Eq. 2.8): ``dP pi D**2/4 = N Ffriction pi D``. The friction per disk comes from the
analytical wall force model (:func:`pigfem.analytical.wall.wall_force`, optionally with the
FEM-derived correction) times a friction coefficient, fixed or from the EHL model at the
pig's speed. A bypass pig lets fluid through; its speed follows from
``dP = 1/2 Cd rho (umix - upig)**2`` (Eq. 2.7) with Idelchik's ``Cd``
(:mod:`pigfem.flow.pressure_drop`). A bypass so large that the whole flow through it cannot
build the driving pressure leaves the pig stuck: a result, not an error.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from pigfem.core.constants import E_THESIS, NU_THESIS
from pigfem.core.errors import ConvergenceError, InputError
from pigfem.core.sealing_disk import SealingDisk
from pigfem.flow.balance import (
    PigDesign,
    cordell_K,
    driving_pressure,
    resolve_oversize,
    stuck_bypass_diameter,
)
from pigfem.flow.pig_speed import BypassState, bypass_pig_velocity
from pigfem.flow.pressure_drop import WATER, Fluid

__all__ = [
    "BYPASS_FIELDS",
    "EHL_MAX_ITER",
    "EHL_MU_RTOL",
    "EHL_MU_START",
    "PigBalance",
    "ehl_friction",
    "fe_ehl_friction",
    "pig_balance",
    "pig_from_inputs",
]

#: the bypass and deflector fields of :class:`~pigfem.flow.balance.PigDesign`
BYPASS_FIELDS = (
    "bypass_diameter",
    "bypass_length",
    "roughness",
    "deflector_diameter",
    "deflector_gap",
)

#: the EHL friction iteration stops when mu changes by less than this, relative (well below
#: any accuracy of the friction models, above the EHL solver's own tolerance)
EHL_MU_RTOL = 1e-6
#: at most this many friction/speed fixed-point iterations with the EHL friction
EHL_MAX_ITER = 60
#: first friction coefficient of the EHL iteration (the thesis compares the BH disk at 0.3)
EHL_MU_START = 0.3


@dataclass(frozen=True)
class PigBalance:
    """Force balance of a pig (all SI; per-disk forces per metre of circumference).

    Attributes
    ----------
    n_disks, oversize_pct, pipe_diameter : int, float [%], float [m]
    mu : float
        Friction coefficient used [-] (from the EHL model when ``ehl_iterations``).
    fwall : float
        Wall force per disk in motion, pressure-loaded (Eq. 3.17-3.18) [N/m].
    ffriction_per_disk : float
        ``mu fwall`` [N/m].
    dp_drive : float
        Driving pressure in motion [Pa], ``N`` times the disk's own ``dp``.
    fwall_unloaded, dp_drive_unloaded : float
        Wall force [N/m] and driving pressure [Pa] of disks without pressure loading (the
        thesis's pull tests, a pig at rest before the pressure builds up).
    cordell_K : float
        ``dp_drive D`` [N/m] (Eq. 2.8).
    mixture_velocity : float or None
        umix [m/s].
    pig_velocity : float or None
        upig [m/s] (``None`` without umix).
    stuck : bool
        The pig does not move.
    dp_pig : float or None
        Pressure over the pig [Pa] (``dp_drive`` unless stuck).
    bypass : BypassState or None
        Bypass flow (``None`` without bypass or umix).
    stuck_bypass_diameter : float or None
        Smallest bypass diameter that sticks this pig at this umix and mu [m]
        (:func:`stuck_bypass_diameter`; ``None`` without umix or if it never sticks).
    ehl_iterations : int
        Friction/speed fixed-point iterations (0 for a fixed mu).
    """

    n_disks: int
    oversize_pct: float
    pipe_diameter: float
    mu: float
    fwall: float
    ffriction_per_disk: float
    dp_drive: float
    fwall_unloaded: float
    dp_drive_unloaded: float
    cordell_K: float
    mixture_velocity: float | None
    pig_velocity: float | None
    stuck: bool
    dp_pig: float | None
    bypass: BypassState | None
    stuck_bypass_diameter: float | None = None
    ehl_iterations: int = 0

    def to_dict(self) -> dict:
        """JSON-ready dictionary (snake_case, SI)."""
        out = {k: getattr(self, k) for k in self.__dataclass_fields__ if k != "bypass"}
        b = self.bypass
        out["bypass"] = None if b is None else dict(b.__dict__)
        return out


def ehl_friction(viscosity: float, disk: SealingDisk | None = None, **options) -> Callable:
    """Friction coefficient from the Winkler-EHL model as ``mu(fwall, beta, speed)``.

    Parameters
    ----------
    viscosity : float
        Lubricant (pipeline fluid) viscosity [Pa s].
    disk : SealingDisk, optional
        Its ``chamfer`` [m] sets the EHL contact width (otherwise the EHL default).
    **options
        Further EHL inputs, fields of :class:`pigfem.lubrication.EHLParams` (``E`` [Pa],
        ``nu`` [-], ``Ks`` [-], ``sigma`` [m], ``mu_dry`` [-], ...).

    Returns
    -------
    callable
        ``mu(fwall [N/m], beta [rad], speed [m/s]) -> float``.

    Raises
    ------
    InputError
        For a viscosity that is not finite and > 0, or an option the EHL model does not take.

    Notes
    -----
    The friction coefficient of the Winkler-EHL model (thesis Eq. 5.17-5.20),

    .. math:: \\mu = F_{friction} / F_{wall},

    at the pig speed. The gap pressure drop of the EHL model is left at its default (Table
    5.1: 0); the EHL model's own convergence errors reach the caller as ``ConvergenceError``.

    Examples
    --------
    Water, and the wall force and arc angle of thesis Table 5.1 at 1 m/s:

    >>> from pigfem.studies.pig import ehl_friction
    >>> mu = ehl_friction(1e-3)
    >>> round(mu(410.0, 0.6929, 1.0), 2)
    1.02
    """
    from pigfem.lubrication.ehl import solve_ehl
    from pigfem.lubrication.footprint import EHLParams

    if not (math.isfinite(viscosity) and viscosity > 0.0):
        raise InputError(f"viscosity must be finite and > 0 Pa s, got {viscosity}")
    known = set(EHLParams.__dataclass_fields__) - {"fwall", "beta", "eta"}
    unknown = sorted(set(options) - known)
    if unknown:
        raise InputError(
            f"the EHL model takes no option {unknown[0]!r} (known: {', '.join(sorted(known))})"
        )
    chamfer = None if disk is None else disk.chamfer
    extra = {"eta": viscosity, "chamfer": chamfer, **options}
    extra = {k: v for k, v in extra.items() if v is not None}

    def mu(fwall: float, beta: float, speed: float) -> float:
        return float(solve_ehl(EHLParams(fwall=fwall, beta=beta, **extra), speed).mu)

    return mu


def fe_ehl_friction(
    viscosity: float, disk: SealingDisk, oversize_pct: float, *, size: float | None = None
) -> Callable:
    """Friction coefficient of the lubricated FE disk as ``mu(fwall, beta, speed)``.

    Parameters
    ----------
    viscosity : float
        Lubricant (pipeline fluid) viscosity [Pa s].
    disk : SealingDisk
        The disk, meshed with its chamfer.
    oversize_pct : float
        Oversize of the disk in the pipe [%].
    size : float, optional
        Element size [m] (default that of :class:`pigfem.fem.lubricated.disk.LubricatedDisk`).

    Returns
    -------
    callable
        ``mu(fwall [N/m], beta [rad], speed [m/s]) -> float``; ``fwall`` and ``beta`` are
        not used: the FE disk has its own wall force and footprint.

    Notes
    -----
    The Reynolds film and the Greenwood-Williamson asperities on the deformed FE disk in
    the pipe (Hencky, the thesis's material modulus 12.25 MPa, roughness of thesis
    Table 5.1), continued in speed from the dry contact, which is solved once.

    Examples
    --------
    >>> from pigfem.core import get_disk
    >>> from pigfem.studies.pig import fe_ehl_friction
    >>> mu = fe_ehl_friction(1e-3, get_disk("bh-53"), 3.0, size=0.0075)
    >>> callable(mu)
    True
    """
    from pigfem.core.inputs import material_from

    if not (math.isfinite(viscosity) and viscosity > 0.0):
        raise InputError(f"viscosity must be finite and > 0 Pa s, got {viscosity}")
    material = material_from("hencky", E_THESIS, NU_THESIS)
    state: dict = {}

    def mu(fwall: float, beta: float, speed: float) -> float:
        from pigfem.fem.lubricated.disk import LubricatedDisk

        model = LubricatedDisk(disk, material, oversize_pct, eta=viscosity, size=size)
        if "dry" in state:
            model.dry = state["dry"]  # the dry contact is the same at every pig speed
        result = model.run([float(speed)])[-1]
        state["dry"] = model.dry
        return float(result.mu)

    return mu


def _wall_force(design: PigDesign, mu: float, moving: bool):
    from pigfem.analytical.wall import wall_force

    return wall_force(
        design.disk,
        design.oversize_pct,
        E=design.E,
        nu=design.nu,
        mu=mu,
        moving=moving,
        correction=design.correction,
    )


def pig_balance(
    design: PigDesign,
    *,
    mu: float | None = None,
    ehl: Callable[[float, float, float], float] | None = None,
    mixture_velocity: float | None = None,
    fluid: Fluid = WATER,
    friction_on: str = "bypass",
) -> PigBalance:
    """Driving pressure, Cordell K and speed of a pig.

    Parameters
    ----------
    design : PigDesign
        Disks, pipe and bypass.
    mu : float, optional
        Fixed friction coefficient [-] (exactly one of ``mu`` and ``ehl``).
    ehl : callable, optional
        ``mu(fwall, beta, speed)``, e.g. :func:`ehl_friction`; needs ``mixture_velocity``.
    mixture_velocity : float, optional
        Fluid mixture velocity umix [m/s]; without it no speed is computed.
    fluid : Fluid
        Pipeline fluid, density [kg/m^3] and viscosity [Pa s] (water by default).
    friction_on : {"bypass", "pipe"}
        Friction length basis of the bypass loss, see :func:`pigfem.flow.pressure_drop.bypass_cd`.

    Returns
    -------
    PigBalance

    Notes
    -----
    Per disk in motion the pressure share ``dp = 2 mu Fwall / r`` loads the disk (Eq.
    3.17-3.18, solved by :func:`pigfem.analytical.wall.wall_force`), and the pig needs
    ``N dp`` in total, which is Eq. 2.8:

    .. math:: \\Delta P \\frac{\\pi D^2}{4} = N F_{friction} \\pi D, \\qquad K = \\Delta P D

    With the EHL friction the speed and ``mu`` are iterated to a fixed point (speed ->
    ``mu`` -> wall force and driving pressure -> speed). A stuck pig stops the iteration at
    the ``mu`` of the last moving state: the EHL friction grows as the speed falls
    (Stribeck), so a pig stuck at that ``mu`` stays stuck.

    Examples
    --------
    Four Baker Hughes disks at 2 % oversize with the thesis's correction and ``mu = 0.3``,
    without and with a 20 mm bypass in a 1 m/s flow:

    >>> from pigfem.core import get_disk
    >>> from pigfem.flow.balance import PigDesign
    >>> from pigfem.studies.pig import pig_balance
    >>> pig = PigDesign(get_disk("bh-53"), 4, 2.0, E=12.25e6, correction=1.45)
    >>> bal = pig_balance(pig, mu=0.3)
    >>> round(bal.dp_drive / 1e3, 1), round(bal.cordell_K)  # [kPa], [N/m]
    (29.9, 9455)
    >>> from dataclasses import replace
    >>> bal = pig_balance(replace(pig, bypass_diameter=0.02), mu=0.3, mixture_velocity=1.0)
    >>> bal.stuck, round(bal.pig_velocity, 3)
    (False, 0.978)
    """
    if (mu is None) == (ehl is None):
        raise InputError("give exactly one of a fixed mu and an EHL friction model")
    if mixture_velocity is not None and not (
        math.isfinite(mixture_velocity) and mixture_velocity >= 0.0
    ):
        raise InputError(f"mixture velocity must be finite and >= 0 m/s, got {mixture_velocity}")
    if ehl is not None and mixture_velocity is None:
        raise InputError("the EHL friction depends on the pig speed: give a mixture velocity")
    D = design.pipe_diameter
    bypass = design.bypass
    n = design.n_disks

    def at(mu_k: float):
        wf = _wall_force(design, mu_k, moving=True)
        dp_drive = n * float(wf.dp)
        if mixture_velocity is None:
            return wf, dp_drive, None
        st = bypass_pig_velocity(
            dp_drive,
            mixture_velocity,
            bypass,
            fluid,
            kind=design.bypass_kind,
            friction_on=friction_on,
        )
        return wf, dp_drive, st

    iterations = 0
    if ehl is None:
        mu_used = float(mu)
        wf, dp_drive, st = at(mu_used)
    else:
        mu_used = EHL_MU_START
        for iterations in range(1, EHL_MAX_ITER + 1):  # noqa: B007 - count reported
            wf, dp_drive, st = at(mu_used)
            if st.stuck:
                break
            try:
                mu_new = float(ehl(float(wf.fwall), float(wf.beta), st.pig_velocity))
            except ConvergenceError as exc:
                raise ConvergenceError(
                    f"EHL friction at {st.pig_velocity:.4g} m/s (mu iterate {mu_used:.6g}): {exc}"
                ) from exc
            if not (math.isfinite(mu_new) and mu_new >= 0.0):
                raise ConvergenceError(f"EHL friction gave mu = {mu_new}", last_converged=None)
            converged = abs(mu_new - mu_used) <= EHL_MU_RTOL * max(abs(mu_new), 1e-12)
            mu_used = mu_new
            if converged:
                wf, dp_drive, st = at(mu_used)
                break
        else:
            raise ConvergenceError(
                f"friction/speed iteration with the EHL friction did not settle in "
                f"{EHL_MAX_ITER} iterations (mu {mu_used:.6g})"
            )
    rest = _wall_force(design, mu_used, moving=False)
    dp_unloaded = float(driving_pressure(n, rest.ffriction, D))
    has_flow = st is not None
    d_stuck = None
    if has_flow and dp_drive > 0.0 and mixture_velocity > 0.0:
        d_stuck = stuck_bypass_diameter(
            design, dp_drive, mixture_velocity, fluid, friction_on=friction_on
        )
    return PigBalance(
        n_disks=n,
        oversize_pct=float(design.oversize_pct),
        pipe_diameter=D,
        mu=mu_used,
        fwall=float(wf.fwall),
        ffriction_per_disk=float(wf.ffriction),
        dp_drive=dp_drive,
        fwall_unloaded=float(rest.fwall),
        dp_drive_unloaded=dp_unloaded,
        cordell_K=float(cordell_K(dp_drive, D)),
        mixture_velocity=None if mixture_velocity is None else float(mixture_velocity),
        pig_velocity=st.pig_velocity if has_flow else None,
        stuck=bool(st.stuck) if has_flow else False,
        dp_pig=st.dp if has_flow else None,
        bypass=st if has_flow and bypass.d > 0.0 else None,
        stuck_bypass_diameter=d_stuck,
        ehl_iterations=iterations,
    )


def pig_from_inputs(
    disk: SealingDisk,
    n_disks: int,
    *,
    E: float,
    oversize_pct: float | None = None,
    pipe_diameter: float | None = None,
    nu: float = NU_THESIS,
    correction: float = 1.0,
    mu: float | None = None,
    ehl: bool | str = False,
    mixture_velocity: float | None = None,
    density: float = WATER.rho,
    viscosity: float = WATER.viscosity,
    friction_on: str = "bypass",
    **bypass: float | None,
) -> tuple[PigDesign, PigBalance]:
    """A pig from flat inputs and its balance: what ``pigfem pig`` and the ``pig`` sweep run.

    Parameters
    ----------
    disk : SealingDisk
        Sealing disk geometry [m].
    n_disks : int
        Number of sealing disks N.
    E : float
        Young's modulus of the wall force model [Pa] (see :mod:`pigfem.core.inputs`).
    oversize_pct, pipe_diameter : float, optional
        Oversize [%] or pipe inner diameter [m] (both: they must agree).
    nu : float
        Poisson's ratio [-].
    correction : float
        Wall force correction [-]; the EHL model sees ``E correction``.
    mu : float, optional
        Fixed friction coefficient [-]; exactly one of ``mu`` and ``ehl``.
    ehl : bool or {"winkler", "fe"}
        Friction at the pig speed (needs ``mixture_velocity``) from the Winkler-EHL model
        (``True`` or ``"winkler"``) or from the lubricated FE disk (``"fe"``,
        :func:`fe_ehl_friction`).
    mixture_velocity : float, optional
        Fluid mixture velocity [m/s].
    density, viscosity : float
        Pipeline fluid [kg/m^3], [Pa s] (water by default).
    friction_on : {"bypass", "pipe"}
        Friction length basis of the bypass loss.
    **bypass
        Fields of :data:`BYPASS_FIELDS` [m]; ``None`` takes the design's default.

    Returns
    -------
    (PigDesign, PigBalance)

    Examples
    --------
    >>> from pigfem.core import get_disk
    >>> design, bal = pig_from_inputs(get_disk("bh-53"), 4, E=17.76e6, oversize_pct=2.0, mu=0.3)
    >>> bal.dp_drive > 0
    True
    """
    unknown = sorted(set(bypass) - set(BYPASS_FIELDS))
    if unknown:
        raise InputError(f"a pig has no field {unknown[0]!r} (bypass: {', '.join(BYPASS_FIELDS)})")
    oversize = resolve_oversize(disk, oversize_pct, pipe_diameter)
    given = {k: v for k, v in bypass.items() if v is not None}
    design = PigDesign(disk, n_disks, oversize, E=E, nu=nu, correction=correction, **given)
    if ehl not in (False, True, "winkler", "fe"):
        raise InputError(f"ehl must be False, True, 'winkler' or 'fe', got {ehl!r}")
    if ehl == "fe":
        friction = fe_ehl_friction(viscosity, disk, oversize)
    elif ehl:
        friction = ehl_friction(viscosity, disk=disk, E=E * correction, nu=nu)
    else:
        friction = None
    bal = pig_balance(
        design,
        mu=None if ehl else mu,
        ehl=friction,
        mixture_velocity=mixture_velocity,
        fluid=Fluid(rho=density, viscosity=viscosity),
        friction_on=friction_on,
    )
    return design, bal
