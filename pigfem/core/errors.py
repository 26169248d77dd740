"""Named errors of pigfem.

Every failure a user can cause or meet is one of these, so the CLI can print one line and
exit non-zero instead of a traceback, and so no solver ever returns a silent NaN.
"""

from __future__ import annotations

__all__ = [
    "CacheWarning",
    "ConvergenceError",
    "GeometryError",
    "InputError",
    "NotCompressiveError",
    "PigfemError",
]


class PigfemError(Exception):
    """Base class of every error pigfem raises on purpose."""


class InputError(PigfemError, ValueError):
    """A parameter is outside the range a model can take (negative thickness, nu >= 0.5, ...)."""


class GeometryError(InputError):
    """A geometry cannot be built or meshed (``ri >= rp``, a degenerate element, ...)."""


class ConvergenceError(PigfemError, RuntimeError):
    """A solver did not converge.

    Parameters
    ----------
    message : str
        What was tried and how it failed.
    last_converged : float or None
        The last converged load level (load factor, oversize in %, speed in m/s, ... as the
        solver names it in ``message``); ``None`` when nothing converged.
    history : sequence of float, optional
        Residual norms of the failed attempt, for diagnosis.
    """

    def __init__(self, message: str, last_converged=None, history=()):
        #: the message without the last-converged suffix, for wrapping in outer solvers
        self.reason = message
        if last_converged is not None:
            message = f"{message} (last converged: {last_converged:.6g})"
        super().__init__(message)
        self.last_converged = last_converged
        self.history = tuple(history)


class NotCompressiveError(InputError):
    """The inputs give a state whose wall force is not compressive (``fwall <= 0``): the disk
    would pull on the pipe wall (e.g. a pressure drop that bends it away from the wall)."""


class CacheWarning(UserWarning):
    """A cache entry was damaged or foreign and is rebuilt (the result is unaffected)."""
