"""Parameter sweeps on any ``concurrent.futures.Executor``: a process pool or a Dask cluster.

A sweep runs one registered model (:data:`pigfem.sweep.models.MODELS`: ``analytical``,
``pig``, ``ehl``, ``fem-tip``, ``fem-contact``) over a grid or a list of design points.
Every finished point is appended to a CSV file at once (flushed row by row), so a crash
loses at most the points in flight and a rerun skips the points already on disk (each
row carries a stable hash of the model name and the point's parameters). A point whose
model raises is recorded with ``status`` (the error type) and ``error`` (its message)
and the sweep goes on. Nothing is home-made for distribution: the default executor is a
local ``ProcessPoolExecutor`` (``spawn`` start method, BLAS/OpenMP threads pinned to one
per worker); ``dask.distributed.Client(...).get_executor()`` runs the same sweep on a
cluster (the ``dask`` extra; the workers need pigfem installed; Dask's nanny already pins
the BLAS threads of its workers to one). A script that runs the default pool needs the usual
``if __name__ == "__main__":`` guard of the ``spawn`` start method.

Spec format (TOML)
------------------
::

    model = "analytical"          # analytical | pig | ehl | fem-tip | fem-contact
    description = "Fcirc over oversize and clamping, BH disk"

    [fixed]                       # parameters shared by every point (SI units)
    disk = "bh-53"                # a thesis disk; rs, ri, t, clamping, chamfer override it
    E = 12.25e6
    nu = 0.45
    mu = 0.9

    [grid]                        # cartesian product, first axis slowest
    clamping = [0.5325, 0.6228, 0.76]
    oversize_pct = { start = 1.0, stop = 10.0, num = 10 }   # linspace; log = true: geomspace

    # [[points]]                  # and/or explicit design points; each is combined with
    # t = 0.013                   # the whole grid (points x grid)

    [output]
    file = "sweeps/analytical.csv"   # .csv (default) or .parquet; relative to the cwd

    [plot]                        # optional: chart axes for `pigfem sweep --plot`
    x = "oversize_pct"
    y = "clamping"
    z = "fcirc"

A parameter may be set in only one of ``[fixed]``, ``[grid]`` and a point. Unknown
models, parameters and keys, wrong types and empty sweeps raise ``InputError`` before
anything runs. The parameters of each model are the keys of its ``params`` in
:data:`~pigfem.sweep.models.MODELS` (``pigfem sweep --list-models`` prints them). Each row of
the output holds ``key``, every parameter of the model (defaults filled in, blank when
unset), the model's outputs, ``status`` (``ok`` or the error type), ``error`` and
``runtime_s`` [s]. A ``.parquet`` output needs pyarrow; its rows are streamed to the CSV
journal ``FILE.parquet.journal.csv`` (the resume record) and the Parquet file is written
from it when the sweep ends. An output file that is not this model's sweep file (a foreign
CSV, a Parquet file without its journal) is refused and left as it is; while a sweep
writes its file it holds a lock on it, so a second sweep on the same file stops at once
(:mod:`pigfem.sweep.store`). A sweep has at most
:data:`~pigfem.sweep.spec.MAX_POINTS` design points.
"""

from __future__ import annotations

import math
import os
import sys
import time
from collections.abc import Callable, Mapping
from concurrent import futures as cf
from dataclasses import dataclass
from pathlib import Path

from pigfem.core.errors import InputError, PigfemError
from pigfem.core.inputs import NONNEGATIVE_RESULTS
from pigfem.core.threads import single_threaded_children
from pigfem.sweep.executors import dask_executor, process_pool
from pigfem.sweep.plot import plot_sweep
from pigfem.sweep.spec import load_spec, parse_spec
from pigfem.sweep.store import CsvStore, columns_of, write_parquet

__all__ = [
    "SweepResult",
    "dask_executor",
    "load_spec",
    "parse_spec",
    "plot_sweep",
    "process_pool",
    "run_point",
    "run_sweep",
    "run_task",
]

#: BLAS and OpenMP thread variables pinned to 1 in the workers: the points are the
#: parallelism, and oversubscribed BLAS threads only slow each other down
#: error messages are cut to this many characters (and to one line) in the output file
ERROR_CHARS = 500
#: points kept submitted per worker: enough to keep workers busy, few enough to stop fast
IN_FLIGHT_PER_WORKER = 2


# ---------------------------------------------------------------- workers
def _result(outputs, runtime_s) -> dict:
    """A point's record from its outputs, or from the exception it raised."""
    if not isinstance(outputs, BaseException):
        outputs = dict(outputs)
        bad = [k for k, v in outputs.items() if isinstance(v, float) and not math.isfinite(v)]
        if bad:
            outputs = PigfemError(f"non-finite output(s) {bad}")
        else:
            neg = [
                k
                for k, v in outputs.items()
                if k in NONNEGATIVE_RESULTS and isinstance(v, (int, float)) and v < 0
            ]
            if neg:
                outputs = PigfemError(f"output(s) {neg} negative, not of their physical sign")
    if isinstance(outputs, BaseException):
        kind, msg = type(outputs).__name__, str(outputs) or repr(outputs)
        return {"outputs": {}, "status": kind, "error": msg, "runtime_s": runtime_s}
    return {"outputs": outputs, "status": "ok", "error": "", "runtime_s": runtime_s}


