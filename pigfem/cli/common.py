"""Shared pieces of the command line: output, argument types, disk geometry flags."""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path

from pigfem.cli.types import (
    MAX_CORRECTION,
    MAX_LENGTH,
    MAX_PRESSURE,
    MAX_SPEED,
    correction_value,
    finite,
    length,
    mu_value,
    positive,
    whole,
)
from pigfem.core.errors import InputError, PigfemError

__all__ = [
    "MAX_CORRECTION",
    "MAX_LENGTH",
    "MAX_PRESSURE",
    "MAX_SPEED",
    "DefaultsFormatter",
    "add_correction_flag",
    "add_disk_flags",
    "add_material_flags",
    "analytical_young",
    "assumed",
    "assumed_line",
    "bad_numbers",
    "check_output",
    "correction_value",
    "disk_from_args",
    "emit",
    "finite",
    "format_table",
    "length",
    "mu_value",
    "positive",
    "whole",
    "young_from_args",
]


def bad_numbers(obj, path: str = "") -> Iterator[tuple[str, float, str]]:
    """``(field, value, why)`` of each number in ``obj`` that is not finite, or negative in
    a field of :data:`pigfem.core.inputs.NONNEGATIVE_RESULTS` (nested dicts and lists too)."""
    from pigfem.core.inputs import NONNEGATIVE_RESULTS

    if isinstance(obj, dict):
        for k, v in obj.items():
            key = str(k)
            sub = f"{path}.{key}" if path else key
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                if not math.isfinite(v):
                    yield sub, v, "is not finite"
                elif key in NONNEGATIVE_RESULTS and v < 0:
                    yield sub, v, "is negative"
            else:
                yield from bad_numbers(v, sub)
    elif isinstance(obj, (list, tuple)):
        for i, v in enumerate(obj):
            sub = f"{path}[{i}]"
            if isinstance(v, float) and not math.isfinite(v):
                yield sub, v, "is not finite"
            elif not isinstance(v, (int, float, str, bool)) and v is not None:
                yield from bad_numbers(v, sub)


def emit(args: argparse.Namespace, payload: dict, table: Callable[[], str]) -> None:
    """Print ``payload`` as JSON with ``--json``, else the readable ``table()``.

    Raises
    ------
    PigfemError
        When a number of ``payload`` is not finite or not of its physical sign
        (:func:`bad_numbers`): such a result is never printed, as JSON or as a table.
    """
    bad = next(bad_numbers(payload), None)
    if bad is not None:
        field, value, why = bad
        raise PigfemError(
            f"the result {field} = {value:g} {why}: the inputs lie outside the range the "
            "model can describe"
        )
    if getattr(args, "json", False):
        print(json.dumps(payload, indent=2, allow_nan=False))
    else:
        print(table())


def check_output(path, flag: str, suffixes: Sequence[str] | None = None) -> Path:
    """An output file path checked before any work starts; its missing folders are made.

    Parameters
    ----------
    path : str or path-like
        The file the command will write.
    flag : str
        The option that named it (``"--out"``), for the message.
    suffixes : sequence of str, optional
        Accepted suffixes (``(".png",)``), lower case with the dot.

    Raises
    ------
    InputError
        For a wrong suffix, a directory in its place, a file in the way of its folder, or
        a folder that cannot be written.
    """
    p = Path(path)
    if suffixes is not None and not any(p.name.lower().endswith(s) for s in suffixes):
        shown = " or ".join(suffixes)
        if len(suffixes) > 6:
            shown = ", ".join(suffixes[:4]) + f" or another of {len(suffixes)}"
        raise InputError(f"{flag} must end in {shown}, got {str(path)!r}")
    if p.is_dir():
        raise InputError(f"{flag} {str(path)!r} is a folder; give a file name")
    _check_folder(p.parent, flag, str(path))
    if p.exists() and not os.access(p, os.W_OK):
        raise InputError(f"{flag} {str(path)!r} is not writable")
    return p


