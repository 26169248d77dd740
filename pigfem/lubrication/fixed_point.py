"""The thesis's own EHL solver (App. C.2), kept as a reference for comparisons only.

Two parts, both as the thesis wrote them:

- ``FDSCHEME_diffmesh_ND`` (App. C.2.3, Eq. E.4): a finite-difference Reynolds scheme whose
  flux at the face ``i+1/2`` uses ``h_i`` (one-sided) and whose flux difference is divided by
  the left spacing ``x_i - x_{i-1}`` instead of the control-volume width. It is first order on
  smooth graded meshes and inconsistent where the spacing jumps.
- the fixed-point update of Eq. 5.22: ``h <- h + (Pf + Pa - Pt)(1 - nu^2) a / (1.013 E RELAX)``,
  ``RELAX`` doubled whenever a film height would become <= 0, stop at a pressure imbalance
  below ``crit`` (1 Pa in the thesis).

Two slips of the C.2.3 code are not reproduced; pigfem solves the same difference equations
in physical units. (1) Its boundary terms mix scaled and unscaled coordinates
(``x(3) - x(2)`` with ``xb``): immaterial at ``dP = 0``. (2) It converts the scaled pressure
back with ``6 eta U / C^2`` where the scaled equation (E.3 with ``x = X xb``) needs
``6 eta U X / C^2``: if its ``x`` was in metres, its film pressure was ``1/X`` (about 200 for
the Table 5.1 footprint) too large, i.e. it ran at a 200 times larger ``eta u``. Mesh2 is not
printed, so this cannot be decided; running pigfem with ``eta / X`` does not reproduce the
thesis's numbers either.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

__all__ = ["FixedPointResult", "fd_pressure", "fd_rows", "fixed_point_solve"]

#: thesis convergence criterion: largest pressure imbalance [Pa] (Sec. 5.3)
THESIS_CRIT = 1.0
#: thesis initial relaxation factor (App. C.2.1)
THESIS_RELAX = 100.0
#: thesis initial guess h = ho + guess, guess / sigma (App. C.2.1: 0.5 sigma)
THESIS_GUESS = 0.5


def fd_rows(x, h, p, eta, u):
    """Interior rows of the thesis scheme (Eq. E.4 times ``dx1 dx2``) and their derivatives.

    Parameters
    ----------
    x, h, p : numpy.ndarray
        Nodes [m], film height [m], pressure [Pa].
    eta : float
        Viscosity [Pa s].
    u : float
        Surface velocity sum [m/s] (the code's ``VP``).

    Returns
    -------
    r : numpy.ndarray
        Row residuals of the interior nodes.
    jac : tuple of numpy.ndarray
        Derivatives with respect to ``h_{i-1}, P_{i-1}, h_i, P_i, h_{i+1}, P_{i+1}``.

    Notes
    -----
    With :math:`\\Delta_1 = x_i - x_{i-1}`, :math:`\\Delta_2 = x_{i+1} - x_i`:

    .. math:: h_i^3\\frac{P_{i+1}-P_i}{\\Delta_2} - h_{i-1}^3\\frac{P_i-P_{i-1}}{\\Delta_1}
              = 6\\eta u\\,(h_{i+1}-h_i)\\frac{\\Delta_1}{\\Delta_2}
    """
    d1 = x[1:-1] - x[:-2]
    d2 = x[2:] - x[1:-1]
    hl, hc, hr = h[:-2], h[1:-1], h[2:]
    pl, pc, pr = p[:-2], p[1:-1], p[2:]
    cu = 6.0 * eta * u * d1 / d2
    r = hc**3 * (pr - pc) / d2 - hl**3 * (pc - pl) / d1 - cu * (hr - hc)
    jac = (
        -3.0 * hl**2 * (pc - pl) / d1,
        hl**3 / d1,
        3.0 * hc**2 * (pr - pc) / d2 + cu,
        -(hc**3) / d2 - hl**3 / d1,
        -cu,
        hc**3 / d2,
    )
    return r, jac


def fd_pressure(x, h, eta, u, p_in, p_out):
    """Film pressure of the thesis scheme for a given film [Pa] (tridiagonal solve).

    Parameters
    ----------
    x, h : array_like
        Nodes [m] and film height [m] (> 0).
    eta, u : float
        Viscosity [Pa s] and surface velocity sum [m/s].
    p_in, p_out : float
        Boundary pressures [Pa].

    Notes
    -----
    Thesis Eq. E.4 (:func:`fd_rows`); first order, so about 1 % off the App. E.2 linear
    slider on 100 nodes, where :func:`~pigfem.lubrication.reynolds.reynolds_pressure` is
    within 1e-4.

    Examples
    --------
    >>> import numpy as np
    >>> from pigfem.lubrication.fixed_point import fd_pressure
    >>> from pigfem.lubrication.reynolds import slider_pressure
    >>> x = np.linspace(0.0, 1.0, 100)
    >>> p = fd_pressure(x, 2e-3 - 1e-3 * x, eta=1e-3, u=5.0, p_in=0.0, p_out=0.0)
    >>> exact = slider_pressure(x, 1.0, h0=1e-3, h1=2e-3, u=5.0, eta=1e-3)
    >>> round(float(np.abs(p - exact).max() / exact.max()), 3)
    0.011
    """
    from pigfem.lubrication.reynolds import solve_rows

    return solve_rows(x, h, eta, u, p_in, p_out, fd_rows)


@dataclass(frozen=True)
class FixedPointResult:
    """Outcome of the thesis iteration (converged or stopped by the time budget).

    ``imbalance`` is the final ``max |Pt - Pa - Pf|`` [Pa]; ``relax`` the final factor.
    """

    x: np.ndarray
    film_height: np.ndarray
    imbalance: float
    converged: bool
    iterations: int
    relax: float
    runtime_s: float
    history: tuple


def fixed_point_solve(
    params,
    speed,
    *,
    n_nodes=400,
    x=None,
    crit=THESIS_CRIT,
    relax=THESIS_RELAX,
    guess=THESIS_GUESS,
    time_budget=10.0,
    max_iter=10_000_000,
    scheme="thesis",
) -> FixedPointResult:
    """The thesis iteration of Eq. 5.22 (App. C.2.2) on pigfem's graded mesh.

    Parameters
    ----------
    params : pigfem.lubrication.ehl.EHLParams
        Model inputs.
    speed : float
        Pig speed [m/s] (``VP = -speed`` in the Reynolds equation).
    n_nodes : int
        Mesh size when ``x`` is not given.
    x : array_like, optional
        Nodes [m] on ``[a-, a+]``.
    crit : float
        Stop when the largest pressure imbalance is below this [Pa].
    relax : float
        Initial ``RELAX`` [-].
    guess : float
        Initial film ``h = ho + guess sigma`` [-].
    time_budget : float
        Wall-time cap [s]; the result then says ``converged=False``.
    max_iter : int
        Iteration cap.
    scheme : {"thesis", "fv"}
        Reynolds discretization used for ``Pf``: :func:`fd_pressure` or
        :func:`~pigfem.lubrication.reynolds.reynolds_pressure`.

    Notes
    -----
    Eq. 5.22:

    .. math:: h^{n+1} = h^n + (P_f^n + P_a^n - P_t^n)\\frac{(1-\\nu^2)\\,a}{1.013\\,E\\,RELAX}

    Examples
    --------
    Thesis Table 5.1 at 1 m/s on a coarse 50-node mesh, to the thesis's 1 Pa:

    >>> from pigfem.lubrication import EHLParams, fixed_point_solve
    >>> res = fixed_point_solve(EHLParams(), 1.0, n_nodes=50)
    >>> res.converged, res.imbalance < 1.0, res.x.size
    (True, True, 50)
    """
    from pigfem.lubrication.footprint import geometry_of, graded_mesh
    from pigfem.lubrication.reynolds import reynolds_pressure

    geom = geometry_of(params)
    x = graded_mesh(geom, n_nodes) if x is None else np.asarray(x, dtype=float)
    solve_p = fd_pressure if scheme == "thesis" else reynolds_pressure
    d = geom.delta_o - geom.ho(x)
    k = geom.stiffness
    pa0, sig = params.asperity_pressure0, params.sigma
    u = -float(speed)
    h = geom.ho(x) + guess * sig
    t0 = time.perf_counter()
    history = []
    it = 0
    while True:
        pf = solve_p(x, h, params.eta, u, params.dp, 0.0)
        imb = pf + pa0 * np.exp(-h / sig) - k * (d + h)
        worst = float(np.max(np.abs(imb)))
        if it % 100 == 0:
            history.append(worst)
        done = worst < crit
        if done or it >= max_iter or time.perf_counter() - t0 > time_budget:
            break
        h_new = h + imb / (k * relax)
        while np.any(h_new <= 0.0):
            relax *= 2.0
            h_new = h + imb / (k * relax)
        h = h_new
        it += 1
    return FixedPointResult(x, h, worst, done, it, relax, time.perf_counter() - t0, tuple(history))
