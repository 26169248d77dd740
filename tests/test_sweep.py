import dataclasses
import importlib
import importlib.util
import json
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest

from pigfem.analytical.wall import wall_force
from pigfem.cli import main
from pigfem.core.disk import get_disk
from pigfem.core.errors import GeometryError, InputError
from pigfem.sweep.models import MODELS, analytical_point
from pigfem.sweep.run import SweepResult, plot_sweep, process_pool, run_sweep
from pigfem.sweep.spec import load_spec, parse_spec, point_key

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
EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def spec(**changes):
    return parse_spec({**BASE, **changes})


def outputs(rows):
    """Rows without their run times (the only part that may differ between runs)."""
    return [{k: v for k, v in r.items() if k != "runtime_s"} for r in rows]


def threads(n=2):
    return ThreadPoolExecutor(max_workers=n)


# ---------------------------------------------------------------- spec
def test_grid_expands_in_order_with_defaults():
    pts = spec().points_list()
    assert len(pts) == 6
    assert [p["oversize_pct"] for _, p in pts[:3]] == [1.0, 4.0, 7.0]
    assert [p["clamping"] for _, p in pts] == [0.5325] * 3 + [0.6228] * 3
    assert pts[0][1]["dp"] == 0.0 and pts[0][1]["moving"] is False
    assert len({k for k, _ in pts}) == 6


def test_points_times_grid_and_log_axis():
    s = parse_spec(
        {
            "model": "ehl",
            "fixed": {"fwall": 410.0},
            "points": [{"beta": 0.5}, {"beta": 0.7}],
            "grid": {"speed": {"start": 0.01, "stop": 10.0, "num": 4, "log": True}},
        }
    )
    pts = [p for _, p in s.points_list()]
    assert len(pts) == 8
    assert np.allclose([p["speed"] for p in pts[:4]], [0.01, 0.1, 1.0, 10.0], rtol=1e-12)
    assert s.axes == ["speed", "beta"]


def test_point_key_is_stable():
    a = point_key("analytical", {"oversize_pct": 1, "mu": 0.9, "E": None})
    assert a == point_key("analytical", {"mu": 0.9, "oversize_pct": 1.0})
    assert a != point_key("pig", {"mu": 0.9, "oversize_pct": 1.0})
    assert a != point_key("analytical", {"mu": 0.9, "oversize_pct": 1.1})


@pytest.mark.parametrize(
    "data",
    [
        {"model": "nope", "grid": {"oversize_pct": [1]}},
        {**BASE, "fixed": {**BASE["fixed"], "thickness": 0.01}},  # unknown parameter
        {**BASE, "fixed": {**BASE["fixed"], "mu": "high"}},  # wrong type
        {**BASE, "grid": {"oversize_pct": []}},
        {**BASE, "grid": {}},
        {**BASE, "grid": {"mu": [0.1, 0.2]}, "fixed": BASE["fixed"]},  # set twice
        {**BASE, "grid": {"oversize_pct": {"start": 1, "stop": 2}}},
        {**BASE, "fixed": {k: v for k, v in BASE["fixed"].items() if k != "mu"}},  # needs mu
        {**BASE, "output": {"file": "out.txt"}},
        {**BASE, "plot": {"z": "nothing"}},
        {**BASE, "runs": 3},
        {**BASE, "grid": {"oversize_pct": [1.0, True]}},
        {**BASE, "points": [{"mu": 0.1}]},  # a point sets a fixed parameter
        {**BASE, "batch": True},  # the analytical model has no load path to batch along
        {**BASE, "batch": "yes"},
    ],
)
def test_bad_spec_is_input_error(data):
    with pytest.raises(InputError):
        parse_spec(data)


