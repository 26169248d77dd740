"""Closed forms: the wall force model (thesis Ch. 3.1), Hertz and Winkler line contact
(App. D), plate and arc formulas the FE models are checked against."""

from pigfem.core.lazy import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "WallForce": "wall",
        "beta_residual": "wall",
        "hoop_integral": "wall",
        "moments": "wall",
        "solve_beta": "wall",
        "wall_force": "wall",
        "WINKLER_FACTORS": "hertz",
        "HertzLineContact": "hertz",
        "JohnsonCylinder": "hertz",
        "WinklerLineContact": "hertz",
        "cylinder_approach": "hertz",
        "cylinder_on_flat": "hertz",
        "effective_modulus": "hertz",
        "effective_radius": "hertz",
        "hertz_line_contact": "hertz",
        "winkler_line_contact": "hertz",
        "winkler_stiffness": "hertz",
    },
)
