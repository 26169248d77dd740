"""Where sweep points run: a local process pool or a Dask cluster's executor.

:func:`process_pool` is a ``ProcessPoolExecutor`` with the ``spawn`` start method and one
BLAS/OpenMP thread per worker, whose workers exit when their parent dies (a pool whose
parent was killed would otherwise wait forever). :func:`dask_executor` connects to a Dask
scheduler (or starts a local cluster) with a hard deadline: a server that accepts the TCP
connection but never answers Dask's handshake is given up after
``CONNECT_TIMEOUT + CONNECT_GRACE`` seconds with an ``InputError``.
"""

from __future__ import annotations

import os
import time
from concurrent import futures as cf
from contextlib import contextmanager

from pigfem.core.errors import InputError
from pigfem.core.threads import THREAD_VARS, single_threaded_children

__all__ = ["CONNECT_GRACE", "CONNECT_TIMEOUT", "dask_executor", "process_pool"]

#: how often a pool worker checks that its parent process is alive [s]
ORPHAN_POLL = 1.0
#: seconds to wait for a Dask scheduler before giving up
CONNECT_TIMEOUT = 20
#: extra seconds past CONNECT_TIMEOUT before a connection that hangs (a server that accepts
#: TCP but does not speak Dask's protocol: the client's own timeout never fires) is given up
CONNECT_GRACE = 5


def _init_worker() -> None:
    import threading

    for var in THREAD_VARS:
        os.environ[var] = "1"
    parent = os.getppid()

    def watch() -> None:
        # a pool whose parent was killed (not interrupted) would otherwise wait forever
        while os.getppid() == parent:
            time.sleep(ORPHAN_POLL)
        os._exit(1)

    threading.Thread(target=watch, daemon=True, name="pigfem-orphan-watch").start()


def process_pool(workers: int | None = None) -> cf.ProcessPoolExecutor:
    """A ``ProcessPoolExecutor`` with the ``spawn`` start method (no fork of BLAS threads or
    gmsh state) and one BLAS thread per worker.

    Parameters
    ----------
    workers : int, optional
        Worker processes (default: ``os.cpu_count()``).
    """
    import multiprocessing

    if workers is not None and workers < 1:
        raise InputError(f"workers must be >= 1, got {workers}")
    return cf.ProcessPoolExecutor(
        max_workers=workers or os.cpu_count() or 1,
        mp_context=multiprocessing.get_context("spawn"),
        initializer=_init_worker,
    )


@contextmanager
def dask_executor(scheduler: str | None = None, local_workers: int | None = None):
    """A Dask ``ClientExecutor`` and its thread count, as a context manager.

    Parameters
    ----------
    scheduler : str, optional
        Address of a running scheduler, ``tcp://HOST:PORT``.
    local_workers : int, optional
        Start a ``LocalCluster`` of this many single-threaded worker processes instead.

    Yields
    ------
    (concurrent.futures.Executor, int)
        The executor (``pure=False``: every submission runs) and the cluster's threads.
    """
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise InputError("a Dask run needs the dask extra: pip install 'pigfem[dask]'") from None
    if (scheduler is None) == (local_workers is None):
        raise InputError("give exactly one of a scheduler address and a local worker count")
    cluster = None
    if local_workers is not None:
        if local_workers < 1:
            raise InputError(f"local Dask workers must be >= 1, got {local_workers}")
        with single_threaded_children():
            cluster = LocalCluster(
                n_workers=local_workers, threads_per_worker=1, dashboard_address=None
            )
    try:
        try:
            if cluster is not None:
                client = Client(cluster, timeout=CONNECT_TIMEOUT)
            else:
                client = _connect(Client, scheduler)
        except InputError:
            raise
        except (OSError, ValueError, TypeError) as exc:
            raise InputError(f"cannot reach the Dask scheduler {scheduler}: {exc}") from None
        with client:
            threads = sum(client.nthreads().values()) or 1
            yield client.get_executor(pure=False), threads
    finally:
        if cluster is not None:
            cluster.close()


def _connect(client_cls, scheduler: str):
    """``client_cls(scheduler)`` with a hard deadline of CONNECT_TIMEOUT + CONNECT_GRACE s.

    The connection runs in a daemon thread, so a server that never answers the handshake
    is left behind (and dies with the process) instead of hanging the sweep.
    """
    import threading

    box: dict = {}

    def connect() -> None:
        try:
            box["client"] = client_cls(scheduler, timeout=CONNECT_TIMEOUT)
        except BaseException as exc:  # handed to the caller's thread
            box["error"] = exc

    th = threading.Thread(target=connect, daemon=True, name="pigfem-dask-connect")
    th.start()
    th.join(CONNECT_TIMEOUT + CONNECT_GRACE)
    if th.is_alive():
        raise InputError(
            f"the Dask scheduler {scheduler} did not answer within "
            f"{CONNECT_TIMEOUT + CONNECT_GRACE} s (is a Dask scheduler listening there?)"
        )
    if "error" in box:
        raise box["error"]
    return box["client"]
