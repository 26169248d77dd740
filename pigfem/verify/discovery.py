"""Finding the verification cases, and the digest of pigfem's sources that keys caches.

The cases live in the project's ``verification/`` folder, one module per case, installed as
the package :data:`CASES_PACKAGE` (a pigfem-specific name, so it cannot clash with another
distribution's ``verification`` package). They are imported by name at run time: the
library never imports a case statically.
"""

from __future__ import annotations

import functools
import hashlib
import importlib
import pkgutil
from pathlib import Path

from pigfem.core.errors import InputError
from pigfem.verify.case import Case

__all__ = ["CASES_PACKAGE", "broken_case", "discover", "get_case", "source_digest"]

#: the installed package that holds the verification cases (the ``verification/`` folder)
CASES_PACKAGE = "pigfem_verification"


def discover(package: str = CASES_PACKAGE) -> dict[str, Case]:
    """Import every module of ``package`` and collect its ``CASE``, by name (sorted).

    Parameters
    ----------
    package : str
        Importable package holding one case module each (default :data:`CASES_PACKAGE`).

    Returns
    -------
    dict of str to Case

    Examples
    --------
    >>> from pigfem.verify import discover
    >>> cases = discover()
    >>> "shore_table_b1" in cases, "reynolds_slider" in cases
    (True, True)
    """
    pkg = importlib.import_module(package)
    cases: dict[str, Case] = {}
    for info in sorted(pkgutil.iter_modules(pkg.__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        try:
            mod = importlib.import_module(f"{package}.{info.name}")
        except Exception as exc:  # one broken module is one red row, not a dead command
            cases[info.name] = broken_case(info.name, exc)
            continue
        case = getattr(mod, "CASE", None)
        if isinstance(case, Case):
            cases[case.name] = case
    return cases


def broken_case(name: str, exc: BaseException) -> Case:
    """A stand-in :class:`Case` for a case module that fails to import: running it gives a
    failed run whose error is the import error, so the other cases still run.

    Parameters
    ----------
    name : str
        Module name of the case.
    exc : Exception
        What importing it raised.

    Examples
    --------
    >>> run = broken_case("demo", ImportError("no module named 'x'")).run("quick")
    >>> run.passed, run.error
    (False, "InputError: the case module does not import: ImportError: no module named 'x'")
    """
    why = f"the case module does not import: {type(exc).__name__}: {exc}"

    def compute(level: str):
        raise InputError(why)

    return Case(name, f"{name} (does not import)", "-", why, "-", compute)


def get_case(name: str, package: str = CASES_PACKAGE) -> Case:
    """Import one case by module name without importing the other cases.

    Parameters
    ----------
    name : str
        Module name of the case in ``package``.
    package : str
        Importable package of the cases (default :data:`CASES_PACKAGE`).

    Examples
    --------
    >>> from pigfem.verify import get_case
    >>> get_case("shore_table_b1").name
    'shore_table_b1'
    """
    if not name or not all(part.isidentifier() for part in name.split(".")) or "." in name:
        raise InputError(f"unknown verification case {name!r} (a case is a module name)")
    try:
        mod = importlib.import_module(f"{package}.{name}")
    except ModuleNotFoundError as exc:
        if exc.name == f"{package}.{name}":
            known = ", ".join(sorted(discover(package)))
            raise InputError(f"unknown verification case {name!r} (known: {known})") from None
        return broken_case(name, exc)
    except Exception as exc:  # the module exists but breaks on import: a red row
        return broken_case(name, exc)
    case = getattr(mod, "CASE", None)
    if not isinstance(case, Case):
        raise InputError(f"verification module {name!r} defines no CASE")
    return case


@functools.cache
def source_digest() -> str:
    """SHA-256 of every pigfem source file (names and bytes), read once per process.

    Cache keys of case runs and render scenes include it, so any change to the library
    invalidates them.
    """
    h = hashlib.sha256()
    for f in sorted(Path(__file__).resolve().parents[1].rglob("*.py")):
        h.update(f.name.encode())
        h.update(f.read_bytes())
    return h.hexdigest()
