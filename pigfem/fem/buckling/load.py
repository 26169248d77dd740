"""The critical load factor of a load-controlled axisymmetric problem, for one harmonic.

The converged state ``x(lambda)`` of the solver (:meth:`SolidProblem.solve`) is followed in
the load factor and the smallest eigenvalue of ``K_n(x(lambda))`` is driven to zero by the
secant method; every state starts from the last one. This is the continuum counterpart of
the classical linearized buckling load (the prebuckling state is the nonlinear one).
"""

from __future__ import annotations

from dataclasses import dataclass

from pigfem.core.errors import ConvergenceError, InputError

__all__ = ["CriticalLoad", "critical_load_factor"]

#: secant stop: the load factor changes by less than this fraction, or the smallest
#: eigenvalue is below EIGEN_RTOL of its unloaded value (it falls about linearly to zero, so
#: the load factor is then as close; the eigenvalue near zero carries the Newton tolerance)
LOAD_RTOL = 1e-8
EIGEN_RTOL = 1e-9
#: a secant step this small that leaves the Newton state unchanged has converged
STALL_RTOL = 1e-6
#: secant iterations before giving up
MAX_SECANT = 20
#: the noise floor: the eigenvalue of a Newton state carries the Newton tolerance (about
#: 1e-6 of its unloaded value on fine meshes, over a slope of about its unloaded value per
#: unit load factor), so the secant can wander at the critical load; when it has not
#: stopped but its last FLOOR_POINTS load factors agree to FLOOR_RTOL, it has settled there
FLOOR_RTOL = 1e-5
FLOOR_POINTS = 4


@dataclass(frozen=True)
class CriticalLoad:
    """Critical load factor [-], the harmonic, the state and the secant iterations."""

    load_factor: float
    n: int
    x: object
    iterations: int


def critical_load_factor(problem, check, n: int, first: float) -> CriticalLoad:
    """Load factor at which ``K_n`` of the problem's state becomes singular.

    Parameters
    ----------
    problem : pigfem.fem.solid.SolidProblem
        Load-controlled problem (loads scale with the load factor).
    check : StabilityCheck
        Stability check of ``problem`` with the perturbation's supports.
    n : int
        Harmonic.
    first : float
        First load factor to try (> 0), below the critical one.

    Returns
    -------
    CriticalLoad

    Raises
    ------
    ConvergenceError
        When the secant iteration does not settle or a state fails (with the last load
        factor reached).

    Notes
    -----
    With :math:`\\mu(\\lambda)` the smallest eigenvalue of ``K_n``:
    :math:`\\lambda_{k+1} = \\lambda_k - \\mu_k (\\lambda_k - \\lambda_{k-1}) /
    (\\mu_k - \\mu_{k-1})`, from :math:`\\lambda_0 = 0` (the unloaded state) and ``first``.
    When the iterations run out at the noise floor of the Newton states
    (:data:`FLOOR_RTOL`), the state with the smallest ``|mu|`` among the last
    :data:`FLOOR_POINTS` is returned.
    """
    import numpy as np

    if not (np.isfinite(first) and first > 0):
        raise InputError(f"first load factor must be > 0, got {first}")
    x0 = np.zeros(problem.ndofs)
    l0, m0 = 0.0, check.check(x0, [n], load_factor=0.0)[0].smallest
    m_start = m0
    sol = problem.solve(float(first))
    l1, m1 = float(first), check.check(sol.x, [n], load_factor=float(first))[0].smallest
    history = [(l1, m1, sol.x)]
    for it in range(MAX_SECANT):
        if abs(m1) <= EIGEN_RTOL * abs(m_start):
            return CriticalLoad(float(l1), int(n), sol.x, it)
        if m1 == m0:
            # the state did not move: the eigenvalue is at the noise floor of the Newton state
            if abs(l1 - l0) <= STALL_RTOL * abs(l1):
                return CriticalLoad(float(l1), int(n), sol.x, it)
            break
        l2 = l1 - m1 * (l1 - l0) / (m1 - m0)
        if not np.isfinite(l2) or l2 <= 0:
            break
        sol = problem.solve(l2, start=sol)
        l0, m0, l1, m1 = l1, m1, l2, check.check(sol.x, [n], load_factor=l2)[0].smallest
        if abs(l1 - l0) <= LOAD_RTOL * abs(l1):
            return CriticalLoad(float(l1), int(n), sol.x, it + 1)
        history.append((l1, m1, sol.x))
    last = [h[0] for h in history[-FLOOR_POINTS:]]
    if len(last) == FLOOR_POINTS and max(last) - min(last) <= FLOOR_RTOL * abs(l1):
        # the secant wandered at the noise floor: the best of its last states
        lb, _, xb = min(history[-FLOOR_POINTS:], key=lambda h: abs(h[1]))
        return CriticalLoad(float(lb), int(n), xb, len(history))
    raise ConvergenceError(
        f"critical load of harmonic n={n} not found by the secant iteration",
        last_converged=float(l1),
    )
