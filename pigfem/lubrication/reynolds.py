"""Steady 1D Reynolds equation on a non-uniform grid (thesis Ch. 5, App. E).

Conservative finite volumes: the volume flux per unit width through the face between two
nodes is approximated at the face midpoint, so the discrete solution has one constant flux,
exactly like the continuous one, and the pressure difference over a cell is the midpoint rule
of its exact integral. That makes the scheme second order on any mesh, graded or not.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import solve_banded

from pigfem.core.errors import InputError

__all__ = [
    "couette_poiseuille_flux",
    "fitting_weight",
    "fv_rows",
    "reynolds_pressure",
    "slider_pressure",
    "solve_rows",
]


def _check_grid(x: np.ndarray, h: np.ndarray) -> None:
    if x.ndim != 1 or x.shape != h.shape or x.size < 3:
        raise InputError("x and h must be 1D arrays of equal length >= 3")
    if not np.all(np.isfinite(x)) or not np.all(np.isfinite(h)):
        raise InputError("x and h must be finite")
    if np.any(np.diff(x) <= 0.0):
        raise InputError("x must be strictly increasing")
    if np.any(h <= 0.0):
        raise InputError(f"film height must be > 0 everywhere (min {h.min():.3g} m)")


def couette_poiseuille_flux(h_face, dpdx_face, eta, u):
    """Volume flux per unit width through a film [m^2/s].

    Parameters
    ----------
    h_face : array_like
        Film height at the faces [m].
    dpdx_face : array_like
        Pressure gradient at the faces [Pa/m].
    eta : float
        Dynamic viscosity [Pa s].
    u : float
        Sum of the two surface velocities [m/s] (positive along +x).

    Notes
    -----
    Integrating the Couette-Poiseuille velocity profile over the gap (thesis Eq. E.1-E.2):

    .. math:: q = -\\frac{h^3}{12\\eta}\\frac{dP}{dx} + \\frac{u h}{2}

    Examples
    --------
    Pure Couette flow through a 1 mm gap at a velocity sum of 5 m/s [m^2/s]:

    >>> from pigfem.lubrication import couette_poiseuille_flux
    >>> round(float(couette_poiseuille_flux(1e-3, 0.0, eta=1e-3, u=5.0)), 6)
    0.0025
    """
    h_face = np.asarray(h_face, dtype=float)
    return -(h_face**3) / (12.0 * eta) * np.asarray(dpdx_face, dtype=float) + 0.5 * u * h_face


def reynolds_pressure(x, h, eta, u, p_in, p_out):
    """Fluid film pressure of the steady 1D Reynolds equation.

    Parameters
    ----------
    x : array_like, shape (n,)
        Strictly increasing node coordinates [m]; any spacing.
    h : array_like, shape (n,)
        Film height at the nodes [m], > 0.
    eta : float
        Dynamic viscosity [Pa s], > 0.
    u : float
        Sum of the surface velocities [m/s] along +x (the EHL model passes ``-speed``: the
        thesis code's ``VP = -1``).
    p_in, p_out : float
        Pressure at ``x[0]`` and ``x[-1]`` [Pa].

    Returns
    -------
    numpy.ndarray, shape (n,)
        Pressure at the nodes [Pa].

    Notes
    -----
    Thesis Eq. E.2 (standard sign, surfaces moving with ``u``):

    .. math:: \\frac{d}{dx}\\left(\\frac{h^3}{12\\eta}\\frac{dP}{dx}\\right)
              = \\frac{u}{2}\\frac{dh}{dx}

    Finite volume about node ``i``: :math:`q_{i+1/2} - q_{i-1/2} = 0` with
    :math:`q_{i+1/2} = -\\frac{h_m^3}{12\\eta}\\frac{P_{i+1}-P_i}{x_{i+1}-x_i} + \\frac{u h_m}{2}`,
    :math:`h_m = (h_i + h_{i+1})/2`. The system is tridiagonal (LAPACK ``gbsv``).

    Examples
    --------
    The linear slider of thesis App. E.2 (L = 1 m, h from 2 mm to 1 mm, U = 5 m/s,
    eta = 1e-3 Pa s, 100 nodes) against its closed form, peak 1250 Pa:

    >>> import numpy as np
    >>> from pigfem.lubrication import reynolds_pressure, slider_pressure
    >>> x = np.linspace(0.0, 1.0, 100)
    >>> p = reynolds_pressure(x, 2e-3 - 1e-3 * x, eta=1e-3, u=5.0, p_in=0.0, p_out=0.0)
    >>> exact = slider_pressure(x, 1.0, h0=1e-3, h1=2e-3, u=5.0, eta=1e-3)
    >>> round(float(p.max())), bool(np.abs(p - exact).max() < 1e-4 * exact.max())
    (1250, True)
    """
    x = np.asarray(x, dtype=float)
    h = np.asarray(h, dtype=float)
    _check_grid(x, h)
    if not eta > 0.0:
        raise InputError(f"viscosity eta must be > 0, got {eta}")
    n = x.size
    dx = np.diff(x)
    hm = 0.5 * (h[1:] + h[:-1])
    k = hm**3 / (12.0 * eta * dx)  # face conductance [m^3/(Pa s) / m]
    c = 0.5 * u * hm  # Couette flux at the faces [m^2/s]
    # row i: k_{i-1/2}(P_i - P_{i-1}) - k_{i+1/2}(P_{i+1} - P_i) = c_{i-1/2} - c_{i+1/2}
    ab = np.zeros((3, n))
    ab[1, 1:-1] = k[:-1] + k[1:]
    ab[0, 2:] = -k[1:]
    ab[2, :-2] = -k[:-1]
    ab[1, 0] = ab[1, -1] = 1.0
    rhs = np.empty(n)
    rhs[1:-1] = c[:-1] - c[1:]
    rhs[0], rhs[-1] = p_in, p_out
    # scale rows so the Dirichlet rows and the flux rows are comparable
    s = np.ones(n)
    s[1:-1] = 1.0 / ab[1, 1:-1]
    ab[0, 1:] *= s[:-1]
    ab[1] *= s
    ab[2, :-1] *= s[1:]
    return solve_banded((1, 1), ab, rhs * s)


def slider_pressure(x, length, h0, h1, u, eta):
    """Analytic pressure of the linear (inclined) slider (thesis App. E.2, Eq. E.19).

    Parameters
    ----------
    x : array_like
        Positions in ``[0, length]`` [m].
    length : float
        Slider length ``L`` [m].
    h0, h1 : float
        Film height at ``x = L`` and ``x = 0`` [m] (``h = h1 - (h1 - h0) x / L``).
    u : float
        Sum of the surface velocities [m/s].
    eta : float
        Viscosity [Pa s].

    Returns
    -------
    numpy.ndarray
        Pressure [Pa], zero at both ends.

    Notes
    -----
    With :math:`n = h_1/h_0` and :math:`\\bar x = x/L`:

    .. math:: P = \\frac{6\\eta u L}{h_0^2}
              \\frac{(n-1)(1-\\bar x)\\bar x}{(n+1)(n - n\\bar x + \\bar x)^2}

    Examples
    --------
    The App. E.2 slider peaks at :math:`\\bar x = n / (n + 1) = 2/3`:

    >>> from pigfem.lubrication import slider_pressure
    >>> round(float(slider_pressure(2.0 / 3.0, 1.0, h0=1e-3, h1=2e-3, u=5.0, eta=1e-3)), 6)
    1250.0
    """
    if not (length > 0 and h0 > 0 and h1 > 0 and eta > 0):
        raise InputError("slider length, h0, h1 and eta must be > 0")
    xb = np.asarray(x, dtype=float) / length
    n = h1 / h0
    return (
        6.0
        * eta
        * u
        * length
        / h0**2
        * (n - 1.0)
        * (1.0 - xb)
        * xb
        / ((n + 1.0) * (n - n * xb + xb) ** 2)
    )


def fitting_weight(pe):
    """Exponential-fitting upwind weight ``coth(Pe/2) - 2/Pe`` and its derivative [-].

    Parameters
    ----------
    pe : numpy.ndarray
        Cell Peclet numbers [-] (>= 0).

    Notes
    -----
    Il'in / Allen-Southwell (Scharfetter-Gummel) weighting: nodally exact for constant
    coefficients, :math:`\\theta \\approx Pe/6` for small :math:`Pe` (the central scheme
    up to :math:`O(\\Delta x^2)`), :math:`\\theta \\to 1` (upwind) for large :math:`Pe`.

    .. math:: \\theta = \\coth(Pe/2) - 2/Pe,\\qquad
              \\theta' = 2/Pe^2 - \\tfrac12 \\sinh^{-2}(Pe/2)

    Examples
    --------
    Central for small Peclet numbers, upwind for large ones:

    >>> import numpy as np
    >>> from pigfem.lubrication.reynolds import fitting_weight
    >>> theta, _ = fitting_weight(np.array([1e-3, 1.0, 1e3]))
    >>> [round(v, 4) for v in theta.tolist()]
    [0.0002, 0.164, 0.998]
    """
    pe = np.asarray(pe, dtype=float)
    small = pe < 1e-2
    big = pe > 600.0
    mid = ~(small | big)
    theta = np.empty_like(pe)
    dtheta = np.empty_like(pe)
    ps = pe[small]
    theta[small] = ps / 6.0 - ps**3 / 360.0
    dtheta[small] = 1.0 / 6.0 - ps**2 / 120.0
    pm = pe[mid]
    theta[mid] = 1.0 / np.tanh(0.5 * pm) - 2.0 / pm
    dtheta[mid] = 2.0 / pm**2 - 0.5 / np.sinh(0.5 * pm) ** 2
    pb = pe[big]
    theta[big] = 1.0 - 2.0 / pb
    dtheta[big] = 2.0 / pb**2
    return theta, dtheta


def fv_rows(x, h, p, eta, u, film_stiffness=None):
    """Interior rows of the finite-volume Reynolds scheme and their exact derivatives.

    Parameters
    ----------
    x, h, p : numpy.ndarray, shape (n,)
        Nodes [m], film height [m] and pressure [Pa].
    eta : float
        Viscosity [Pa s].
    u : float
        Surface velocity sum [m/s].
    film_stiffness : callable, optional
        ``k(h) -> (dP/dh, d2P/dh2)`` of a local balance that ties pressure to film
        [Pa/m, Pa/m^2]. Given, the Couette face value is exponentially fitted with the cell
        Peclet number ``6 eta |u| dx / (h^3 dP/dh)``; without it, it is central.

    Returns
    -------
    r : numpy.ndarray, shape (n - 2,)
        ``12 eta (q_{i+1/2} - q_{i-1/2})`` at the interior nodes [Pa m^2].
    jac : tuple of six numpy.ndarray
        Derivatives of ``r`` with respect to ``h_{i-1}, P_{i-1}, h_i, P_i, h_{i+1}, P_{i+1}``
        (the bands of the coupled EHL Jacobian).

    Notes
    -----
    The flux of :func:`reynolds_pressure`, times :math:`12\\eta`, with
    :math:`h_m = (h_i + h_{i+1})/2` and the Couette value
    :math:`h_f = h_m + \\theta(Pe)(h_{up} - h_m)` (:math:`\\theta = 0`: central):

    .. math:: 12\\eta\\, q_{i+1/2} = -h_m^3\\frac{P_{i+1}-P_i}{x_{i+1}-x_i}
              + 6\\eta u h_f

    Where a film equation's edge layer is thinner than the cells, the central value makes an
    odd-even oscillating film; the fitted one is monotone there and second order where the
    mesh resolves the film (:math:`\\theta = O(\\Delta x)`).
    """
    dx = np.diff(x)
    hm = 0.5 * (h[1:] + h[:-1])
    dp = np.diff(p)
    kf = hm**3 / dx
    c6 = 6.0 * eta * u
    dpoise = -3.0 * hm**2 / dx * dp  # d(-kf dp)/dhm
    if film_stiffness is None:
        hf = hm
        dfl = dfr = np.full_like(hm, 0.5)
    else:
        ke, dke = film_stiffness(hm)
        pe = 6.0 * eta * abs(u) * dx / (hm**3 * ke)
        theta, dtheta = fitting_weight(pe)
        up_right = u < 0.0  # flow towards -x: the right node is upstream
        hup = h[1:] if up_right else h[:-1]
        hf = hm + theta * (hup - hm)
        dpe = pe * (-3.0 / hm - dke / ke)
        common = 0.5 * (1.0 - theta) + 0.5 * (hup - hm) * dtheta * dpe
        dfl = common + (0.0 if up_right else theta)
        dfr = common + (theta if up_right else 0.0)
    q = -kf * dp + c6 * hf  # 12 eta q at the faces
    dql = 0.5 * dpoise + c6 * dfl
    dqr = 0.5 * dpoise + c6 * dfr
    r = q[1:] - q[:-1]
    jac = (
        -dql[:-1],  # h_{i-1}
        -kf[:-1],  # P_{i-1}
        dql[1:] - dqr[:-1],  # h_i
        kf[1:] + kf[:-1],  # P_i
        dqr[1:],  # h_{i+1}
        -kf[1:],  # P_{i+1}
    )
    return r, jac


def solve_rows(x, h, eta, u, p_in, p_out, rows):
    """Pressure of any 3-point Reynolds discretization ``rows`` (linear in P) [Pa].

    Parameters
    ----------
    x, h : numpy.ndarray
        Nodes [m] and film height [m] (> 0).
    eta, u : float
        Viscosity [Pa s] and surface velocity sum [m/s].
    p_in, p_out : float
        Boundary pressures [Pa].
    rows : callable
        ``rows(x, h, p, eta, u) -> (r, jac)`` as :func:`fv_rows`.
    """
    x = np.asarray(x, dtype=float)
    h = np.asarray(h, dtype=float)
    _check_grid(x, h)
    n = x.size
    r0, jac = rows(x, h, np.zeros(n), eta, u)
    ab = np.zeros((3, n))
    ab[1, 1:-1] = jac[3]
    ab[2, :-2] = jac[1]
    ab[0, 2:] = jac[5]
    ab[1, 0] = ab[1, -1] = 1.0
    rhs = np.empty(n)
    rhs[1:-1] = -r0
    rhs[0], rhs[-1] = p_in, p_out
    s = np.ones(n)
    s[1:-1] = 1.0 / np.abs(jac[3])
    ab[0, 1:] *= s[:-1]
    ab[1] *= s
    ab[2, :-1] *= s[1:]
    return solve_banded((1, 1), ab, rhs * s)
