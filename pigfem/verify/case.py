"""Verification cases and their results: what a case checks, what it found, how it ran.

A verification case lives in ``verification/NAME.py`` and exposes ``CASE``, a
:class:`Case`. ``Case.run(level)`` calls the module's ``compute(level)`` and wraps what it
returns in a :class:`CaseRun` with the run time, catching any exception so a broken case is
reported, not fatal. Every rung of a resolution ladder is one :class:`Result` with its
``resolution``, ``dofs`` and ``runtime_s``, so the report can plot error against run time.
"""

from __future__ import annotations

import math
import time
import traceback
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from pigfem.core.errors import InputError, PigfemError

__all__ = [
    "LEVELS",
    "Case",
    "CaseRun",
    "Result",
    "StabilityEntry",
    "compare",
    "probe",
    "stability_summary",
    "timed",
]

#: verification levels: ``quick`` runs in CI and the tests, ``full`` in the report
LEVELS = ("quick", "full")


@dataclass(frozen=True)
class Result:
    """One verified quantity.

    Parameters
    ----------
    case : str
        Case name (the module name in ``verification/``).
    quantity : str
        What is compared, with its unit, e.g. ``"fwall [N/m]"``.
    value : float
        pigfem's value.
    reference : float
        The reference value (thesis, closed form, peer code).
    error : float
        Error of ``value`` against ``reference`` (relative unless ``error_kind`` says ``abs``).
    tolerance : float
        Largest accepted ``error``.
    passed : bool
        ``error <= tolerance`` (and finite).
    resolution : float or None
        Mesh parameter of a ladder rung (element size [m], node count, ...).
    dofs : int or None
        Unknowns of the rung.
    runtime_s : float
        Wall time of the computation behind ``value`` [s].
    source : str
        Where the reference comes from (``"thesis Table 5.1"``, ``"Lame closed form"``).
    error_kind : str
        ``"rel"`` or ``"abs"``.
    note : str
        One line on the comparison (why a difference is expected, ...).
    informational : bool
        A reported comparison, not a check: pigfem's value beside a thesis value that
        pigfem does not claim to reproduce (the ``note`` says why). ``passed`` still says
        whether it lies within ``tolerance``, but it does not decide the case's verdict.
    """

    case: str
    quantity: str
    value: float
    reference: float
    error: float
    tolerance: float
    passed: bool
    resolution: float | None = None
    dofs: int | None = None
    runtime_s: float = 0.0
    source: str = ""
    error_kind: str = "rel"
    note: str = ""
    informational: bool = False

    @property
    def verdict(self) -> str:
        """``pass`` / ``FAIL`` for checks, ``agrees`` / ``differs`` for comparisons."""
        if self.informational:
            return "agrees" if self.passed else "differs"
        return "pass" if self.passed else "FAIL"

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dictionary (NaN and inf become None)."""
        return {k: _json_number(v) for k, v in asdict(self).items()}

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> Result:
        """Inverse of :meth:`to_dict` (None numbers come back as NaN)."""
        nums = ("value", "reference", "error", "tolerance")
        return cls(**{k: (math.nan if k in nums and v is None else v) for k, v in d.items()})


def compare(
    case: str,
    quantity: str,
    value: float,
    reference: float,
    tolerance: float,
    *,
    kind: str = "rel",
    **extra: Any,
) -> Result:
    """Build a :class:`Result`, computing the error and the verdict.

    Parameters
    ----------
    case, quantity : str
        As in :class:`Result`.
    value, reference : float
        pigfem's value and the reference, in the unit ``quantity`` names.
    tolerance : float
        Largest accepted error (relative [-] for ``kind="rel"``, else in the unit of
        ``value``).
    kind : {"rel", "abs"}
        Relative error ``|v - ref| / |ref|`` or absolute ``|v - ref|``.
    **extra
        Further :class:`Result` fields (``resolution``, ``dofs``, ``runtime_s``, ``source``,
        ``note``).

    Notes
    -----
    .. math:: e_{rel} = \\frac{|v - v_{ref}|}{|v_{ref}|}, \\qquad e_{abs} = |v - v_{ref}|

    Examples
    --------
    >>> from pigfem.verify import compare
    >>> r = compare("demo", "fwall [N/m]", 411.0, 410.0, 0.01, source="thesis Table 5.1")
    >>> r.passed, round(r.error, 5), r.verdict
    (True, 0.00244, 'pass')
    """
    value = float(value)
    reference = float(reference)
    if kind == "rel":
        if reference == 0.0:
            raise InputError(f"{case}: relative error against a zero reference ({quantity})")
        error = abs(value - reference) / abs(reference)
    elif kind == "abs":
        error = abs(value - reference)
    else:
        raise InputError(f"error kind must be 'rel' or 'abs', got {kind!r}")
    passed = bool(math.isfinite(error) and error <= tolerance)
    return Result(
        case=case,
        quantity=quantity,
        value=value,
        reference=reference,
        error=error,
        tolerance=float(tolerance),
        passed=passed,
        error_kind=kind,
        **extra,
    )


@dataclass(frozen=True)
class StabilityEntry:
    """Outcome of one stiff or extreme input.

    ``outcome`` is ``"converged"`` (finite, sane output), ``"named error"`` (a pigfem error
    with its message) or ``"failed"`` (an unexpected exception, a NaN, or an insane value).
    """

    model: str
    inputs: str
    outcome: str
    detail: str
    iterations: int | None
    runtime_s: float

    @property
    def ok(self) -> bool:
        """Converged or stopped with a named error: both are acceptable outcomes."""
        return self.outcome in ("converged", "named error")

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dictionary (NaN and inf become None)."""
        return {k: _json_number(v) for k, v in asdict(self).items()}

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> StabilityEntry:
        """Inverse of :meth:`to_dict`."""
        return cls(**d)


