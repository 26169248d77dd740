"""Lubrication of the disk rim: the Reynolds equation, the Winkler soft-EHL model
(thesis Ch. 5), the thesis's fixed-point scheme and the Stribeck curve; the Winkler
soft-EHL line contact (a cylinder on a flat) beside it."""

from pigfem.core.lazy import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "GW_CONSTANT": "footprint",
        "WINKLER_CONSTANT": "footprint",
        "ContactGeometry": "footprint",
        "EHLParams": "footprint",
        "contact_geometry": "footprint",
        "dry_film_height": "footprint",
        "geometry_of": "footprint",
        "graded_mesh": "footprint",
        "RTOL": "ehl",
        "SCHEMES": "ehl_system",
        "EHLSolution": "ehl",
        "film_height_mean": "ehl",
        "solve_ehl": "ehl",
        "StribeckCurve": "stribeck_curve",
        "plot_stribeck": "stribeck_curve",
        "stribeck": "stribeck_curve",
        "couette_poiseuille_flux": "reynolds",
        "fv_rows": "reynolds",
        "reynolds_pressure": "reynolds",
        "slider_pressure": "reynolds",
        "DryLineContact": "line_contact",
        "LineEHLSolution": "line_contact",
        "WinklerCylinder": "line_contact",
        "dry_line_contact": "line_contact",
        "winkler_stiffness": "line_contact",
        "solve_line_ehl": "line_ehl",
        "FixedPointResult": "fixed_point",
        "fixed_point_solve": "fixed_point",
    },
)
