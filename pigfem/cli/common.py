"""Shared pieces of the command line: output, argument types, disk geometry flags."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Callable, Sequence

from pigfem.core.errors import InputError

__all__ = [
    "add_disk_flags",
    "add_material_flags",
    "disk_from_args",
    "emit",
    "format_table",
    "positive",
    "young_from_args",
]


def emit(args: argparse.Namespace, payload: dict, table: Callable[[], str]) -> None:
    """Print ``payload`` as JSON with ``--json``, else the readable ``table()``."""
    if getattr(args, "json", False):
        print(json.dumps(payload, indent=2, allow_nan=False))
    else:
        print(table())


def format_table(headers: Sequence[str], rows: Sequence[Sequence[object]]) -> str:
    """A plain aligned text table; floats with 4 significant digits."""

    def cell(v: object) -> str:
        if isinstance(v, float):
            return f"{v:.4g}"
        if isinstance(v, bool):
            return "yes" if v else "no"
        return str(v)

    cells = [[cell(v) for v in row] for row in rows]
    widths = [
        max(len(h), *(len(r[i]) for r in cells)) if cells else len(h)
        for i, h in enumerate(headers)
    ]
    lines = ["  ".join(h.rjust(w) for h, w in zip(headers, widths, strict=True))]
    lines.append("  ".join("-" * w for w in widths))
    lines += ["  ".join(c.rjust(w) for c, w in zip(r, widths, strict=True)) for r in cells]
    return "\n".join(lines)


def positive(name: str) -> Callable[[str], float]:
    """argparse type: a float > 0, with the flag's name in the error."""

    def conv(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}") from None
        if not v > 0:
            raise argparse.ArgumentTypeError(f"{name} must be > 0, got {text}")
        return v

    return conv


class _Parser(argparse.ArgumentParser):
    """argparse that reports bad usage as one line and exit code 2 (as argparse does)."""

    def error(self, message: str) -> None:  # pragma: no cover - exercised through the CLI
        print(f"pigfem: error: {message}", file=sys.stderr)
        raise SystemExit(2)


def add_disk_flags(p: argparse.ArgumentParser) -> None:
    """``--disk NAME`` plus geometry flags that override its fields."""
    g = p.add_argument_group("disk geometry (flags override --disk fields)")
    g.add_argument("--disk", default=None, help="thesis disk: bh-53, bh-62, bh-76, rosen-75, ...")
    g.add_argument("--rs", type=float, help="outer radius [m]")
    g.add_argument("--ri", type=float, help="inner radius [m]")
    g.add_argument("--thickness", type=float, help="thickness t [m]")
    g.add_argument("--clamping", type=float, help="clamping rate rp/rs [-]")
    g.add_argument("--chamfer", type=float, help="worn-edge chamfer length [m]")


def disk_from_args(args):
    """The sealing disk named by ``--disk`` and the geometry flags (through
    :func:`pigfem.core.inputs.disk_from`, as every front end)."""
    from pigfem.core.inputs import disk_from

    flags = {"rs": "--rs", "ri": "--ri", "t": "--thickness", "clamping": "--clamping"}
    over = {"rs": args.rs, "ri": args.ri, "t": args.thickness, "clamping": args.clamping}
    missing = [flags[k] for k, v in over.items() if v is None]
    if args.disk is None and missing:
        raise InputError(
            f"give --disk NAME or all of --rs --ri --thickness --clamping "
            f"(missing: {', '.join(missing)})"
        )
    return disk_from(args.disk, chamfer=args.chamfer, **over)


def add_material_flags(p: argparse.ArgumentParser, choices=None) -> None:
    """``--material`` with the one default and spelling of :mod:`pigfem.core.inputs`."""
    from pigfem.core.inputs import DEFAULT_MATERIAL, MATERIAL_ALIASES, MATERIALS

    names = tuple(MATERIALS if choices is None else choices)
    aliases = tuple(a for a, m in MATERIAL_ALIASES.items() if m in names)
    p.add_argument(
        "--material",
        default=DEFAULT_MATERIAL,
        choices=names + aliases,
        metavar="{" + ",".join(names) + "}",
        help=f"disk material (default {DEFAULT_MATERIAL})",
    )


def young_from_args(args, model: str) -> float:
    """``--E``, else the default of ``model``'s family
    (:func:`pigfem.core.inputs.young_modulus`)."""
    from pigfem.core.inputs import young_modulus

    if args.E is None and model == "analytical" and getattr(args, "disk", None) is None:
        raise InputError("give --E (Young's modulus in Pa) when no --disk is named")
    return young_modulus(E=args.E, disk=getattr(args, "disk", None), model=model)
