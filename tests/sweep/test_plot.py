"""Sweep charts (pigfem.sweep.plot)."""

from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

from pigfem.core.errors import InputError
from pigfem.sweep.plot import plot_sweep
from pigfem.sweep.run import SweepResult, run_sweep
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
