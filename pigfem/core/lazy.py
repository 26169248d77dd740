"""Lazy re-exports for subpackages whose modules import heavy dependencies.

A subpackage's ``__init__`` names its public API in ``__all__`` and where each name lives;
the module behind a name is imported on first access only, so ``import pigfem.fem`` (or a
verification case that needs one name) loads only what it uses (PEP 562).
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping

__all__ = ["lazy_exports"]


def lazy_exports(
    package: str, where: Mapping[str, str]
) -> tuple[list[str], Callable[[str], object], Callable[[], list[str]]]:
    """``__all__``, ``__getattr__`` and ``__dir__`` for a package with lazy re-exports.

    Parameters
    ----------
    package : str
        The package's dotted name (``__name__`` of its ``__init__``).
    where : mapping
        ``{public name: submodule name}``, the submodule relative to ``package``.

    Returns
    -------
    tuple
        ``(__all__, __getattr__, __dir__)`` to bind at module level.

    Examples
    --------
    >>> all_, getattr_, dir_ = lazy_exports("pigfem.analytical", {"wall_force": "wall"})
    >>> getattr_("wall_force").__name__
    'wall_force'
    """
    names = sorted(where)

    def __getattr__(name: str) -> object:
        try:
            module = where[name]
        except KeyError:
            raise AttributeError(f"module {package!r} has no attribute {name!r}") from None
        return getattr(importlib.import_module(f"{package}.{module}"), name)

    def __dir__() -> list[str]:
        return names

    return names, __getattr__, __dir__
