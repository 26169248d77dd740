"""The ``pigfem`` command line.

Every subcommand has ``--json`` (SI units, snake_case keys) and prints a readable table
otherwise. A :class:`~pigfem.core.errors.PigfemError` becomes one line on stderr and exit code 2;
a failed verification exits with 1. Each subcommand is a pair ``add_NAME(subparsers)`` /
``run_NAME(args)`` in the module of its model family; ``run_NAME`` imports its model lazily,
so ``pigfem shore`` never loads gmsh or scikit-fem.
"""

from __future__ import annotations

import argparse
import sys
import warnings
from collections.abc import Callable, Sequence

from pigfem.cli import (
    analytical,
    bem,
    buckling,
    ehl,
    fe_ehl,
    fem,
    flow,
    studies,
    sweep,
    verify,
)
from pigfem.cli.common import _Parser
from pigfem.core.errors import InputError, PigfemError

__all__ = ["build_parser", "main"]


def _one_line_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """Warnings to users as one line, without the source location."""
    kind = "deprecated" if issubclass(category, FutureWarning) else category.__name__
    print(f"pigfem: {kind}: {message}", file=sys.stderr)


#: the subcommands in the order ``--help`` lists them: models, studies, reports, tools
_REGISTRY: list[Callable] = [
    analytical.add_wall_force,
    analytical.add_shore,
    fem.add_disk,
    fem.add_hertz,
    ehl.add_ehl,
    ehl.add_stribeck,
    fe_ehl.add_fe_ehl,
    bem.add_bem,
    buckling.add_buckling,
    flow.add_pig,
    flow.add_bypass,
    studies.add_correction,
    sweep.add_sweep,
    verify.add_verify,
    verify.add_report,
    verify.add_render,
    fem.add_mesh,
    verify.add_bench,
]


def build_parser() -> argparse.ArgumentParser:
    """The full ``pigfem`` parser."""
    from pigfem import __version__

    parser = _Parser(
        prog="pigfem",
        description="Verified simulation of pipeline-pig sealing disks.",
    )
    parser.add_argument("--version", action="version", version=f"pigfem {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for add in _REGISTRY:
        add(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; returns the exit code (0 ok, 1 failed verification, 2 bad input)."""
    parser = build_parser()
    args = parser.parse_args(argv)
    # numerical RuntimeWarnings (overflow, invalid value) are held back: after a named
    # error only its one line is shown; after success each distinct one is shown once
    held: list[tuple] = []

    def show(message, category, *rest, **kw) -> None:
        if issubclass(category, RuntimeWarning):
            if (str(message), category) not in held:
                held.append((str(message), category))
        else:
            _one_line_warning(message, category, *rest, **kw)

    try:
        with warnings.catch_warnings():
            warnings.showwarning = show
            code = int(args.func(args) or 0)
        for message, category in held:
            _one_line_warning(message, category, "", 0)
        return code
    except PigfemError as exc:
        kind = "input error" if isinstance(exc, InputError) else type(exc).__name__
        print(f"pigfem: {kind}: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    except (OverflowError, FloatingPointError, MemoryError) as exc:
        # the last guard of a model that does not yet bound an input: still one line
        what = " ".join(str(exc).split()) or "out of memory"
        print(
            f"pigfem: input error: an input is too large for the model ({type(exc).__name__}: "
            f"{what})",
            file=sys.stderr,
        )
        return 2
    except KeyboardInterrupt:
        print("pigfem: interrupted", file=sys.stderr)
        return 130
