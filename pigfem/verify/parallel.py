"""Running independent verification cases in worker processes, in a deterministic order.

The cases share nothing at run time, so they run side by side in a
``concurrent.futures.ProcessPoolExecutor``. Workers start with the ``spawn`` method (gmsh and
threaded BLAS do not survive a ``fork``) and with one BLAS/OpenMP thread each: the cases are
the parallelism, and oversubscribed BLAS threads only slow each other down. A worker imports
its case by name, runs it and sends back ``CaseRun.to_dict()``, a plain JSON-ready dictionary;
the parent rebuilds the :class:`~pigfem.verify.case.CaseRun`. The runs come back in the order
of the names asked for, whatever order they finished in, and with the same values as a serial
run in this process, with one exception: where a case calls a dense LAPACK solve (the BEM
cases), a serial run with a multithreaded BLAS sums in another order than a single-threaded
worker, and values differ in the last digits (below 1e-9 relative at the quick level;
the verdicts do not change). A serial run with ``OPENBLAS_NUM_THREADS=1`` matches a pooled
run bit for bit.

A worker process that dies (a crash in native code, the kernel's out-of-memory killer) breaks
the whole pool. The runs that finished before are kept; the cases still unfinished are rerun
one at a time, each in a fresh one-worker pool, so a case that kills its worker again is
recorded as a failed run with the error message, and the parent survives it.
"""

from __future__ import annotations

import multiprocessing
import os
import time
from collections.abc import Callable, Mapping, Sequence
from concurrent import futures as cf
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from pigfem.core.errors import InputError
from pigfem.core.threads import single_threaded_children
from pigfem.verify.case import LEVELS, CaseRun
from pigfem.verify.discovery import get_case

__all__ = ["run_parallel"]

#: thread-count variables of OpenBLAS, MKL, OpenMP and numexpr, pinned to 1 in the workers

#: ``progress(run, running)``: see :func:`run_parallel`
Progress = Callable[[CaseRun | None, list[str]], None]


def run_parallel(
    names: Sequence[str],
    level: str,
    workers: int | None = None,
    progress: Progress | None = None,
    expected_s: Mapping[str, float] | None = None,
) -> list[CaseRun]:
    """Run verification cases in worker processes and return their runs in input order.

    Parameters
    ----------
    names : sequence of str
        Case names (module names in ``verification/``); a name may repeat, each occurrence
        is one run.
    level : {"quick", "full"}
        Verification level.
    workers : int, optional
        Worker processes (default ``os.cpu_count()``), never more than there are cases.
        With one worker (or one case) the cases run in this process, one after the other,
        with no pool.
    progress : callable, optional
        ``progress(run, running)`` is called once per finished case in the order they
        finish, with its :class:`~pigfem.verify.case.CaseRun`, and with ``run=None`` when
        cases start without one finishing (before the first case, and before each rerun
        after a worker died); ``running`` lists the names of the cases running at that
        moment, oldest first. It is called in this process.
    expected_s : mapping of str to float, optional
        Expected run time [s] per case name (e.g. from a previous run). The slowest cases
        are started first, so that a long case does not start last and keep one worker busy
        while the others idle; cases without an estimate start before all others, since
        they may be slow. Only the scheduling depends on it, never the result.

    Returns
    -------
    list of CaseRun
        One run per name, in the order of ``names``. A case that raises is a failed run
        (as :meth:`~pigfem.verify.case.Case.run` makes it); a case whose worker process
        died is a failed run whose ``error`` says so.

    Raises
    ------
    InputError
        For an unknown level or case name, or ``workers < 1``, before any case runs.

    Notes
    -----
    The workers are spawned, so they import the main module of the calling program again:
    a script that runs cases with more than one worker needs the usual
    ``if __name__ == "__main__":`` guard around its own work. Each worker pays for its own
    imports (numpy, scipy, scikit-fem, gmsh: about a second), so the pool pays off only for
    cases that take longer than that.

    Examples
    --------
    >>> from pigfem.verify.parallel import run_parallel
    >>> runs = run_parallel(["shore_table_b1"], "quick", workers=1)
    >>> [r.passed for r in runs]
    [True]
    """
    if level not in LEVELS:
        raise InputError(f"level must be one of {LEVELS}, got {level!r}")
    if workers is not None and workers < 1:
        raise InputError(f"workers must be >= 1, got {workers}")
    names = list(names)
    # every name is imported here first, so a typo fails at once and not in a worker
    for name in dict.fromkeys(names):
        get_case(name)
    n_workers = min(workers or os.cpu_count() or 1, len(names))
    if n_workers <= 1:
        return _run_here(names, level, progress)
    return _run_pool(names, level, n_workers, progress, expected_s or {})


