"""Running sweeps (pigfem.sweep.run): executors, failed points, resume, batched load paths."""

import dataclasses
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest

from pigfem.analytical.wall import wall_force
from pigfem.core.errors import GeometryError
from pigfem.core.sealing_disk import get_disk
from pigfem.sweep.models import analytical_point
from pigfem.sweep.run import process_pool, run_sweep
from pigfem.sweep.spec import parse_spec

BASE = {
    "model": "analytical",
    "fixed": {"disk": "bh-53", "chamfer": 0.001, "E": 12.25e6, "nu": 0.45, "mu": 0.9},
    "grid": {"clamping": [0.5325, 0.6228], "oversize_pct": {"start": 1, "stop": 7, "num": 3}},
}
#: a point reached along a load path and one solved alone agree to the FEM's oversize
#: matching (1e-7 rs) and Newton tolerances, far below 1e-4
PATH_TOL = 1e-4
#: scalar and array evaluations of the same model may take other SIMD paths in numpy
ROUND_OFF = 1e-13


def spec(**changes):
    return parse_spec({**BASE, **changes})


def outputs(rows):
    """Rows without their run times (the only part that may differ between runs)."""
    return [{k: v for k, v in r.items() if k != "runtime_s"} for r in rows]


def threads(n=2):
    return ThreadPoolExecutor(max_workers=n)


