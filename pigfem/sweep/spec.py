"""Sweep specs: parsing and validating the TOML spec, expanding it into design points.

:func:`parse_spec` turns a spec (format in :mod:`pigfem.sweep.run`) into a :class:`SweepSpec`
whose :meth:`SweepSpec.points_list` are complete parameter dicts (defaults filled in), each
with a stable key (:func:`point_key`) by which a rerun finds the points already on disk.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from pigfem.core.errors import InputError
from pigfem.sweep.models import MODELS, Model, get_model

__all__ = ["KEY_LENGTH", "SweepSpec", "load_spec", "parse_spec", "point_key"]

#: digits of the sha256 of a point kept as its key (64 bits: no collision in any sweep)
KEY_LENGTH = 16
#: grid axes given as ``{start, stop, num}`` may not ask for more points than this
MAX_AXIS_POINTS = 100_000
#: design points of one sweep at most: each costs about 2 kB of memory before it runs and
#: a millisecond (analytical) to seconds (FEM) of work; a larger study is split in specs
MAX_POINTS = 100_000


def point_key(model: str, params: Mapping) -> str:
    """Stable key of a design point: sha256 of the model name and its set parameters.

    Integers and floats of equal value hash alike (``1`` and ``1.0``), ``None`` entries are
    left out, and the key does not depend on the order of the parameters.

    Parameters
    ----------
    model : str
        Model name.
    params : mapping
        The point's parameters (SI units, as the model takes them).

    Returns
    -------
    str
        The first :data:`KEY_LENGTH` hex digits of the SHA-256.

    Examples
    --------
    >>> from pigfem.sweep.spec import point_key
    >>> a = point_key("analytical", {"oversize_pct": 2, "mu": 0.3, "dp": None})
    >>> a == point_key("analytical", {"mu": 0.3, "oversize_pct": 2.0}), len(a)
    (True, 16)
    """

    def norm(v):
        return float(v) if isinstance(v, int) and not isinstance(v, bool) else v

    canon = {k: norm(v) for k, v in params.items() if v is not None}
    text = json.dumps({"model": model, "params": canon}, sort_keys=True, allow_nan=False)
    return hashlib.sha256(text.encode()).hexdigest()[:KEY_LENGTH]


# ---------------------------------------------------------------- the spec
@dataclass(frozen=True)
class SweepSpec:
    """A parsed sweep spec.

    Attributes
    ----------
    model : Model
    fixed : dict
        Parameters shared by every point.
    grid : dict
        Axis name -> list of values (cartesian product, first axis slowest).
    points : tuple of dict
        Explicit design points (each combined with the whole grid).
    out : pathlib.Path or None
        Output file (``.csv`` or ``.parquet``).
    plot : dict
        Optional ``x``, ``y``, ``z`` names for ``pigfem sweep --plot``.
    description : str
    batch : bool
        Run the points that differ only in the model's ``batch`` parameter (``oversize_pct``
        of the FEM models) as one load path in one task.
    """

    model: Model
    fixed: dict
    grid: dict
    points: tuple = ()
    out: Path | None = None
    plot: dict = field(default_factory=dict)
    description: str = ""
    batch: bool = False

    @property
    def axes(self) -> list[str]:
        """Names of the varied parameters: grid axes, then those the points vary."""
        names = list(self.grid)
        for pt in self.points:
            names += [k for k in pt if k not in names]
        return names

    def points_list(self) -> list[tuple[str, dict]]:
        """Every design point as ``(key, complete parameters)``, in spec order."""
        axes = list(self.grid)
        combos = list(itertools.product(*(self.grid[a] for a in axes)))
        out = []
        for base in self.points or ({},):
            for combo in combos:
                given = {**self.fixed, **base, **dict(zip(axes, combo, strict=True))}
                params = self.model.complete(given)
                out.append((point_key(self.model.name, params), params))
        return out


def _axis(name: str, values) -> list:
    if isinstance(values, list):
        if not values:
            raise InputError(f"grid axis {name!r} is empty")
        return values
    if isinstance(values, dict):
        extra = set(values) - {"start", "stop", "num", "log"}
        if extra or not {"start", "stop", "num"} <= set(values):
            raise InputError(
                f"grid axis {name!r}: give a list or {{start, stop, num[, log]}}, got {values}"
            )
        a, b, n, log = values["start"], values["stop"], values["num"], values.get("log", False)
        if not isinstance(n, int) or isinstance(n, bool) or not 1 <= n <= MAX_AXIS_POINTS:
            raise InputError(f"grid axis {name!r}: num must be an integer in [1, 1e5], got {n}")
        for v in (a, b):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise InputError(f"grid axis {name!r}: start/stop must be numbers, got {v!r}")
        if log and not (a > 0 and b > 0):
            raise InputError(f"grid axis {name!r}: a log axis needs start, stop > 0")
        if n == 1:
            return [float(a)]
        if log:
            la, lb = math.log(a), math.log(b)
            return [math.exp(la + (lb - la) * i / (n - 1)) for i in range(n)]
        return [a + (b - a) * i / (n - 1) for i in range(n)]
    raise InputError(f"grid axis {name!r}: give a list or {{start, stop, num}}, got {values!r}")


def parse_spec(data: Mapping, base: Path | None = None) -> SweepSpec:
    """Validate a spec dictionary (as read from TOML) into a :class:`SweepSpec`.

    Parameters
    ----------
    data : mapping
        ``model``, optional ``description``, tables ``fixed``, ``grid``, ``output``,
        ``plot`` and an array of tables ``points``.
    base : pathlib.Path, optional
        Unused for paths (relative output paths are relative to the working directory);
        named in error messages.

    Raises
    ------
    InputError
        Unknown keys, an unknown model or parameter, a wrong type, an empty sweep, a
        parameter given twice, or a first point the model cannot take.

    Examples
    --------
    The analytical wall force model of the Baker Hughes disk at three oversizes [%]:

    >>> from pigfem.sweep import parse_spec
    >>> spec = parse_spec({
    ...     "model": "analytical",
    ...     "fixed": {"disk": "bh-53", "E": 12.25e6, "mu": 0.3},
    ...     "grid": {"oversize_pct": {"start": 1.0, "stop": 3.0, "num": 3}},
    ... })
    >>> spec.model.name, spec.axes, [p["oversize_pct"] for _, p in spec.points_list()]
    ('analytical', ['oversize_pct'], [1.0, 2.0, 3.0])
    """
    where = f" in {base}" if base else ""
    allowed = {"model", "description", "batch", "fixed", "grid", "points", "output", "plot"}
    unknown = sorted(set(data) - allowed)
    if unknown:
        raise InputError(f"unknown spec key(s) {unknown}{where}; allowed: {sorted(allowed)}")
    if "model" not in data:
        raise InputError(f"the spec needs model = NAME{where} (one of {', '.join(MODELS)})")
    model = get_model(data["model"])
    batch = data.get("batch", False)
    if not isinstance(batch, bool):
        raise InputError(f"batch must be true or false, got {batch!r}{where}")
    if batch and model.batch is None:
        raise InputError(f"model {model.name!r} cannot batch points along a load path{where}")
    fixed = _table(data, "fixed", where)
    grid = {k: _axis(k, v) for k, v in _table(data, "grid", where).items()}
    points = data.get("points", [])
    if not isinstance(points, list) or not all(isinstance(p, dict) for p in points):
        raise InputError(f"points must be an array of tables ([[points]]){where}")
    if not grid and not points:
        raise InputError(f"the spec needs a [grid] with axes or [[points]]{where}")
    for i, pt in enumerate(points):
        clash = sorted((set(pt) & set(fixed)) | (set(pt) & set(grid)))
        if clash:
            raise InputError(f"point {i} sets {clash}, which [fixed] or [grid] also set{where}")
    clash = sorted(set(grid) & set(fixed))
    if clash:
        raise InputError(f"{clash} set both in [fixed] and in [grid]{where}")
    output = _table(data, "output", where)
    bad = sorted(set(output) - {"file"})
    if bad:
        raise InputError(f"unknown [output] key(s) {bad}{where}; allowed: ['file']")
    if "file" in output and not isinstance(output["file"], str):
        raise InputError(f"[output] file must be a file name, got {output['file']!r}{where}")
    out = Path(output["file"]) if "file" in output else None
    if out is not None and out.suffix not in (".csv", ".parquet"):
        raise InputError(f"output file must end in .csv or .parquet, got {out}")
    plot = _table(data, "plot", where)
    bad = sorted(set(plot) - {"x", "y", "z"})
    if bad:
        raise InputError(f"unknown [plot] key(s) {bad}{where}; allowed: x, y, z")
    for k, v in plot.items():
        if not isinstance(v, str):
            raise InputError(f"[plot] {k} must be a parameter or output name, got {v!r}{where}")
    if not isinstance(data.get("description", ""), str):
        raise InputError(f"description must be a string{where}")
    n_points = math.prod(len(v) for v in grid.values()) * max(1, len(points))
    if n_points > MAX_POINTS:
        sizes = " x ".join(str(len(v)) for v in grid.values())
        raise InputError(
            f"the sweep has {n_points:.3g} design points ({sizes} grid"
            f"{f' x {len(points)} points' if points else ''}), more than {MAX_POINTS:,}; "
            f"split it into smaller sweeps{where}"
        )
    spec = SweepSpec(
        model=model,
        fixed=dict(fixed),
        grid=grid,
        points=tuple(dict(p) for p in points),
        out=out,
        plot=dict(plot),
        description=str(data.get("description", "")),
        batch=batch,
    )
    for name in plot.values():
        if name not in model.params and name not in model.outputs:
            raise InputError(f"[plot] names {name!r}, not a parameter or output of {model.name}")
    # names, types and required parameters: every point with the first grid values,
    # every grid value with the first point
    first = {k: v[0] for k, v in grid.items()}
    base = spec.points[0] if spec.points else {}
    trials = [(f"point {i}: ", {**fixed, **pt, **first}) for i, pt in enumerate(spec.points)]
    trials += [(f"{k} = {v!r}: ", {**fixed, **base, **first, k: v}) for k in grid for v in grid[k]]
    for label, given in trials or [("", {**fixed, **first})]:
        try:
            model.complete(given)
        except InputError as exc:
            raise InputError(f"{label}{exc}{where}") from None
    return spec


def _table(data: Mapping, name: str, where: str) -> dict:
    t = data.get(name, {})
    if not isinstance(t, dict):
        raise InputError(f"[{name}] must be a table{where}")
    return t


def load_spec(path) -> SweepSpec:
    """Read and validate a TOML sweep spec (InputError on a missing file or bad TOML)."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError(f"sweep spec {path} not found") from None
    except IsADirectoryError:
        raise InputError(f"sweep spec {path} is a folder, not a TOML file") from None
    except UnicodeDecodeError:
        raise InputError(f"sweep spec {path} is not a text (TOML) file") from None
    except OSError as exc:
        raise InputError(f"cannot read the sweep spec {path}: {exc.strerror}") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"sweep spec {path} is not valid TOML: {exc}") from None
    return parse_spec(data, path)