def _run_here(names: list[str], level: str, progress: Progress | None) -> list[CaseRun]:
    """The serial path: in this process, in order, as ``Case.run`` does it."""
    runs = []
    if progress is not None and names:
        progress(None, names[:1])
    for i, name in enumerate(names):
        run = get_case(name).run(level)
        runs.append(run)
        if progress is not None:
            progress(run, names[i + 1 : i + 2])
    return runs


def _run_pool(
    names: list[str],
    level: str,
    n_workers: int,
    progress: Progress | None,
    expected_s: Mapping[str, float],
) -> list[CaseRun]:
    # slowest first; a stable sort keeps the input order among equal estimates
    order = sorted(range(len(names)), key=lambda i: -expected_s.get(names[i], float("inf")))
    done: dict[int, CaseRun] = {}
    # the pool runs its queue first in, first out: the oldest unfinished are the running ones
    unfinished = list(order)

    def running() -> list[str]:
        return [names[i] for i in unfinished[:n_workers]]

    if progress is not None:
        progress(None, running())
    lost: list[int] = []
    with _pool(n_workers) as pool:
        # the workers are spawned by the submissions, so only these need the pinned threads
        with single_threaded_children():
            futs = {pool.submit(_work, names[i], level): i for i in order}
        try:
            for fut in cf.as_completed(futs):
                i = futs[fut]
                unfinished.remove(i)
                try:
                    run = _collect(fut, names[i], level)
                except BrokenProcessPool:
                    # a dead worker fails every unfinished future alike, so which case
                    # killed it is unknown here; the runs that finished before still
                    # arrive through this loop and are kept
                    lost.append(i)
                    continue
                done[i] = run
                if progress is not None:
                    progress(run, running())
        except BaseException:
            # an interrupt: drop the queued cases instead of waiting for all of them
            pool.shutdown(wait=True, cancel_futures=True)
            raise
    if lost:
        _rerun_isolated(names, level, sorted(lost, key=order.index), done, progress)
    return [done[i] for i in range(len(names))]


def _rerun_isolated(
    names: list[str],
    level: str,
    todo: list[int],
    done: dict[int, CaseRun],
    progress: Progress | None,
) -> None:
    """Rerun the cases ``todo`` one at a time after a worker died, filling ``done``.

    Each case runs alone in a one-worker pool, so a case that kills its worker again is
    known for sure; only that pool is replaced, and the parent is never at risk.
    """
    pool = None
    try:
        for k, i in enumerate(todo):
            if progress is not None:
                progress(None, [names[i]])
            if pool is None:
                pool = _pool(1)
                with single_threaded_children():
                    fut = pool.submit(_work, names[i], level)
            else:
                fut = pool.submit(_work, names[i], level)
            t0 = time.perf_counter()
            try:
                run = _collect(fut, names[i], level)
            except BrokenProcessPool as exc:
                run = _failed(names[i], level, time.perf_counter() - t0, exc)
                pool.shutdown(wait=True)
                pool = None
            done[i] = run
            if progress is not None:
                progress(run, [names[j] for j in todo[k + 1 : k + 2]])
    finally:
        if pool is not None:
            pool.shutdown(wait=True, cancel_futures=True)


def _collect(fut: cf.Future, name: str, level: str) -> CaseRun:
    """The run a worker sent back; BrokenProcessPool passes through, the caller handles it.

    ``Case.run`` already turns an exception of the case into a failed run; what can still
    fail here lies around it (an unpicklable result, a case module that fails to import in
    the worker), and it is reported for that case alone, as ``Case.run`` would report it.
    """
    try:
        return CaseRun.from_dict(fut.result())
    except BrokenProcessPool:
        raise
    except Exception as exc:
        return _failed(name, level, 0.0, exc)


def _failed(name: str, level: str, runtime_s: float, exc: BaseException) -> CaseRun:
    if isinstance(exc, BrokenProcessPool):
        msg = f"BrokenProcessPool: the worker process running the case died ({exc})"
    else:
        msg = f"{type(exc).__name__}: {exc}"
    return CaseRun(name, level, (), runtime_s, error=msg)


def _pool(n_workers: int) -> cf.ProcessPoolExecutor:
    return cf.ProcessPoolExecutor(
        max_workers=n_workers,
        mp_context=multiprocessing.get_context("spawn"),
    )


def _work(name: str, level: str) -> dict[str, Any]:
    """Run one case in a worker; the dictionary pickles cheaply and safely."""
    return get_case(name).run(level).to_dict()
