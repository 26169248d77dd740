"""BEM lubrication model of thesis Ch. 7 (Table 7.1).

The sealing disk cross-section (plane strain, axial ``x`` across the thickness, radial ``y``)
is a BEM body clamped on both faces between ``ri`` and ``rp`` (the spacer), pressed into the
pipe wall ``y = r`` by its oversize. The rim face (flat land plus the worn chamfer of length
``tw`` at angle ``alpha`` on the leading edge, so that ``u > 0`` drags fluid into the
converging chamfer) carries

- the asperity pressure (Greenwood-Williamson, exponential heights, thesis Eq. 7.3-7.4)
  ``Pa = (sqrt 2 / 2) Ks E / (1 - nu^2) exp(-h / sigma)`` (any sign of ``h``),
- the fluid pressure ``Pf`` of the steady 1D Reynolds equation along the face
  (:func:`pigfem.lubrication.reynolds.reynolds_pressure`, wall moving at ``-u`` in the disk's
  frame,
  ambient pressure at both face ends), with a half-Sommerfeld cavitation clip and the film
  thickness floored at ``FILM_FLOOR sigma`` where the asperities are pressed below their mean
  plane (the thesis replaces ``h < 0`` by ``sigma / 10``),

combined into tractions by the traction law of :mod:`pigfem.bem.contact_face` (``"thesis"``:
Eq. 7.3-7.4 as written, the default; ``"coulomb"``: asperity friction and fluid shear along
the face). The film height is the radial gap after deformation, ``h = r - (y + u_y)``
(Eq. 7.2; conditions applied on the undeformed shape, small deformation). Since the BEM is
linear, ``u_y = C t`` with a compliance ``C`` from one LU factorization, and the film height
solves ``R(h) = h + y + C t(h) - r = 0`` by damped Newton with the exact Reynolds sensitivity
(instead of the thesis's under-relaxed fixed point), continued in speed from a fully
lubricated start.

Convergence criterion: ``max |R| < FILM_TOL * sigma``, i.e. the film height that generates the
tractions and the gap those tractions produce agree to a thousandth of the roughness, which
fixes the asperity pressure ``~ exp(-h/sigma)`` to 0.1 %. (The thesis notes that a pressure
balance ``Pt - Pf - Pa = 0`` is met by construction here; the gap consistency is not.)
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace

import numpy as np
import scipy.linalg as sla
from scipy.optimize import brentq

from pigfem.bem.contact_face import LAWS, ContactFace, node_integrals
from pigfem.bem.geometry import graded_breaks, polygon_mesh
from pigfem.core.errors import ConvergenceError, GeometryError, InputError

__all__ = [
    "FILM_TOL",
    "TABLE_7_1",
    "LubricationInput",
    "LubricationResult",
    "disk_section_mesh",
    "solve_lubrication",
    "solve_lubrication_fixed_point",
]

#: Newton stops when the film height is self-consistent to this fraction of sigma
FILM_TOL = 1e-3
#: Newton iterations per continuation step (converged steps take 2-15)
MAX_NEWTON = 40
#: smallest continuation step, as a fraction of the speed ramp, before giving up
MIN_STEP = 1.0 / 512
#: the speed continuation starts fully lubricated at this multiple of the pig speed ...
START_SPEED_FACTOR = 1000.0
#: ... from a uniform film of this many sigma
START_FILM = 30.0
#: polygon edges of the cross-section (counter-clockwise from the inner corner at x = 0)
EDGES = ("inner", "clamp_back", "free_front", "chamfer", "land", "free_back", "clamp_front")
_CONTACT = (3, 4)
_CLAMP = (1, 6)


@dataclass(frozen=True)
class LubricationInput:
    """Inputs of the BEM lubrication model (defaults: thesis Table 7.1).

    Parameters
    ----------
    E : float
        Young's modulus [Pa].
    nu : float
        Poisson's ratio [-] (0.5 allowed).
    rs, ri, rp : float
        Disk outer, inner and spacer radius [m].
    t : float
        Disk thickness [m].
    tw : float
        Chamfer length [m] (along the chamfer).
    alpha : float
        Chamfer angle to the rim face [rad].
    r : float
        Pipe inner radius [m] (oversize ``rs - r``).
    Ks : float
        Greenwood-Williamson friction number [-].
    sigma : float
        Wall asperity height [m].
    mu_dry : float
        Dry (asperity) friction coefficient [-].
    u : float
        Pig speed [m/s] along ``+x`` (the chamfer leads for ``u > 0``).
    eta : float
        Viscosity [Pa s].
    """

    E: float = 6.5e6
    nu: float = 0.5
    rs: float = 0.1615
    ri: float = 0.05
    rp: float = 0.1
    t: float = 0.015
    tw: float = 0.005
    alpha: float = 0.10
    r: float = 0.161
    Ks: float = 0.0115
    sigma: float = 6.7e-6
    mu_dry: float = 0.91
    u: float = 1.0
    eta: float = 1e-3

    def __post_init__(self):
        for name in ("E", "rs", "ri", "rp", "t", "tw", "alpha", "r", "Ks", "sigma", "eta"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise InputError(f"{name} must be > 0, got {v}")
        if not (np.isfinite(self.nu) and -1.0 < self.nu <= 0.5):
            raise InputError(f"nu must lie in (-1, 0.5], got {self.nu}")
        if not (np.isfinite(self.mu_dry) and self.mu_dry >= 0 and np.isfinite(self.u)):
            raise InputError("mu_dry must be >= 0 and u finite")
        if not self.ri < self.rp < self.rs - self.tw * np.sin(self.alpha):
            raise GeometryError("need ri < rp < rs - tw sin(alpha)")
        if not self.tw * np.cos(self.alpha) < self.t:
            raise GeometryError("the chamfer must be shorter than the disk thickness")
        if not self.r > self.rp:
            raise GeometryError("the pipe radius must exceed the spacer radius")

    @property
    def asperity_scale(self) -> float:
        """``Pa(0) = (sqrt 2/2) Ks E / (1 - nu^2)`` [Pa]."""
        return np.sqrt(0.5) * self.Ks * self.E / (1.0 - self.nu**2)


#: the thesis's input (Table 7.1)
TABLE_7_1 = LubricationInput()


@dataclass(frozen=True, eq=False)
class LubricationResult:
    """Converged BEM lubrication state.

    Attributes
    ----------
    nodes : int
        Boundary nodes.
    law : str
        Traction law (``"coulomb"`` or ``"thesis"``).
    branch : str
        ``"lubricated"`` (reached from a fast, fully lubricated start) or ``"contact"``
        (reached by speeding up from the dry contact at rest): near 1 m/s the Table 7.1
        problem has a fold, and the two paths can end on different solutions.
    film_height : float
        Mean film height over the flat land [m].
    film_height_min, film_height_max : float
        Extremes of the film height on the contact face [m].
    fwall : float
        Radial contact force per unit circumference [N/m].
    faxial : float
        Axial contact force opposing the motion [N/m] (friction, plus on the chamfer the
        axial part of the pressure).
    mu : float
        ``faxial / fwall`` [-] (friction over normal force; thesis Eq. 7.1 writes the
        ratio with its ``x`` and ``y`` the other way round).
    fluid_fraction : float
        Share of the radial load carried by the fluid [-].
    reaction_balance : float
        ``|clamp reaction + contact load| / fwall`` (radial): BEM equilibrium check [-].
    iterations : int
        Newton iterations over all continuation steps.
    history : tuple of float
        ``max |R| / sigma`` of the final Newton solve.
    x, h, p_fluid, p_asperity : ndarray
        Contact-node axial position [m], film height [m], fluid and asperity pressure [Pa].
    runtime_s : float
        Wall time [s].
    """

    nodes: int
    law: str
    branch: str
    film_height: float
    film_height_min: float
    film_height_max: float
    fwall: float
    faxial: float
    mu: float
    fluid_fraction: float
    reaction_balance: float
    iterations: int
    history: tuple = ()
    x: np.ndarray = field(default_factory=lambda: np.zeros(0))
    h: np.ndarray = field(default_factory=lambda: np.zeros(0))
    p_fluid: np.ndarray = field(default_factory=lambda: np.zeros(0))
    p_asperity: np.ndarray = field(default_factory=lambda: np.zeros(0))
    runtime_s: float = 0.0


def _grading_for(length: float, n_el: int, first: float) -> float:
    """Last/first element ratio of a geometric edge of ``n_el`` elements starting at ``first``."""
    if n_el <= 1 or first * n_el >= length:
        return 1.0

    def f(q):
        return first * (q**n_el - 1.0) / (q - 1.0) - length

    q = brentq(f, 1.0 + 1e-9, 10.0)
    return q ** (n_el - 1)


#: fewest boundary nodes of the disk section: with fewer, the side edges get too few
#: elements for the graded spacing to match the land's first element (no grading exists)
MIN_NODES = 24
#: most boundary nodes: the dense BEM system then takes about 1 GB and a minute; beyond it
#: the graded spacing underflows
MAX_NODES = 2000


def disk_section_mesh(inp: LubricationInput, nodes: int, land_grading: float = 1.0):
    """Boundary mesh of the disk cross-section, refined on the rim face.

    Parameters
    ----------
    inp : LubricationInput
    nodes : int
        Total boundary nodes, in [:data:`MIN_NODES`, :data:`MAX_NODES`]; about 55 % go to
        the rim face.
    land_grading : float
        Ratio of the largest to the smallest element on the flat land, the smallest at the
        trailing corner ``x = 0`` (1: uniform; 100: elements of size ratio 1:100 along the
        contact). The free faces start with the smallest land element and coarsen away.

    Returns
    -------
    BoundaryMesh
    """
    nodes = int(nodes)
    if not MIN_NODES <= nodes <= MAX_NODES:
        raise InputError(
            f"the disk section takes {MIN_NODES} to {MAX_NODES} boundary nodes, got {nodes}"
        )
    t, tw, a = inp.t, inp.tw, inp.alpha
    y3 = inp.rs - tw * np.sin(a)
    verts = np.array(
        [
            [0.0, inp.ri],
            [t, inp.ri],
            [t, inp.rp],
            [t, y3],
            [t - tw * np.cos(a), inp.rs],
            [0.0, inp.rs],
            [0.0, inp.rp],
        ]
    )
    land = t - tw * np.cos(a)
    n_face = round(0.55 * nodes)
    n_ch = max(3, round(n_face * tw / (tw + land)))
    n_side = max(3, round(0.15 * nodes))
    n_clamp = max(2, round(0.06 * nodes))
    n_inner = max(2, nodes - n_face - 2 * n_side - 2 * n_clamp)
    n_land = nodes - n_ch - 2 * n_side - 2 * n_clamp - n_inner
    if n_land < 3:
        raise InputError(f"{nodes} nodes are too few for the disk section")
    if not (np.isfinite(land_grading) and land_grading >= 1.0):
        raise InputError(f"land_grading must be >= 1, got {land_grading}")
    first = land * np.diff(graded_breaks(n_land - 1, 1.0 / land_grading)).min()
    g2 = _grading_for(y3 - inp.rp, n_side - 1, first)  # edge 2 runs towards the rim
    g5 = _grading_for(inp.rs - inp.rp, n_side - 1, first)
    counts = [n_inner, n_clamp, n_side, n_ch, n_land, n_side, n_clamp]
    grading = [1.0, 1.0, 1.0 / g2, 1.0, 1.0 / land_grading, g5, 1.0]
    return polygon_mesh(verts, counts, grading)


def solve_lubrication(
    inp: LubricationInput = TABLE_7_1,
    nodes: int = 137,
    law: str = "thesis",
    land_grading: float = 1.0,
) -> LubricationResult:
    """Solve the coupled BEM-lubrication problem by Newton with parameter continuation.

    Parameters
    ----------
    inp : LubricationInput
        Default: thesis Table 7.1.
    nodes : int
        Boundary nodes (the thesis's ladder: 29, 65, 137, 281).
    law : {"thesis", "coulomb"}
        Traction law on the contact face (see :mod:`pigfem.bem.contact_face`).
    land_grading : float
        Element size ratio along the land (see :func:`disk_section_mesh`).

    Returns
    -------
    LubricationResult

    Raises
    ------
    ConvergenceError
        If a continuation step cannot be completed even at ``MIN_STEP``; ``last_converged``
        is the last converged speed [m/s].

    Notes
    -----
    Thesis Eq. (7.2)-(7.4). Newton on :math:`R(h) = h + y + u_y(t(h)) - r` with
    :math:`J = I + C\\,\\partial t/\\partial h`, started fully lubricated at
    ``START_SPEED_FACTOR u`` from a uniform film of ``START_FILM sigma`` and continued
    geometrically down to ``u``, each step warm-started from the last (adaptive steps). If
    that branch folds before ``u``, the speed is ramped up from the dry contact at rest
    instead (``branch`` of the result says which). Near 1 m/s the two paths can end on
    different solutions (a fold of the coupled problem).

    Examples
    --------
    The thesis's input on the coarsest mesh of its ladder: the land is largely in asperity
    contact, the film a fraction of the roughness.

    >>> from pigfem.bem.lubrication import TABLE_7_1, solve_lubrication
    >>> r = solve_lubrication(TABLE_7_1, nodes=29)
    >>> print(f"Fwall {r.fwall:.0f} N/m, film {r.film_height / TABLE_7_1.sigma:.2f} sigma")
    Fwall 951 N/m, film 0.34 sigma
    >>> r.branch, r.reaction_balance < 5e-3
    ('lubricated', True)
    """
    if law not in LAWS:
        raise InputError(f"law must be one of {LAWS}, got {law!r}")
    t0 = time.perf_counter()
    mesh = disk_section_mesh(inp, nodes, land_grading)
    face = ContactFace(mesh, inp.E, inp.nu, _CONTACT, _CLAMP, inp.r, (0.0, inp.t), law)
    if inp.u == 0.0:  # dry contact at rest: no fluid pressure, start in contact
        face.set_params(inp)
        h, state, hist = _newton(face, np.zeros(face.nc))
        out = (h, state, hist, len(hist) - 1)
        return _result(face, *out, "contact", time.perf_counter() - t0)
    try:  # lubricated start at a high speed, speed ramped down
        face.set_params(replace(inp, u=inp.u * START_SPEED_FACTOR))
        h, _, hist = _newton(face, np.full(face.nc, START_FILM * inp.sigma))
        h, state, hist, its = _speed_ramp(face, inp, h, inp.u * START_SPEED_FACTOR)
        return _result(
            face, h, state, hist, its + len(hist) - 1, "lubricated", time.perf_counter() - t0
        )
    except ConvergenceError as exc:
        first = exc
    try:  # from the dry contact at rest, speed ramped up
        face.set_params(replace(inp, u=0.0))
        h, _, hist = _newton(face, np.zeros(face.nc))
        h, state, hist, its = _speed_ramp(face, inp, h, inp.u / START_SPEED_FACTOR)
        return _result(face, h, state, hist, its, "contact", time.perf_counter() - t0)
    except ConvergenceError as exc:
        raise ConvergenceError(
            f"BEM lubrication ({law} law, {mesh.n_nodes} nodes) at u = {inp.u:g} m/s: "
            f"down from {START_SPEED_FACTOR:g} u: {first}; up from rest: {exc}",
            last_converged=first.last_converged,
            history=exc.history,
        ) from None


def solve_lubrication_fixed_point(
    inp: LubricationInput = TABLE_7_1,
    nodes: int = 29,
    relax: float = 300.0,
    max_iter: int = 5000,
) -> LubricationResult:
    """The thesis's scheme: under-relaxed fixed point on the film height (thesis Eq. 7.6).

    Parameters
    ----------
    inp : LubricationInput
    nodes : int
        Boundary nodes.
    relax : float
        Relaxation factor ``RELAX`` (>= 1), kept fixed (doubling it whenever the mismatch
        grows, as the thesis suggests, only freezes the iteration).
    max_iter : int
        Iteration cap.

    Returns
    -------
    LubricationResult

    Raises
    ------
    ConvergenceError
        If ``max |R| < FILM_TOL sigma`` is not reached within ``max_iter`` iterations.

    Notes
    -----
    From the undeformed shape, ``h < 0`` replaced by ``sigma / 10`` (also for the asperity
    pressure, as in the thesis); that clip excludes the solutions Newton finds, whose land
    dips below the asperities' mean plane, so the iteration stalls at a mismatch of several
    sigma (7.6 sigma at 29 nodes for RELAX 300 to 3000):

    .. math:: h_{n+1} = \\frac{(\\mathrm{RELAX} - 1)\\,h_n + g(h_n)}{\\mathrm{RELAX}},
              \\qquad g(h) = r - y - u_y(t(h))
    """
    if not relax >= 1.0:
        raise InputError(f"relax must be >= 1, got {relax}")
    t0 = time.perf_counter()
    mesh = disk_section_mesh(inp, nodes)
    face = ContactFace(mesh, inp.E, inp.nu, _CONTACT, _CLAMP, inp.r, (0.0, inp.t), "thesis")
    face.set_params(inp)
    floor = 0.1 * inp.sigma
    h = np.maximum(inp.r - face.ys, floor)
    history: list[float] = []
    for _ in range(max_iter):
        R, state = face.residual(h)
        history.append(float(np.abs(R).max() / inp.sigma))
        if history[-1] < FILM_TOL:
            return _result(
                face, h, state, history, len(history) - 1, "fixed point", time.perf_counter() - t0
            )
        h = np.maximum(((relax - 1.0) * h + (h - R)) / relax, floor)
    raise ConvergenceError(
        f"thesis fixed point ({mesh.n_nodes} nodes): max |R| = {history[-1]:.3g} sigma after "
        f"{max_iter} iterations (RELAX {relax:g})",
        history=history[-20:],
    )


def _speed_ramp(face: ContactFace, inp: LubricationInput, h, u_from: float):
    """Geometric continuation in speed from ``u_from`` to ``inp.u`` with adaptive steps."""
    s, ds, total = 0.0, 0.25, 0
    hist: list = []
    state = None
    while s < 1.0:
        s_try = min(1.0, s + ds)
        face.set_params(replace(inp, u=u_from * (inp.u / u_from) ** s_try))
        try:
            h_new, st_new, hist_new = _newton(face, h)
        except ConvergenceError as exc:
            ds *= 0.5
            if ds < MIN_STEP:
                raise ConvergenceError(
                    f"speed continuation stalled ({exc})",
                    last_converged=u_from * (inp.u / u_from) ** s,
                    history=exc.history,
                ) from None
            continue
        s, h, state, hist = s_try, h_new, st_new, hist_new
        total += len(hist) - 1
        ds = min(0.5, 2.0 * ds)
    face.set_params(inp)
    return h, state, hist, total


def _result(face, h, state, history, iterations, branch, runtime) -> LubricationResult:
    """Integrated forces and checks of a converged state."""
    tr, pa, pf, _, _ = state
    load, reaction = face.forces(tr)
    fwall, faxial = -load[1], -load[0] * face.direction
    land = face.mesh.edge_of_node[face.contact] == 4
    nint = node_integrals(face.mesh)[face.contact]
    wn = nint * np.abs(face.normal[:, 1])
    return LubricationResult(
        nodes=face.mesh.n_nodes,
        law=face.law,
        branch=branch,
        film_height=float(np.average(h[land], weights=nint[land])),
        film_height_min=float(h.min()),
        film_height_max=float(h.max()),
        fwall=float(fwall),
        faxial=float(faxial),
        mu=float(faxial / fwall),
        fluid_fraction=float((wn * pf).sum() / (wn * (pf + pa)).sum()),
        reaction_balance=float(abs(reaction[1] + load[1]) / abs(fwall)),
        iterations=int(iterations),
        history=tuple(history),
        x=face.xs,
        h=h,
        p_fluid=pf,
        p_asperity=pa,
        runtime_s=runtime,
    )


def _newton(face: ContactFace, h):
    """Damped Newton with Deuflhard's natural monotonicity test.

    Steps are capped at ``2 sigma + |h|/2`` per node; a damping factor ``lam`` is accepted
    when the simplified Newton correction ``J^-1 R(h + lam dh)`` (same LU) is shorter than
    ``(1 - lam/4) |dh|``, an affine-invariant test that lets Newton's non-monotone residual
    through (Deuflhard 2004, *Newton Methods for Nonlinear Problems*, Sec. 3.3).
    """
    sig = face.inp.sigma
    R, state = face.residual(h)
    history = [float(np.abs(R).max() / sig)]
    for _ in range(MAX_NEWTON):
        if history[-1] < FILM_TOL:
            return h, state, history
        lu = sla.lu_factor(face.jacobian(h, state))
        dh = -sla.lu_solve(lu, R)
        lam = min(1.0, float(((2.0 * sig + 0.5 * np.abs(h)) / np.abs(dh)).min()))
        norm = np.linalg.norm(dh)
        for _ in range(30):
            Rn, sn = face.residual(h + lam * dh)
            if np.linalg.norm(sla.lu_solve(lu, Rn)) <= (1.0 - 0.25 * lam) * norm:
                break
            lam *= 0.5
        else:
            break  # no acceptable damping: a stalled Newton
        h, R, state = h + lam * dh, Rn, sn
        history.append(float(np.abs(R).max() / sig))
    if history[-1] < FILM_TOL:
        return h, state, history
    raise ConvergenceError(
        f"Newton stalled at max |R| = {history[-1]:.3g} sigma after {len(history) - 1} iterations",
        history=history,
    )
