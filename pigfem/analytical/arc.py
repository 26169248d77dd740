"""The deformed mid-surface of the analytical wall force model: an arc (thesis Ch. 3.1)."""

from __future__ import annotations

import numpy as np

from pigfem.analytical.wall import solve_beta

__all__ = ["N_ARC", "analytical_arc", "arc_beta"]

#: points of the analytical arc polyline (as many as the deformed-shape comparison uses)
N_ARC = 401


def arc_beta(disk, oversize_pct: float) -> float:
    """Arc angle beta [rad] of the analytical model at ``oversize_pct`` [%] (Eq. 3.5)."""
    return float(solve_beta(disk.pipe_radius(oversize_pct), disk)[0])


def analytical_arc(disk, oversize_pct: float, n: int = N_ARC) -> np.ndarray:
    """Mid-surface of the analytical model, shape (2, n) [m], from the spacer edge to the rim.

    Notes
    -----
    Thesis Eq. 3.3-3.6: arc of length ``l = rs - rp`` and angle ``beta``, centre
    ``(rp, -R)``, :math:`R = l/\\beta`:

    .. math:: r(\\alpha) = r_p + R \\sin\\alpha, \\quad z(\\alpha) = -R (1 - \\cos\\alpha),
              \\quad 0 \\le \\alpha \\le \\beta
    """
    beta = arc_beta(disk, oversize_pct)
    R = disk.free_length / beta
    a = np.linspace(0.0, beta, n)
    return np.vstack([disk.rp + R * np.sin(a), -R * (1.0 - np.cos(a))])
