"""Studies that combine models: the FEM / analytical correction factor (thesis Ch. 3.3),
the E-fit of a linear material, and the pig balance with wall force, friction and flow."""

from pigfem.core.lazy import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "CorrectionCase": "correction",
        "CorrectionStudy": "correction",
        "correction_study": "correction",
        "EFit": "efit",
        "fit_linear_E": "efit",
        "linear_material": "efit",
        "PigBalance": "pig",
        "ehl_friction": "pig",
        "pig_balance": "pig",
    },
)
