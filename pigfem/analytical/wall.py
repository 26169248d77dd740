"""The analytical wall force model of a clamped sealing disk (thesis Ch. 3.1, App. A, C.1).

The bent part of the disk, from the spacer edge to the rim, is an arc of constant curvature
and constant length ``l = rs - rp``; a moment balance about the clamp point A gives the wall
force. Everything is per radian of circumference (``d theta`` divided out) and vectorized
over oversize.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pigfem.core.errors import ConvergenceError, GeometryError, InputError, NotCompressiveError
from pigfem.core.inputs import check_mu
from pigfem.core.sealing_disk import SealingDisk

__all__ = [
    "WallForce",
    "beta_residual",
    "hoop_integral",
    "moments",
    "solve_beta",
    "wall_force",
]

#: sign-change search grid over (0, pi) for the first root of f(beta)
_N_BRACKET = 257
#: Newton-bisection stops when the bracket or step is below this [rad] (round-off level)
_BETA_XTOL = 1e-14
_MAX_ITER = 100
#: Gauss-Legendre points for the hoop integral (smooth integrand: round-off by 24 points)
_N_GAUSS = 24
_GL_X, _GL_W = np.polynomial.legendre.leggauss(_N_GAUSS)


@dataclass(frozen=True)
class WallForce:
    """Result of :func:`wall_force`; arrays when the oversize was an array.

    Attributes
    ----------
    oversize_pct : oversize [%]
    pipe_radius : pipe inner radius ``r`` [m]
    beta : arc angle of the bent part [rad]
    R : arc radius ``l / beta`` [m]
    fwall : wall force [N/m of circumference]
    fcirc : ``fwall r`` [N/rad]
    ffriction : ``mu fwall`` [N/m]
    faxial : pull force ``2 pi r ffriction`` [N]
    dp : pressure drop over the disk used in the balance [Pa]
    beta_beyond_half_pi : the root lies beyond pi/2, outside the thesis's stated validity
    mu, E, nu : the inputs [-], [Pa], [-] (``E`` already times ``correction``)
    """

    oversize_pct: np.ndarray | float
    pipe_radius: np.ndarray | float
    beta: np.ndarray | float
    R: np.ndarray | float
    fwall: np.ndarray | float
    fcirc: np.ndarray | float
    ffriction: np.ndarray | float
    faxial: np.ndarray | float
    dp: np.ndarray | float
    beta_beyond_half_pi: np.ndarray | bool
    mu: float
    E: float
    nu: float

    def rows(self) -> list[dict]:
        """One dictionary per oversize (JSON-ready, SI units)."""
        keys = (
            "oversize_pct",
            "beta",
            "R",
            "fwall",
            "fcirc",
            "ffriction",
            "faxial",
            "dp",
            "pipe_radius",
            "beta_beyond_half_pi",
        )
        cols = {k: np.atleast_1d(getattr(self, k)) for k in keys}
        n = cols["beta"].size
        return [
            {
                k: (bool(v[i]) if k == "beta_beyond_half_pi" else float(v[i]))
                for k, v in cols.items()
            }
            for i in range(n)
        ]


def beta_residual(beta, r, disk: SealingDisk):
    """Geometry equation of the bent disk and its derivative.

    Parameters
    ----------
    beta : array_like
        Arc angle [rad], > 0.
    r : array_like
        Pipe radius [m].
    disk : SealingDisk
        Geometry (``rp``, ``t``, ``chamfer``).

    Returns
    -------
    f, dfdbeta : numpy.ndarray
        Residual [m] and its derivative [m/rad].

    Notes
    -----
    Thesis Eq. 3.3-3.6 with ``l = R beta``, App. A:

    .. math:: f(\\beta) = (r - r_p) - \\tfrac{t}{2} \\sin\\beta + c \\sin\\beta\\cos\\beta
              - l \\frac{\\sin\\beta}{\\beta}
    """
    b = np.asarray(beta, dtype=float)
    t, c, l = disk.t, disk.chamfer, disk.free_length
    s, co = np.sin(b), np.cos(b)
    f = (r - disk.rp) - 0.5 * t * s + c * s * co - l * s / b
    df = -0.5 * t * co + c * np.cos(2.0 * b) - l * (b * co - s) / b**2
    return f, df


def solve_beta(r, disk: SealingDisk) -> np.ndarray:
    """The arc angle ``beta`` [rad] for pipe radii ``r`` [m]: the first root in (0, pi).

    Parameters
    ----------
    r : float or array_like
        Pipe inner radius [m], ``rp < r < rs``.
    disk : SealingDisk
        Geometry (``rs``, ``rp``, ``t``, ``chamfer``) [m].

    Returns
    -------
    numpy.ndarray
        ``beta`` [rad], one per radius (at least 1D).

    The root is bracketed by the first sign change of ``f`` on a grid over (0, pi), then
    refined by Newton steps safeguarded with bisection, all vectorized over ``r``.
    ``f(0+) = r - rs < 0`` for a positive oversize and ``f(pi) = r - rp > 0``, so a root
    always exists; the first one is the least bent equilibrium shape.

    Raises
    ------
    GeometryError
        If ``r <= rp`` or ``r >= rs`` (no bent shape reaches the wall), or the disk has a
        rounded edge (the geometry equation knows the sharp and the chamfered rim only).
    ConvergenceError
        If the safeguarded iteration does not close the bracket (not expected).

    Notes
    -----
    The geometry equation of thesis Eq. 3.3-3.6 (:func:`beta_residual`), which the thesis
    solves by plain Newton-Raphson (App. A).

    Examples
    --------
    >>> from pigfem.analytical import solve_beta
    >>> from pigfem.core import get_disk
    >>> disk = get_disk("bh-53")
    >>> [round(b, 4) for b in solve_beta(disk.pipe_radius([1.0, 2.0]), disk).tolist()]
    [0.736, 0.8522]
    """
    if disk.edge_radius > 0:
        raise GeometryError(
            f"the analytical model describes a sharp or chamfered rim; a rounded edge "
            f"(edge_radius {disk.edge_radius:g} m) needs a finite element model"
        )
    r = np.atleast_1d(np.asarray(r, dtype=float))
    if np.any(r <= disk.rp) or np.any(r >= disk.rs):
        raise GeometryError("pipe radius must lie between the spacer radius rp and rs")
    grid = np.linspace(0.0, np.pi, _N_BRACKET)[1:]
    fg, _ = beta_residual(grid[None, :], r[:, None], disk)
    positive = fg > 0
    first = np.argmax(positive, axis=1)
    if not np.all(positive[np.arange(r.size), first]):
        raise ConvergenceError("no sign change of the beta equation found on (0, pi)")
    hi = grid[first]
    lo = np.where(first > 0, grid[np.maximum(first - 1, 0)], 1e-12)
    x = 0.5 * (lo + hi)
    for _ in range(_MAX_ITER):
        f, df = beta_residual(x, r, disk)
        neg = f < 0
        lo = np.where(neg, x, lo)
        hi = np.where(neg, hi, x)
        with np.errstate(divide="ignore", invalid="ignore"):
            step = x - f / df
        bad = ~np.isfinite(step) | (step < lo) | (step > hi)
        # an exact root (f == 0) is kept: bisecting away from it would lose it
        x_new = np.where(f == 0, x, np.where(bad, 0.5 * (lo + hi), step))
        done = (np.abs(x_new - x) < _BETA_XTOL) | (hi - lo < _BETA_XTOL)
        x = x_new
        if np.all(done):
            return x
    raise ConvergenceError("beta root not converged in safeguarded Newton iterations")


def hoop_integral(beta, rp_over_R):
    """The hoop strain integral of Eq. 3.14 [-], by Gauss-Legendre quadrature.

    Notes
    -----
    .. math:: I(\\beta) = \\int_0^\\beta \\frac{(\\alpha - \\sin\\alpha)(1 - \\cos\\alpha)}
              {\\alpha + r_p / R} \\, d\\alpha
    """
    b = np.asarray(beta, dtype=float)[..., None]
    k = np.asarray(rp_over_R, dtype=float)[..., None]
    a = 0.5 * b * (_GL_X + 1.0)
    integrand = (a - np.sin(a)) * (1.0 - np.cos(a)) / (a + k)
    return 0.5 * np.asarray(beta) * np.sum(_GL_W * integrand, axis=-1)


def moments(beta, disk: SealingDisk, E: float, nu: float, dp=0.0) -> dict[str, np.ndarray]:
    """Internal and pressure moments about the clamp point A [N m / rad].

    Parameters
    ----------
    beta : array_like
        Arc angle [rad].
    disk : SealingDisk
        Geometry.
    E : float
        Young's modulus [Pa] (Hooke material).
    nu : float
        Poisson's ratio [-].
    dp : float or array_like
        Pressure drop over the disk [Pa].

    Returns
    -------
    dict
        ``Mc``, ``Mt`` (bending, Eq. 3.12-3.13), ``Mtheta`` (hoop, Eq. 3.14), ``Mdp``
        (pressure, Eq. 3.10), ``Kdp`` (``Mdp / dp``, the pressure moment arm [m^3]) and
        ``R`` [m].

    Notes
    -----
    .. math:: M_c = M_t = \\frac{E t^3 r_p}{24 R}, \\quad
              M_\\theta = \\frac{E R^2 t}{1 - \\nu^2} I(\\beta), \\quad
              M_{\\Delta P} = \\Delta P R_{\\Delta P}^2 \\left(\\frac{R_{\\Delta P}\\beta}{2}
              - \\frac{R_{\\Delta P} \\sin 2\\beta}{4} + r_p (1 - \\cos\\beta)\\right)

    with :math:`R_{\\Delta P} = R - t/2` as Eq. 3.10 says (the App. C.1 code uses ``R``).

    Examples
    --------
    >>> from pigfem.analytical import moments
    >>> from pigfem.core import get_disk
    >>> m = moments(0.5, get_disk("bh-53"), E=12.25e6, nu=0.45)
    >>> round(float(m["Mc"]), 3), round(float(m["Mtheta"]), 3), round(float(m["R"]), 3)
    (0.981, 1.119, 0.151)
    """
    b = np.asarray(beta, dtype=float)
    t, rp = disk.t, disk.rp
    R = disk.free_length / b
    mc = E * t**3 * rp / (24.0 * R)
    mtheta = E * R**2 * t / (1.0 - nu**2) * hoop_integral(b, rp / R)
    rdp = R - 0.5 * t
    kdp = rdp**2 * (0.5 * rdp * b - 0.25 * rdp * np.sin(2.0 * b) + rp * (1.0 - np.cos(b)))
    return {"Mc": mc, "Mt": mc, "Mtheta": mtheta, "Mdp": dp * kdp, "Kdp": kdp, "R": R}


def wall_force(
    disk: SealingDisk,
    oversize_pct,
    *,
    E: float,
    nu: float,
    mu: float,
    dp=0.0,
    moving: bool = False,
    correction: float = 1.0,
) -> WallForce:
    """Wall force of a sealing disk in a pipe by the analytical moment balance.

    Parameters
    ----------
    disk : SealingDisk
        Geometry (``rs``, ``rp``, ``t``, ``chamfer``).
    oversize_pct : float or array_like
        Oversize [%], > 0.
    E : float
        Young's modulus [Pa].
    nu : float
        Poisson's ratio [-], in (-1, 0.5).
    mu : float
        Coulomb friction coefficient at the wall [-], in
        ``[0, MU_MAX]`` (:data:`pigfem.core.inputs.MU_MAX`).
    dp : float, optional
        Pressure drop over the disk [Pa] (ignored when ``moving``); a negative one bends
        the disk away from the wall.
    moving : bool, optional
        Moving pig: the pressure drop drives the friction, ``dp = 2 mu Fwall / r``
        (Eq. 3.17), solved together with the balance (Eq. 3.18).
    correction : float, optional
        Correction factor ``Cor`` [-]; the model uses ``E_fit = Cor E`` (thesis Ch. 3.3).

    Returns
    -------
    WallForce
        Every force is finite and > 0 (a compressive wall force).

    Raises
    ------
    NotCompressiveError
        When the inputs (a negative ``dp`` large enough) give ``fwall <= 0``: the disk would
        have to pull on the wall, which the model (a contact) cannot describe.

    Notes
    -----
    Moment balance about A (Eq. 3.15-3.16), per radian:

    .. math:: F_{wall} \\, r \\left[R(1 - \\cos\\beta) - \\tfrac{t}{2}\\cos\\beta
              + \\mu (r - r_p)\\right] = M_{\\Delta P} + M_c + M_t + M_\\theta

    With ``moving`` the pressure moment is ``(2 mu Fwall / r) K_dp``; the balance stays
    linear in Fwall and is solved exactly; it has no positive solution when the pressure
    moment grows faster than the wall-force moment, which raises ``InputError``.

    Examples
    --------
    Thesis Table 5.1 takes ``Fwall = 410 N/m`` and ``beta = 0.6929`` from this model (Baker
    Hughes disk, 1 % oversize, 1 mm chamfer, ``mu = 0.9``):

    >>> from pigfem.analytical import wall_force
    >>> from pigfem.core import get_disk
    >>> res = wall_force(get_disk("bh-53", chamfer=0.001), 1.0, E=12.25e6, nu=0.45, mu=0.9)
    >>> round(res.beta, 4), round(res.fwall)
    (0.6929, 410)

    An array of oversizes gives arrays; ``moving`` balances the pressure drop of Eq. 3.17:

    >>> res = wall_force(get_disk("bh-53"), [1.0, 3.0, 5.0], E=12.25e6, nu=0.45, mu=0.3)
    >>> [round(f) for f in res.fwall.tolist()]
    [921, 1384, 1816]
    >>> res = wall_force(get_disk("bh-53"), 2.0, E=12.25e6, nu=0.45, mu=0.3, moving=True)
    >>> round(res.dp), round(2 * 0.3 * res.fwall / res.pipe_radius)
    (5148, 5148)
    """
    d = np.asarray(oversize_pct, dtype=float)
    for name, v in (("E", E), ("correction", correction)):
        if not np.isfinite(v) or v <= 0:
            raise InputError(f"{name} must be finite and > 0, got {v}")
    if not -1.0 < nu < 0.5:
        raise InputError(f"nu must lie in (-1, 0.5), got {nu}")
    mu = check_mu(mu)
    if np.any(~np.isfinite(np.asarray(dp, dtype=float))):
        raise InputError("dp must be finite")
    e_fit = correction * E
    r = np.atleast_1d(disk.pipe_radius(d))
    beta = solve_beta(r, disk)
    m = moments(beta, disk, e_fit, nu, 0.0)
    arm = r * (m["R"] * (1.0 - np.cos(beta)) - 0.5 * disk.t * np.cos(beta) + mu * (r - disk.rp))
    internal = m["Mc"] + m["Mt"] + m["Mtheta"]
    if moving:
        denom = arm - 2.0 * mu / r * m["Kdp"]
        if np.any(denom <= 0):
            raise InputError(
                "moving pig: the driving-pressure moment outgrows the wall-force moment "
                "(no positive wall force balances it); reduce mu or the oversize"
            )
        fw = internal / denom
        dp_used = 2.0 * mu * fw / r
    else:
        dp_used = np.broadcast_to(np.asarray(dp, dtype=float), r.shape).astype(float)
        if np.any(arm <= 0):
            raise GeometryError("the wall force has no positive lever arm about the clamp")
        fw = (internal + dp_used * m["Kdp"]) / arm
    if np.any(~np.isfinite(fw)):
        raise ConvergenceError("wall force model produced a non-finite value")
    if np.any(fw <= 0):
        i = int(np.argmin(fw))
        raise NotCompressiveError(
            f"the wall force is not compressive (fwall = {fw[i]:.4g} N/m at "
            f"{np.ravel(d)[min(i, d.size - 1)]:g} % oversize): the pressure drop dp = "
            f"{np.ravel(dp_used)[i]:g} Pa bends the disk away from the wall"
        )
    ff = mu * fw
    out = {
        "oversize_pct": d,
        "pipe_radius": r,
        "beta": beta,
        "R": m["R"],
        "fwall": fw,
        "fcirc": fw * r,
        "ffriction": ff,
        "faxial": 2.0 * np.pi * r * ff,
        "dp": dp_used,
        "beta_beyond_half_pi": beta > 0.5 * np.pi,
    }
    if np.ndim(oversize_pct) == 0:
        out = {
            k: (bool(v[0]) if k == "beta_beyond_half_pi" else float(np.ravel(v)[0]))
            for k, v in out.items()
        }
    return WallForce(**out, mu=float(mu), E=float(e_fit), nu=float(nu))
