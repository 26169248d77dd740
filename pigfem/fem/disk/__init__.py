"""The axisymmetric sealing disk models on one base (:class:`DiskFEM`): the rim (tip) load
of the thesis (Ch. 3.2, 4), the disk pressed into a rigid pipe, and the pure rim moment."""

from pigfem.core.lazy import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "DiskFEM": "base",
        "DiskModel": "tip",
        "DiskPoint": "base",
        "DiskSweep": "base",
        "TipLoad": "tip",
        "PipeContact": "pipe",
        "PipeContactModel": "pipe",
        "MomentModel": "moment",
        "MomentPoint": "moment",
        "MomentSweep": "moment",
    },
)
