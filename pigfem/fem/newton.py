"""Newton-Raphson with line search, load stepping with cut-back, and continuation.

The solver knows nothing about finite elements: a nonlinear system is a callable
``fun(z) -> (r, J, rnorm)`` returning the residual vector, its sparse Jacobian and a
dimensionless residual norm (the caller scales it). Paths in a parameter (load factor, or a
prescribed displacement with the load factor as extra unknown) are followed by
:func:`continuation`, which halves the step on failure and raises
:class:`~pigfem.core.errors.ConvergenceError` naming the last converged parameter value.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from pigfem.core.errors import ConvergenceError, InputError

__all__ = [
    "DEFAULT_OPTIONS",
    "DEFAULT_STEPS",
    "NewtonOptions",
    "NewtonResult",
    "PathResult",
    "StepOptions",
    "StepRecord",
    "continuation",
    "jacobian_error",
    "newton",
    "sparse_solve",
]

#: relative residual tolerance (dimensionless norm); quadratic convergence reaches it
#: within one iteration of the round-off floor (about 1e-13 here)
RTOL = 1e-9
#: energy criterion |dz_{k-1} . r_k| <= ETOL |dz_0 . r_0| (work of the last correction)
ETOL = 1e-8
#: round-off floor: a residual below this that no longer falls (ill-conditioned nearly
#: incompressible systems stall at cond * eps, about 1e-9 .. 1e-7) counts as converged when
#: the energy criterion holds
STALL_RTOL = 1e-6


@dataclass(frozen=True)
class NewtonOptions:
    """Settings of one Newton solve.

    Parameters
    ----------
    rtol : float
        Tolerance on the dimensionless residual norm [-].
    etol : float
        Tolerance on the energy norm relative to the first iteration [-].
    max_iter : int
        Iterations before the solve counts as diverged.
    line_search : bool
        Backtrack when a full step increases the residual and the work ``dz . r``.
    max_backtracks : int
        Step reductions per iteration.
    divergence : float
        A residual norm this many times the initial one counts as divergence.
    verbose : bool
        Print the residual norm, energy and step length of every iteration.
    callback : callable, optional
        Called as ``callback(info)`` with a dict ``iteration, rnorm, energy, eta, label``.
    min_iterations : int
        Iterations taken before convergence may be declared: with a loose ``rtol`` a
        start whose constraint residual is already below it would otherwise not move.
    """

    rtol: float = RTOL
    etol: float = ETOL
    max_iter: int = 25
    line_search: bool = True
    max_backtracks: int = 6
    divergence: float = 1e8
    verbose: bool = False
    callback: Callable[[dict], None] | None = None
    min_iterations: int = 0

    def __post_init__(self):
        if not (self.rtol > 0 and self.etol > 0 and self.max_iter >= 1):
            raise InputError("NewtonOptions: rtol, etol > 0 and max_iter >= 1 required")
        if not 0 <= self.min_iterations <= self.max_iter:
            raise InputError("NewtonOptions: need 0 <= min_iterations <= max_iter")


@dataclass(frozen=True)
class NewtonResult:
    """Outcome of one Newton solve: the iterate, whether it converged, and its history."""

    z: np.ndarray
    converged: bool
    iterations: int
    residuals: tuple[float, ...]
    energies: tuple[float, ...]
    reason: str = ""


@dataclass(frozen=True)
class StepOptions:
    """Load stepping settings (fractions of the parameter range ``end - start``).

    Parameters
    ----------
    initial : float
        First step [-].
    minimum : float
        Smallest step before giving up [-].
    maximum : float
        Largest step [-].
    grow : float
        Step growth factor after an easy step (at most ``easy_iterations``).
    easy_iterations : int
        Newton iterations that count as easy.
    """

    initial: float = 1.0
    minimum: float = 1.0 / 1024.0
    maximum: float = 1.0
    grow: float = 2.0
    easy_iterations: int = 5

    def __post_init__(self):
        if not (0 < self.minimum <= self.initial <= 1 and self.minimum <= self.maximum <= 1):
            raise InputError("StepOptions: need 0 < minimum <= initial, maximum <= 1")


@dataclass(frozen=True)
class StepRecord:
    """One converged step: parameter value, Newton iterations and residual history."""

    parameter: float
    iterations: int
    residuals: tuple[float, ...]


@dataclass(frozen=True)
class PathResult:
    """End state of a continuation and its converged steps."""

    z: np.ndarray
    parameter: float
    steps: tuple[StepRecord, ...]
    states: tuple[np.ndarray, ...] = ()


#: default settings (module-level singletons, so no call in argument defaults)
DEFAULT_OPTIONS = NewtonOptions()
DEFAULT_STEPS = StepOptions()


def sparse_solve(J, r):
    """Solve ``J x = r`` with a sparse LU; a singular matrix raises ``ConvergenceError``.

    Parameters
    ----------
    J : scipy.sparse matrix, or an operator with ``solve(r)`` and ``tocsc()``
        Square system matrix (any unit). An operator's own ``solve`` (e.g. the block
        elimination of :class:`pigfem.fem.control.BorderedMatrix`) is tried first; where it
        returns None the assembled matrix is factorized
        (:func:`pigfem.fem.linsolve.factorize`: LDL^T when symmetric, else LU).
    r : numpy.ndarray
        Right-hand side (units of ``J x``).

    Examples
    --------
    >>> import numpy as np
    >>> from scipy import sparse
    >>> from pigfem.fem.newton import sparse_solve
    >>> sparse_solve(sparse.diags([2.0, 4.0]), np.array([2.0, 2.0])).tolist()
    [1.0, 0.5]
    """
    own = getattr(J, "solve", None)
    if own is not None:
        x = own(r)
        if x is not None:
            return x
    from pigfem.fem.linsolve import factorize

    J = J.tocsr() if hasattr(J, "tocsr") else J.tocsc().tocsr()
    return factorize(J).solve(r)


def jacobian_error(fun, z, step: float, scale=None, seed: int = 0) -> float:
    """Relative error of a Jacobian against central differences of its residual.

    Parameters
    ----------
    fun : callable
        ``fun(z, tangent=True) -> (r, J)``; with ``tangent=False`` only ``r`` is used.
    z : numpy.ndarray
        State at which to check.
    step : float
        Difference step along the direction (in the units of ``z``).
    scale : numpy.ndarray, optional
        Per-entry scale of the random direction (mixed units).
    seed : int
        Seed of the random direction.

    Returns
    -------
    float
        :math:`\\|J v - (r(z + h v) - r(z - h v)) / 2h\\| / \\|J v\\|` [-]; central
        differences have an :math:`O(h^2)` truncation error.

    Examples
    --------
    >>> import numpy as np
    >>> from scipy import sparse
    >>> from pigfem.fem.newton import jacobian_error
    >>> def fun(z, tangent=True):
    ...     r = np.array([z[0] ** 2 + z[1], np.sin(z[1])])
    ...     return r, sparse.csr_matrix([[2.0 * z[0], 1.0], [0.0, np.cos(z[1])]])
    >>> jacobian_error(fun, np.array([1.0, 0.5]), step=1e-4) < 1e-6
    True
    """
    v = np.random.default_rng(seed).standard_normal(z.size)
    if scale is not None:
        v = v * scale
    _, J = fun(z)
    rp, _ = fun(z + step * v, tangent=False)
    rm, _ = fun(z - step * v, tangent=False)
    Jv = J @ v
    return float(np.linalg.norm(Jv - (rp - rm) / (2.0 * step)) / np.linalg.norm(Jv))


def _takes_tangent(fun) -> bool:
    """Whether ``fun`` has a ``tangent`` parameter (then it can skip the Jacobian)."""
    import inspect

    try:
        return "tangent" in inspect.signature(fun).parameters
    except (TypeError, ValueError):
        return False


#: an iterate whose predecessor's residual norm was below ``rtol`` to this power is probably
#: converged (Newton's quadratic rate squares the norm): it is evaluated without the
#: Jacobian first, and only if it is not converged is the Jacobian computed
_EXPECT_CONVERGED_POWER = 0.5


def _report(options, info):
    if options.verbose:
        print(
            f"  newton {info['label']} it {info['iteration']:2d}: |r| = {info['rnorm']:.3e}"
            f"  |dz.r| = {info['energy']:.3e}  eta = {info['eta']:.3g}"
        )
    if options.callback is not None:
        options.callback(info)


def newton(fun, z0, options: NewtonOptions = DEFAULT_OPTIONS, label: str = "") -> NewtonResult:
    """Solve ``r(z) = 0`` by Newton-Raphson with a backtracking line search.

    Parameters
    ----------
    fun : callable
        ``fun(z) -> (r, J, rnorm)``: residual, sparse Jacobian ``dr/dz``, scaled norm [-].
        It may raise :class:`ConvergenceError` for an inadmissible iterate (an inverted
        element), which the line search treats as a rejected step. If it takes a keyword
        ``tangent``, an iterate that is probably converged is first evaluated with
        ``tangent=False`` (``J`` may then be ``None``), and the Jacobian is assembled only if
        the iteration goes on: the same iterates, one tangent fewer per solve.
    z0 : numpy.ndarray
        Initial iterate.
    options : NewtonOptions
        Tolerances and hooks.
    label : str
        Printed with every iteration (the load level).

    Returns
    -------
    NewtonResult
        Never raises for a diverged solve; ``converged`` says how it ended.

    Notes
    -----
    Converged when :math:`\\|r_k\\| \\le` ``rtol`` and
    :math:`|\\Delta z_{k-1} \\cdot r_k| \\le` ``etol`` :math:`|\\Delta z_0 \\cdot r_0|`
    (residual and energy criteria, Bathe, Finite Element Procedures, 1996, Sec. 8.4.4), or
    when the energy criterion holds and the residual stalls below ``STALL_RTOL`` (the
    round-off floor of an ill-conditioned system).
    Line search on :math:`s(\\eta) = \\Delta z \\cdot r(z + \\eta \\Delta z)` by linear
    interpolation to its root (Bonet & Wood 2008, Sec. 9.5.1).

    Examples
    --------
    The square root of 2 as the root of :math:`z^2 - 2`:

    >>> import numpy as np
    >>> from scipy import sparse
    >>> from pigfem.fem.newton import newton
    >>> def fun(z):
    ...     r = z**2 - 2.0
    ...     return r, sparse.csr_matrix(np.diag(2.0 * z)), float(np.abs(r).max()) / 2.0
    >>> out = newton(fun, np.array([1.0]))
    >>> out.converged, round(float(out.z[0]), 9)
    (True, 1.414213562)
    """
    z = np.array(z0, dtype=float)
    res, ens = [], []
    lazy = _takes_tangent(fun)
    try:
        r, J, rn = fun(z)
    except ConvergenceError as exc:
        return NewtonResult(z, False, 0, (), (), f"initial iterate inadmissible: {exc}")
    e0 = None
    dz_prev = None
    eta = 1.0
    for k in range(options.max_iter + 1):
        en = abs(float(dz_prev @ r)) if dz_prev is not None else np.inf
        res.append(rn)
        ens.append(en)
        _report(options, {"iteration": k, "rnorm": rn, "energy": en, "eta": eta, "label": label})
        energy_ok = k > 0 and en <= options.etol * e0
        if rn <= options.rtol and (k == 0 or energy_ok) and k >= options.min_iterations:
            return NewtonResult(z, True, k, tuple(res), tuple(ens))
        if k >= 2 and energy_ok and rn <= STALL_RTOL and rn > 0.1 * res[-2]:
            return NewtonResult(z, True, k, tuple(res), tuple(ens), "round-off floor")
        if not np.isfinite(rn) or rn > options.divergence * max(res[0], options.rtol):
            return NewtonResult(z, False, k, tuple(res), tuple(ens), "residual diverged")
        if k == options.max_iter:
            break
        try:
            if J is None:  # the residual-only guess of convergence was wrong
                r, J, rn = fun(z)
            dz = -sparse_solve(J, r)
        except ConvergenceError as exc:
            return NewtonResult(z, False, k, tuple(res), tuple(ens), str(exc))
        s0 = float(dz @ r)
        if e0 is None:
            e0 = max(abs(s0), np.finfo(float).tiny)
        expect = lazy and rn <= options.rtol**_EXPECT_CONVERGED_POWER
        step = _line_search(fun, z, dz, s0, rn, options, expect)
        if step is None:
            return NewtonResult(z, False, k, tuple(res), tuple(ens), "line search failed")
        eta, z, r, J, rn = step
        dz_prev = eta * dz
    return NewtonResult(z, False, options.max_iter, tuple(res), tuple(ens), "max iterations")


def _line_search(fun, z, dz, s0, rn0, options, residual_only=False):
    eta = 1.0
    best = None
    for _ in range(options.max_backtracks + 1):
        zt = z + eta * dz
        try:
            r, J, rn = fun(zt, tangent=False) if residual_only else fun(zt)
        except ConvergenceError:
            eta *= 0.5
            continue
        s1 = float(dz @ r)
        if not options.line_search or rn < rn0 or abs(s1) <= 0.5 * abs(s0):
            return eta, zt, r, J, rn
        if best is None or rn < best[4]:
            best = (eta, zt, r, J, rn)
        if s0 * s1 < 0.0:
            eta = float(np.clip(eta * s0 / (s0 - s1), 0.1 * eta, 0.9 * eta))
        else:
            eta *= 0.5
    return best


def continuation(
    make_fun,
    z0,
    start: float,
    end: float,
    *,
    predictor=None,
    options: NewtonOptions = DEFAULT_OPTIONS,
    steps: StepOptions = DEFAULT_STEPS,
    name: str = "load factor",
    keep_states: bool = False,
    history=(),
) -> PathResult:
    """Follow the solution of ``r(z; t) = 0`` from ``t = start`` to ``t = end``.

    Parameters
    ----------
    make_fun : callable
        ``make_fun(t)`` returns the system ``fun(z) -> (r, J, rnorm)`` at parameter ``t``.
    z0 : numpy.ndarray
        Converged state at ``t = start``.
    start, end : float
        Parameter range (load factor [-], prescribed displacement [m], ...).
    predictor : callable, optional
        ``predictor(z, t_old, t_new, history) -> z`` initial iterate of a step; ``history``
        is the list of converged ``(t, z)``. Default: the last converged state.
    options, steps : NewtonOptions, StepOptions
        Newton and step-size settings.
    name : str
        Name of the parameter in messages (``ConvergenceError`` names its last value).
    keep_states : bool
        Keep every converged state in the result.
    history : sequence of (float, numpy.ndarray), optional
        Converged ``(t, z)`` states before ``start`` (oldest first), so that a predictor
        can extrapolate across consecutive paths (the targets of a sweep).

    Returns
    -------
    PathResult

    Raises
    ------
    ConvergenceError
        When the step falls below ``steps.minimum`` of the range.

    Notes
    -----
    Incremental load stepping with Newton corrections at every step (Bathe, Finite Element
    Procedures, 1996, Sec. 8.4), halving the step after a failed one.

    Examples
    --------
    Follow the root of :math:`z^3 + z - t` from ``t = 0`` to ``t = 10`` (``z = 2``):

    >>> import numpy as np
    >>> from scipy import sparse
    >>> from pigfem.fem.newton import continuation
    >>> def make_fun(t):
    ...     def fun(z):
    ...         r = z**3 + z - t
    ...         return r, sparse.csr_matrix(np.diag(3.0 * z**2 + 1.0)), float(abs(r[0])) / 10.0
    ...     return fun
    >>> path = continuation(make_fun, np.array([0.0]), 0.0, 10.0)
    >>> path.parameter, round(float(path.z[0]), 6)
    (10.0, 2.0)
    """
    span = end - start
    if span == 0.0:
        return PathResult(np.asarray(z0, dtype=float), start, ())
    t, z = start, np.asarray(z0, dtype=float)
    h = steps.initial
    records = []
    history = [*[(float(s), np.asarray(y, dtype=float)) for s, y in history][-2:], (t, z)]
    n_given = len(history) - 1  # states of earlier paths: for the predictor, not the result
    while (end - t) * np.sign(span) > 1e-12 * abs(span):
        t_new = t + h * span
        if (t_new - end) * np.sign(span) > 0:
            t_new = end
        try:
            zp = predictor(z, t, t_new, history) if predictor is not None else z
        except ConvergenceError as exc:  # e.g. a singular tangent: treat like a failed step
            out = NewtonResult(z, False, 0, (), (), f"predictor failed: {exc}")
        else:
            out = newton(make_fun(t_new), zp, options, label=f"{name}={t_new:.6g}")
        if out.converged:
            records.append(StepRecord(float(t_new), out.iterations, out.residuals))
            t, z = t_new, out.z
            history.append((t, z))
            if not keep_states:
                del history[:-2]  # a predictor extrapolates from the last two states
            if out.iterations <= steps.easy_iterations:
                h = min(h * steps.grow, steps.maximum)
            continue
        h *= 0.5
        if options.verbose:
            print(f"  cut back ({out.reason}): {name} step -> {h * abs(span):.4g}")
        if h < steps.minimum:
            raise ConvergenceError(
                f"Newton failed at {name} = {t_new:.6g} ({out.reason}) after cutting the "
                f"step to {h * abs(span):.3g}",
                last_converged=float(t),
                history=out.residuals,
            )
    states = tuple(s for _, s in history[n_given:]) if keep_states else ()
    return PathResult(z, float(t), tuple(records), states)
