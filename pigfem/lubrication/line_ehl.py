"""Winkler soft-EHL of a line contact: the film of a Winkler cylinder on a sliding flat.

The flat slides at ``U``; the film obeys the steady isoviscous Reynolds equation with the
Reynolds (Swift-Stieber) cavitation condition, as the lubricated finite element cylinder
does, on smooth surfaces; the approach follows from the load. Unknowns: the film at the
nodes and the approach; the cavitation set by a primal-dual active set around a damped
Newton (:func:`solve_line_ehl`).
"""

from __future__ import annotations

import time
from functools import partial

import numpy as np
from scipy import sparse
from scipy.sparse.linalg import spsolve

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.lubrication.line_contact import LineEHLSolution, WinklerCylinder
from pigfem.lubrication.reynolds import fv_rows

__all__ = ["RTOL", "solve_line_ehl"]

#: Newton stops when every scaled row (pressures over the mean dry pressure, the load over
#: the applied load) is below this: round-off of the banded rows is about 1e-13
RTOL = 1e-10
#: Newton iterations per attempt (a converging one takes 3-30)
_MAX_ITER = 60
#: round-off of the scaled rows in units of eps k max(ho) / p_ref (the cancellation in p)
_ROUNDOFF = 100.0
#: smallest ratio of the film after a Newton step to the film before (keeps h > 0)
_MIN_RATIO = float(np.exp(-2.0))
#: halvings of the backtracking line search before an attempt is given up
_MAX_BACKTRACK = 30
#: give an attempt up when the residual has not halved over this many iterations
_STALL_WINDOW = 10
#: first, largest and smallest log10 speed step of the continuation [decades]
_STEP0, _STEP_MAX, _STEP_MIN = 0.5, 1.0, 1.0 / 512.0
#: the cold start guesses a film of this many soft-regime scales over the dry contact
_START_FILMS = (1.0, 3.0, 0.3)
#: Martin's rigid cylinder, fully flooded, Reynolds condition: w = 2.4475 eta U R / h0 and
#: the outlet at tan(gamma_c) = 0.4751 (Hamrock 2004, Ch. 17)
_MARTIN, _MARTIN_OUTLET = 2.4475, 0.4751
#: grids finer than this start from the film of the grid with every other node
_COARSE_NODES = 801
#: active-set updates of the cavitation condition (one rupture: a handful)
_MAX_ACTIVE_SET = 50


