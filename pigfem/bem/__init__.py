"""2D boundary element method: plane-strain elasticity and Stokes flow (thesis Ch. 6-7).

Direct collocation BEM with linear elements on closed polygons (:mod:`.geometry`), Kelvin's
plane-strain kernels valid up to and including ``nu = 0.5`` (:mod:`.kelvin`), vectorized
assembly and LAPACK solve with mixed boundary conditions (:mod:`.assembly`), interior
displacement and stress (:mod:`.interior`), the cantilever verification problem
(:mod:`.beam`) and the BEM lubrication model of Ch. 7 (:mod:`.lubrication`).
"""

from pigfem.bem.assembly import BemSolution, BoundaryConditions, assemble, solve
from pigfem.bem.beam import (
    CantileverProblem,
    exact_displacement,
    exact_stress,
    solve_cantilever,
    tip_deflection,
)
from pigfem.bem.geometry import BoundaryMesh, polygon_mesh
from pigfem.bem.interior import boundary_value, interior_displacement, interior_stress
from pigfem.bem.kelvin import kelvin_T, kelvin_U, stokeslet, stresslet
from pigfem.bem.lubrication import TABLE_7_1, LubricationInput, solve_lubrication

__all__ = [
    "TABLE_7_1",
    "BemSolution",
    "BoundaryConditions",
    "BoundaryMesh",
    "CantileverProblem",
    "LubricationInput",
    "assemble",
    "boundary_value",
    "exact_displacement",
    "exact_stress",
    "interior_displacement",
    "interior_stress",
    "kelvin_T",
    "kelvin_U",
    "polygon_mesh",
    "solve",
    "solve_cantilever",
    "solve_lubrication",
    "stokeslet",
    "stresslet",
    "tip_deflection",
]