def run_point(fn: Callable[[Mapping], dict], params: Mapping) -> dict:
    """Run one design point in a worker; never raises for a model error.

    Returns
    -------
    dict
        ``outputs`` (dict), ``status`` (``"ok"`` or the exception type), ``error``
        (message), ``runtime_s`` [s].
    """
    t0 = time.perf_counter()
    try:
        out = fn(dict(params))
    except Exception as exc:
        out = exc
    return _result(out, time.perf_counter() - t0)


def run_task(fn: Callable, batch_fn: Callable | None, params: list) -> list[dict]:
    """Run a task of design points in a worker: one by one with ``fn``, or all along one
    path with ``batch_fn`` (see :class:`~pigfem.sweep.models.Model`); one record each."""
    if batch_fn is None or len(params) == 1:
        return [run_point(fn, p) for p in params]
    t0 = time.perf_counter()
    try:
        pairs = batch_fn([dict(p) for p in params])
    except Exception as exc:
        pairs = [(exc, (time.perf_counter() - t0) / len(params))] * len(params)
    return [_result(out, rt) for out, rt in pairs]


# ---------------------------------------------------------------- the sweep
@dataclass(frozen=True)
class SweepResult:
    """Outcome of :func:`run_sweep`.

    Attributes
    ----------
    model : str
    out : pathlib.Path
        The output file (CSV, or Parquet with its CSV journal beside it).
    rows : list of dict
        One row per design point in spec order (parameters, outputs, status, error,
        runtime_s; ``None`` where unset or failed).
    computed, skipped, failed : int
        Points run now, points found on disk, rows whose status is not ``ok``.
    runtime_s : float
        Wall time of this run [s].
    axes : list of str
        The varied parameters.
    """

    model: str
    out: Path
    rows: list
    computed: int
    skipped: int
    failed: int
    runtime_s: float
    axes: list

    def to_dict(self) -> dict:
        """JSON-ready summary and rows (SI units)."""
        return {
            "model": self.model,
            "out": str(self.out),
            "n_points": len(self.rows),
            "computed": self.computed,
            "skipped": self.skipped,
            "failed": self.failed,
            "runtime_s": self.runtime_s,
            "axes": self.axes,
            "rows": self.rows,
        }


