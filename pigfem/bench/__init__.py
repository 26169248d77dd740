"""``pigfem bench``: each model timed beside a baseline in the same run, as ratios."""

from pigfem.core.lazy import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "BENCHES": "registry",
        "run_benches": "registry",
    },
)
