"""Contact of a deformable body with a rigid obstacle: augmented Lagrangian, Coulomb slip.

The obstacles pigfem needs are straight lines in the analysis plane: a rigid flat (the Hertz
check, plane strain) and a cylinder of radius ``r`` around the axis (the pipe wall, which in
the meridian plane of an axisymmetric model is the line ``r = const``). For both the gap of a
boundary point is linear in its displacement, ``g = n . (X + u) - c``, evaluated on the
deformed configuration at the boundary nodes (node-to-obstacle contact with lumped
boundary weights: Simpson's rule on the P2 facets, whose weights are all positive).
The normal pressure (force per reference area) is ``p = max(0, lambda - eps g)``: a
penalty Newton for a fixed multiplier field ``lambda``, with an Uzawa outer loop
``lambda <- p`` until the update is below a tolerance of the peak pressure. The active set
is re-evaluated at every Newton iterate and the tangent is the consistent one of that set
(semi-smooth Newton). Friction is full slip in a prescribed direction ``s`` (the pig in
motion): a tangential traction ``mu p s``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.fem.forms import FacetForms

__all__ = [
    "ContactState",
    "RigidContact",
    "RigidCylinder",
    "RigidFlat",
    "solve_contact",
]

#: default penalty eps = PENALTY_FACTOR E* / h [Pa/m]: stiff enough that Uzawa gains about a
#: decade per outer iteration, soft enough to keep the tangent well conditioned
PENALTY_FACTOR = 100.0
#: default Uzawa stop: the multiplier update (the pressure of the remaining penetration,
#: eps g) below this fraction of the peak pressure; scale-free, so small-strain problems
#: are not polluted (a tolerance on the penetration alone would be relative to h, not to u)
MULTIPLIER_RTOL = 1e-6
#: the kink of max(0, x) is rounded over a band of this fraction of E* in pressure: a C1
#: force stops the two-cycles of semi-smooth Newton when a node sits at the contact edge;
#: active nodes stay exact (the rounding is centred on 0), nodes within the band of the edge
#: carry at most SMOOTHING E* / 8
SMOOTHING = 1e-4
#: Uzawa outer iterations before giving up
MAX_UZAWA = 30
#: a slip direction must be tangent to the obstacle to round-off
_TANGENT_TOL = 1e-9


@dataclass(frozen=True)
class RigidFlat:
    """A rigid straight obstacle through ``point`` [m] with unit ``normal`` into the body.

    In plane strain a flat; the body lies on the side the normal points to.

    Parameters
    ----------
    point : tuple of float
        A point of the line ``(x, y)`` [m].
    normal : tuple of float
        Unit normal ``(n_x, n_y)`` [-] pointing into the body.

    Notes
    -----
    The gap of a body point at ``X + u`` (Wriggers, Computational Contact Mechanics, 2006,
    normal gap of a rigid surface), negative for penetration:

    .. math:: g = n \\cdot (X + u) - n \\cdot x_0

    Examples
    --------
    >>> from pigfem.fem.contact import RigidFlat
    >>> n, c = RigidFlat(point=(0.0, -0.01)).line(load_factor=1.0)
    >>> n.tolist(), c
    ([0.0, 1.0], -0.01)
    """

    point: tuple[float, float] = (0.0, 0.0)
    normal: tuple[float, float] = (0.0, 1.0)

    def __post_init__(self):
        n = np.asarray(self.normal, dtype=float)
        x = np.asarray(self.point, dtype=float)
        if n.shape != (2,) or x.shape != (2,) or not np.all(np.isfinite(np.r_[n, x])):
            raise InputError("RigidFlat needs a finite point (x, y) and normal (n_x, n_y)")
        if not abs(np.linalg.norm(n) - 1.0) < 1e-12:
            raise InputError(f"normal must be a unit vector, got {self.normal}")

    def line(self, load_factor: float) -> tuple[np.ndarray, float]:
        """Unit normal ``n`` and offset ``c = n . point`` [m] of the line ``n . x = c``."""
        n = np.asarray(self.normal, dtype=float)
        return n, float(n @ np.asarray(self.point, dtype=float))


@dataclass(frozen=True)
class RigidCylinder:
    """A rigid pipe wall of radius ``radius`` [m] around the axis, the body inside it.

    With ``start`` [m] the radius moves linearly with the load factor from ``start``
    (load factor 0) to ``radius`` (load factor 1): the pipe closing in on the disk.

    Parameters
    ----------
    radius : float
        Pipe inner radius at load factor 1 [m].
    start : float, optional
        Pipe radius at load factor 0 [m] (default ``radius``).

    Notes
    -----
    In the meridian plane the wall is the line ``r = r_pipe``; the gap of a boundary point at
    radius ``r`` displaced by ``u_r`` at load factor :math:`\\lambda` is

    .. math:: g = r_{pipe}(\\lambda) - (r + u_r), \\qquad
              r_{pipe}(\\lambda) = r_0 + \\lambda (r_{pipe} - r_0)

    Examples
    --------
    A pipe closing in from the Baker Hughes disk's rim radius to 0.158 m:

    >>> from pigfem.fem.contact import RigidCylinder
    >>> wall = RigidCylinder(radius=0.158, start=0.1615)
    >>> round(wall.radius_at(0.5), 6), round(wall.radius_at(1.0), 6)
    (0.15975, 0.158)
    """

    radius: float
    start: float | None = None

    def __post_init__(self):
        for name in ("radius", "start"):
            v = getattr(self, name)
            if v is not None and not (np.isfinite(v) and v > 0):
                raise InputError(f"{name} must be a finite radius > 0 m, got {v}")

    def radius_at(self, load_factor: float) -> float:
        """Pipe radius [m] at a load factor."""
        r0 = self.radius if self.start is None else self.start
        return float(r0 + load_factor * (self.radius - r0))

    def line(self, load_factor: float) -> tuple[np.ndarray, float]:
        """``n = -e_r`` and ``c = -r_pipe``: ``g = r_pipe - (r + u_r)``."""
        return np.array([-1.0, 0.0]), -self.radius_at(load_factor)


@dataclass(frozen=True)
class ContactState:
    """Contact output of one state, sorted along the obstacle (deformed positions).

    Parameters
    ----------
    position : numpy.ndarray
        Coordinate of the boundary nodes along the obstacle's tangent ``(n_1, -n_0)``
        (x for a flat with normal +y, z for the pipe wall) [m].
    pressure : numpy.ndarray
        Cauchy contact pressure (per current area) [Pa].
    gap : numpy.ndarray
        Gap [m] (negative: penetration).
    normal_force, tangential_force : float
        Resultants [N/m plane strain, N/rad axisymmetric]; tangential = mu x normal.
    extent : tuple of float
        First and last point of the contact zone along ``position`` [m] (edges located
        by a line fitted to ``p^2``: the square-root edge of a smooth contact).
    peak_pressure : float
        Largest pressure [Pa].
    penetration : float
        Largest penetration [m] (>= 0).
    """

    position: np.ndarray
    pressure: np.ndarray
    gap: np.ndarray
    normal_force: float
    tangential_force: float
    extent: tuple[float, float]
    peak_pressure: float
    penetration: float

    @property
    def length(self) -> float:
        """Length of the contact zone [m] (0 without contact)."""
        return float(self.extent[1] - self.extent[0])


class RigidContact:
    """Contact of a boundary group of a :class:`~pigfem.fem.solid.SolidProblem` with an obstacle.

    Creating it registers the contact force with the problem (``add_state_force``).

    Parameters
    ----------
    problem : SolidProblem
        The body.
    boundary : str or array_like
        Boundary group (or facet indices) that may touch.
    obstacle : RigidFlat or RigidCylinder
        The rigid obstacle.
    mu : float
        Coulomb friction coefficient [-] (0: frictionless).
    slip : tuple of float, optional
        Unit direction of the friction force on the body (opposite to its sliding), tangent
        to the obstacle; needed when ``mu > 0``.
    penalty : float, optional
        Penalty stiffness ``eps`` [Pa/m]; default ``PENALTY_FACTOR E* / h`` with the
        smallest facet length ``h`` of the boundary and ``E* = 2 G / (1 - nu)``.
    augmented : bool
        Uzawa updates of the multiplier in :func:`solve_contact` (False: pure penalty).
    smoothing : float
        Width of the rounded kink of ``max(0, .)`` as a fraction of ``E*`` [-] (0: sharp).

    Notes
    -----
    Augmented Lagrangian (Simo & Laursen 1992; Wriggers, Computational Contact Mechanics,
    2006, Sec. 6.3), node to obstacle with the lumped weights :math:`W_a = \\int N_a w\\, dS`
    of the reference boundary:

    .. math:: p_a = \\max(0, \\lambda_a - \\epsilon g_a), \\qquad
              f_a = p_a W_a (n + \\mu s), \\qquad
              \\frac{\\partial f_a}{\\partial u_a} = -\\epsilon W_a [p_a > 0]\\,
              (n + \\mu s) \\otimes n

    with ``w = r`` in axisymmetry (per radian), 1 in plane strain. The frictional tangent is
    unsymmetric (full slip in a fixed direction).
    """

    def __init__(
        self,
        problem,
        boundary,
        obstacle,
        *,
        mu: float = 0.0,
        slip=None,
        penalty: float | None = None,
        augmented: bool = True,
        smoothing: float = SMOOTHING,
    ):
        from skfem import FacetBasis

        if not isinstance(obstacle, (RigidFlat, RigidCylinder)):
            raise InputError("obstacle must be a RigidFlat or a RigidCylinder")
        if isinstance(obstacle, RigidCylinder) and problem.kinematics != "axisymmetric":
            raise InputError("a RigidCylinder around the axis needs axisymmetric kinematics")
        if not (np.isfinite(mu) and mu >= 0):
            raise InputError(f"mu must be finite and >= 0, got {mu}")
        n0, _ = obstacle.line(0.0)
        if mu > 0 and slip is None:
            raise InputError("friction (mu > 0) needs a slip direction")
        s = np.zeros(2)
        if slip is not None:
            s = np.asarray(slip, dtype=float)
            if s.shape != (2,) or abs(np.linalg.norm(s) - 1) > 1e-12 or abs(s @ n0) > _TANGENT_TOL:
                raise InputError(f"slip must be a unit vector tangent to the obstacle, got {slip}")
        self.problem, self.obstacle, self.mu, self.slip = problem, obstacle, float(mu), s
        self.augmented = bool(augmented)
        facets = problem._facets(boundary)
        fb = FacetBasis(problem.mesh, problem.uelement, facets=facets, intorder=problem.intorder)
        self.ff = FacetForms(fb, problem.kinematics, problem.ndofs)
        ends = problem.mesh.p[:, problem.mesh.facets[:, facets]]
        self.h = float(np.linalg.norm(ends[:, 1] - ends[:, 0], axis=0).min())
        dofs = problem.ubasis.get_dofs(facets)
        self.dofs = np.vstack([dofs.all("u^1"), dofs.all("u^2")])  # (2, n_nodes)
        self.X = problem.ubasis.doflocs[0, self.dofs[0]], problem.ubasis.doflocs[1, self.dofs[0]]
        self.X = np.vstack(self.X)
        if not np.allclose(problem.ubasis.doflocs[:, self.dofs[1]], self.X):
            raise InputError("internal: the two displacement components are not paired")
        # lumped (Simpson for P2, trapezoidal for P1) boundary weights: positive on 1D facets
        one = np.ones_like(self.ff.ds)
        self.weight = self.ff.traction(np.stack([one, 0 * one]))[self.dofs[0]]
        if not np.all(self.weight > 0):
            raise InputError("contact boundary has non-positive nodal weights (r = 0 on it?)")
        G, K = problem.model.shear_modulus, problem.model.bulk
        nu = 0.5 if not np.isfinite(K) else (3 * K - 2 * G) / (2 * (3 * K + G))
        self.E_star = 2.0 * G / (1.0 - nu)
        if penalty is None:
            penalty = PENALTY_FACTOR * self.E_star / self.h
        if not (np.isfinite(penalty) and penalty > 0):
            raise InputError(f"penalty must be finite and > 0 Pa/m, got {penalty}")
        self.penalty = float(penalty)
        if not (np.isfinite(smoothing) and smoothing >= 0):
            raise InputError(f"smoothing must be finite and >= 0, got {smoothing}")
        self.smoothing = float(smoothing) * self.E_star
        self.multiplier = np.zeros(self.weight.size)
        problem.add_state_force(self.force)

    # ------------------------------------------------------------------ kinematics
    def current(self, x) -> np.ndarray:
        """Deformed positions (2, n_nodes) [m] of the boundary nodes."""
        return self.X + x[self.dofs]

    def gap(self, x, load_factor: float) -> np.ndarray:
        """Gap ``n . (X + u) - c`` [m] at the boundary nodes."""
        n, c = self.obstacle.line(load_factor)
        return n @ self.current(x) - c

    def _ramp(self, x, load_factor: float):
        """Smoothed ``max(0, lambda - eps g)`` and its derivative in ``lambda - eps g``."""
        arg = self.multiplier - self.penalty * self.gap(x, load_factor)
        w = self.smoothing
        if w == 0.0:
            return np.maximum(0.0, arg), (arg > 0).astype(float)
        s = np.clip((arg + 0.5 * w) / w, 0.0, 1.0)
        p = np.where(arg >= 0.5 * w, arg, 0.5 * w * s * s)
        return p, s

    def nominal_pressure(self, x, load_factor: float) -> np.ndarray:
        """``max(0, lambda - eps g)`` [Pa per reference area] at the boundary nodes."""
        return self._ramp(x, load_factor)[0]

    def force(self, x, load_factor: float, tangent: bool = True):
        """Contact force on the body [N/m or N/rad] and its tangent ``df/dx``."""
        from scipy import sparse

        n, _ = self.obstacle.line(load_factor)
        d = n + self.mu * self.slip
        p, slope = self._ramp(x, load_factor)
        fn = p * self.weight
        f = np.zeros(self.ff.ndofs)
        f[self.dofs[0]] += d[0] * fn
        f[self.dofs[1]] += d[1] * fn
        if not tangent:
            return f, None
        k = -self.penalty * self.weight * slope
        rows = np.concatenate([self.dofs[i] for i in (0, 0, 1, 1)])
        cols = np.concatenate([self.dofs[j] for j in (0, 1, 0, 1)])
        vals = np.concatenate([d[i] * n[j] * k for i, j in ((0, 0), (0, 1), (1, 0), (1, 1))])
        shape = (self.ff.ndofs, self.ff.ndofs)
        return f, sparse.csr_matrix((vals, (rows, cols)), shape=shape)

    def update(self, x, load_factor: float) -> float:
        """Uzawa step ``lambda <- max(0, lambda - eps g)``; returns the penetration [m]."""
        self.multiplier = self.nominal_pressure(x, load_factor)
        return self.penetration(x, load_factor)

    def penetration(self, x, load_factor: float) -> float:
        """Largest penetration ``max(0, -g)`` [m] over the boundary nodes."""
        return float(max(0.0, -self.gap(x, load_factor).min()))

    def multiplier_change(self, x, load_factor: float) -> float:
        """Largest Uzawa update ``|p - lambda|`` relative to the peak pressure [-]."""
        p = self.nominal_pressure(x, load_factor)
        peak = float(p.max())
        change = float(np.abs(p - self.multiplier).max())
        return change / peak if peak > 0 else change

    # ------------------------------------------------------------------ output
    def _current_weight(self, x):
        """Lumped weights of the deformed boundary (current area per radian or metre)."""
        ue = x[self.ff.dofs]
        H = np.einsum("aE,aijEq->ijEq", ue, self.ff.G)
        N = self.ff.N
        T = np.stack([-N[1], N[0]])
        st = np.linalg.norm(T + np.einsum("ijEq,jEq->iEq", H, T), axis=0)
        if self.problem.kinematics == "axisymmetric":
            u_r = np.einsum("aE,aEq->Eq", ue, self.ff.V[:, 0])
            st = st * (self.ff.r + u_r) / self.ff.r
        return self.ff.traction(np.stack([st, 0 * st]))[self.dofs[0]]

    def state(self, x, load_factor: float) -> ContactState:
        """Contact pressure along the boundary, contact zone and resultants of a state."""
        n, _ = self.obstacle.line(load_factor)
        t = np.array([n[1], -n[0]])
        g = self.gap(x, load_factor)
        fn = self.nominal_pressure(x, load_factor) * self.weight
        pc = fn / self._current_weight(x)
        s = t @ self.current(x)
        order = np.argsort(s)
        s, pc, g = s[order], pc[order], g[order]
        return ContactState(
            position=s,
            pressure=pc,
            gap=g,
            normal_force=float(fn.sum()),
            tangential_force=self.mu * float(fn.sum()),
            extent=_extent(s, pc),
            peak_pressure=float(pc.max()),
            penetration=float(max(0.0, -g.min())),
        )


#: active nodes next to an edge used to fit the square-root edge
_EDGE_NODES = 4


def _edge(s, p, i, step):
    """Edge beyond active node ``i`` in direction ``step``: zero of a line fitted to ``p^2``.

    Near the edge of a smooth contact the pressure falls like a square root (Johnson 1985,
    Sec. 4.2), so ``p^2`` is linear in the position; fitted over the last ``_EDGE_NODES``
    active nodes and clamped between node ``i`` and the first open node beyond it.
    """
    j = i + step
    if not 0 <= j < s.size:
        return float(s[i])
    idx = np.arange(i, i - step * _EDGE_NODES, -step)
    idx = idx[(idx >= 0) & (idx < s.size)]
    idx = idx[p[idx] > 0]
    edge = s[i]
    if idx.size >= 2 and np.ptp(s[idx]) > 0:
        slope, icpt = np.polyfit(s[idx], p[idx] ** 2, 1)
        if slope * step < 0:
            edge = -icpt / slope
    lo, hi = sorted((s[i], s[j]))
    return float(np.clip(edge, lo, hi))


def _extent(s, p):
    active = np.flatnonzero(p > 0)
    if active.size == 0:
        return (0.0, 0.0)
    return _edge(s, p, active[0], -1), _edge(s, p, active[-1], 1)


def solve_contact(
    problem,
    contacts,
    load_factor: float = 1.0,
    *,
    start=None,
    options=None,
    steps=None,
    tolerance: float = MULTIPLIER_RTOL,
    max_uzawa: int = MAX_UZAWA,
):
    """Solve to ``load_factor`` with load stepping, then run the Uzawa loop there.

    Parameters
    ----------
    problem : SolidProblem
        The body (the contacts registered with it).
    contacts : sequence of RigidContact
        Contacts whose multipliers are updated.
    load_factor : float
        Target load factor [-].
    start : SolidSolution, optional
        Converged state to continue from.
    options, steps : NewtonOptions, StepOptions, optional
        Newton and load-step settings.
    tolerance : float
        Uzawa stops when every multiplier update is below ``tolerance`` times the peak
        pressure [-] (see :meth:`RigidContact.multiplier_change`).
    max_uzawa : int
        Largest number of outer iterations.

    Returns
    -------
    tuple
        ``(solution, uzawa_iterations)``.

    Raises
    ------
    ConvergenceError
        Newton failing on the load path or in an outer iteration, or Uzawa not reaching the
        tolerance, naming the last converged load factor.

    Notes
    -----
    Uzawa's algorithm for the augmented Lagrangian (Wriggers 2006, Sec. 6.3.3): solve the
    penalized equilibrium for fixed :math:`\\lambda^k`, then

    .. math:: \\lambda^{k+1}_a = \\max(0, \\lambda^k_a - \\epsilon g_a(u^k)),

    until :math:`\\max_a |\\lambda^{k+1}_a - \\lambda^k_a| \\le`
    ``tolerance`` :math:`\\max_a \\lambda^{k+1}_a`. The rate improves with the penalty (a
    soft one, 0.1 E*/h, needs more than ``MAX_UZAWA`` outer iterations).

    Examples
    --------
    The Hertz cylinder of :class:`pigfem.fem.hertz.HertzFEM` (a quarter model) pressed
    10 mm on a coarse mesh; the load factor is the indentation [m]:

    >>> from pigfem.fem.contact import solve_contact
    >>> from pigfem.fem.hertz import HertzFEM
    >>> model = HertzFEM(size=0.5, refine=3, max_indentation=0.01)
    >>> sol, uzawa = solve_contact(model.problem, [model.contact], 0.01)
    >>> state = model.contact.state(sol.x, 0.01)
    >>> state.penetration < 1e-6, round(2 * state.normal_force / 1e3)  # [kN/m]
    (True, 62)
    """
    from pigfem.fem.newton import DEFAULT_OPTIONS, DEFAULT_STEPS, newton
    from pigfem.fem.solid import SolidSolution

    options = options or DEFAULT_OPTIONS
    steps = steps or DEFAULT_STEPS
    last = start.load_factor if start is not None else 0.0
    sol = problem.solve(load_factor, start=start, options=options, steps=steps)
    augmented = [c for c in contacts if c.augmented]
    for k in range(max_uzawa + 1):
        ok = all(c.multiplier_change(sol.x, load_factor) <= tolerance for c in augmented)
        if ok:
            return sol, k
        if k == max_uzawa:
            break
        for c in augmented:
            c.update(sol.x, load_factor)
        out = newton(problem.system(load_factor), problem.reduce(sol.x), options)
        if not out.converged:
            raise ConvergenceError(
                f"Newton failed in Uzawa iteration {k + 1} at load factor {load_factor:.6g} "
                f"({out.reason})",
                last_converged=last,
                history=out.residuals,
            )
        sol = SolidSolution(problem.expand(out.z, load_factor), load_factor, sol.path)
    raise ConvergenceError(
        f"Uzawa loop did not reach the multiplier tolerance in {max_uzawa} iterations "
        f"at load factor {load_factor:.6g}",
        last_converged=last,
    )
