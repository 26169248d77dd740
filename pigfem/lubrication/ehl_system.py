"""The discrete Winkler soft-EHL system and its damped Newton solve (thesis Ch. 5, App. E).

Unknowns per node: ``log(h / sigma)`` and ``Pf / p_ref``. Rows: the local balance
``Pt(h) - Pa(h) - Pf = 0`` and the finite-volume Reynolds rows of the chosen scheme, with the
pressure drop and the ambient pressure as boundary rows. The Jacobian is banded (3 lower, 2
upper diagonals) and analytic; Newton takes a backtracking line search and gives up on a
stall, an odd-even oscillating film, or a non-finite residual (then the caller continues in
speed, :func:`pigfem.lubrication.ehl.solve_ehl`).
"""

from __future__ import annotations

from functools import partial

import numpy as np
from scipy.linalg import solve_banded

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.lubrication.footprint import EHLParams, geometry_of
from pigfem.lubrication.reynolds import fv_rows, reynolds_pressure, solve_rows

__all__ = ["SCHEMES", "EHLSystem", "has_wiggles", "newton_solve", "state_of"]

#: Reynolds discretizations: exponentially fitted finite volumes (default: second order
#: where the film is resolved, monotone where its edge layers are not), central finite
#: volumes (second order, saw-tooth films in unresolved layers), the thesis's FDSCHEME
SCHEMES = ("fitted", "fv", "thesis")
#: largest change of log h in one Newton step (keeps the line search in a sane region)
_MAX_DLOG = 2.0
_MAX_BACKTRACK = 30
#: give an attempt up when the residual has not halved over this many iterations
_STALL_WINDOW = 10
#: jump of log h between neighbours that counts towards an odd-even oscillation
_WIGGLE = 0.05


class EHLSystem:
    """Residual and banded Jacobian of the coupled system in ``(log(h/sigma), P/p_ref)``."""

    def __init__(self, params: EHLParams, speed: float, x: np.ndarray, scheme: str):
        self.p = params
        self.geom = geometry_of(params)
        self.x = x
        self.d = self.geom.delta_o - self.geom.ho(x)
        self.p_ref = params.fwall / (2.0 * self.geom.a)
        self.u = -float(speed)  # surface velocity sum, VP = -1 of the thesis code
        self.scheme = scheme
        if scheme == "fv":
            self.rows = fv_rows
        elif scheme == "fitted":
            self.rows = partial(fv_rows, film_stiffness=self._film_stiffness)
        elif scheme == "thesis":
            from pigfem.lubrication.fixed_point import fd_rows

            self.rows = fd_rows
        else:
            raise InputError(f"scheme must be one of {SCHEMES}, got {scheme!r}")

    def _film_stiffness(self, h):
        """``dP/dh`` of the local balance and its derivative, for the Peclet number."""
        e = self.p.asperity_pressure0 / self.p.sigma * np.exp(-h / self.p.sigma)
        return self.geom.stiffness + e, -e / self.p.sigma

    def pressures(self, h):
        k, p = self.geom.stiffness, self.p
        pt = k * (self.d + h)
        pa = p.asperity_pressure0 * np.exp(-h / p.sigma)
        return pt, pa

    def film_pressure(self, h):
        """Film pressure re-solved from ``h`` by a separate linear solve [Pa]."""
        if self.rows is fv_rows:
            return reynolds_pressure(self.x, h, self.p.eta, self.u, self.p.dp, 0.0)
        return solve_rows(self.x, h, self.p.eta, self.u, self.p.dp, 0.0, self.rows)

    def check(self, h):
        """Honest relative residual ``max |Pt - Pa - Pf(h)| / p_ref`` [-]."""
        pt, pa = self.pressures(h)
        return float(np.max(np.abs(pt - pa - self.film_pressure(h))) / self.p_ref)

    def residual(self, z, scale=None):
        n = self.x.size
        h = self.p.sigma * np.exp(z[0::2])
        pf = self.p_ref * z[1::2]
        pt, pa = self.pressures(h)
        res = np.empty(2 * n)
        res[0::2] = (pt - pa - pf) / self.p_ref
        rr, jac = self.rows(self.x, h, pf, self.p.eta, self.u)
        if scale is None:
            scale = 1.0 / (np.abs(jac[3]) * self.p_ref)
        res[3:-2:2] = rr * scale
        res[1] = z[1] - self.p.dp / self.p_ref
        res[-1] = z[-1]
        return res, h, pf, pt, pa, jac, scale

    def jacobian(self, h, pa, jac, scale):
        n = self.x.size
        ab = np.zeros((6, 2 * n))  # (l, u) = (3, 2): ab[2 + r - c, c] = A[r, c]
        dbal = (self.geom.stiffness + pa / self.p.sigma) * h / self.p_ref
        ab[2, 0::2] = dbal  # A[2i, 2i]
        ab[1, 1::2] = -1.0  # A[2i, 2i+1]
        i = np.arange(1, n - 1)
        r = 2 * i + 1
        dh = (h[i - 1], None, h[i], None, h[i + 1], None)
        cols = (2 * i - 2, 2 * i - 1, 2 * i, 2 * i + 1, 2 * i + 2, 2 * i + 3)
        for band, c, hh in zip(jac, cols, dh, strict=True):
            val = band * scale * (hh if hh is not None else self.p_ref)
            ab[2 + r - c, c] = val
        ab[2, 1] = 1.0
        ab[2, 2 * n - 1] = 1.0
        return ab