def run_sweep(
    spec,
    *,
    executor: cf.Executor | None = None,
    workers: int | None = None,
    out=None,
    retry_failed: bool = False,
    progress: bool = True,
    in_flight: int | None = None,
    batch: bool | None = None,
) -> SweepResult:
    """Run a sweep, streaming each finished point to the output file.

    Parameters
    ----------
    spec : SweepSpec, mapping or path
        A parsed spec, a spec dictionary, or a TOML file.
    executor : concurrent.futures.Executor, optional
        Where the points run, e.g. ``Client(...).get_executor()``; default: a
        :func:`process_pool` of ``workers`` processes, shut down at the end.
    workers : int, optional
        Processes of the default pool (default ``os.cpu_count()``).
    out : path, optional
        Output file (``.csv`` or ``.parquet``); default: the spec's ``[output] file``,
        else ``sweep_<model>.csv`` in the working directory.
    retry_failed : bool
        Run again the points on disk whose status is not ``ok`` (default: skip them).
    progress : bool
        Show a tqdm progress bar on stderr.
    in_flight : int, optional
        Tasks submitted but not finished at any time (default: 2 per worker, or 64 with
        a foreign executor); a crash loses at most their points.
    batch : bool, optional
        Run points that differ only in the model's ``batch`` parameter as one task along
        one load path (default: the spec's ``batch``). Fewer load steps, less
        parallelism; the results agree with single points to the solver tolerance only.

    Returns
    -------
    SweepResult

    Raises
    ------
    InputError
        A bad spec, or an output file holding another model's columns.
    PigfemError
        The executor broke (a worker process died); rerunning resumes.
    KeyboardInterrupt
        Re-raised after the finished points are on disk and the pending ones cancelled.

    Examples
    --------
    A three-point analytical sweep on a one-thread executor into a temporary file; a rerun
    finds every point on disk:

    >>> import os
    >>> import tempfile
    >>> from concurrent.futures import ThreadPoolExecutor
    >>> from pigfem.sweep import run_sweep
    >>> spec = {"model": "analytical", "fixed": {"disk": "bh-53", "E": 12.25e6, "mu": 0.3},
    ...         "grid": {"oversize_pct": [1.0, 2.0, 4.0]}}
    >>> with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(1) as ex:
    ...     out = os.path.join(tmp, "sweep.csv")
    ...     res = run_sweep(spec, executor=ex, out=out, progress=False)
    ...     again = run_sweep(spec, executor=ex, out=out, progress=False)
    >>> res.computed, res.failed, [round(r["fwall"]) for r in res.rows], again.skipped
    (3, 0, [921, 1159, 1602], 3)
    """
    from tqdm import tqdm

    t0 = time.perf_counter()
    if isinstance(spec, (str, os.PathLike)):
        spec = load_spec(spec)
    elif isinstance(spec, Mapping):
        spec = parse_spec(spec)
    model = spec.model
    path = Path(out) if out is not None else (spec.out or Path(f"sweep_{model.name}.csv"))
    if path.suffix not in (".csv", ".parquet"):
        raise InputError(f"output file must end in .csv or .parquet, got {path}")
    parquet = path.suffix == ".parquet"
    journal = path.with_name(path.name + ".journal.csv") if parquet else path
    if parquet and path.exists() and not journal.exists():
        raise InputError(
            f"{path} exists without the sweep journal {journal.name} beside it (not a sweep "
            "file, or its journal was removed); pigfem leaves it as it is: give another "
            "output file or remove it"
        )
    if path.is_dir():
        raise InputError(f"the sweep output {path} is a folder; give a file name")
    if parquet:
        try:
            import pyarrow  # noqa: F401
        except ImportError:
            raise InputError("a .parquet output needs pyarrow; use a .csv file") from None
    points = dict(spec.points_list())  # a point listed twice runs once
    cols, types = columns_of(model)
    store = CsvStore(journal, cols, types)
    try:

        def done(key: str) -> bool:
            row = store.rows.get(key)
            return row is not None and (row["status"] == "ok" or not retry_failed)

        todo = [k for k in points if not done(k)]
        skipped = len(points) - len(todo)
        if todo:
            own = executor is None
            n_workers = workers or os.cpu_count() or 1
            window = in_flight or (IN_FLIGHT_PER_WORKER * n_workers if own else 64)
            with single_threaded_children():
                ex = process_pool(n_workers) if own else executor
            bar = tqdm(
                total=len(points),
                initial=skipped,
                desc=f"sweep {model.name}",
                unit="pt",
                disable=not progress,
                file=sys.stderr,
            )
            try:
                tasks = _tasks(model, points, todo, spec.batch if batch is None else batch)
                _drive(ex, model, points, tasks, store, bar, window)
            finally:
                bar.close()
                if own:
                    ex.shutdown(wait=True, cancel_futures=True)
        rows = [store.rows[k] for k in points]
        if parquet:
            # this sweep's points in spec order, then the other rows the journal holds; written
            # under the journal's lock, so two sweeps never interleave their Parquet files
            others = [r for k, r in store.rows.items() if k not in points]
            write_parquet(path, rows + others, cols)
    finally:
        store.close()
    return SweepResult(
        model=model.name,
        out=path,
        rows=rows,
        computed=len(todo),
        skipped=skipped,
        failed=sum(r["status"] != "ok" for r in rows),
        runtime_s=time.perf_counter() - t0,
        axes=spec.axes,
    )


def _tasks(model, points, todo, batch: bool) -> list[list[str]]:
    """Keys per task: single points, or the points that differ only in ``model.batch``."""
    if not batch or model.batch is None:
        return [[k] for k in todo]
    groups: dict[tuple, list] = {}
    for k in todo:
        sig = tuple((n, v) for n, v in points[k].items() if n != model.batch)
        groups.setdefault(sig, []).append(k)
    return list(groups.values())


def _drive(ex, model, points, tasks, store, bar, window) -> None:
    """Keep ``window`` tasks in flight; record each point as its task returns."""
    queue = iter(tasks)
    pending: dict[cf.Future, list] = {}
    batch_fn = model.batch_fn
    failed = 0

    def refill() -> None:
        for keys in queue:
            try:
                args = (model.fn, batch_fn, [points[k] for k in keys])
                pending[ex.submit(run_task, *args)] = keys
            except cf.BrokenExecutor as exc:
                raise PigfemError(f"the executor broke ({exc}); rerun to resume") from exc
            if len(pending) >= window:
                return

    try:
        refill()
        while pending:
            finished, _ = cf.wait(pending, return_when=cf.FIRST_COMPLETED)
            for fut in finished:
                keys = pending.pop(fut)
                exc = fut.exception()
                if isinstance(exc, cf.BrokenExecutor):
                    raise PigfemError(
                        f"the executor broke ({exc}): a worker died (memory? a crash in "
                        "native code?); rerun to resume from the points on disk"
                    ) from exc
                if exc is not None and not isinstance(exc, Exception):
                    raise exc  # KeyboardInterrupt / SystemExit from a point: stop the sweep
                # an executor error fails the task's points (e.g. dask's KilledWorker)
                results = [_result(exc, None)] * len(keys) if exc else fut.result()
                for key, res in zip(keys, results, strict=True):
                    error = " ".join(str(res["error"]).split())[:ERROR_CHARS]
                    row = {"key": key, **points[key], **res["outputs"]}
                    row.update(status=res["status"], error=error, runtime_s=res["runtime_s"])
                    store.append(row)
                    failed += res["status"] != "ok"
                bar.update(len(keys))
                if failed:
                    bar.set_postfix(failed=failed)
            refill()
    finally:
        for fut in pending:
            fut.cancel()