class _System:
    """Rows and Jacobian in ``y = (h / h_s, delta / delta_s)`` for a cavitation set.

    The unknowns are linear in the pressure ``p = k (h - ho + delta)``: in the rigid limit
    ``p / k`` is a round-off fraction of ``h``, and any nonlinear map of ``h`` (a log)
    would turn its linearization error into huge pressures.
    """

    def __init__(self, cyl: WinklerCylinder, z, speed):
        self.cyl, self.z, self.u = cyl, z, float(speed)
        dry = cyl.dry
        self.k, self.ho = cyl.stiffness, cyl.gap(z)
        self.p_ref = cyl.load / (2.0 * dry.half_width)
        self.d_s = dry.approach
        self.h_s = cyl.film_scale(speed)
        dz = np.diff(z)
        self.w = np.zeros(z.size)  # trapezoid weights
        self.w[1:] += 0.5 * dz
        self.w[:-1] += 0.5 * dz
        # round-off floor of the scaled rows: p = k (h - ho + delta) cancels digits of ho
        self.floor = _ROUNDOFF * np.finfo(float).eps * self.k * self.ho.max() / self.p_ref
        ones = np.full(z.size - 1, cyl.stiffness)
        self.rows = partial(fv_rows, film_stiffness=lambda h: (ones, 0.0 * ones))

    def unpack(self, y):
        h = self.h_s * y[:-1]
        delta = self.d_s * y[-1]
        return h, delta, self.k * (h - self.ho + delta)

    def pack(self, h, delta):
        return np.r_[h / self.h_s, delta / self.d_s]

    def residual(self, y, cav, scale=None):
        """Scaled rows: ``p / p_ref`` at the ends and on ``cav``, Reynolds elsewhere, load."""
        h, _, p = self.unpack(y)
        r, jac = self.rows(self.z, h, p, self.cyl.eta, self.u)
        if scale is None:
            scale = 1.0 / (jac[3] * self.p_ref)
        pr = p / self.p_ref
        f = np.empty(y.size)
        f[0], f[-2] = pr[0], pr[-1]
        f[1:-2] = np.where(cav[1:-1], pr[1:-1], r * scale)
        f[-1] = (self.w @ p - self.cyl.load) / self.cyl.load
        return f, (h, p, r, jac, scale)

    def jacobian(self, aux, cav):
        h, _, _, jac, scale = aux
        n, k, ds = h.size, self.k, self.d_s
        rows, cols, vals = [], [], []

        def add(r, c, v):
            rows.append(np.asarray(r))
            cols.append(np.asarray(c))
            vals.append(np.asarray(v, dtype=float))

        # pressure rows (ends, cavitated nodes): p_i / p_ref with p = k (h - ho + delta)
        prow = np.r_[0, np.flatnonzero(cav[1:-1]) + 1, n - 1]
        add(prow, prow, np.full(prow.size, k * self.h_s / self.p_ref))
        add(prow, np.full(prow.size, n), np.full(prow.size, k * ds / self.p_ref))
        # Reynolds rows: the chain rule through p(h, delta)
        i = np.flatnonzero(~cav[1:-1]) + 1
        j = i - 1
        sc = scale[j]
        for off, bh, bp in ((-1, jac[0], jac[1]), (0, jac[2], jac[3]), (1, jac[4], jac[5])):
            add(i, i + off, sc * (bh[j] + k * bp[j]) * self.h_s)
        add(i, np.full(i.size, n), sc * k * ds * (jac[1][j] + jac[3][j] + jac[5][j]))
        load = self.cyl.load
        add(np.full(n, n), np.arange(n), self.w * k * self.h_s / load)
        add([n], [n], [k * ds * self.w.sum() / load])
        M = sparse.csr_matrix(
            (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
            shape=(n + 1, n + 1),
        )
        return M.tocsc()


def _newton(sys_: _System, y0, cav, rtol, max_iter):
    """Damped Newton for a fixed cavitation set: ``(y, iterations, aux)``."""
    rtol = max(rtol, sys_.floor)
    y = y0.copy()
    f, aux = sys_.residual(y, cav)
    history = []
    for it in range(max_iter + 1):
        norm = float(np.max(np.abs(f)))
        history.append(norm)
        if not np.isfinite(norm):
            break
        if norm < rtol:
            return y, it, aux
        if it == max_iter or (it >= _STALL_WINDOW and norm > 0.5 * history[-_STALL_WINDOW]):
            break
        try:
            dy = spsolve(sys_.jacobian(aux, cav), -f)
        except RuntimeError:
            break
        if not np.all(np.isfinite(dy)):
            break
        # fraction to the boundary: no film thins by more than a factor e^2 in one step
        shrink = np.min(dy[:-1] / y[:-1])
        if shrink < _MIN_RATIO - 1.0:
            dy *= (_MIN_RATIO - 1.0) / shrink
        phi0 = float(f @ f)
        alpha = 1.0
        for _ in range(_MAX_BACKTRACK):
            trial, _ = sys_.residual(y + alpha * dy, cav, aux[4])
            phi = float(trial @ trial)
            if np.isfinite(phi) and phi < (1.0 - 1e-4 * alpha) * phi0:
                break
            alpha *= 0.5
        else:
            break
        y = y + alpha * dy
        f, aux = sys_.residual(y, cav)
    raise ConvergenceError(
        f"Winkler line EHL: Newton stopped at {sys_.u:.4g} m/s after {len(history) - 1} "
        f"iterations, scaled residual {history[-1]:.3g}",
        history=history,
    )


def _solve(sys_: _System, y0, cav0, rtol, max_iter):
    """Primal-dual active set on the cavitation condition around the smooth Newton.

    A node is cavitated when its multiplier (the Reynolds row at ``p = 0``, a net outflow)
    is positive, free when its pressure is; the set is updated from each converged smooth
    solve until it repeats (Hintermueller, Ito & Kunisch 2003). Returns ``(y, cav, its)``.
    """
    y, cav, its = y0, cav0.copy(), 0
    tol = max(rtol, sys_.floor)
    seen = set()
    for _ in range(_MAX_ACTIVE_SET):
        y, k, (_, p, r, _, scale) = _newton(sys_, y, cav, rtol, max_iter)
        its += k
        new = np.zeros_like(cav)
        inner = cav[1:-1]
        # round-off pressures (and multipliers) at the rupture point must not flip a node
        new[1:-1] = np.where(inner, r * scale >= -tol, p[1:-1] < -tol * sys_.p_ref)
        if np.array_equal(new, cav):
            return y, cav, its
        key = new.tobytes()
        if key in seen:
            break
        seen.add(key)
        cav = new
    raise ConvergenceError(
        f"Winkler line EHL at {sys_.u:.4g} m/s: the cavitation set did not settle"
    )


def _rupture(sol: LineEHLSolution) -> float:
    """Position of the first cavitated node [m] (the outlet when none is)."""
    idx = np.flatnonzero(sol.cavitated)
    return float(sol.z[idx[0]]) if idx.size else float(sol.z[-1])


def _start_guesses(sys_: _System):
    """Cold starts ``(y, cav)``, the likelier first.

    Soft: the dry contact lifted by a uniform film of a few soft-regime scales ``h_s``,
    cavitated downstream of the dry contact. Rigid: Martin's film ``h_0 = 2.4475 eta U R / w``
    over the undeformed gap, cavitated beyond his outlet ``0.4751 sqrt(2 R h_0)``.
    """
    cyl, dry, z = sys_.cyl, sys_.cyl.dry, sys_.z
    soft = []
    for films in _START_FILMS:
        hc = films * sys_.h_s
        h = hc + np.maximum(sys_.ho - dry.approach, 0.0)
        cav = z > dry.half_width
        cav[[0, -1]] = False
        soft.append((sys_.pack(h, dry.approach - hc), cav))
    h0 = _MARTIN * cyl.eta * sys_.u * cyl.radius / cyl.load
    cav = z > _MARTIN_OUTLET * np.sqrt(2.0 * cyl.radius * h0)
    cav[[0, -1]] = False
    rigid = [(sys_.pack(sys_.ho + h0, -h0), cav)]
    # the rigid film is the thicker one outside the soft regime
    return rigid + soft if h0 > _START_FILMS[0] * sys_.h_s else soft + rigid


def _solution(sys_: _System, y, cav, its, runtime):
    h, delta, p = sys_.unpack(y)
    f, _ = sys_.residual(y, cav)
    return LineEHLSolution(
        speed=sys_.u,
        h_min=float(h.min()),
        h_central=float(h[int(np.argmax(p))]),
        approach=float(delta),
        load=float(sys_.w @ p),
        iterations=int(its),
        runtime_s=float(runtime),
        residual=float(np.max(np.abs(f))),
        z=sys_.z,
        h=h,
        p=p,
        cavitated=cav.copy(),
    )


def solve_line_ehl(
    cyl: WinklerCylinder,
    speed: float,
    *,
    n_nodes: int = 2001,
    z=None,
    rtol: float = RTOL,
    max_iter: int = _MAX_ITER,
) -> LineEHLSolution:
    """Film and pressure of the Winkler cylinder at one sliding speed.

    Parameters
    ----------
    cyl : WinklerCylinder
        The contact.
    speed : float
        Sliding speed of the flat ``U`` [m/s], > 0 (towards ``+z``: the inlet is at
        ``cyl.inlet``).
    n_nodes : int
        Nodes of the uniform grid on ``[inlet, outlet]`` (ignored when ``z`` is given).
        The outlet constriction is about ``h_min R / a`` wide: on ``[-3a, 3a]`` 3201 nodes
        resolve ``h_min`` to 1e-4 down to ``h_s / a`` of about 2e-3 (0.01 m/s for the
        cylinder of the example); ``h_central`` needs fewer.
    z : array_like, optional
        Strictly increasing nodes [m] from ``cyl.inlet`` to ``cyl.outlet``.
    rtol : float
        Stop when every scaled row is below ``rtol`` [-].
    max_iter : int
        Newton iterations per speed step.

    Returns
    -------
    LineEHLSolution

    Raises
    ------
    ConvergenceError
        When the continuation stalls, naming the last converged speed.

    Notes
    -----
    Winkler film and the Reynolds condition as a complementarity problem (thesis Eq. 5.12,
    5.16, App. D.2; Hamrock, Fundamentals of Fluid Film Lubrication, 2004, Ch. 17):

    .. math:: h = \\frac{z^2}{2R} - \\delta + \\frac pk,\\qquad
              \\frac{d}{dz}\\Big(\\frac{h^3}{12\\eta}\\frac{dp}{dz}\\Big) =
              \\frac U2\\frac{dh}{dz}\\ \\text{where}\\ p > 0,\\qquad p \\ge 0,\\qquad
              \\int p\\,dz = w

    Discretized by pigfem's finite volumes with the exponentially fitted Couette flux
    (:func:`~pigfem.lubrication.reynolds.fv_rows`, Peclet number from the film stiffness
    ``k``), unknowns ``h`` and ``delta`` (linear in ``p``). The Reynolds condition is a
    primal-dual active set (Hintermueller, Ito & Kunisch 2003) around a damped Newton on
    the smooth rows of each set. Cold start: the dry contact lifted by a uniform film of a
    few soft scales :math:`h_s = \\sqrt{6\\eta U R/(k a)}`, or Martin's rigid film when it
    is the thicker; grids of more than 801 nodes start from the film of every other node;
    a failed solve continues in speed from a faster one.

    Soft limit: where the pressure slope of the dry contact edge, :math:`ka/R`, drives the
    Poiseuille flow against the Couette flow, :math:`h^3 k a/(12\\eta R) \\sim U h/2`, so
    the film scales with :math:`h_s` and :math:`h \\propto U^{1/2}`. The elastic
    half-space's film goes as :math:`U^{0.6}` (Herrebrugh 1968): its surface deflects
    nonlocally, ahead of the contact, and the inlet gap closes as
    :math:`(|z| - a)^{3/2}`, not linearly as a Winkler foundation's.

    Examples
    --------
    The matched Winkler cylinder of the lubricated FE check at 1 m/s:

    >>> from pigfem.lubrication import WinklerCylinder, solve_line_ehl, winkler_stiffness
    >>> k = winkler_stiffness(1000.0, 0.01, 12.25e6 / (1 - 0.45**2))
    >>> cyl = WinklerCylinder(0.01, k, 1000.0, eta=0.1, inlet=-0.003, outlet=0.003)
    >>> sol = solve_line_ehl(cyl, 1.0, n_nodes=801)
    >>> round(sol.h_min * 1e6, 2), round(sol.h_central * 1e6, 2), abs(sol.load / 1e3 - 1) < 1e-9
    (8.58, 10.07, True)
    """
    speed = float(speed)
    if not (np.isfinite(speed) and speed > 0):
        raise InputError(f"speed must be finite and > 0 m/s, got {speed}")
    t0 = time.perf_counter()
    if z is None:
        n_nodes = int(n_nodes)
        if n_nodes < 11:
            raise InputError(f"n_nodes must be >= 11, got {n_nodes}")
        z = np.linspace(cyl.inlet, cyl.outlet, n_nodes)
    z = np.asarray(z, dtype=float)
    if z.ndim != 1 or z.size < 11 or np.any(np.diff(z) <= 0) or not np.all(np.isfinite(z)):
        raise InputError("z must be >= 11 finite, strictly increasing nodes [m]")
    sys_ = _System(cyl, z, speed)
    if z.size > _COARSE_NODES:
        # grid sequencing: the film of every other node, interpolated
        coarse = np.r_[z[:-1:2], z[-1]]
        sol = solve_line_ehl(cyl, speed, z=coarse, rtol=rtol, max_iter=max_iter)
        h0 = np.exp(np.interp(z, coarse, np.log(sol.h)))
        cav0 = z > _rupture(sol)
        cav0[[0, -1]] = False
        y, cav, its = _solve(sys_, sys_.pack(h0, sol.approach), cav0, rtol, max_iter)
        return _solution(sys_, y, cav, its + sol.iterations, time.perf_counter() - t0)
    last = None
    for guess in _start_guesses(sys_):
        try:
            y, cav, its = _solve(sys_, *guess, rtol, max_iter)
            return _solution(sys_, y, cav, its, time.perf_counter() - t0)
        except ConvergenceError as exc:
            last = exc
    # continue down from a faster speed, where the film is thicker and the problem milder
    for decades in (1, 2, 3):
        fast = _System(cyl, z, speed * 10.0**decades)
        try:
            y0, cav0, its0 = _solve(fast, *_start_guesses(fast)[0], rtol, max_iter)
        except ConvergenceError:
            continue
        start = _solution(fast, y0, cav0, its0, 0.0)
        sys_, y, cav, its = _march(cyl, z, start, speed, rtol, max_iter)
        return _solution(sys_, y, cav, its + its0, time.perf_counter() - t0)
    raise ConvergenceError(
        f"Winkler line EHL at {speed:.4g} m/s: no start found", history=last.history
    ) from last


def _march(cyl, z, start: LineEHLSolution, speed, rtol, max_iter):
    """Continuation in log10 speed from ``start`` to ``speed`` with an adaptive step."""
    cur, target = np.log10(start.speed), np.log10(speed)
    h_cur, d_cur, cav = start.h, start.approach, start.cavitated.copy()
    step, its = _STEP0, 0
    sys_ = _System(cyl, z, start.speed)
    y = sys_.pack(h_cur, d_cur)
    while abs(target - cur) > 1e-12:
        nxt = target if abs(target - cur) <= step else cur + np.sign(target - cur) * step
        trial = _System(cyl, z, 10.0**nxt)
        try:
            y, cav_new, k = _solve(trial, trial.pack(h_cur, d_cur), cav, rtol, max_iter)
        except ConvergenceError as exc:
            step *= 0.5
            if step < _STEP_MIN:
                raise ConvergenceError(
                    f"Winkler line EHL: continuation towards {speed:.4g} m/s stalled",
                    last_converged=10.0**cur,
                    history=exc.history,
                ) from exc
            continue
        sys_, cav = trial, cav_new
        h_cur, d_cur, _ = sys_.unpack(y)
        cur, its = nxt, its + k
        step = min(_STEP_MAX, 1.5 * step)
    if its == 0:  # already at the target speed: converge there once
        y, cav, its = _solve(sys_, y, cav, rtol, max_iter)
    return sys_, y, cav, its
