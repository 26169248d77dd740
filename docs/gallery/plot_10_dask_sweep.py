"""
A sweep on a local Dask cluster
===============================

A parameter sweep of the analytical wall force over oversize and clamping rate, the same as
``pigfem sweep examples/sweep_analytical.toml --local-dask 2``, here as a dictionary spec. The
points run on a local Dask cluster of two worker processes; without Dask (``pip install
'pigfem[dask]'``) the example runs them in this process instead. Every finished point is
written to the output file at once, so a crash loses only the points in flight.
"""

import concurrent.futures as cf
import contextlib
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from pigfem.sweep import dask_executor, parse_spec, run_sweep

spec = parse_spec(
    {
        "model": "analytical",
        "fixed": {"disk": "bh-53", "chamfer": 0.001, "E": 12.25e6, "nu": 0.45, "mu": 0.9},
        "grid": {
            "clamping": [0.5325, 0.58, 0.6228, 0.68],
            "oversize_pct": {"start": 1.0, "stop": 7.0, "num": 13},
        },
    }
)


class _InProcess(cf.Executor):
    """Runs each submission at once, in this process."""

    def submit(self, fn, /, *args, **kwargs):
        future = cf.Future()
        future.set_result(fn(*args, **kwargs))
        return future


def run(spec):
    """The sweep on a local Dask cluster, or in this process without Dask."""
    try:
        import distributed  # noqa: F401

        cluster = dask_executor(local_workers=2)
    except ImportError:
        print("dask is not installed: running the points in this process")
        cluster = contextlib.nullcontext((_InProcess(), 1))
    with tempfile.TemporaryDirectory() as tmp, cluster as (executor, _threads):
        return run_sweep(spec, executor=executor, out=Path(tmp) / "sweep.csv", progress=False)


# %%
# The guard matters when this file runs as a script: Dask starts its workers as new Python
# processes, which import the main module again. The chart shows Fcirc over oversize, one
# line per clamping rate.
if __name__ == "__main__":
    result = run(spec)
    print(f"{len(result.rows)} points ({result.failed} failed) in {result.runtime_s:.1f} s")
    fig, ax = plt.subplots(figsize=(6, 4))
    for clamping in sorted({r["clamping"] for r in result.rows}):
        rows = [r for r in result.rows if r["clamping"] == clamping]
        x = np.array([r["oversize_pct"] for r in rows])
        ax.plot(x, [r["fcirc"] for r in rows], "o-", ms=3, label=f"clamping {clamping:.2%}")
    ax.set_xlabel("oversize [%]")
    ax.set_ylabel("Fcirc [N/rad]")
    ax.set_title("Analytical sweep, bh-53 geometry, mu = 0.9")
    ax.legend()
    fig.tight_layout()
