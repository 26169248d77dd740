"""How a sweepable model declares itself: parameters with types and defaults, outputs, and
the shared parameter groups (disk geometry, elasticity) with their one input layer.

A :class:`Model` is a module-level point function with its declared parameters, checked
before any point runs (:meth:`Model.complete`). The registry of models is
:data:`pigfem.sweep.models.MODELS`.
"""

from __future__ import annotations

import inspect
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

from pigfem.core.constants import NU_THESIS
from pigfem.core.errors import InputError
from pigfem.core.inputs import MATERIAL_ALIASES, check_mu, material_name

__all__ = ["Model"]

_TYPES = {float: "number", int: "integer", bool: "boolean", str: "string"}
#: parameters that are Coulomb friction coefficients (range: pigfem.core.inputs.MU_MAX)
_FRICTION = ("mu", "mu_dry", "wall_mu")

# ---------------------------------------------------------------- shared parameter groups
_CODES = {"f": float, "i": int, "b": bool, "s": str}


def _decl(text: str) -> dict:
    """``{name: (type, default)}`` from ``"name:f name:i=3 name:b=False name:s=word"``
    (codes f float, i int, b bool, s str; no ``=``: no default)."""
    out = {}
    for tok in text.split():
        name, _, rest = tok.partition(":")
        code, eq, default = rest.partition("=")
        typ = _CODES[code]
        out[name] = (typ, (default == "True" if typ is bool else typ(default)) if eq else None)
    return out


def _outs(text: str) -> dict:
    """``{name: type}`` from ``"name:f name:b ..."``."""
    return {k: t for k, (t, _) in _decl(text).items()}


_DISK = _decl("disk:s rs:f ri:f t:f clamping:f chamfer:f edge_radius:f")
_ELASTIC = _decl(f"E:f shore:f nu:f={NU_THESIS}")


def _disk(p: Mapping):
    """The disk of a point (:func:`pigfem.core.inputs.disk_from`)."""
    from pigfem.core.inputs import disk_from

    geom = {k: p.get(k) for k in ("rs", "ri", "t", "clamping", "chamfer", "edge_radius")}
    return disk_from(p.get("disk"), **geom)


def _young(p: Mapping, model: str) -> float:
    """Young's modulus [Pa] of a point (:func:`pigfem.core.inputs.young_modulus`)."""
    from pigfem.core.inputs import young_modulus

    return young_modulus(E=p.get("E"), shore=p.get("shore"), disk=p.get("disk"), model=model)


def _accepted(target, options: Mapping) -> dict:
    """The ``options`` that ``target`` (a class or function) takes as keyword arguments."""
    try:
        sig = inspect.signature(target)
    except (TypeError, ValueError):
        return {}
    if any(q.kind is q.VAR_KEYWORD for q in sig.parameters.values()):
        return dict(options)
    return {k: v for k, v in options.items() if k in sig.parameters}


@dataclass(frozen=True)
class Model:
    """A sweepable model.

    Parameters
    ----------
    name : str
        Registry name used in a spec.
    fn : callable
        Module-level (picklable) ``fn(params: dict) -> dict`` of outputs (SI units).
    params : dict
        Parameter name -> ``(type, default)``; ``default`` None means not given.
    outputs : dict
        Output name -> type (``float``, ``int``, ``bool``).
    requires : tuple of tuple of str
        Each inner tuple needs at least one of its parameters set.
    choices : dict
        Parameter name -> allowed string values.
    description : str
        One line for listings.
    batch : str or None
        Parameter along which ``batch_fn`` continues one solution (spec ``batch = true``).
    batch_fn : callable or None
        Module-level ``batch_fn(list of params) -> list of (outputs or exception,
        runtime_s)`` for points that differ only in ``batch``.
    """

    name: str
    fn: Callable[[Mapping], dict]
    params: dict
    outputs: dict
    requires: tuple = ()
    choices: dict = field(default_factory=dict)
    description: str = ""
    batch: str | None = None
    batch_fn: Callable[[list], list] | None = None

    def complete(self, given: Mapping) -> dict:
        """``given`` with every declared parameter's default filled in (InputError on
        unknown names or wrong types)."""
        unknown = sorted(set(given) - set(self.params))
        if unknown:
            raise InputError(
                f"model {self.name!r} has no parameter(s) {unknown}; it takes "
                f"{sorted(self.params)}"
            )
        out = {}
        for name, (typ, default) in self.params.items():
            v = given.get(name, default)
            out[name] = None if v is None else _check_type(name, v, typ)
            if name in self.choices and v is not None and v not in self.choices[name]:
                raise InputError(f"{name} must be one of {self.choices[name]}, got {v!r}")
            if name in _FRICTION and v is not None:
                check_mu(v, name)  # the one physical range, before any point runs
            if name == "material" and v in MATERIAL_ALIASES:
                material_name(v)  # the deprecation message; the value stays for resume keys
        for group in self.requires:
            if all(out.get(k) is None for k in group):
                raise InputError(f"model {self.name!r} needs {' or '.join(group)}")
        return out


def _check_type(name: str, v, typ):
    if typ is float and isinstance(v, (int, float)) and not isinstance(v, bool):
        if not math.isfinite(v):
            raise InputError(f"{name} must be finite, got {v}")
        return float(v)
    if typ is int and isinstance(v, int) and not isinstance(v, bool):
        return v
    if typ in (bool, str) and isinstance(v, typ):
        return v
    raise InputError(f"{name} must be a {_TYPES[typ]}, got {v!r}")
