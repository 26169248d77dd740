"""Finite element solid mechanics on scikit-fem: materials at quadrature points, forms,
Newton and continuation, boundary conditions, rigid contact, fields, and the models built
on them (the sealing disk in :mod:`pigfem.fem.disk`, the Hertz cylinder, the cantilever)."""

from pigfem.core.lazy import lazy_exports

__all__, __getattr__, __dir__ = lazy_exports(
    __name__,
    {
        "BodyForce": "conditions",
        "Couple": "conditions",
        "Fix": "conditions",
        "PointLoad": "conditions",
        "Pressure": "conditions",
        "SolidProblem": "solid",
        "SolidSolution": "solid",
        "Traction": "conditions",
        "NewtonOptions": "newton",
        "StepOptions": "newton",
        "newton": "newton",
        "continuation": "newton",
        "Factorization": "linsolve",
        "factorize": "linsolve",
        "model_for": "constitutive",
        "RigidCylinder": "contact",
        "RigidFlat": "contact",
        "solve_contact": "contact",
        "HertzFEM": "hertz",
        "HertzPoint": "hertz",
    },
)
