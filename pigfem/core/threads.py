"""One BLAS thread per worker process: the environment that spawned workers inherit.

A spawned worker imports numpy (and so loads BLAS, which reads these variables once) while it
unpickles its first task, before any code of ours runs there; even a pool initializer comes
too late, since importing it imports numpy. The variables must therefore be set in the
environment the worker is started with. Used by the verification pool and the sweep pool.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from contextlib import contextmanager

__all__ = ["THREAD_VARS", "single_threaded_children", "thread_budget"]

#: the thread-count variables of OpenMP, OpenBLAS, MKL and numexpr
THREAD_VARS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS")


@contextmanager
def single_threaded_children() -> Iterator[None]:
    """Pin :data:`THREAD_VARS` to 1 while worker processes are started; restore them after.

    Examples
    --------
    >>> import os
    >>> before = os.environ.get("OMP_NUM_THREADS")
    >>> with single_threaded_children():
    ...     os.environ["OMP_NUM_THREADS"]
    '1'
    >>> os.environ.get("OMP_NUM_THREADS") == before
    True
    """
    old = {v: os.environ.get(v) for v in THREAD_VARS}
    os.environ.update(dict.fromkeys(THREAD_VARS, "1"))
    try:
        yield
    finally:
        for v, val in old.items():
            if val is None:
                os.environ.pop(v, None)
            else:
                os.environ[v] = val


def thread_budget() -> int:
    """Threads this process may use for its own array work: the BLAS thread count it was
    started with (one in a worker of the verification and sweep pools, which pin it), else
    the number of cores.

    Examples
    --------
    >>> import os
    >>> with single_threaded_children():
    ...     thread_budget()
    1
    """
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
        val = os.environ.get(var, "")
        if val.isdigit() and int(val) > 0:
            return int(val)
    return os.cpu_count() or 1
