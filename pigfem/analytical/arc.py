"""The deformed mid-surface of the analytical wall force model: an arc (thesis Ch. 3.1)."""

from __future__ import annotations

import numpy as np

from pigfem.analytical.wall import solve_beta

__all__ = ["N_ARC", "analytical_arc", "arc_beta"]

#: points of the analytical arc polyline (as many as the deformed-shape comparison uses)
N_ARC = 401


def arc_beta(disk, oversize_pct: float) -> float:
    """Arc angle beta [rad] of the analytical model at ``oversize_pct`` [%] (Eq. 3.5).

    Parameters
    ----------
    disk : SealingDisk
        Geometry [m].
    oversize_pct : float
        Oversize [%], > 0.

    Examples
    --------
    >>> from pigfem.analytical.arc import arc_beta
    >>> from pigfem.core import get_disk
    >>> round(arc_beta(get_disk("bh-53"), 2.0), 4)
    0.8522
    """
    return float(solve_beta(disk.pipe_radius(oversize_pct), disk)[0])


def analytical_arc(disk, oversize_pct: float, n: int = N_ARC) -> np.ndarray:
    """Mid-surface of the analytical model, shape (2, n) [m], from the spacer edge to the rim.

    Parameters
    ----------
    disk : SealingDisk
        Geometry [m].
    oversize_pct : float
        Oversize [%], > 0.
    n : int, optional
        Number of points of the polyline.

    Returns
    -------
    numpy.ndarray, shape (2, n)
        ``(r, z)`` of the points [m], ``z`` along the pipe (0 at the clamp).

    Notes
    -----
    Thesis Eq. 3.3-3.6: arc of length ``l = rs - rp`` and angle ``beta``, centre
    ``(rp, -R)``, :math:`R = l/\\beta`:

    .. math:: r(\\alpha) = r_p + R \\sin\\alpha, \\quad z(\\alpha) = -R (1 - \\cos\\alpha),
              \\quad 0 \\le \\alpha \\le \\beta

    Examples
    --------
    The arc starts at the spacer edge ``rp`` and keeps the free length ``l = rs - rp``:

    >>> import numpy as np
    >>> from pigfem.analytical.arc import analytical_arc
    >>> from pigfem.core import get_disk
    >>> disk = get_disk("bh-53")
    >>> arc = analytical_arc(disk, 2.0)
    >>> arc.shape, round(float(arc[0, 0]), 4), round(disk.rp, 4)
    ((2, 401), 0.086, 0.086)
    >>> round(float(np.hypot(*np.diff(arc, axis=1)).sum()), 4), round(disk.free_length, 4)
    (0.0755, 0.0755)
    """
    beta = arc_beta(disk, oversize_pct)
    R = disk.free_length / beta
    a = np.linspace(0.0, beta, n)
    return np.vstack([disk.rp + R * np.sin(a), -R * (1.0 - np.cos(a))])
