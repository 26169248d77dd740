"""Boundary conditions and loads of a solid problem, each a small frozen record.

:class:`~pigfem.fem.solid.SolidProblem` takes a tuple of these: prescribed displacements
(:class:`Fix`), rigid couplings (:class:`Couple`), point or ring loads (:class:`PointLoad`),
pressures (:class:`Pressure`, dead or follower), tractions (:class:`Traction`) and body
forces (:class:`BodyForce`). Every load scales with the load factor.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from pigfem.core.errors import InputError

__all__ = [
    "BodyForce",
    "Couple",
    "Fix",
    "PointLoad",
    "Pressure",
    "Traction",
    "component_index",
    "pair_field",
]

_COMPONENTS = {0: 0, 1: 1, "r": 0, "z": 1, "x": 0, "y": 1}


def component_index(component) -> int:
    """Index 0 or 1 of a displacement component given as 0, 1, "r", "z", "x" or "y"."""
    try:
        return _COMPONENTS[component]
    except (KeyError, TypeError):
        raise InputError(f"component must be one of 0, 1, r, z, x, y; got {component!r}") from None


@dataclass(frozen=True)
class Fix:
    """Prescribed displacement component [m] on a boundary, at a node or on a coupling.

    Exactly one of ``boundary`` (physical group name or facet indices), ``point`` ((r, z) of a
    node [m]) or ``coupling`` (name of a :class:`Couple`) selects the DOFs. ``value`` is a
    number [m] or ``value(x) -> array`` of the DOF coordinates ``x`` (2, n); with
    ``ramp=True`` it is multiplied by the load factor (displacement-driven loading).
    """

    component: Any
    value: float | Callable = 0.0
    boundary: Any = None
    point: Sequence[float] | None = None
    coupling: str | None = None
    ramp: bool = False


@dataclass(frozen=True)
class Couple:
    """Rigid coupling of one displacement component over a boundary (one shared unknown)."""

    name: str
    boundary: Any
    component: Any


@dataclass(frozen=True)
class PointLoad:
    """Force on a node or a coupling [N/rad axisymmetric (a ring load), N/m plane strain]."""

    component: Any
    value: float
    point: Sequence[float] | None = None
    coupling: str | None = None


@dataclass(frozen=True)
class Pressure:
    """Pressure [Pa] on a boundary, acting against the outward normal.

    ``follower=False``: dead load on the reference surface; ``True``: follows the deformed
    surface (a fluid pressure).
    """

    boundary: Any
    value: float
    follower: bool = False


@dataclass(frozen=True)
class Traction:
    """Dead traction per reference area [Pa]: a pair ``(t_0, t_1)`` or ``value(x)``."""

    boundary: Any
    value: Any


@dataclass(frozen=True)
class BodyForce:
    """Dead body force per reference volume [N/m^3]: a pair or ``value(x) -> (2, ...)``."""

    value: Any


def pair_field(value, x):
    """A constant pair ``(v_0, v_1)`` broadcast over quadrature points ``x`` (2, ...)."""
    v = np.asarray(value, dtype=float)
    if v.shape != (2,):
        raise InputError(f"a traction/body force needs two components, got {value!r}")
    return np.broadcast_to(v[:, None, None], (2, *x.shape[1:])) + 0.0 * x