def has_wiggles(h) -> bool:
    """Odd-even oscillation of ``log h``: four alternating jumps of more than 5 % in a row.

    A central Couette flux converges to a saw-tooth film where the film's edge layer is
    thinner than the cells; that is a discretization failure, not an answer. A single dip
    with a decaying overshoot (the under-pressure at the outlet) is not flagged.
    """
    d = np.diff(np.log(h))
    if d.size < 4:
        return False
    alt = (d[:-3] * d[1:-2] < 0.0) & (d[1:-2] * d[2:-1] < 0.0) & (d[2:-1] * d[3:] < 0.0)
    mags = np.abs(d)
    big = np.minimum(np.minimum(mags[:-3], mags[1:-2]), np.minimum(mags[2:-1], mags[3:]))
    return bool(np.any(alt & (big > _WIGGLE)))


def newton_solve(prob: EHLSystem, z0, rtol: float, max_iter: int):
    """Damped Newton from ``z0`` to a relative residual ``rtol``: ``(z, history, iterations)``."""
    z = z0.copy()
    history = []
    res, h, _, _, pa, jac, scale = prob.residual(z)
    for it in range(max_iter + 1):
        norm = float(np.max(np.abs(res)))
        history.append(norm)
        if not np.isfinite(norm):
            break
        if norm < rtol and prob.check(h) < rtol:
            if has_wiggles(h):
                raise ConvergenceError(
                    f"EHL at {-prob.u:.4g} m/s: converged to an odd-even oscillating film; "
                    f"the mesh of {h.size} nodes does not resolve the film's edge layer",
                    history=history,
                )
            return z, history, it
        if it == max_iter or (it >= _STALL_WINDOW and norm > 0.5 * history[-_STALL_WINDOW]):
            break
        ab = prob.jacobian(h, pa, jac, scale)
        try:
            dz = solve_banded((3, 2), ab, -res)
        except (np.linalg.LinAlgError, ValueError):
            break
        big = np.max(np.abs(dz[0::2]))
        if big > _MAX_DLOG:
            dz *= _MAX_DLOG / big
        phi0 = float(res @ res)
        alpha = 1.0
        for _ in range(_MAX_BACKTRACK):
            trial = prob.residual(z + alpha * dz, scale)
            phi = float(trial[0] @ trial[0])
            if np.isfinite(phi) and phi < (1.0 - 1e-4 * alpha) * phi0:
                break
            alpha *= 0.5
        else:
            break
        z = z + alpha * dz
        res, h, _, _, pa, jac, scale = prob.residual(z)
    raise ConvergenceError(
        f"EHL Newton stopped at speed {-prob.u:.4g} m/s after {len(history) - 1} iterations, "
        f"relative residual {history[-1]:.3g}",
        history=history,
    )


def state_of(prob: EHLSystem, h):
    """Unknown vector of a film ``h`` [m], its film pressure re-solved from it."""
    z = np.empty(2 * h.size)
    z[0::2] = np.log(h / prob.p.sigma)
    z[1::2] = prob.film_pressure(h) / prob.p_ref
    return z
