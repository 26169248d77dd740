"""Winkler soft-EHL lubrication model of the sealing-disk rim (thesis Ch. 5, App. D.3, E).

A Winkler foundation (contact pressure ``Pt``) carries the wall force on the footprint of the
wall force model; Greenwood-Williamson asperities (``Pa``) and a Reynolds film (``Pf``) push
back. ``Pt(h) - Pa(h) - Pf(h) = 0`` holds at every node. pigfem solves it by Newton on all
nodes at once (film height in ``log h`` and film pressure, a banded analytic Jacobian, a
backtracking line search and, if needed, continuation in speed and pressure drop). The
Couette flux of the finite volumes is exponentially fitted
(:func:`pigfem.lubrication.reynolds.fv_rows`) so films with edge layers thinner than the
cells stay monotone. The thesis's own fixed-point scheme lives in
:mod:`pigfem.lubrication.fixed_point` as a reference.

Sign convention: ``speed`` is the pig speed ``u >= 0``; the Reynolds equation is solved with
the surface velocity sum ``-speed`` (the thesis code's ``VP = -1``), so fluid enters the gap
at ``a+`` (the converging edge) and leaves at ``a-`` (the diverging edge).
"""

import time
from dataclasses import dataclass, field

import numpy as np

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.lubrication.ehl_system import SCHEMES, EHLSystem, newton_solve, state_of
from pigfem.lubrication.footprint import (
    ContactGeometry,
    EHLParams,
    dry_film_height,
    geometry_of,
    graded_mesh,
)

__all__ = ["RTOL", "SCHEMES", "EHLSolution", "film_height_mean", "solution_from_film", "solve_ehl"]

#: default relative residual (of the mean contact pressure) at which Newton stops: below
#: 1e-8, since one more quadratic step costs little
RTOL = 1e-10
#: Newton iterations per attempt (a converging solve needs 5-20)
_MAX_ITER = 80
#: smallest log10 speed step of the continuation before it gives up
_MIN_LOG_STEP = 1e-3


@dataclass(frozen=True)
class EHLSolution:
    """Converged EHL state; arrays over the nodes ``x`` [m].

    ``friction_fluid`` is the fluid's contribution to the friction force opposing the pig,
    ``int (eta u/h - h/2 dPf/dx) dx`` (= ``-Ff`` of Eq. 5.17-5.18); ``residual`` is the final
    ``max |Pt - Pa - Pf| / (Fwall / 2a)`` with ``Pf`` re-solved from the final film.
    """

    speed: float
    x: np.ndarray
    film_height: np.ndarray
    ho: np.ndarray
    pressure_contact: np.ndarray
    pressure_asperity: np.ndarray
    pressure_fluid: np.ndarray
    friction_asperity: float
    friction_fluid: float
    friction: float
    mu: float
    force_conservation: float
    residual: float
    residual_history: tuple
    iterations: int
    runtime_s: float
    scheme: str
    geometry: ContactGeometry = field(repr=False)
    params: EHLParams = field(repr=False)

    @property
    def film_height_max(self) -> float:
        """Peak film height [m]."""
        return float(self.film_height.max())

    @property
    def film_height_min(self) -> float:
        """Smallest film height [m]."""
        return float(self.film_height.min())

    def summary(self) -> dict:
        """JSON-ready scalars (SI units)."""
        return {
            "speed": self.speed,
            "film_height_max": self.film_height_max,
            "film_height_min": self.film_height_min,
            "film_height_max_over_sigma": self.film_height_max / self.params.sigma,
            "film_height_chamfer_max": float(
                self.film_height[(self.x >= 0.0) & (self.x <= self.params.chamfer)].max()
            ),
            "film_height_mean": film_height_mean(self),
            "mu": self.mu,
            "friction": self.friction,
            "friction_asperity": self.friction_asperity,
            "friction_fluid": self.friction_fluid,
            "force_conservation": self.force_conservation,
            "residual": self.residual,
            "iterations": self.iterations,
            "nodes": int(self.x.size),
            "runtime_s": self.runtime_s,
        }


def film_height_mean(sol: EHLSolution) -> float:
    """Footprint-averaged film height ``int h dx / (a+ - a-)`` [m]."""
    x, h = sol.x, sol.film_height
    return float(np.sum(0.5 * (h[1:] + h[:-1]) * np.diff(x)) / (x[-1] - x[0]))


#: cold starts: the dry film floored at these multiples of sigma (the thesis guesses
#: ho + 0.5..3 sigma); the film pressure starts as the Reynolds pressure of that film
_COLD_FLOORS = (0.5, 0.05)


def _solve_at(params, speed, x, scheme, rtol, max_iter, z0=None):
    prob = EHLSystem(params, speed, x, scheme)
    if z0 is not None:
        # predictor: the old film with its Reynolds pressure at the new speed
        return (
            prob,
            *newton_solve(prob, state_of(prob, params.sigma * np.exp(z0[0::2])), rtol, max_iter),
        )
    hdry = dry_film_height(params, x, prob.geom)
    err = None
    for floor in _COLD_FLOORS:
        try:
            z0 = state_of(prob, np.maximum(hdry, floor * params.sigma))
            return (prob, *newton_solve(prob, z0, rtol, max_iter))
        except ConvergenceError as exc:
            err = exc
    raise err