def test_pool_and_dask_give_identical_results(tmp_path):
    distributed = pytest.importorskip("distributed")
    with process_pool(2) as pool:
        a = run_sweep(spec(), executor=pool, out=tmp_path / "pool.csv", progress=False)
    with (
        distributed.LocalCluster(
            n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        b = run_sweep(
            spec(),
            executor=client.get_executor(pure=False),
            out=tmp_path / "dask.csv",
            progress=False,
        )
    assert a.computed == b.computed == 6 and a.failed == b.failed == 0
    assert outputs(a.rows) == outputs(b.rows)
    # and both are the model itself, value for value
    d = get_disk("bh-53", chamfer=0.001, clamping=0.6228)
    ref = wall_force(d, [1.0, 4.0, 7.0], E=12.25e6, nu=0.45, mu=0.9)
    assert np.allclose([r["fcirc"] for r in a.rows[3:]], ref.fcirc, rtol=ROUND_OFF, atol=0)


def test_failed_point_is_recorded_and_sweep_completes(tmp_path):
    s = spec(grid={"oversize_pct": [1.0, 100.0, 3.0]})  # 100 %: the wall inside the spacer
    with threads() as ex:
        res = run_sweep(s, executor=ex, out=tmp_path / "s.csv", progress=False)
    status = [r["status"] for r in res.rows]
    assert status == ["ok", "GeometryError", "ok"]
    bad = res.rows[1]
    assert "spacer" in bad["error"] and bad["fcirc"] is None
    assert res.failed == 1 and res.rows[2]["fcirc"] > res.rows[0]["fcirc"] > 0


_CALLS = {"n": 0, "stop_after": None}


def counting_point(p):
    if _CALLS["stop_after"] is not None and _CALLS["n"] >= _CALLS["stop_after"]:
        raise KeyboardInterrupt
    _CALLS["n"] += 1
    return analytical_point(p)


def counting_spec(**changes):
    s = spec(**changes)
    return dataclasses.replace(s, model=dataclasses.replace(s.model, fn=counting_point))


def test_interrupted_sweep_resumes_without_recomputing(tmp_path):
    out = tmp_path / "s.csv"
    _CALLS.update(n=0, stop_after=4)
    with threads(1) as ex, pytest.raises(KeyboardInterrupt):
        run_sweep(counting_spec(), executor=ex, out=out, progress=False, in_flight=1)
    assert len(out.read_text().splitlines()) == 1 + 4  # header + the finished points
    _CALLS.update(n=0, stop_after=None)
    with threads() as ex:
        res = run_sweep(counting_spec(), executor=ex, out=out, progress=False)
    assert _CALLS["n"] == 2 and (res.computed, res.skipped) == (2, 4)
    with threads() as ex:
        fresh = run_sweep(spec(), executor=ex, out=tmp_path / "fresh.csv", progress=False)
    assert outputs(res.rows) == outputs(fresh.rows)


def test_partial_file_from_a_crash_resumes(tmp_path):
    out = tmp_path / "s.csv"
    with threads() as ex:
        full = run_sweep(spec(), executor=ex, out=out, progress=False)
    lines = out.read_text().splitlines(keepends=True)
    out.write_text("".join(lines[:3]) + lines[3][:25])  # two rows and a cut third one
    _CALLS.update(n=0, stop_after=None)
    with threads() as ex:
        res = run_sweep(counting_spec(), executor=ex, out=out, progress=False)
    assert _CALLS["n"] == 4 and res.skipped == 2
    assert outputs(res.rows) == outputs(full.rows)
    assert len(out.read_text().splitlines()) == 7


def test_rerun_skips_failed_points_unless_retried(tmp_path):
    out = tmp_path / "s.csv"
    s = dict(grid={"oversize_pct": [1.0, 100.0]})
    _CALLS.update(n=0, stop_after=None)
    with threads() as ex:
        run_sweep(counting_spec(**s), executor=ex, out=out, progress=False)
        run_sweep(counting_spec(**s), executor=ex, out=out, progress=False)
        assert _CALLS["n"] == 2  # the second run ran nothing
        res = run_sweep(
            counting_spec(**s), executor=ex, out=out, progress=False, retry_failed=True
        )
    assert _CALLS["n"] == 3
    assert (res.computed, res.skipped, res.failed) == (1, 1, 1)


_BATCHES = []


def analytical_batch(ps):
    _BATCHES.append([p["oversize_pct"] for p in ps])
    if ps[0]["clamping"] > 0.6:
        raise GeometryError("no mesh for this disk")  # the whole task fails
    return [(analytical_point(p), 0.5) for p in ps]


def test_batched_points_share_a_task(tmp_path):
    s = spec()
    model = dataclasses.replace(s.model, batch="oversize_pct", batch_fn=analytical_batch)
    _BATCHES.clear()
    with threads() as ex:
        res = run_sweep(
            dataclasses.replace(s, model=model, batch=True),
            executor=ex,
            out=tmp_path / "b.csv",
            progress=False,
        )
        single = run_sweep(s, executor=ex, out=tmp_path / "s.csv", progress=False)
    assert sorted(_BATCHES) == [[1.0, 4.0, 7.0]] * 2
    assert outputs(res.rows[:3]) == outputs(single.rows[:3])
    assert [r["runtime_s"] for r in res.rows[:3]] == [0.5] * 3
    assert [r["status"] for r in res.rows[3:]] == ["GeometryError"] * 3


@pytest.mark.slow
def test_fem_tip_sweep_on_pool_and_dask(tmp_path):
    pytest.importorskip("pigfem.fem.disk.tip")
    distributed = pytest.importorskip("distributed")
    s = parse_spec(
        {
            "model": "fem-tip",
            "fixed": {"disk": "bh-53", "E": 12.25e6, "nu": 0.45, "mu": 0.3},
            "grid": {"clamping": [0.5325, 0.6228], "oversize_pct": [1.0, 2.0]},
        }
    )
    with process_pool(2) as pool:
        a = run_sweep(s, executor=pool, out=tmp_path / "pool.csv", progress=False)
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        b = run_sweep(
            s,
            executor=client.get_executor(pure=False),
            out=tmp_path / "dask.csv",
            progress=False,
        )
    assert a.failed == 0, a.rows
    assert outputs(a.rows) == outputs(b.rows)
    assert 0 < a.rows[0]["fcirc"] < a.rows[1]["fcirc"]
    assert a.rows[2]["fcirc"] > a.rows[0]["fcirc"]  # stiffer with more clamping
    with process_pool(2) as pool:
        c = run_sweep(s, executor=pool, out=tmp_path / "path.csv", progress=False, batch=True)
    assert c.failed == 0, c.rows
    assert np.allclose(
        [r["fcirc"] for r in c.rows], [r["fcirc"] for r in a.rows], rtol=PATH_TOL, atol=0
    )


def test_a_scheduler_that_never_answers_is_given_up(monkeypatch):
    import threading

    from pigfem.core.errors import InputError
    from pigfem.sweep import executors

    monkeypatch.setattr(executors, "CONNECT_TIMEOUT", 0.1)
    monkeypatch.setattr(executors, "CONNECT_GRACE", 0.1)
    never = threading.Event()

    def hangs(address, timeout):  # a server that accepts TCP but never speaks Dask
        never.wait(5.0)

    with pytest.raises(InputError, match="did not answer within"):
        executors._connect(hangs, "tcp://127.0.0.1:1")
    never.set()