def probe(
    model: str,
    inputs: str,
    fn: Callable[[], Any],
    sane: Callable[[Any], bool] | None = None,
    describe: Callable[[Any], str] | None = None,
    iterations: Callable[[Any], int | None] | None = None,
) -> StabilityEntry:
    """Run ``fn`` and classify its outcome for the stability matrix.

    Parameters
    ----------
    model : str
        Model name (``"analytical"``, ``"ehl"``, ...).
    inputs : str
        Short description of the extreme input.
    fn : callable
        Computes the model's output.
    sane : callable, optional
        Returns True when the output is physically sane; finiteness of every number in the
        output is always checked.
    describe, iterations : callable, optional
        Turn the output into a one-line detail and an iteration count.

    Examples
    --------
    A negative modulus stops the wall force model with a named error, an accepted outcome:

    >>> from pigfem.analytical import wall_force
    >>> from pigfem.core import get_disk
    >>> from pigfem.verify import probe
    >>> e = probe("analytical", "E = -1 Pa", lambda: wall_force(
    ...     get_disk("bh-53"), 1.0, E=-1.0, nu=0.45, mu=0.3))
    >>> e.outcome, e.ok
    ('named error', True)
    """
    t0 = time.perf_counter()
    try:
        out = fn()
    except PigfemError as exc:
        return StabilityEntry(
            model, inputs, "named error", f"{type(exc).__name__}: {exc}", None, _since(t0)
        )
    except Exception as exc:  # an unexpected failure is exactly what the matrix reports
        return StabilityEntry(
            model, inputs, "failed", f"{type(exc).__name__}: {exc}", None, _since(t0)
        )
    dt = _since(t0)
    its = iterations(out) if iterations else None
    detail = describe(out) if describe else ""
    if not _all_finite(out):
        return StabilityEntry(model, inputs, "failed", "non-finite output " + detail, its, dt)
    if sane is not None and not sane(out):
        return StabilityEntry(model, inputs, "failed", "insane output " + detail, its, dt)
    return StabilityEntry(model, inputs, "converged", detail, its, dt)


