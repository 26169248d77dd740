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