def check_folder(path, flag: str) -> Path:
    """An output folder checked (and made) before any work starts; see :func:`check_output`."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise InputError(f"{flag} {str(path)!r} is a file, not a folder")
    _check_folder(p, flag, str(path))
    return p


def _check_folder(folder: Path, flag: str, shown: str) -> None:
    folder = Path(folder) if str(folder) else Path(".")
    up = folder
    while not up.exists() and up != up.parent:
        up = up.parent
    if not up.is_dir():
        raise InputError(f"{flag} {shown!r}: {str(up)!r} is a file, not a folder")
    if not os.access(up, os.W_OK | os.X_OK):
        raise InputError(f"{flag} {shown!r}: the folder {str(up)!r} is not writable")
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"{flag} {shown!r}: cannot make its folder ({exc.strerror})") from None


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


#: what argparse takes for a negative number: with e-notation (``-1e5``), which argparse's
#: own pattern (``-1``, ``-1.5``) misreads as an option
_NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


class DefaultsFormatter(argparse.ArgumentDefaultsHelpFormatter):
    """``--help`` shows every default: argparse's ``(default: ...)`` where the help text
    does not already say it, and not for flags that are off or values that are unset."""

    def _get_help_string(self, action):
        text = action.help or ""
        if "default" in text or action.default in (None, False, argparse.SUPPRESS):
            return text
        if not action.option_strings and action.nargs not in ("?", "*"):
            return text
        return text + " (default: %(default)s)"


class _Parser(argparse.ArgumentParser):
    """argparse that reports bad usage as one line and exit code 2 (as argparse does), and
    reads ``-1e5`` as a number."""

    def __init__(self, *args, **kwargs):
        # every default in --help (DefaultsFormatter)
        kwargs.setdefault("formatter_class", DefaultsFormatter)
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = _NEGATIVE_NUMBER

    def error(self, message: str) -> None:  # pragma: no cover - exercised through the CLI
        print(f"pigfem: error: {' '.join(message.split())}", file=sys.stderr)
        raise SystemExit(2)


#: how each model measures the oversize [%] it is given (thesis Ch. 3: delta = rs / r - 1)
OVERSIZE_DEFINITIONS = {
    "analytical": "rs / r_pipe - 1 (free disk radius over pipe radius)",
    "outermost": "rs / r_pipe - 1, r_pipe reached by the outermost rim point",
    "load_point": "rs / r_pipe - 1, r_pipe reached by the loaded rim point (thesis)",
    "contact": "rs / r_pipe - 1, rigid pipe wall at r_pipe",
}


def assumed(disk=None, disk_name: str | None = None, **fields) -> dict:
    """What a command assumed, defaults included: ``inputs`` in ``--json`` (SI units) and
    the header of the table (:func:`assumed_line`). Fields left ``None`` are left out.

    Typical fields: ``material``, ``E`` [Pa], ``E_source``, ``nu``, ``mu``, ``load``,
    ``oversize_definition``, ``mesh``.
    """
    out: dict = {}
    if disk is not None:
        out["disk"] = {
            "name": disk_name or "custom",
            "rs": disk.rs,
            "ri": disk.ri,
            "t": disk.t,
            "clamping": disk.clamping,
            "chamfer": disk.chamfer,
            "edge_radius": disk.edge_radius,
        }
    out.update({k: v for k, v in fields.items() if v is not None})
    return out


def assumed_line(inputs: dict) -> str:
    """The header line of a table output: what the numbers below it assumed."""
    parts = []
    d = inputs.get("disk")
    if d:
        parts.append(
            f"disk {d['name']} (rs {d['rs']:.4g} m, ri {d['ri']:.4g} m, t {d['t']:.4g} m, "
            f"clamping {d['clamping']:.4g}, chamfer {d['chamfer']:.4g} m"
            + (f", edge radius {d['edge_radius']:.4g} m" if d.get("edge_radius") else "")
            + ")"
        )
    for k, v in inputs.items():
        if k in ("disk", "E_source"):
            continue
        if k == "correction":
            c = v["factor"]
            parts.append(f"correction {v['choice']}" + (f" C {c:g} ({v['applied']})" if c else ""))
            continue
        if k == "E":
            src = f" ({inputs['E_source']})" if inputs.get("E_source") else ""
            parts.append(f"E {v / 1e6:.4g} MPa{src}")
        elif isinstance(v, float):
            parts.append(f"{k} {v:g}")
        else:
            parts.append(f"{k.replace('_', ' ')}: {v}")
    import textwrap

    return textwrap.fill(
        "assumed: " + "; ".join(parts),
        width=99,
        subsequent_indent="  ",
        break_long_words=False,
        break_on_hyphens=False,
    )


def add_disk_flags(p: argparse.ArgumentParser) -> None:
    """``--disk NAME`` plus geometry flags that override its fields."""
    g = p.add_argument_group("disk geometry (flags override --disk fields)")
    g.add_argument("--disk", default=None, help="thesis disk: bh-53, bh-62, bh-76, rosen-75, ...")
    # finite here; signs and sizes are the disk's to check (GeometryError, in its words)
    g.add_argument("--rs", type=finite("--rs"), help="outer radius [m]")
    g.add_argument("--ri", type=finite("--ri"), help="inner radius [m]")
    g.add_argument("--thickness", type=finite("--thickness"), help="thickness t [m]")
    g.add_argument("--clamping", type=finite("--clamping"), help="clamping rate rp/rs [-]")
    g.add_argument("--chamfer", type=finite("--chamfer"), help="worn-edge chamfer length [m]")
    g.add_argument(
        "--edge-radius",
        type=finite("--edge-radius"),
        help="radius of the rounded front rim corner [m] (finite element models only)",
    )


def disk_from_args(args):
    """The sealing disk named by ``--disk`` and the geometry flags (through
    :func:`pigfem.core.inputs.disk_from`, as every front end)."""
    from pigfem.core.inputs import disk_from

    flags = {"rs": "--rs", "ri": "--ri", "t": "--thickness", "clamping": "--clamping"}
    over = {"rs": args.rs, "ri": args.ri, "t": args.thickness, "clamping": args.clamping}
    for k, v in over.items():
        if k != "clamping" and v is not None and v > MAX_LENGTH:
            raise InputError(f"{flags[k]} must be at most {MAX_LENGTH:g} m, got {v:g} m")
    missing = [flags[k] for k, v in over.items() if v is None]
    if args.disk is None and missing:
        raise InputError(
            f"give --disk NAME or all of --rs --ri --thickness --clamping "
            f"(missing: {', '.join(missing)})"
        )
    return disk_from(args.disk, chamfer=args.chamfer, edge_radius=args.edge_radius, **over)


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


def add_correction_flag(p: argparse.ArgumentParser) -> None:
    """``--correction``: which FE/analytical correction factor the analytical model uses."""
    p.add_argument(
        "--correction",
        type=correction_value,
        default="thesis",
        metavar="thesis|derived|C",
        help="thesis: a Baker Hughes disk's E_fit = 1.45 x 12.25 MPa (thesis Table 4.1); "
        "derived: pigfem's own factor for the disk (Hencky FEM, pigfem correction) in "
        "place of 1.45; a number C: the disk's E_fit (or --E) with the force times C "
        "(default: thesis)",
    )


def analytical_young(args, disk) -> tuple[float, float, dict]:
    """Young's modulus [Pa] of the analytical model, the force factor Cor [-] and what
    was used (``correction`` in ``inputs``), from ``--E``, ``--disk`` and ``--correction``.

    Raises
    ------
    InputError
        ``derived`` with ``--E`` or for a disk without a derived factor.
    """
    from pigfem.core.constants import CORRECTION_THESIS, E_THESIS
    from pigfem.core.inputs import young_modulus

    choice = getattr(args, "correction", "thesis")
    name = getattr(args, "disk", None)
    if not isinstance(choice, str):  # a number: the force times it, E as by default
        E = young_from_args(args, "analytical")
        src = "--E" if args.E is not None else f"E_fit of {name} (thesis Table 4.1)"
        return (
            E,
            float(choice),
            {"choice": "given", "factor": float(choice), "applied": "force x C", "E_source": src},
        )
    if args.E is not None:
        if choice == "derived":
            raise InputError(
                "--correction derived replaces the 1.45 in a disk's E_fit: leave out --E, "
                "or give the factor as a number"
            )
        return (
            float(args.E),
            1.0,
            {"choice": "none", "factor": None, "applied": "none (--E given)", "E_source": "--E"},
        )
    E = young_from_args(args, "analytical")
    if abs(E / (CORRECTION_THESIS * E_THESIS) - 1) > 1e-12:  # a measured E_fit (Rosen)
        if choice == "derived":
            young_modulus(disk=name, correction=1.0)  # raises: no factor in a measured E_fit
        return (
            E,
            1.0,
            {
                "choice": "none",
                "factor": None,
                "applied": "none",
                "E_source": f"measured E_fit of {name} (thesis Table 4.1)",
            },
        )
    if choice == "thesis":
        return (
            E,
            1.0,
            {
                "choice": "thesis",
                "factor": CORRECTION_THESIS,
                "applied": "E_fit = C x 12.25 MPa",
                "E_source": f"E_fit = {CORRECTION_THESIS} x 12.25 MPa (thesis)",
            },
        )
    from pigfem.studies.correction import derived_factor

    factor = derived_factor(disk.clamping, disk.t)
    return (
        young_modulus(disk=name, correction=factor),
        1.0,
        {
            "choice": "derived",
            "factor": factor,
            "applied": "E_fit = C x 12.25 MPa",
            "E_source": f"E_fit = {factor} x 12.25 MPa (pigfem's derived C, Hencky FEM)",
        },
    )


def young_from_args(args, model: str) -> float:
    """``--E``, else the default of ``model``'s family
    (:func:`pigfem.core.inputs.young_modulus`)."""
    from pigfem.core.inputs import young_modulus

    if args.E is None and model == "analytical" and getattr(args, "disk", None) is None:
        raise InputError("give --E (Young's modulus in Pa) when no --disk is named")
    return young_modulus(E=args.E, disk=getattr(args, "disk", None), model=model)