def solve_ehl(
    params: EHLParams | None = None,
    speed: float = 1.0,
    *,
    n_nodes: int = 400,
    rtol: float = RTOL,
    max_iter: int = _MAX_ITER,
    continuation: bool = True,
    scheme: str = "fitted",
    initial: EHLSolution | None = None,
) -> EHLSolution:
    """Solve the Winkler-EHL balance ``Pt - Pa - Pf = 0`` at one pig speed.

    Parameters
    ----------
    params : EHLParams, optional
        Model inputs (default: thesis Table 5.1).
    speed : float
        Pig speed ``u`` [m/s], >= 0.
    n_nodes : int
        Nodes of the graded mesh on ``[a-, a+]``.
    rtol : float
        Stop when every residual is below ``rtol`` times the mean contact pressure
        ``Fwall / 2a`` [-].
    max_iter : int
        Newton iterations per attempt.
    continuation : bool
        On failure, march in speed from an easy end (the dry state ``u = 0`` when the dry
        film is positive, else from a faster speed) to ``speed``.
    scheme : {"fitted", "fv", "thesis"}
        Reynolds discretization (:data:`SCHEMES`): pigfem's finite volumes with an
        exponentially fitted Couette flux (default), the same with a central one, or the
        thesis's FDSCHEME (App. C.2.3, first order) for comparisons.
    initial : EHLSolution, optional
        Start from this solution (same mesh size), e.g. the previous Stribeck point.

    Returns
    -------
    EHLSolution

    Notes
    -----
    Eq. 5.12, 5.14-5.16 with :math:`K = 1.013E/((1-\\nu^2)a)`:

    .. math:: K(\\delta_o - h_o + h) - \\frac{\\sqrt2}{2}\\frac{K_s E}{1-\\nu^2}e^{-h/\\sigma}
              - P_f = 0,\\qquad
              \\frac{d}{dx}\\Big(\\frac{h^3}{12\\eta}\\frac{dP_f}{dx}\\Big)
              = -\\frac{u}{2}\\frac{dh}{dx}

    Friction (Eq. 5.17-5.20): :math:`F = \\mu_{dry}\\int P_a dx + \\int(\\eta u/h -
    \\tfrac h2 P_f')dx`, :math:`\\mu = F/F_{wall}`; conservation of force (Eq. 5.24):
    :math:`F_{wall}/\\int P_t dx`.

    Examples
    --------
    The Table 5.1 rim at 1 m/s:

    >>> from pigfem.lubrication import EHLParams, solve_ehl
    >>> sol = solve_ehl(EHLParams(), 1.0)
    >>> round(sol.mu, 2), sol.residual < 1e-8
    (1.02, True)
    """
    params = params or EHLParams()
    speed = float(speed)
    if not (np.isfinite(speed) and speed >= 0.0):
        raise InputError(f"speed must be finite and >= 0 m/s, got {speed}")
    t0 = time.perf_counter()
    geom = geometry_of(params)
    x = graded_mesh(geom, n_nodes)
    z0 = None
    if initial is not None and initial.x.size == x.size:
        z0 = state_of(EHLSystem(params, speed, x, scheme), initial.film_height)
    try:
        prob, z, hist, its = _solve_at(params, speed, x, scheme, rtol, max_iter, z0)
    except ConvergenceError as first:
        if not continuation:
            raise
        try:
            prob, z, hist, its = _continuation(params, speed, x, scheme, rtol, max_iter, first)
        except ConvergenceError:
            if params.dp == 0.0:
                raise
            prob, z, hist, its = _dp_continuation(params, speed, x, scheme, rtol, max_iter)
    return _finish(prob, z, hist, its, time.perf_counter() - t0)


def _dp_continuation(params, speed, x, scheme, rtol, max_iter):
    """Solve without the pressure drop, then ramp it up with an adaptive step."""
    import dataclasses

    p0 = dataclasses.replace(params, dp=0.0)
    try:
        prob, z, hist, its = _solve_at(p0, speed, x, scheme, rtol, max_iter)
    except ConvergenceError as exc:
        prob, z, hist, its = _continuation(p0, speed, x, scheme, rtol, max_iter, exc)
    cur, step = 0.0, 0.25
    while cur < 1.0:
        nxt = min(1.0, cur + step)
        try:
            prob, z_new, hist, k = _solve_at(
                dataclasses.replace(params, dp=nxt * params.dp),
                speed,
                x,
                scheme,
                rtol,
                max_iter,
                z,
            )
        except ConvergenceError as exc:
            step *= 0.5
            if step < _MIN_LOG_STEP:
                raise ConvergenceError(
                    f"EHL at {speed:.4g} m/s: pressure-drop ramp stalled (pressure drop in Pa)",
                    last_converged=cur * params.dp,
                    history=exc.history,
                ) from exc
            continue
        z, cur, its = z_new, nxt, its + k
        step *= 1.5
    return prob, z, hist, its