@dataclass(frozen=True)
class CaseRun:
    """Everything one run of a case produced.

    ``series`` holds JSON-ready named curves for the case's figures, e.g.
    ``{"stribeck": {"lubrication": [...], "mu": [...]}}``; ``error`` is the message of an
    exception the case raised (then ``results`` is empty and the run counts as failed).
    """

    case: str
    level: str
    results: tuple[Result, ...]
    runtime_s: float
    series: Mapping[str, Mapping[str, Any]] = field(default_factory=dict)
    stability: tuple[StabilityEntry, ...] = ()
    error: str | None = None

    @property
    def passed(self) -> bool:
        """No exception, at least one check, every check and stability entry acceptable."""
        checks = [r for r in self.results if not r.informational]
        return (
            self.error is None
            and len(checks) > 0
            and all(r.passed and math.isfinite(r.error) for r in checks)
            and all(s.ok for s in self.stability)
        )

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dictionary of the run, its results and stability entries."""
        return {
            "case": self.case,
            "level": self.level,
            "passed": self.passed,
            "runtime_s": self.runtime_s,
            "error": self.error,
            "results": [r.to_dict() for r in self.results],
            "stability": [s.to_dict() for s in self.stability],
            "series": _jsonable(self.series),
        }

    @classmethod
    def from_dict(cls, d: Mapping[str, Any]) -> CaseRun:
        """Rebuild a run from :meth:`to_dict` output (the report's cache)."""
        return cls(
            case=d["case"],
            level=d["level"],
            results=tuple(Result.from_dict(r) for r in d["results"]),
            runtime_s=d["runtime_s"],
            series=d.get("series", {}),
            stability=tuple(StabilityEntry.from_dict(s) for s in d.get("stability", ())),
            error=d.get("error"),
        )


@dataclass(frozen=True)
class Case:
    """A verification case.

    Parameters
    ----------
    name : str
        Identifier, the module name in ``verification/``.
    title : str
        One line: what is checked.
    source : str
        Where the reference comes from (thesis section, closed form, peer code).
    description : str
        What the case checks and why, a short paragraph for the report.
    tolerance_reason : str
        Why the tolerances are what they are.
    compute : callable
        ``compute(level) -> iterable of Result`` or a dict with keys ``results`` and
        optionally ``series`` and ``stability``. It must load and compute only what it needs.
    ladders : mapping, optional
        The resolution ladder per level (documentation for the report).
    figures : callable, optional
        ``figures(run: CaseRun, outdir: pathlib.Path) -> list of Path``; matplotlib only,
        called by the report.

    Examples
    --------
    >>> from pigfem.verify import Case, compare
    >>> def compute(level):
    ...     return [compare("demo", "sum [-]", 2 + 2, 4.0, 0.0)]
    >>> case = Case("demo", "2 + 2", "arithmetic", "Adds two numbers.", "exact", compute)
    >>> run = case.run("quick")
    >>> run.passed, run.results[0].verdict, run.error
    (True, 'pass', None)
    """

    name: str
    title: str
    source: str
    description: str
    tolerance_reason: str
    compute: Callable[[str], Any]
    ladders: Mapping[str, Any] = field(default_factory=dict)
    figures: Callable[..., list] | None = None

    def run(self, level: str = "quick") -> CaseRun:
        """Run the case at ``level``; an exception becomes a failed :class:`CaseRun`."""
        if level not in LEVELS:
            raise InputError(f"level must be one of {LEVELS}, got {level!r}")
        t0 = time.perf_counter()
        try:
            out = self.compute(level)
            if isinstance(out, Mapping):
                results = tuple(out.get("results", ()))
                series = dict(out.get("series", {}))
                stability = tuple(out.get("stability", ()))
            else:
                results, series, stability = tuple(out), {}, ()
        except Exception as exc:  # reported in the run, never fatal to the report
            msg = f"{type(exc).__name__}: {exc}"
            tb = traceback.format_exc(limit=3)
            return CaseRun(self.name, level, (), _since(t0), {"traceback": {"text": tb}}, (), msg)
        return CaseRun(self.name, level, results, _since(t0), series, stability)


def stability_summary(
    case: str,
    entries: Sequence[StabilityEntry],
    source: str,
    quantity: str = "entries converged or stopped with a named error [fraction]",
) -> Result:
    """The check of a stability matrix: the fraction of acceptable entries must be 1.

    Parameters
    ----------
    case : str
        Case name.
    entries : sequence of StabilityEntry
        The matrix, from :func:`probe`.
    source : str
        Where the matrix comes from.
    quantity : str
        What an acceptable entry is, with the unit ``[fraction]``.

    Examples
    --------
    >>> from pigfem.verify import probe, stability_summary
    >>> entries = [probe("demo", "x = 2", lambda: 2.0)]
    >>> r = stability_summary("demo", entries, "a demo")
    >>> r.value, r.passed, r.note
    (1.0, True, '1 of 1 converged, 0 named errors')
    """
    ok = sum(e.ok for e in entries)
    conv = sum(e.outcome == "converged" for e in entries)
    return compare(
        case,
        quantity,
        ok / len(entries),
        1.0,
        0.0,
        kind="abs",
        source=source,
        note=f"{conv} of {len(entries)} converged, {ok - conv} named errors",
    )


def timed(fn: Callable[..., Any], *args: Any, **kwargs: Any) -> tuple[Any, float]:
    """Call ``fn`` and return ``(result, wall time [s])``.

    Examples
    --------
    >>> from pigfem.verify import timed
    >>> out, seconds = timed(sum, [1, 2, 3])
    >>> out, seconds >= 0.0
    (6, True)
    """
    t0 = time.perf_counter()
    out = fn(*args, **kwargs)
    return out, _since(t0)


def _since(t0: float) -> float:
    return time.perf_counter() - t0


def _json_number(v: Any) -> Any:
    if isinstance(v, (float, np.floating)):
        v = float(v)
        return v if math.isfinite(v) else None
    if isinstance(v, np.integer):
        return int(v)
    if isinstance(v, np.bool_):
        return bool(v)
    return v


def _jsonable(obj: Any) -> Any:
    if isinstance(obj, Mapping):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, np.ndarray):
        return _jsonable(obj.tolist())
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    return _json_number(obj)


def _all_finite(obj: Any) -> bool:
    if isinstance(obj, (bool, np.bool_, str)) or obj is None:
        return True
    if isinstance(obj, (int, float, np.number)):
        return bool(np.isfinite(obj))
    if isinstance(obj, np.ndarray):
        return bool(np.all(np.isfinite(obj))) if obj.dtype.kind in "fc" else True
    if isinstance(obj, Mapping):
        return all(_all_finite(v) for v in obj.values())
    if isinstance(obj, (list, tuple)):
        return all(_all_finite(v) for v in obj)
    if hasattr(obj, "__dataclass_fields__"):
        return all(_all_finite(getattr(obj, f)) for f in obj.__dataclass_fields__)
    return True
