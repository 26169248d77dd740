"""Lubricated finite element contact: the soft-EHL film on the deformed surface of a
large-deformation body sliding on a rigid wall (Reynolds film with Swift-Stieber cavitation
plus Greenwood-Williamson asperities, solved together with the equilibrium by one Newton),
the lubricated cylinder on a flat and the lubricated sealing disk in the pipe."""

from pigfem.core.lazy import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "FilmSolution": "film",
        "Lubricant": "film",
        "film_jacobian": "film",
        "film_thickness": "film",
        "martin_load": "film",
        "solve_film": "film",
        "TRACTIONS": "contact",
        "FilmState": "contact",
        "LubricatedContact": "contact",
        "FilmJacobian": "solver",
        "SpeedPath": "solver",
        "coupled_system": "solver",
        "solve_at_speed": "solver",
        "speed_continuation": "solver",
        "CylinderEHL": "cylinder",
        "LubricatedCylinder": "cylinder",
        "ehl_line_film": "cylinder",
        "DiskEHL": "disk",
        "LubricatedDisk": "disk",
        "LadderRung": "disk",
        "mesh_ladder": "disk",
        "refined_disk": "disk",
    },
)
