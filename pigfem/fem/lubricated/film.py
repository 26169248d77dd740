"""The lubricant film along a rigid wall: Reynolds with Swift-Stieber cavitation, asperities.

Given the gap ``g`` of the body's surface nodes to the wall and their positions ``s`` along
it, this module gives the film thickness, the film pressure of the steady isoviscous
Reynolds equation with the Reynolds (Swift-Stieber) cavitation condition, the
Greenwood-Williamson asperity pressure (thesis Ch. 5, Eq. 5.14) and the exact sensitivities
``dp/dh`` and ``dp/ds`` that the coupled finite element Newton needs. The discretization is
pigfem's finite-volume Reynolds scheme (:func:`pigfem.lubrication.reynolds.fv_rows`, central
Couette flux, second order on any grid).

Cavitation: the Reynolds condition :math:`p \\ge p_{cav}`, with the Reynolds equation where
:math:`p > p_{cav}` (a linear complementarity problem, solved exactly by a primal-dual
active set). It is chosen over a mass-conserving (Jakobsson-Floberg-Olsson / Elrod) model
because the sliding rim is fully flooded at the inlet and the film ruptures once, at the
diverging outlet; there is no reformation inside the footprint, and for a single rupture
the Swift-Stieber and JFO rupture conditions (:math:`p = p_{cav}`, :math:`dp/ds = 0`)
coincide. ``p_cav = -inf`` gives the full-Sommerfeld film of the thesis's Winkler model.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import sparse
from scipy.linalg import solve_banded

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.lubrication.footprint import GW_CONSTANT
from pigfem.lubrication.reynolds import fv_rows

__all__ = [
    "FilmSolution",
    "Lubricant",
    "film_jacobian",
    "film_thickness",
    "martin_load",
    "solve_film",
]

#: smallest h^3 relative to the largest that the Reynolds matrix resolves (round-off)
_H3_FLOOR = 1e-45
#: primal-dual active-set sweeps of the cavitation condition (1D M-matrix: a handful)
_MAX_ACTIVE_SET = 200


@dataclass(frozen=True)
class Lubricant:
    """Lubricant, roughness and boundary pressures of a sliding lubricated contact.

    Parameters
    ----------
    eta : float
        Viscosity [Pa s], > 0.
    speed : float
        Velocity of the wall along ``+s`` relative to the body [m/s] (signed).
    sigma : float
        Standard deviation of the roughness [m], > 0 (thesis Table 5.1: 6.7e-6).
    Ks : float
        Greenwood-Williamson number ``Ra^1/2 Na sigma^3/2`` [-] (0: smooth surfaces).
    mu_dry : float
        Asperity (dry) friction coefficient [-].
    p_start, p_end : float
        Film pressure at the first and last node along ``s`` [Pa] (gauge).
    p_cav : float
        Cavitation pressure [Pa] (gauge; ``-inf``: full Sommerfeld, no cavitation).

    Notes
    -----
    Asperity pressure of the exponential Greenwood-Williamson model (thesis Eq. 5.14) with
    the gap ``g`` between the mean planes and :math:`E^* = E/(1-\\nu^2)` of the body:

    .. math:: P_a(g) = \\tfrac{\\sqrt 2}{2} K_s E^* e^{-g/\\sigma}

    Examples
    --------
    >>> from pigfem.fem.lubricated.film import Lubricant
    >>> lub = Lubricant(eta=1e-3, speed=1.0, sigma=6.7e-6, Ks=0.0115)
    >>> round(float(lub.asperity(0.0, E_star=15.36e6)[0]) / 1e3, 1)  # Pa(0) [kPa]
    124.9
    """

    eta: float = 1e-3
    speed: float = 1.0
    sigma: float = 6.7e-6
    Ks: float = 0.0115
    mu_dry: float = 0.9
    p_start: float = 0.0
    p_end: float = 0.0
    p_cav: float = 0.0

    def __post_init__(self):
        for name in ("eta", "sigma"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise InputError(f"{name} must be finite and > 0, got {v}")
        for name in ("speed", "p_start", "p_end"):
            if not np.isfinite(getattr(self, name)):
                raise InputError(f"{name} must be finite, got {getattr(self, name)}")
        if not (np.isfinite(self.Ks) and self.Ks >= 0):
            raise InputError(f"Ks must be finite and >= 0, got {self.Ks}")
        if not (np.isfinite(self.mu_dry) and self.mu_dry >= 0):
            raise InputError(f"mu_dry must be finite and >= 0, got {self.mu_dry}")
        if np.isnan(self.p_cav) or self.p_cav == np.inf:
            raise InputError(f"p_cav must be a number or -inf, got {self.p_cav}")
        if self.p_cav > min(self.p_start, self.p_end):
            raise InputError("p_cav must not exceed the boundary pressures")

    def asperity(self, g, E_star: float):
        """Asperity pressure ``Pa(g)`` [Pa] and ``dPa/dg`` [Pa/m] at gaps ``g`` [m]."""
        pa = GW_CONSTANT * self.Ks * E_star * np.exp(-np.asarray(g, dtype=float) / self.sigma)
        return pa, -pa / self.sigma


def film_thickness(g, sigma: float):
    """Lubricant film thickness [m] of a gap ``g`` [m] between the mean planes, and ``dh/dg``.

    Notes
    -----
    The gap of the mean planes turns negative where asperities carry the load, while the
    Reynolds film must stay positive. pigfem uses the smooth roughness offset

    .. math:: h = \\sigma \\ln(1 + e^{g/\\sigma})

    which is the gap itself for :math:`g \\gg \\sigma` (the full film; 0.5 % off at
    :math:`g = 3\\sigma`) and closes like :math:`\\sigma e^{g/\\sigma}` in asperity contact,
    so the film flux dies out where the asperities touch (the thesis solves for
    ``log h`` for the same reason). Smooth surfaces (``Ks = 0``) have no offset: the film
    is the gap, which must stay positive (the classical EHL problem).

    Examples
    --------
    >>> from pigfem.fem.lubricated.film import film_thickness
    >>> h, dh = film_thickness([-1e-5, 0.0, 1e-4], 1e-6)
    >>> [float(f"{v:.3g}") for v in h]
    [4.54e-11, 6.93e-07, 0.0001]
    """
    z = np.asarray(g, dtype=float) / sigma
    h = sigma * np.logaddexp(0.0, z)
    dh = 0.5 * (1.0 + np.tanh(0.5 * z))
    return h, dh


@dataclass(frozen=True)
class FilmSolution:
    """Film pressure on the nodes ``s`` and, if asked, its sensitivities.

    ``cavitated`` marks the interior nodes held at ``p_cav``; ``dp_dh`` and ``dp_ds`` are
    dense ``(n, n)`` [Pa/m] (None unless ``derivatives=True``); ``sweeps`` counts the
    active-set solves.
    """

    pressure: np.ndarray
    cavitated: np.ndarray
    dp_dh: np.ndarray | None
    dp_ds: np.ndarray | None
    sweeps: int


def _assemble(s, h, lub_u, eta, fixed, values):
    """Tridiagonal Reynolds matrix (Dirichlet rows on ``fixed``) and its right-hand side."""
    n = s.size
    r0, jac = fv_rows(s, h, np.zeros(n), eta, lub_u)
    ab = np.zeros((3, n))
    ab[1, 1:-1] = jac[3]
    ab[2, :-2] = jac[1]
    ab[0, 2:] = jac[5]
    rhs = np.empty(n)
    rhs[1:-1] = -r0
    ab[1, fixed] = 1.0
    idx = np.flatnonzero(fixed)
    # a Dirichlet row has only its diagonal: clear the off-diagonals of those rows
    ab[0, idx[idx + 1 < n] + 1] = 0.0
    ab[2, idx[idx >= 1] - 1] = 0.0
    rhs[fixed] = values[fixed]
    scale = 1.0 / np.abs(ab[1])
    return ab, rhs, scale, jac


def _banded_solve(ab, rhs, scale):
    a = ab.copy()
    a[0, 1:] *= scale[:-1]
    a[1] *= scale
    a[2, :-1] *= scale[1:]
    b = rhs * (scale if rhs.ndim == 1 else scale[:, None])
    return solve_banded((1, 1), a, b)


def solve_film(s, h, lub: Lubricant, *, derivatives: bool = False) -> FilmSolution:
    """Film pressure of the steady Reynolds equation with Swift-Stieber cavitation.

    Parameters
    ----------
    s : array_like, shape (n,)
        Strictly increasing node positions along the wall [m].
    h : array_like, shape (n,)
        Film thickness [m], > 0.
    lub : Lubricant
        Viscosity, wall speed, boundary and cavitation pressures.
    derivatives : bool
        Also return the exact ``dp/dh`` and ``dp/ds`` of the discrete solution at its
        active set.

    Returns
    -------
    FilmSolution

    Notes
    -----
    Wall moving with ``u`` along ``s``, body at rest (Reynolds; thesis Eq. E.2 with the
    velocity sum ``u``), the Reynolds condition as a complementarity problem:

    .. math:: \\frac{d}{ds}\\Big(\\frac{h^3}{12\\eta}\\frac{dp}{ds}\\Big)
              = \\frac{u}{2}\\frac{dh}{ds}\\ \\text{where}\\ p > p_{cav},\\qquad
              p \\ge p_{cav}

    Discretely :math:`A(h,s)p - b(h) = \\lambda \\ge 0`, :math:`p \\ge p_{cav}`,
    :math:`\\lambda (p - p_{cav}) = 0` with the symmetric M-matrix ``A`` of the finite
    volumes; the primal-dual active set (Hintermueller, Ito & Kunisch 2003) takes the
    nodes with :math:`\\lambda_i + A_{ii}(p_{cav} - p_i) > 0` as cavitated until the set
    repeats. On the free nodes :math:`dp/d\\theta = -A_{FF}^{-1} \\partial r/\\partial\\theta`.

    Examples
    --------
    A rigid cylinder (R = 10 mm) 1 um above a sliding flat: the load is Martin's with the
    Reynolds condition (:func:`martin_load`, same inlet) within 0.05 %:

    >>> import numpy as np
    >>> from pigfem.fem.lubricated.film import Lubricant, martin_load, solve_film
    >>> R, h0 = 0.01, 1e-6
    >>> b = np.sqrt(2 * R * h0)
    >>> s = np.linspace(-30, 10, 1601) * b
    >>> sol = solve_film(s, h0 + s**2 / (2 * R), Lubricant(eta=0.1, speed=1.0))
    >>> w = np.trapezoid(sol.pressure, s)
    >>> bool(abs(w / martin_load(R, h0, 0.1, 1.0, inlet=-30 * b) - 1) < 5e-4)
    True
    """
    s = np.asarray(s, dtype=float)
    h = np.asarray(h, dtype=float)
    n = s.size
    if s.ndim != 1 or h.shape != s.shape or n < 3:
        raise InputError("s and h must be 1D arrays of equal length >= 3")
    if not (np.all(np.isfinite(s)) and np.all(np.isfinite(h))):
        raise ConvergenceError("film: non-finite node positions or film thickness")
    if np.any(np.diff(s) <= 0):
        raise ConvergenceError("film: the surface nodes folded over along the wall")
    # a closed film (h^3 below the floating-point range) has no flux: an inadmissible
    # iterate, not an answer
    if np.any(h <= 0) or np.min(h) ** 3 < _H3_FLOOR * np.max(h) ** 3:
        raise ConvergenceError(f"film closed: thickness {h.min():.3g} m")
    u, eta, pc = lub.speed, lub.eta, lub.p_cav
    fixed = np.zeros(n, dtype=bool)
    fixed[[0, -1]] = True
    values = np.full(n, pc if np.isfinite(pc) else 0.0)
    values[0], values[-1] = lub.p_start, lub.p_end
    cav = np.zeros(n, dtype=bool)
    sweep = 0
    for sweep in range(1, max(_MAX_ACTIVE_SET, n) + 1):  # noqa: B007
        ab, rhs, scale, jac = _assemble(s, h, u, eta, fixed | cav, values)
        p = _banded_solve(ab, rhs, scale)
        if not np.isfinite(pc):
            break
        r, _ = fv_rows(s, h, p, eta, u)
        lam = np.zeros(n)
        lam[1:-1] = np.where(cav[1:-1], r, 0.0)
        diag = np.ones(n)
        diag[1:-1] = jac[3]
        new = np.zeros(n, dtype=bool)
        new[1:-1] = (lam + diag * (pc - p))[1:-1] > 0.0
        if np.array_equal(new, cav):
            break
        cav = new
    else:
        raise ConvergenceError("film: the cavitation active set did not settle")
    if not derivatives:
        return FilmSolution(p, cav, None, None, sweep)
    _, Rh, Rs = film_jacobian(s, h, p, cav, lub)
    rhs = -sparse.hstack([Rh, Rs]).toarray()
    sens = _banded_solve(ab, rhs, scale)
    return FilmSolution(p, cav, sens[:, :n], sens[:, n:], sweep)


def film_jacobian(s, h, p, cavitated, lub: Lubricant):
    """Sparse Jacobian of the discrete Reynolds rows at a solved film.

    Parameters
    ----------
    s, h, p : numpy.ndarray
        Nodes [m], film thickness [m] and film pressure [Pa] (a :func:`solve_film` result).
    cavitated : numpy.ndarray of bool
        Its cavitated nodes.
    lub : Lubricant
        The lubricant it was solved with.

    Returns
    -------
    A, Rh, Rs : scipy.sparse.csr_matrix, shape (n, n)
        ``dr/dp``, ``dr/dh``, ``dr/ds`` of the rows ``r = 12 eta (q_{i+1/2} - q_{i-1/2})``
        on the free nodes; boundary and cavitated nodes are identity rows of ``A`` and zero
        rows of ``Rh``, ``Rs`` (their pressure is fixed). ``dp = -A^{-1}(Rh dh + Rs ds)``.
    """
    n = s.size
    fixed = np.asarray(cavitated, dtype=bool).copy()
    fixed[[0, -1]] = True
    _, jac = fv_rows(s, h, p, lub.eta, lub.speed)
    i = np.arange(1, n - 1)
    dx = np.diff(s)
    hm = 0.5 * (h[1:] + h[:-1])
    dq = hm**3 * np.diff(p) / dx**2  # d q_face / d dx_face
    # r_i = q_i - q_{i-1} (faces i-1 | i around node i), dx_j = s_{j+1} - s_j
    rows = np.concatenate([i, i, i])
    cols = np.concatenate([i - 1, i, i + 1])
    keep = ~fixed[rows]

    def tri(lo, mid, hi):
        vals = np.concatenate([lo, mid, hi])
        return sparse.csr_matrix((vals[keep], (rows[keep], cols[keep])), shape=(n, n))

    A = tri(jac[1], jac[3], jac[5]) + sparse.diags(fixed.astype(float))
    Rh = tri(jac[0], jac[2], jac[4])
    Rs = tri(dq[i - 1], -dq[i] - dq[i - 1], dq[i])
    return A.tocsr(), Rh, Rs


def martin_load(
    radius: float, h0: float, eta: float, speed: float, inlet: float = -np.inf
) -> float:
    """Load per unit length of a rigid cylinder on a sliding flat, Reynolds condition [N/m].

    Parameters
    ----------
    radius : float
        Cylinder radius ``R`` [m].
    h0 : float
        Minimum film thickness [m].
    eta : float
        Viscosity [Pa s].
    speed : float
        Sliding speed of the flat ``U`` (the velocity sum) [m/s].
    inlet : float
        Position of the inlet ``x_in < 0`` [m] where ``p = 0`` (default: fully flooded).

    Notes
    -----
    Martin's rigid isoviscous cylinder (1916) in the parabolic gap
    :math:`h = h_0 + x^2/2R`, fully flooded, with the Reynolds condition
    :math:`p = dp/dx = 0` at the outlet (Hamrock, Fundamentals of Fluid Film Lubrication,
    2004, Ch. 17). With :math:`x = \\sqrt{2Rh_0}\\tan\\gamma`:

    .. math:: p = \\frac{6\\eta U\\sqrt{2Rh_0}}{h_0^2}\\int_{-\\pi/2}^{\\gamma}
              \\Big(\\cos^2 t - \\frac{\\cos^4 t}{\\cos^2\\gamma_c}\\Big)dt,\\qquad
              p(\\gamma_c) = 0,

    and :math:`w = \\int p\\,dx = -\\int x\\,dp`; the outlet root is
    :math:`\\tan\\gamma_c = 0.4751` and
    :math:`w = 3\\eta U R \\cos^2\\gamma_c / h_0 = 2.4475\\,\\eta U R/h_0`
    (:math:`4.895\\,\\eta\\bar u R/h_0` with the mean velocity :math:`\\bar u = U/2`).
    Evaluated here in closed form (the integrals of :math:`\\cos^{2k}`) with a Brent root.

    Examples
    --------
    >>> from pigfem.fem.lubricated.film import martin_load
    >>> round(martin_load(1.0, 1.0, 1.0, 1.0), 4)
    2.4475
    """
    from scipy.optimize import brentq

    def i2(a, b):
        return 0.5 * (b - a) + 0.25 * (np.sin(2 * b) - np.sin(2 * a))

    def i4(a, b):
        f = lambda t: 3 * t / 8 + np.sin(2 * t) / 4 + np.sin(4 * t) / 32  # noqa: E731
        return f(b) - f(a)

    if not (radius > 0 and h0 > 0 and eta > 0 and inlet < 0):
        raise InputError("radius, h0 and eta must be > 0 and the inlet < 0")
    b = np.sqrt(2 * radius * h0)
    lo = -0.5 * np.pi if not np.isfinite(inlet) else float(np.arctan(inlet / b))

    def outlet(gc):
        return i2(lo, gc) - i4(lo, gc) / np.cos(gc) ** 2

    gc = brentq(outlet, 1e-6, 0.5 * np.pi - 1e-6, xtol=1e-15)
    # w = -int x dp = -sqrt(2Rh0) K int tan(t) (cos^2 t - cos^4 t / cos^2 gc) dt
    #   (int tan cos^2 = -cos^2/2, int tan cos^4 = -cos^4/4)
    c, c0 = np.cos(gc) ** 2, np.cos(lo) ** 2
    j = -0.5 * (c - c0) + 0.25 * (c**2 - c0**2) / c
    K = 6.0 * eta * speed * b / h0**2
    return float(-b * K * j)
