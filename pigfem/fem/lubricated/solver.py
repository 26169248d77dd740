"""The coupled lubricated solve: one Newton on the body with the film inside, and the
continuation in speed that carries it from a dry (or rigid) state to any speed.

Method. The film pressure is eliminated node by node through the Reynolds solve, so the
Newton unknowns are the body's displacements only and the tangent carries the exact film
sensitivities (:class:`~pigfem.fem.lubricated.contact.LubricatedContact`): a monolithic
Newton on ``(u, p)`` in Schur-complement form. Compared with an outer/inner scheme with
influence coefficients (Salant's rod-seal codes), it converges quadratically without a
relaxation factor and needs no compliance matrix of the body; the price is a dense block of
the size of the contact nodes in the sparse tangent. Continuation: Newton from the last
converged state at the next speed, the speed marched in ``log10`` with a step that grows
after easy solves and halves after a failed one.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.fem.newton import NewtonOptions, newton

__all__ = ["FilmJacobian", "SpeedPath", "coupled_system", "solve_at_speed", "speed_continuation"]

#: Newton iterations per speed (a converged continuation step takes 3-8)
MAX_ITER = 30
#: first log10 speed step of the continuation, its largest and smallest size [decades]
STEP0, STEP_MAX, STEP_MIN = 0.5, 1.0, 1.0 / 256.0
#: a solve in at most this many iterations lets the step grow
EASY = 6


class FilmJacobian:
    """The exact tangent of the lubricated body, solved through the extended system.

    With the local tangent ``J`` (reduced), the film force's pressure coupling ``Cf``
    (``df = Cf dp``) and the Reynolds rows ``A dp + E du = 0``:

    .. math:: J_{exact} = J + T^T C_f A^{-1} E T, \\qquad
              \begin{bmatrix} J & -T^T C_f \\ E T & A \\end{bmatrix}
              \begin{bmatrix} \\Delta q \\ \\Delta p \\end{bmatrix} =
              \begin{bmatrix} r \\ 0 \\end{bmatrix}

    (block elimination of ``dp`` gives :math:`J_{exact} \\Delta q = r`). The extended matrix
    is sparse (the Reynolds rows are tridiagonal in ``p`` and in the nodal gap and
    position), so one sparse LU solves the equilibrium and the film together. Rows and
    columns are equilibrated (largest entry 1) before the factorization.
    """

    def __init__(self, J, coupling, T):
        Cf, A, E = coupling
        self.J, self.C, self.A, self.E = J, -(T.T @ Cf), A, E @ T
        self.n = J.shape[0]

    def extended(self):
        from scipy import sparse

        M = sparse.bmat([[self.J, self.C], [self.E, self.A]], format="csr")
        row = 1.0 / np.maximum(abs(M).max(axis=1).toarray().ravel(), 1e-300)
        M = sparse.diags(row) @ M
        col = 1.0 / np.maximum(abs(M).max(axis=0).toarray().ravel(), 1e-300)
        return (M @ sparse.diags(col)).tocsc(), row, col

    def solve(self, r):
        from scipy.sparse.linalg import splu

        M, row, col = self.extended()
        b = np.concatenate([r, np.zeros(self.A.shape[0])]) * row
        y = splu(M).solve(b) * col
        return y[: self.n]

    def tocsc(self):
        """The exact tangent assembled (dense coupling block; for checks only)."""
        from scipy import sparse
        from scipy.sparse.linalg import splu

        dense = splu(self.A.tocsc()).solve(self.E.toarray())
        return sparse.csc_matrix(self.J - self.C @ dense)


def coupled_system(problem, contact):
    """``fun(q, tangent) -> (r, J, rnorm)`` of the body with its film (exact tangent)."""
    base = problem.system(1.0)
    T = problem.T

    def fun(q, tangent=True):
        r, J, rn = base(q, tangent)
        if not tangent:
            return r, None, rn
        return r, FilmJacobian(J, contact.coupling, T), rn

    return fun


@dataclass(frozen=True)
class SpeedPath:
    """Converged states of a speed continuation (ordered as marched).

    ``speeds`` [m/s], ``states`` (reduced unknowns), ``iterations`` per converged step,
    ``attempts`` (Newton solves including rejected steps), ``total_iterations``.
    """

    speeds: tuple[float, ...]
    states: tuple[np.ndarray, ...]
    iterations: tuple[int, ...]
    attempts: int
    total_iterations: int


def solve_at_speed(problem, contact, speed: float, q0, options: NewtonOptions | None = None):
    """Newton on the body at one wall speed from the reduced unknowns ``q0``.

    Returns ``(q, iterations)``; raises :class:`ConvergenceError` on failure.
    """
    options = options or NewtonOptions(max_iter=MAX_ITER)
    contact.set_lubricant(speed=float(speed) * _sign(contact))
    out = newton(coupled_system(problem, contact), np.asarray(q0, dtype=float), options)
    if not out.converged:
        raise ConvergenceError(
            f"lubricated Newton failed at {abs(speed):.4g} m/s ({out.reason}, "
            f"{out.iterations} iterations)",
            history=out.residuals,
        )
    return out.z, out.iterations


def _sign(contact) -> float:
    return -1.0 if contact.lubricant.speed < 0 else 1.0


def speed_continuation(
    problem,
    contact,
    q0,
    speed_from: float,
    targets,
    *,
    options: NewtonOptions | None = None,
    progress=None,
) -> SpeedPath:
    """March the wall speed from ``speed_from`` through ``targets`` [m/s] (monotone).

    Parameters
    ----------
    problem : SolidProblem
        The body with the lubricated contact registered.
    contact : LubricatedContact
        Its film (the sign of ``lubricant.speed`` gives the sliding direction).
    q0 : numpy.ndarray
        Converged reduced unknowns at ``speed_from``.
    speed_from : float
        Speed of ``q0`` [m/s] (> 0).
    targets : sequence of float
        Speeds to stop at [m/s], all above or all below ``speed_from``, monotone.
    options : NewtonOptions, optional
        Newton settings.
    progress : callable, optional
        ``progress(speed, q, iterations)`` at every target reached.

    Returns
    -------
    SpeedPath
        The states at the targets.

    Raises
    ------
    ConvergenceError
        When the step falls below ``STEP_MIN`` decades, naming the last converged speed.
    """
    targets = np.asarray(targets, dtype=float)
    if targets.ndim != 1 or targets.size == 0 or np.any(~np.isfinite(targets)):
        raise InputError("target speeds must be a non-empty list of finite numbers")
    if speed_from <= 0 or np.any(targets <= 0):
        raise InputError("speeds of a continuation must be > 0 m/s")
    d = np.diff(np.r_[speed_from, targets])
    if not (np.all(d >= 0) or np.all(d <= 0)):
        raise InputError("target speeds must be monotone away from the start speed")
    cur, q = np.log10(speed_from), np.asarray(q0, dtype=float)
    step = STEP0
    speeds, states, its = [], [], []
    attempts = total = 0
    last_error = None
    for target in np.log10(targets):
        direction = np.sign(target - cur) or 1.0
        step_its = 0
        while True:
            if abs(target - cur) < 1e-12:
                break
            nxt = target if abs(target - cur) <= step else cur + direction * step
            attempts += 1
            try:
                q_new, k = solve_at_speed(problem, contact, 10.0**nxt, q, options)
            except ConvergenceError as exc:
                last_error = exc
                step *= 0.5
                if step < STEP_MIN:
                    raise ConvergenceError(
                        f"speed continuation towards {10.0**target:.4g} m/s stalled "
                        f"({exc.reason})",
                        last_converged=10.0**cur,
                        history=exc.history,
                    ) from exc
                continue
            q, cur = q_new, nxt
            step_its += k
            total += k
            if k <= EASY:
                step = min(STEP_MAX, 1.5 * step)
        # leave the contact at the converged target speed
        contact.set_lubricant(speed=10.0**cur * _sign(contact))
        speeds.append(10.0**cur)
        states.append(q.copy())
        its.append(step_its)
        if progress is not None:
            progress(10.0**cur, q, step_its)
    del last_error
    return SpeedPath(tuple(speeds), tuple(states), tuple(its), attempts, total)
