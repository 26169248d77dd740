"""Flow past the pig: bypass pressure drop (thesis Ch. 8), bypass pig speed (Eq. 2.7) and
the force balance of a pig (Eq. 2.8)."""

from pigfem.core.lazy import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "TABLE_8_1": "pressure_drop",
        "WATER": "pressure_drop",
        "BypassDrop": "pressure_drop",
        "BypassGeometry": "pressure_drop",
        "Fluid": "pressure_drop",
        "bypass_cd": "pressure_drop",
        "bypass_dp": "pressure_drop",
        "bypass_pressure_drop": "pressure_drop",
        "churchill_darcy": "losses",
        "churchill_fanning": "losses",
        "contraction_idelchik": "losses",
        "deflector_disk_loss": "losses",
        "expansion_borda_carnot": "losses",
        "reynolds_number": "pressure_drop",
        "BypassState": "pig_speed",
        "bypass_pig_velocity": "pig_speed",
        "PigDesign": "balance",
        "cordell_K": "balance",
        "driving_pressure": "balance",
        "stuck_bypass_diameter": "balance",
    },
)
