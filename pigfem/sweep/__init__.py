"""Parameter sweeps: TOML specs, the sweepable models, streaming stores, executors
(process pool, Dask) and charts."""

from pigfem.core.lazy import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "SweepResult": "run",
        "dask_executor": "executors",
        "process_pool": "executors",
        "run_sweep": "run",
        "SweepSpec": "spec",
        "load_spec": "spec",
        "parse_spec": "spec",
        "MODELS": "models",
        "Model": "models",
        "get_model": "models",
        "plot_sweep": "plot",
    },
)
