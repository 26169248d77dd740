"""Stribeck curve of the Winkler-EHL model (thesis Fig. 5.7): continuation in speed, plot."""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from pigfem.core.errors import ConvergenceError, InputError
from pigfem.lubrication.footprint import EHLParams

__all__ = ["StribeckCurve", "plot_stribeck", "stribeck"]


@dataclass(frozen=True)
class StribeckCurve:
    """Friction against the lubrication parameter ``eta u / Fwall`` (Fig. 5.7); arrays."""

    speed: np.ndarray
    lubrication: np.ndarray
    mu: np.ndarray
    mu_asperity: np.ndarray
    mu_fluid: np.ndarray
    film_height_mean: np.ndarray
    film_height_min: np.ndarray
    force_conservation: np.ndarray
    iterations: np.ndarray
    mu_dry: float
    runtime_s: float

    #: the per-speed arrays (the other fields are scalars)
    ARRAYS = (
        "speed",
        "lubrication",
        "mu",
        "mu_asperity",
        "mu_fluid",
        "film_height_mean",
        "film_height_min",
        "force_conservation",
        "iterations",
    )

    def to_dict(self) -> dict:
        """JSON-ready lists (SI units)."""
        out = {k: np.asarray(getattr(self, k)).tolist() for k in self.ARRAYS}
        out.update(mu_dry=self.mu_dry, runtime_s=self.runtime_s)
        return out

    @classmethod
    def from_arrays(cls, arrays, *, mu_dry: float, runtime_s: float = 0.0) -> StribeckCurve:
        """A curve from the lists of :meth:`to_dict` (a stored series) and its scalars.

        Parameters
        ----------
        arrays : mapping
            The :attr:`ARRAYS` by name (other keys are ignored).
        mu_dry : float
            Dry friction coefficient [-].
        runtime_s : float
            Run time of the curve [s].
        """
        return cls(
            **{k: np.asarray(arrays[k]) for k in cls.ARRAYS}, mu_dry=mu_dry, runtime_s=runtime_s
        )


def stribeck(
    params: EHLParams | None = None, speeds=None, *, n_nodes: int = 400, rtol: float | None = None
) -> StribeckCurve:
    """Stribeck curve by continuation from slow to fast.

    Parameters
    ----------
    params : EHLParams, optional
        Model inputs (default Table 5.1).
    speeds : array_like, optional
        Increasing pig speeds [m/s] (default 50 points from 1e-3 to 1e2, five decades).
    n_nodes : int
        Mesh size (nodes of the :func:`~pigfem.lubrication.footprint.graded_mesh`).
    rtol : float, optional
        Relative residual per point (default :data:`pigfem.lubrication.ehl.RTOL`).

    Returns
    -------
    StribeckCurve

    Notes
    -----
    Each point starts from the previous one; a point that fails from there falls back to
    :func:`solve_ehl`'s own starts and continuation. Lubrication parameter (Fig. 5.7):

    .. math:: \\Lambda = \\eta u / F_{wall}\\quad [\\mathrm{m}]

    Examples
    --------
    Three speeds of thesis Table 5.1's contact on a coarse mesh: the friction falls as the
    film builds up.

    >>> import numpy as np
    >>> from pigfem.lubrication import stribeck
    >>> curve = stribeck(speeds=[0.1, 1.0, 10.0], n_nodes=100)
    >>> [round(v, 2) for v in curve.mu.tolist()], bool(np.all(np.diff(curve.mu) < 0))
    ([1.03, 1.02, 0.96], True)
    """
    from pigfem.lubrication.ehl import RTOL, film_height_mean, solve_ehl

    rtol = RTOL if rtol is None else rtol
    params = params or EHLParams()
    speeds = np.logspace(-3, 2, 50) if speeds is None else np.asarray(speeds, dtype=float)
    if speeds.ndim != 1 or speeds.size < 2 or np.any(np.diff(speeds) <= 0):
        raise InputError("speeds must be a strictly increasing 1D array of >= 2 values")
    t0 = time.perf_counter()
    rows = []
    prev = None
    for u in speeds:
        try:
            sol = solve_ehl(
                params, u, n_nodes=n_nodes, rtol=rtol, initial=prev, continuation=prev is None
            )
        except ConvergenceError:
            sol = solve_ehl(params, u, n_nodes=n_nodes, rtol=rtol)
        prev = sol
        rows.append(
            (
                sol.mu,
                sol.friction_asperity / params.fwall,
                sol.friction_fluid / params.fwall,
                film_height_mean(sol),
                sol.film_height_min,
                sol.force_conservation,
                sol.iterations,
            )
        )
    a = np.array(rows)
    return StribeckCurve(
        speeds,
        params.eta * speeds / params.fwall,
        a[:, 0],
        a[:, 1],
        a[:, 2],
        a[:, 3],
        a[:, 4],
        a[:, 5],
        a[:, 6].astype(int),
        params.mu_dry,
        time.perf_counter() - t0,
    )


def plot_stribeck(curve: StribeckCurve, path, *, title: str | None = None):
    """Log-log plot of ``mu`` (total, asperity, fluid) against ``eta u / Fwall``; returns path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4.2))
    lam = curve.lubrication
    ax.loglog(lam, curve.mu, "k-", label="mu (pigfem)")
    ax.loglog(lam, curve.mu_asperity, "b--", label="asperity part")
    fluid = np.where(curve.mu_fluid > 0, curve.mu_fluid, np.nan)
    ax.loglog(lam, fluid, "g:", label="fluid part")
    ax.axhline(curve.mu_dry, color="r", lw=0.8, label="mu dry")
    ax.set_xlabel("lubrication parameter eta u / Fwall [m]")
    ax.set_ylabel("coefficient of friction mu [-]")
    ax.set_title(title or "Winkler-EHL Stribeck curve")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