def test_load_spec_errors(tmp_path):
    with pytest.raises(InputError, match="not found"):
        load_spec(tmp_path / "missing.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("model = \n")
    with pytest.raises(InputError, match="TOML"):
        load_spec(bad)


@pytest.mark.parametrize("name", ["sweep_analytical.toml", "sweep_fem.toml"])
def test_example_specs_parse(name):
    s = load_spec(EXAMPLES / name)
    assert len(s.points_list()) >= 16


# ---------------------------------------------------------------- running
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


def test_file_of_another_model_is_refused(tmp_path):
    out = tmp_path / "s.csv"
    out.write_text("key,a,b\n1,2,3\n")
    with threads() as ex, pytest.raises(InputError, match="other columns"):
        run_sweep(spec(), executor=ex, out=out, progress=False)


def test_parquet_output(tmp_path):
    pq = pytest.importorskip("pyarrow.parquet")
    with threads() as ex:
        res = run_sweep(spec(), executor=ex, out=tmp_path / "s.parquet", progress=False)
    table = pq.read_table(res.out).to_pylist()
    assert [r["fcirc"] for r in table] == [r["fcirc"] for r in res.rows]


def test_parquet_without_pyarrow_is_input_error(tmp_path):
    if importlib.util.find_spec("pyarrow") is not None:
        pytest.skip("pyarrow is installed")
    with pytest.raises(InputError, match="pyarrow"):
        run_sweep(spec(), out=tmp_path / "s.parquet", progress=False)


def test_fem_contact_bad_point_is_recorded(tmp_path):
    s = parse_spec(
        {
            "model": "fem-contact",
            "fixed": {"disk": "bh-53", "mu": -1.0},
            "grid": {"oversize_pct": [1]},
        }
    )
    with threads() as ex:
        res = run_sweep(s, executor=ex, out=tmp_path / "f.csv", progress=False)
    assert res.rows[0]["status"] == "InputError"
    assert "mu" in res.rows[0]["error"]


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


def test_ehl_and_pig_points(tmp_path):
    s_ehl = parse_spec({"model": "ehl", "grid": {"speed": [0.1, 1.0]}})
    s_pig = parse_spec(
        {
            "model": "pig",
            "fixed": {"disk": "bh-53", "E": 12.25e6, "n_disks": 4, "mu": 0.3},
            "grid": {"oversize_pct": [1.0, 3.0]},
        }
    )
    with threads() as ex:
        ehl = run_sweep(s_ehl, executor=ex, out=tmp_path / "e.csv", progress=False)
        pig = run_sweep(s_pig, executor=ex, out=tmp_path / "p.csv", progress=False)
    assert [r["status"] for r in ehl.rows] == ["ok", "ok"], ehl.rows
    # the viscous share of the friction grows with the speed
    assert ehl.rows[1]["friction_fluid"] > ehl.rows[0]["friction_fluid"] > 0
    assert pig.failed == 0 and pig.rows[1]["dp_drive"] > pig.rows[0]["dp_drive"] > 0


def test_plot_contour_and_line(tmp_path):
    with threads() as ex:
        two = run_sweep(spec(), executor=ex, out=tmp_path / "a.csv", progress=False)
        one = run_sweep(
            spec(grid={"oversize_pct": [1.0, 2.0, 3.0]}),
            executor=ex,
            out=tmp_path / "b.csv",
            progress=False,
        )
    for res in (two, one):
        path = plot_sweep(res, tmp_path / f"{res.out.stem}.png")
        assert path.stat().st_size > 1000
    empty = SweepResult("analytical", Path("x"), [], 0, 0, 0, 0.0, ["oversize_pct"])
    with pytest.raises(InputError):
        plot_sweep(empty, tmp_path / "c.png")


# ---------------------------------------------------------------- CLI
def test_cli_sweep_json_and_resume(tmp_path, capsys):
    path = tmp_path / "s.toml"
    path.write_text(
        'model = "analytical"\n[fixed]\ndisk = "bh-53"\nE = 12.25e6\nmu = 0.9\n'
        "[grid]\noversize_pct = [1.0, 2.0, 4.0]\n"
    )
    argv = [
        "sweep",
        str(path),
        "--workers",
        "1",
        "--out",
        str(tmp_path / "o.csv"),
        "--no-progress",
        "--json",
    ]
    assert main([*argv, "--plot", str(tmp_path / "o.png")]) == 0
    first = json.loads(capsys.readouterr().out)
    assert (first["n_points"], first["computed"], first["failed"]) == (3, 3, 0)
    assert Path(first["plot"]).exists()
    assert main(argv) == 0
    again = json.loads(capsys.readouterr().out)
    assert (again["computed"], again["skipped"]) == (0, 3)
    assert outputs(again["rows"]) == outputs(first["rows"])


def test_cli_bad_spec_and_list(tmp_path, capsys):
    path = tmp_path / "s.toml"
    path.write_text('model = "analytical"\n[grid]\nvelocity = [1.0]\n')
    assert main(["sweep", str(path)]) == 2
    assert "velocity" in capsys.readouterr().err
    assert main(["sweep", "--list-models", "--json"]) == 0
    models = json.loads(capsys.readouterr().out)["models"]
    assert set(models) == set(MODELS)


@pytest.mark.slow
def test_bench_runs():
    from pigfem.bench.sweep import bench_sweep as bench

    out = bench(n_points=4, cost=2, repeats=1)
    assert out["speedup_2_vs_1"] > 0 and out["pool1_per_point_s"] > 0
