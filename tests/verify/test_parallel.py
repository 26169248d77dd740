"""Verification cases in worker processes (pigfem.verify.parallel): order, values, failures."""

import os
from concurrent import futures as cf
from concurrent.futures.process import BrokenProcessPool

import pytest

from pigfem.core.errors import InputError
from pigfem.core.threads import THREAD_VARS, single_threaded_children
from pigfem.verify import parallel
from pigfem.verify.parallel import run_parallel

#: cheap cases, in an order that is not the alphabetical one
CHEAP = ["wall_force_table51", "shore_table_b1", "reynolds_slider", "hertz_formulas"]


def _without_times(obj):
    """A run's dictionary without its wall times, which differ from run to run."""
    if isinstance(obj, dict):
        return {k: _without_times(v) for k, v in obj.items() if k != "runtime_s"}
    if isinstance(obj, list):
        return [_without_times(v) for v in obj]
    return obj


def test_parallel_runs_equal_serial_runs_value_by_value_in_order():
    serial = run_parallel(CHEAP, "quick", workers=1)
    events = []
    pooled = run_parallel(
        CHEAP,
        "quick",
        workers=2,
        progress=lambda run, running: events.append((run and run.case, running)),
        # the last case is said to be the slowest: it is started first, returned last
        expected_s={"hertz_formulas": 9.0, "reynolds_slider": 3.0, "shore_table_b1": 2.0},
    )
    assert [r.case for r in pooled] == CHEAP
    for a, b in zip(serial, pooled, strict=True):
        assert _without_times(b.to_dict()) == _without_times(a.to_dict())
        assert b.results and all(r.passed for r in b.results)
    # one call before the start, then one per finished case, each case once
    assert events[0] == (None, ["wall_force_table51", "hertz_formulas"])  # no estimate: first
    assert sorted(case for case, _ in events[1:]) == sorted(CHEAP)
    assert events[-1][1] == []


def test_a_case_named_twice_runs_twice():
    runs = run_parallel(["shore_table_b1", "shore_table_b1"], "quick", workers=2)
    assert [r.case for r in runs] == ["shore_table_b1"] * 2
    assert runs[0].results[0].value == runs[1].results[0].value


def test_bad_names_and_arguments_raise_before_any_work():
    with pytest.raises(InputError, match="no_such_case"):
        run_parallel(["shore_table_b1", "no_such_case"], "quick", workers=2)
    with pytest.raises(InputError, match="level"):
        run_parallel(["shore_table_b1"], "medium")
    with pytest.raises(InputError, match="workers"):
        run_parallel(["shore_table_b1"], "quick", workers=0)
    assert run_parallel([], "quick") == []


def test_workers_run_with_one_blas_thread_and_the_parent_keeps_its_setting():
    before = {v: os.environ.get(v) for v in THREAD_VARS}
    with parallel._pool(1) as pool:
        with single_threaded_children():
            fut = pool.submit(os.getenv, "OPENBLAS_NUM_THREADS")
        assert fut.result() == "1"
    assert {v: os.environ.get(v) for v in THREAD_VARS} == before


class _DyingPool:
    """A stand-in for the process pool: the worker of ``fatal`` dies, taking the pool with it.

    Like a real broken pool, every future not yet finished when the worker dies fails with
    BrokenProcessPool; the finished ones keep their results.
    """

    def __init__(self, fatal, log):
        self.fatal, self.log, self.broken = fatal, log, False

    def submit(self, fn, name, level):
        self.log.append(name)
        fut = cf.Future()
        if name == self.fatal:
            self.broken = True
        if self.broken:
            fut.set_exception(BrokenProcessPool("a process in the pool died"))
        else:
            fut.set_result(fn(name, level))
        return fut

    def shutdown(self, wait=True, cancel_futures=False):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.shutdown()


def test_a_dying_worker_keeps_finished_runs_and_reruns_the_rest(monkeypatch):
    log = []
    monkeypatch.setattr(parallel, "_pool", lambda n: _DyingPool("reynolds_slider", log))
    runs = run_parallel(CHEAP, "quick", workers=2)
    assert [r.case for r in runs] == CHEAP
    by_name = {r.case: r for r in runs}
    dead = by_name.pop("reynolds_slider")
    assert not dead.passed and "BrokenProcessPool" in dead.error and dead.results == ()
    assert all(r.passed for r in by_name.values())
    # the two cases after the fatal one ran twice: in the broken pool, then alone
    assert log.count("wall_force_table51") == 1 and log.count("shore_table_b1") == 1
    assert log.count("hertz_formulas") == 2 and log.count("reynolds_slider") == 2


def test_an_error_around_a_case_is_reported_for_that_case(monkeypatch):
    class _Pool(_DyingPool):
        def submit(self, fn, name, level):
            fut = cf.Future()
            fut.set_exception(TypeError("cannot pickle the result"))
            return fut

    monkeypatch.setattr(parallel, "_pool", lambda n: _Pool(None, []))
    runs = run_parallel(["shore_table_b1", "hertz_formulas"], "quick", workers=2)
    assert [r.case for r in runs] == ["shore_table_b1", "hertz_formulas"]
    assert all(r.error == "TypeError: cannot pickle the result" for r in runs)