def _continuation(params, speed, x, scheme, rtol, max_iter, first):
    hdry = dry_film_height(params, x)
    if speed == 0.0:
        # without motion Pf = dp-driven only; a dry film below the asperity plane has no
        # positive counterpart, and a positive one is reached directly or not at all
        raise ConvergenceError(
            f"EHL at 0 m/s: no positive film (dry film min {hdry.min():.3g} m)",
            history=first.history,
        ) from first
    its_total = 0
    if hdry.min() > 0.0:
        u_from, z = 0.0, None
    else:
        u_from, z = None, None
        for k in range(1, 7):
            try:
                prob, z, _, its = _solve_at(params, speed * 10.0**k, x, scheme, rtol, max_iter)
                u_from = -prob.u
                its_total += its
                break
            except ConvergenceError:
                continue
        if u_from is None:
            raise ConvergenceError(
                f"EHL at {speed:.4g} m/s: no start for continuation found", history=first.history
            ) from first
    if z is None:
        prob = EHLSystem(params, 0.0, x, scheme)
        z = state_of(prob, np.maximum(hdry, 1e-3 * params.sigma))
    # march in log speed with an adaptive step
    lo = np.log10(max(u_from, 1e-6 * speed))
    target = np.log10(speed)
    cur, step, last_ok = lo, (target - lo) / 4.0, u_from
    while True:
        nxt = target if abs(target - cur) <= abs(step) else cur + step
        try:
            prob, z_new, hist, its = _solve_at(params, 10.0**nxt, x, scheme, rtol, max_iter, z)
        except ConvergenceError as exc:
            step *= 0.5
            if abs(step) < _MIN_LOG_STEP:
                raise ConvergenceError(
                    f"EHL continuation towards {speed:.4g} m/s stalled",
                    last_converged=last_ok,
                    history=exc.history,
                ) from exc
            continue
        its_total += its
        z, cur, last_ok = z_new, nxt, 10.0**nxt
        step *= 1.5
        if nxt == target:
            return prob, z, hist, its_total


def _finish(prob: EHLSystem, z, hist, its, runtime):
    p, x = prob.p, prob.x
    h = p.sigma * np.exp(z[0::2])
    pt, pa = prob.pressures(h)
    # honest check: the film pressure re-solved from the final film with the plain solver
    pf_check = prob.film_pressure(h)
    residual = float(np.max(np.abs(pt - pa - pf_check)) / prob.p_ref)
    dx = np.diff(x)
    speed = -prob.u
    f_asp = p.mu_dry * float(np.sum(0.5 * (pa[1:] + pa[:-1]) * dx))
    shear = p.eta * speed * np.sum(0.5 * (1.0 / h[1:] + 1.0 / h[:-1]) * dx)
    tilt = np.sum(0.25 * (h[1:] + h[:-1]) * np.diff(pf_check))
    f_fluid = float(shear - tilt)
    load = float(np.sum(0.5 * (pt[1:] + pt[:-1]) * dx))
    return EHLSolution(
        speed=speed,
        x=x,
        film_height=h,
        ho=prob.geom.ho(x),
        pressure_contact=pt,
        pressure_asperity=pa,
        pressure_fluid=pf_check,
        friction_asperity=f_asp,
        friction_fluid=f_fluid,
        friction=f_asp + f_fluid,
        mu=(f_asp + f_fluid) / p.fwall,
        force_conservation=p.fwall / load,
        residual=residual,
        residual_history=tuple(hist),
        iterations=int(its),
        runtime_s=float(runtime),
        scheme=prob.scheme,
        geometry=prob.geom,
        params=p,
    )


def solution_from_film(
    params: EHLParams, speed: float, x, film_height, iterations: int, runtime_s: float
) -> EHLSolution:
    """Post-process a film found by another solver exactly as a Newton solution.

    Parameters
    ----------
    params : EHLParams
        The inputs the film was solved for.
    speed : float
        Pig speed [m/s].
    x, film_height : array
        Nodes [m] and film height [m], e.g. of
        :func:`pigfem.lubrication.fixed_point.fixed_point_solve`.
    iterations : int
        Iterations the other solver took.
    runtime_s : float
        Its run time [s].

    Returns
    -------
    EHLSolution
        Pressures, friction and ``mu`` from the film, the film pressure re-solved with the
        thesis's finite-difference scheme (the discretization the film belongs to).
    """
    x = np.asarray(x, dtype=float)
    h = np.asarray(film_height, dtype=float)
    prob = EHLSystem(params, speed, x, "thesis")
    z = np.empty(2 * x.size)
    z[0::2] = np.log(h / params.sigma)
    z[1::2] = prob.film_pressure(h) / prob.p_ref
    return _finish(prob, z, (), iterations, runtime_s)
