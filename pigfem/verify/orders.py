"""Observed convergence orders: a least-squares line through log error against log h."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict
from typing import Any

import numpy as np

from pigfem.core.errors import InputError
from pigfem.verify.case import Result, compare

__all__ = ["observed_order", "order_result", "richardson"]


def observed_order(resolution: Sequence[float], error: Sequence[float]) -> float:
    """Observed convergence order from a least-squares line through ``log error``.

    Parameters
    ----------
    resolution : sequence of float
        Mesh size ``h`` of each rung [m or -]; pass ``1/N`` for node counts ``N`` (1D
        boundaries) or ``N**-0.5`` for 2D node counts so the slope is the order in ``h``.
    error : sequence of float
        Error at each rung (> 0).

    Returns
    -------
    float
        Slope ``p`` of ``log e = p log h + c``.

    Notes
    -----
    At least three rungs are required, as in scikit-fem's ``tests/test_convergence.py``.
    With an error :math:`e \\approx C h^p` (Roache, Verification and Validation in
    Computational Science and Engineering, 1998):

    .. math:: p = \\frac{d \\log e}{d \\log h}

    Examples
    --------
    >>> from pigfem.verify import observed_order
    >>> round(observed_order([0.1, 0.05, 0.025], [1e-2, 2.5e-3, 6.25e-4]), 6)
    2.0
    """
    h = np.asarray(resolution, dtype=float)
    e = np.asarray(error, dtype=float)
    if h.size < 3 or h.shape != e.shape:
        raise InputError("observed_order needs at least three (h, error) pairs of equal length")
    if np.any(h <= 0) or np.any(e <= 0) or not np.all(np.isfinite(e)):
        raise InputError("observed_order needs positive, finite h and errors")
    p, _ = np.polyfit(np.log(h), np.log(e), 1)
    return float(p)


def order_result(
    case: str,
    quantity: str,
    resolution: Sequence[float],
    error: Sequence[float],
    expected: float,
    tolerance: float,
    **extra: Any,
) -> Result:
    """A :class:`Result` for an observed convergence order (absolute error on the order).

    Passes when the fitted order is within ``tolerance`` of ``expected`` *or above it*
    (super-convergence is not a failure).

    Parameters
    ----------
    case, quantity : str
        As in :class:`~pigfem.verify.case.Result`.
    resolution, error : sequence of float
        As in :func:`observed_order` (mesh size [m or -], error > 0).
    expected : float
        Expected order [-].
    tolerance : float
        Accepted shortfall of the order [-].
    **extra
        Further :class:`~pigfem.verify.case.Result` fields.

    Examples
    --------
    A third-order ladder passes a second-order check:

    >>> from pigfem.verify import order_result
    >>> r = order_result("demo", "order [-]", [0.1, 0.05, 0.025], [1e-2, 1.3e-3, 1.6e-4], 2.0, 0.2)
    >>> r.passed, round(r.value, 2)
    (True, 2.98)
    """
    p = observed_order(resolution, error)
    res = compare(case, quantity, p, expected, tolerance, kind="abs", **extra)
    if p > expected and math.isfinite(p):
        res = Result(**{**asdict(res), "passed": True})
    return res


def richardson(fine: float, coarse: float, order: float, ratio: float = 2.0) -> float:
    """The Richardson extrapolation of two rungs to zero mesh size.

    Parameters
    ----------
    fine, coarse : float
        The quantity on the finer and on the coarser rung.
    order : float
        Convergence order ``p`` [-] (> 0), observed or expected.
    ratio : float
        Refinement ratio ``h_coarse / h_fine`` [-].

    Notes
    -----
    With :math:`f_h = f_\\infty + C h^p` (Roache 1998, Sec. 5.4):

    .. math:: f_\\infty = f_{fine} + \\frac{f_{fine} - f_{coarse}}{r^p - 1}

    Examples
    --------
    >>> from pigfem.verify import richardson
    >>> round(richardson(1.01, 1.04, 2.0), 12)  # 1 + 0.04 h^2 at h = 1 and 1/2
    1.0
    """
    if not (math.isfinite(order) and order > 0 and ratio > 1):
        raise InputError(f"richardson needs order > 0 and ratio > 1, got {order}, {ratio}")
    return float(fine + (fine - coarse) / (ratio**order - 1.0))
