"""argparse value types of the command line: numbers in their physical range, named in errors.

Each type turns the text of one flag into a value or raises ``argparse.ArgumentTypeError``
with the flag's name and the range it must lie in, so that a bad input is one line before
any work starts. The ranges are the bounds of the models (named constants with a reason).
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable

from pigfem.core.errors import InputError

__all__ = [
    "MAX_CORRECTION",
    "MAX_FWALL",
    "MAX_KS",
    "MAX_LENGTH",
    "MAX_PRESSURE",
    "MAX_ROUGHNESS",
    "MAX_SPEED",
    "MAX_VISCOSITY",
    "correction_value",
    "finite",
    "length",
    "mu_value",
    "positive",
    "whole",
]


def finite(name: str, lo: float | None = None, hi: float | None = None) -> Callable:
    """argparse type: a finite float, optionally within ``[lo, hi]``, named in the error."""

    def conv(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}") from None
        if not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"{name} must be finite, got {text}")
        if (lo is not None and v < lo) or (hi is not None and v > hi):
            span = (
                f"lie in [{lo:g}, {hi:g}]"
                if lo is not None and hi is not None
                else (f">= {lo:g}" if lo is not None else f"<= {hi:g}")
            )
            raise argparse.ArgumentTypeError(f"{name} must {span}, got {text}")
        return v

    return conv


#: largest length any flag takes [m]: no sealing disk, pipe or test body of these models is
#: larger, and gmsh's and the models' arithmetic stay far from overflow below it
MAX_LENGTH = 100.0


def length(name: str) -> Callable[[str], float]:
    """argparse type: a length [m], finite, > 0 and at most :data:`MAX_LENGTH`."""
    pos = positive(name)

    def conv(text: str) -> float:
        v = pos(text)
        if v > MAX_LENGTH:
            raise argparse.ArgumentTypeError(
                f"{name} must be at most {MAX_LENGTH:g} m, got {text} (a length in metres)"
            )
        return v

    return conv


#: fastest pig, flow or sliding speed any flag takes [m/s]: the speed of sound in air; every
#: model here is incompressible or quasi-static far below it
MAX_SPEED = 340.0
#: largest pressure (drop) any flag takes [Pa]: 1000 bar, beyond any pipeline's pressure class
MAX_PRESSURE = 1.0e8
#: largest correction factor of the wall force model's modulus [-]: the thesis's is 1.45; a
#: model that needs ten times its modulus does not describe the disk
MAX_CORRECTION = 10.0
#: the largest wall force (line load) the lubrication flags take [N/m]: 1 MN per metre of
#: circumference, over 2000 times thesis Table 5.1's 410 N/m and beyond any elastomer
#: sealing disk
MAX_FWALL = 1.0e6
#: largest Greenwood-Williamson number Ks accepted [-]: real surfaces lie near 0.03-0.05
#: (Greenwood and Williamson, Proc. R. Soc. A 295, 1966); thesis Table 5.1 has 0.0115
MAX_KS = 1.0
#: roughest wall accepted [m]: a wall whose roughness sigma is above 1 mm is no sealing
#: surface (thesis Table 5.1: 6.7 um)
MAX_ROUGHNESS = 1e-3
#: most viscous lubricant accepted [Pa s]: above heavy bitumen (about 1e5)
MAX_VISCOSITY = 1e6


def positive(name: str, hi: float | None = None) -> Callable[[str], float]:
    """argparse type: a finite float > 0 (and <= ``hi``), with the flag's name in the error."""

    def conv(text: str) -> float:
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} must be a number, got {text!r}") from None
        if not v > 0:
            raise argparse.ArgumentTypeError(f"{name} must be > 0, got {text}")
        if not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"{name} must be finite, got {text}")
        if hi is not None and v > hi:
            raise argparse.ArgumentTypeError(f"{name} must be at most {hi:g}, got {text}")
        return v

    return conv


def whole(name: str, lo: int = 1, hi: int | None = None) -> Callable[[str], int]:
    """argparse type: a whole number in ``[lo, hi]``, with the flag's name in the error."""

    def conv(text: str) -> int:
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"{name} must be a whole number, got {text!r}"
            ) from None
        if v < lo or (hi is not None and v > hi):
            span = f">= {lo}" if hi is None else f"in [{lo}, {hi}]"
            raise argparse.ArgumentTypeError(f"{name} must be {span}, got {v}")
        return v

    return conv


def mu_value(name: str = "--mu") -> Callable[[str], float]:
    """argparse type: a friction coefficient in the one physical range of
    :func:`pigfem.core.inputs.check_mu`."""
    from pigfem.core.inputs import check_mu

    def conv(text: str) -> float:
        try:
            return check_mu(float(text), name)
        except (ValueError, InputError) as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None

    return conv


def correction_value(text: str):
    """argparse type of ``--correction``: ``thesis``, ``derived`` or a factor > 0."""
    if text in ("thesis", "derived"):
        return text
    try:
        return positive("--correction", MAX_CORRECTION)(text)
    except argparse.ArgumentTypeError:
        raise argparse.ArgumentTypeError(
            f"--correction must be thesis, derived or a number > 0, got {text!r}"
        ) from None
