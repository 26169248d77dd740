"""Contact geometry and inputs of the Winkler-EHL model (thesis Eq. 5.2-5.14, App. D).

The wall force model's ``Fwall`` and ``beta`` fix the dry Winkler footprint ``[a-, a+]`` of the
rim, its indentation ``delta_o`` and the foundation stiffness ``K = 1.013 E* / a``; the
Greenwood-Williamson asperities give ``Pa = E* Ks exp(-h/sigma) / sqrt(2)``. This module
holds those inputs, the footprint, the mesh graded towards its edges and the dry film.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from pigfem.core.constants import E_THESIS, NU_THESIS
from pigfem.core.errors import InputError

__all__ = [
    "GW_CONSTANT",
    "WINKLER_CONSTANT",
    "ContactGeometry",
    "EHLParams",
    "contact_geometry",
    "dry_film_height",
    "geometry_of",
    "graded_mesh",
]

#: Greenwood-Williamson constant 4/3 Gamma(5/2)/sqrt(2 pi) = 1/sqrt(2) (App. D.3)
GW_CONSTANT = np.sqrt(0.5)
#: Winkler stiffness K2/E* = mean of 3 pi/8 and 8/(3 pi) as the thesis rounds it (App. D.2)
WINKLER_CONSTANT = 1.013


@dataclass(frozen=True)
class EHLParams:
    """Inputs of the EHL model; defaults are thesis Table 5.1.

    Parameters
    ----------
    fwall : float
        Wall force [N/m of circumference].
    beta : float
        Arc angle of the bent disk part from the wall force model [rad], in (0, pi/2).
    chamfer : float
        Chamfer length ``c`` parallel to the wall [m] (Table 5.1: 0.005; the C.2 code: 0.001).
    E : float
        Young's modulus [Pa].
    nu : float
        Poisson's ratio [-].
    Ks : float
        Greenwood-Williamson number ``Ra^1/2 Na sigma^3/2`` [-].
    sigma : float
        Standard deviation of the wall roughness [m].
    mu_dry : float
        Dry (asperity) friction coefficient [-].
    eta : float
        Viscosity [Pa s].
    dp : float
        Pressure drop over the gap, ``Pf(a-)`` [Pa] (``Pf(a+) = 0``).

    Notes
    -----
    Asperity pressure of the Greenwood-Williamson model (thesis Eq. 5.14, App. D.3), with
    :math:`E^* = E / (1 - \\nu^2)`:

    .. math:: P_a(h) = \\tfrac{\\sqrt 2}{2} K_s E^* e^{-h/\\sigma}

    Examples
    --------
    Thesis Table 5.1, or the wall force and arc angle of a wall force result:

    >>> from pigfem.analytical import wall_force
    >>> from pigfem.core import get_disk
    >>> from pigfem.lubrication import EHLParams
    >>> p = EHLParams()
    >>> p.fwall, p.beta, round(p.E_star / 1e6, 4), round(float(p.asperity_pressure0) / 1e3, 1)
    (410.0, 0.6929, 15.3605, 124.9)
    >>> wf = wall_force(get_disk("bh-53", chamfer=0.001), 1.0, E=12.25e6, nu=0.45, mu=0.9)
    >>> q = EHLParams.from_wall_force(wf, chamfer=0.001)
    >>> round(q.fwall), round(q.beta, 4), q.E
    (410, 0.6929, 12250000.0)
    """

    fwall: float = 410.0
    beta: float = 0.6929
    chamfer: float = 0.005
    E: float = E_THESIS
    nu: float = NU_THESIS
    Ks: float = 0.0115
    sigma: float = 6.7e-6
    mu_dry: float = 0.9
    eta: float = 1e-3
    dp: float = 0.0

    def __post_init__(self):
        for name in ("fwall", "E", "Ks", "sigma", "eta"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise InputError(f"{name} must be finite and > 0, got {v}")
        if not 0.0 < self.beta < 0.5 * np.pi:
            raise InputError(f"beta must lie in (0, pi/2) rad, got {self.beta}")
        if not (np.isfinite(self.chamfer) and self.chamfer >= 0):
            raise InputError(f"chamfer must be >= 0 m, got {self.chamfer}")
        if not -1.0 < self.nu < 0.5:
            raise InputError(f"nu must lie in (-1, 0.5), got {self.nu}")
        from pigfem.core.inputs import check_mu

        check_mu(self.mu_dry, "mu_dry")  # the one friction range of every front end
        if not np.isfinite(self.dp):
            raise InputError(f"dp must be finite, got {self.dp}")

    @classmethod
    def from_wall_force(cls, wall, *, chamfer: float, **kw) -> EHLParams:
        """Take ``fwall`` and ``beta`` from a wall force result (any object with those names).

        ``E`` and ``nu`` are taken from ``wall`` too when it has them and they are not given.
        """
        for name in ("E", "nu"):
            if name not in kw and hasattr(wall, name):
                kw[name] = float(getattr(wall, name))
        return cls(fwall=float(wall.fwall), beta=float(wall.beta), chamfer=chamfer, **kw)

    @property
    def E_star(self) -> float:
        """Plane-strain modulus ``E / (1 - nu^2)`` [Pa]."""
        return self.E / (1.0 - self.nu**2)

    @property
    def asperity_pressure0(self) -> float:
        """Asperity pressure at zero film height ``Pa(0)`` [Pa] (Eq. 5.14)."""
        return GW_CONSTANT * self.Ks * self.E_star


@dataclass(frozen=True)
class ContactGeometry:
    """Dry Winkler footprint of the rim (Eq. 5.2-5.11); lengths [m], stiffness [Pa/m]."""

    m: float
    delta_o: float
    chamfer: float
    a_minus: float
    a_plus: float
    a: float
    stiffness: float

    def ho(self, x):
        """Undeformed profile ``ho(x)`` [m] (Eq. 5.3-5.5), zero on the chamfer."""
        x = np.asarray(x, dtype=float)
        return np.where(
            x < 0.0, -self.m * x, np.where(x > self.chamfer, (x - self.chamfer) / self.m, 0.0)
        )


def contact_geometry(wall, beta=None, *, chamfer: float, E: float, nu: float):
    """Footprint, indentation and Winkler stiffness from the wall force.

    Parameters
    ----------
    wall : float or object
        Wall force ``fwall`` [N/m], or an object with attributes ``fwall`` and ``beta``
        (e.g. :class:`pigfem.analytical.wall.WallForce`).
    beta : float, optional
        Arc angle [rad]; required when ``wall`` is a number.
    chamfer : float
        Chamfer length ``c`` [m].
    E, nu : float
        Young's modulus [Pa] and Poisson's ratio [-].

    Returns
    -------
    ContactGeometry

    Notes
    -----
    Eq. 5.2, 5.7-5.11 with :math:`s = m + 1/m`, :math:`C_1 = F_{wall}(1-\\nu^2)/(1.013E)`:

    .. math:: m = \\tan(\\pi/2 - \\beta),\\quad a = \\frac{\\delta_o s + c}{2},\\quad
              s\\,\\delta_o^2 + (2c - C_1 s)\\,\\delta_o - C_1 c = 0

    The product of the two roots is :math:`-C_1 c/s < 0`: one root is negative. The physical
    one is the ``+`` root, :math:`\\delta_o = (C_1 s - 2c + \\sqrt{(C_1 s - 2c)^2 + 4 s C_1 c})
    / (2s)`, which gives :math:`\\delta_o = C_1` at :math:`c = 0`. Eq. 5.11 as printed takes
    the ``-`` root, which is negative (or zero at ``c = 0``) -- a sign slip of the text.

    Examples
    --------
    The footprint of thesis Table 5.1 (lengths in micrometres and millimetres):

    >>> from pigfem.lubrication import contact_geometry
    >>> g = contact_geometry(410.0, 0.6929, chamfer=0.005, E=12.25e6, nu=0.45)
    >>> round(g.delta_o * 1e6, 2), round(g.a_minus * 1e6, 2), round(g.a_plus * 1e3, 4)
    (13.21, -10.97, 5.0159)
    """
    if beta is None:
        if not (hasattr(wall, "fwall") and hasattr(wall, "beta")):
            raise InputError("give fwall and beta, or an object with .fwall and .beta")
        fwall, beta = float(wall.fwall), float(wall.beta)
    else:
        fwall = float(wall)
    p = EHLParams(fwall=fwall, beta=float(beta), chamfer=chamfer, E=E, nu=nu)
    return geometry_of(p)


def geometry_of(p: EHLParams) -> ContactGeometry:
    """The dry Winkler footprint of the EHL inputs ``p`` (see :func:`contact_geometry`)."""
    m = 1.0 / np.tan(p.beta)
    k2 = WINKLER_CONSTANT * p.E_star
    c1 = p.fwall / k2
    c = p.chamfer
    s = m + 1.0 / m
    b = c1 * s - 2.0 * c
    disc = np.sqrt(b * b + 4.0 * s * c1 * c)
    # the + root, in the form free of cancellation
    delta = (b + disc) / (2.0 * s) if b >= 0.0 else 2.0 * c1 * c / (disc - b)
    a = 0.5 * (delta * s + c)
    return ContactGeometry(
        float(m),
        float(delta),
        float(c),
        float(-delta / m),
        float(c + delta * m),
        float(a),
        float(k2 / a),
    )


def graded_mesh(geom: ContactGeometry, n_nodes: int) -> np.ndarray:
    """Nodes on ``[a-, a+]``, graded towards the edges and the chamfer corners [m].

    The node density is ``1/(eps + d) + 1/L`` with ``d`` the distance to the nearest of
    ``a-, 0, c, a+`` (nodes sit exactly on these kinks of ``ho``), ``eps`` a twentieth of the
    shorter wedge and ``L`` the footprint length: logarithmic clustering, smooth inside each
    zone.

    Parameters
    ----------
    geom : ContactGeometry
        The footprint [m].
    n_nodes : int
        Number of nodes, >= 8.

    Examples
    --------
    >>> from pigfem.lubrication import contact_geometry, graded_mesh
    >>> g = contact_geometry(410.0, 0.6929, chamfer=0.005, E=12.25e6, nu=0.45)
    >>> x = graded_mesh(g, 50)
    >>> x.size, bool(x[0] == g.a_minus and x[-1] == g.a_plus), 0.0 in x, g.chamfer in x
    (50, True, True, True)
    """
    n_nodes = int(n_nodes)
    if n_nodes < 8:
        raise InputError(f"n_nodes must be >= 8, got {n_nodes}")
    feats = (
        [geom.a_minus, 0.0, geom.chamfer, geom.a_plus]
        if geom.chamfer > 0
        else [geom.a_minus, 0.0, geom.a_plus]
    )
    feats = np.asarray(feats)
    total = geom.a_plus - geom.a_minus
    eps = 0.05 * min(-geom.a_minus, geom.a_plus - geom.chamfer)
    xs = []
    weights = []
    for lo, hi in itertools.pairwise(feats):
        t = np.linspace(0.0, 1.0, 2001)
        xf = lo + (hi - lo) * t
        d = np.minimum(xf - lo, hi - xf)
        rho = 1.0 / (eps + d) + 1.0 / total
        cum = np.concatenate(([0.0], np.cumsum(0.5 * (rho[1:] + rho[:-1]) * np.diff(xf))))
        xs.append((xf, cum))
        weights.append(cum[-1])
    weights = np.asarray(weights)
    cells = n_nodes - 1
    counts = np.maximum(2, np.round(cells * weights / weights.sum()).astype(int))
    counts[np.argmax(counts)] += cells - counts.sum()
    parts = [
        np.interp(np.linspace(0.0, cum[-1], k + 1), cum, xf)[:-1]
        for (xf, cum), k in zip(xs, counts, strict=True)
    ]
    x = np.concatenate([*parts, [feats[-1]]])
    x[0] = feats[0]
    return x


def dry_film_height(params: EHLParams, x=None, geom: ContactGeometry | None = None):
    """Film height without fluid, ``Pt(h) = Pa(h)`` node by node [m] (may be < 0).

    Notes
    -----
    With :math:`d = \\delta_o - h_o`, :math:`K` the Winkler stiffness and
    :math:`\\bar h = h/\\sigma`, :math:`K\\sigma\\bar h + K d = P_{a0} e^{-\\bar h}` gives
    :math:`\\bar h = W\\big((P_{a0}/K\\sigma) e^{d/\\sigma}\\big) - d/\\sigma` (Lambert W),
    evaluated as the root of :math:`e^v + v = L` with :math:`w = e^v` to avoid overflow.

    Parameters
    ----------
    params : EHLParams
        Model inputs.
    x : array_like, optional
        Nodes on ``[a-, a+]`` [m]; default a 400-node :func:`graded_mesh`.
    geom : ContactGeometry, optional
        The footprint of ``params`` (computed when not given).

    Examples
    --------
    Table 5.1: the dry film lies between about 0.3 and 1.1 roughness heights:

    >>> from pigfem.lubrication import EHLParams, dry_film_height
    >>> p = EHLParams()
    >>> h = dry_film_height(p)
    >>> round(float(h.min() / p.sigma), 2), round(float(h.max() / p.sigma), 2)
    (0.29, 1.05)
    """
    geom = geom or geometry_of(params)
    if x is None:
        x = graded_mesh(geom, 400)
    d = geom.delta_o - geom.ho(x)
    lnarg = np.log(params.asperity_pressure0 / (geom.stiffness * params.sigma)) + d / params.sigma
    v = np.where(lnarg > 1.0, np.log(np.maximum(lnarg, 1.0)), lnarg)
    for _ in range(100):
        ev = np.exp(v)
        step = (ev + v - lnarg) / (ev + 1.0)
        v = v - step
        if np.max(np.abs(step)) < 1e-14:
            break
    return params.sigma * (np.exp(v) - d / params.sigma)
