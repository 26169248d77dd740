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

from pigfem.cli import analytical, bem, ehl, fem, flow, sweep, verify
from pigfem.cli.common import _Parser
from pigfem.core.errors import InputError, PigfemError

__all__ = ["build_parser", "main"]


def _one_line_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """Warnings to users as one line, without the source location."""
    kind = "deprecated" if issubclass(category, FutureWarning) else category.__name__
    print(f"pigfem: {kind}: {message}", file=sys.stderr)


_REGISTRY: list[Callable] = [
    verify.add_verify,
    analytical.add_wall_force,
    analytical.add_shore,
    fem.add_mesh,
    flow.add_pig,
    flow.add_bypass,
    ehl.add_ehl,
    ehl.add_stribeck,
    sweep.add_sweep,
    verify.add_report,
    bem.add_bem,
    fem.add_disk,
    fem.add_correction,
    verify.add_render,
    verify.add_bench,
    fem.add_hertz,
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
    try:
        with warnings.catch_warnings():
            warnings.showwarning = _one_line_warning
            return int(args.func(args) or 0)
    except PigfemError as exc:
        kind = "input error" if isinstance(exc, InputError) else type(exc).__name__
        print(f"pigfem: {kind}: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("pigfem: interrupted", file=sys.stderr)
        return 130
