"""Sweep output files (pigfem.sweep.store): foreign files refused, Parquet output."""

import importlib.util
from concurrent.futures import ThreadPoolExecutor

import pytest

from pigfem.core.errors import InputError
from pigfem.sweep.run import run_sweep
from pigfem.sweep.spec import parse_spec

BASE = {
    "model": "analytical",
    "fixed": {"disk": "bh-53", "chamfer": 0.001, "E": 12.25e6, "nu": 0.45, "mu": 0.9},
    "grid": {"clamping": [0.5325, 0.6228], "oversize_pct": {"start": 1, "stop": 7, "num": 3}},
}


def spec(**changes):
    return parse_spec({**BASE, **changes})


def threads(n=2):
    return ThreadPoolExecutor(max_workers=n)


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


_SLOW_SWEEP = """
import sys, time
from concurrent.futures import ThreadPoolExecutor
from pigfem.sweep.run import run_sweep
spec = {"model": "analytical", "fixed": {"disk": "bh-53", "E": 12.25e6, "mu": 0.3},
        "grid": {"oversize_pct": {"start": 1.0, "stop": 6.0, "num": 3000}}}
with ThreadPoolExecutor(1) as ex:
    run_sweep(spec, executor=ex, out=sys.argv[1], progress=False, in_flight=1)
"""


def test_kill_9_mid_sweep_then_resume_loses_and_doubles_nothing(tmp_path):
    import signal
    import subprocess
    import sys
    import time

    out = tmp_path / "k.csv"
    proc = subprocess.Popen([sys.executable, "-c", _SLOW_SWEEP, str(out)])
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and (not out.exists() or out.read_text().count("\n") < 20):
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    spec3000 = {
        **BASE,
        "fixed": {"disk": "bh-53", "E": 12.25e6, "mu": 0.3},
        "grid": {"oversize_pct": {"start": 1.0, "stop": 6.0, "num": 3000}},
    }
    with threads(1) as ex:
        res = run_sweep(parse_spec(spec3000), executor=ex, out=out, progress=False)
    assert res.skipped >= 19 and res.computed > 0 and res.failed == 0  # the kill cut it
    keys = [ln.split(",", 1)[0] for ln in out.read_text().splitlines()[1:]]
    assert len(keys) == len(set(keys)) == 3000


def test_a_row_cut_by_a_crash_is_dropped_from_our_own_file(tmp_path):
    from pigfem.sweep.models import get_model
    from pigfem.sweep.store import CsvStore, columns_of

    cols, types = columns_of(get_model("analytical"))
    out = tmp_path / "s.csv"
    with threads(1) as ex:
        run_sweep(spec(), executor=ex, out=out, progress=False)
    whole = out.read_bytes()
    out.write_bytes(whole + b"deadbeef,1.0,2.")  # a row cut in the middle by kill -9
    store = CsvStore(out, cols, types)
    store.close()
    assert out.read_bytes() == whole and len(store.rows) == 6
