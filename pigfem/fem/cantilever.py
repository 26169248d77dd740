"""FE solution of the exact-data plane-strain cantilever (thesis Table 6.1).

The displacement of the exact solution (:mod:`pigfem.analytical.cantilever`) is prescribed on
the clamped face ``x = 0`` and its tractions on the three other edges, so that the FEM sees
the same smooth, cubic field as the BEM and every error is pure discretization error. P2
displacement, or Taylor-Hood P2/P1 at ``nu = 0.5``, on a structured triangle mesh.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

__all__ = ["FemRung", "exact_field", "exact_traction", "fem_cantilever", "fem_material"]


@dataclass(frozen=True)
class FemRung:
    """One FEM cantilever solve.

    Attributes
    ----------
    size : float
        Element size [m] (square cells split into two triangles).
    dofs : int
        Displacement and pressure unknowns (including the constrained ones).
    tip_deflection : float
        Downward deflection of ``(L, 0)`` [m].
    rel_error : float
        Relative tip deflection error against the exact solution [-].
    l2_rel_error : float
        ``||u_h - u|| / ||u||`` over the beam [-].
    runtime_s : float
        Problem setup (assembly of loads, constraint map) and solve [s]; meshing excluded.
    iterations : int
        Newton iterations (1 or 2 for this linear problem: the second one only polishes
        round-off).
    """

    size: float
    dofs: int
    tip_deflection: float
    rel_error: float
    l2_rel_error: float
    runtime_s: float
    iterations: int


def exact_field(pb):
    """Exact displacement ``u(x)`` [m] for points ``x`` of shape (2, ...) [m], the FEM layout.

    Parameters
    ----------
    pb : pigfem.analytical.cantilever.CantileverProblem
        Beam and material.

    Notes
    -----
    Wraps :func:`pigfem.analytical.cantilever.exact_displacement` (Timoshenko & Goodier
    1970, Sec. 21, face clamp), whose points are (..., 2).

    Examples
    --------
    The loaded end's centre of thesis Table 6.1's beam, in micrometres:

    >>> import numpy as np
    >>> from pigfem.analytical.cantilever import TABLE_6_1
    >>> from pigfem.fem.cantilever import exact_field
    >>> u = exact_field(TABLE_6_1)
    >>> [round(v * 1e6, 2) for v in u(np.array([[5.0], [0.0]])).ravel().tolist()]
    [0.0, -39.75]
    """
    from pigfem.analytical.cantilever import exact_displacement

    def u(x):
        pts = np.moveaxis(np.asarray(x, dtype=float), 0, -1)
        return np.moveaxis(exact_displacement(pb, pts), -1, 0)

    return u


def exact_traction(pb, normal):
    """Exact traction ``t(x) = sigma(x) n`` [Pa] on an edge of outward normal ``normal``.

    Parameters
    ----------
    pb : pigfem.analytical.cantilever.CantileverProblem
    normal : sequence of float
        Unit outward normal of the (straight) edge [-].

    Notes
    -----
    .. math:: t_i = \\sigma_{ij} n_j, \\quad \\sigma_x = \\frac{P (L - x) y}{I},
              \\quad \\tau_{xy} = -\\frac{P (c^2 - y^2)}{2 I}

    (Timoshenko & Goodier 1970, Sec. 21; :func:`pigfem.analytical.cantilever.exact_stress`).

    Examples
    --------
    The end load's shear traction on the axis of the loaded end ``x = L`` [Pa]:

    >>> import numpy as np
    >>> from pigfem.analytical.cantilever import TABLE_6_1
    >>> from pigfem.fem.cantilever import exact_traction
    >>> t = exact_traction(TABLE_6_1, (1.0, 0.0))
    >>> t(np.array([[5.0], [0.0]])).ravel().tolist()
    [0.0, -150.0]
    """
    from pigfem.analytical.cantilever import exact_stress

    n = np.asarray(normal, dtype=float)

    def t(x):
        s = exact_stress(pb, np.moveaxis(np.asarray(x, dtype=float), 0, -1))
        return np.moveaxis(s @ n, -1, 0)

    return t


def fem_material(pb, formulation: str):
    """The FEM material of ``pb``: the incompressible linear model at ``nu = 0.5``.

    Parameters
    ----------
    pb : pigfem.analytical.cantilever.CantileverProblem
        ``E`` [Pa], ``nu`` [-].
    formulation : {"displacement", "mixed"}
        The displacement form rejects ``nu = 0.5`` (as :class:`SolidProblem` does).

    Notes
    -----
    ``LinearElastic`` refuses ``nu = 0.5`` (its Lame ``lambda`` is infinite, thesis Eq. B.3);
    the linear model with shear modulus :math:`G = E / 3` and bulk modulus
    :math:`K = \\infty` is the same material, and the mixed form handles it exactly.

    Examples
    --------
    >>> from pigfem.analytical.cantilever import TABLE_6_1, CantileverProblem
    >>> from pigfem.fem.cantilever import fem_material
    >>> type(fem_material(TABLE_6_1, "mixed")).__name__
    'LinearModel'
    >>> type(fem_material(CantileverProblem(nu=0.3), "displacement")).__name__
    'LinearElastic'
    """
    from pigfem.core.errors import InputError
    from pigfem.core.materials import LinearElastic
    from pigfem.fem.constitutive import LinearModel

    if pb.nu < 0.5:
        return LinearElastic(pb.E, pb.nu)
    if formulation != "mixed":
        raise InputError("nu = 0.5 is incompressible: use formulation='mixed'")
    return LinearModel(pb.shear_modulus, math.inf)


def fem_cantilever(pb, size: float, formulation: str = "mixed", material=None) -> FemRung:
    """Solve the exact-data cantilever with the P2 (or P2/P1) FEM on a structured mesh.

    Parameters
    ----------
    pb : pigfem.analytical.cantilever.CantileverProblem
        Beam, material and load.
    size : float
        Element size [m]; ``h / size`` should be even so that a node sits at ``(L, 0)``.
    formulation : {"mixed", "displacement"}
        Taylor-Hood u/p or displacement P2.
    material : optional
        Overrides :func:`fem_material` (the stability probes).

    Notes
    -----
    Displacement of Timoshenko & Goodier's solution on ``left``, its tractions on ``right``,
    ``top`` and ``bottom`` (zero on the latter two), as for the BEM
    (:func:`pigfem.bem.beam.exact_boundary_conditions`).

    Examples
    --------
    Thesis Table 6.1's incompressible beam on a coarse 0.5 m Taylor-Hood mesh:

    >>> from pigfem.analytical.cantilever import TABLE_6_1
    >>> from pigfem.fem.cantilever import fem_cantilever
    >>> rung = fem_cantilever(TABLE_6_1, size=0.5)
    >>> round(rung.tip_deflection * 1e6, 2), rung.rel_error < 1e-3  # [um], exact 39.75
    (39.75, True)
    """
    from pigfem.analytical.cantilever import tip_deflection
    from pigfem.fem.solid import Fix, SolidProblem, Traction
    from pigfem.mesh.geometry import rectangle_mesh

    c = pb.h / 2.0
    mesh = rectangle_mesh(pb.L, pb.h, size, origin=(0.0, -c), structured=True).mesh
    u = exact_field(pb)
    t0 = time.perf_counter()
    conds = [
        Fix(0, lambda x: u(x)[0], boundary="left"),
        Fix(1, lambda x: u(x)[1], boundary="left"),
        Traction("right", exact_traction(pb, (1.0, 0.0))),
        Traction("top", exact_traction(pb, (0.0, 1.0))),
        Traction("bottom", exact_traction(pb, (0.0, -1.0))),
    ]
    prob = SolidProblem(
        mesh,
        material if material is not None else fem_material(pb, formulation),
        kinematics="plane_strain",
        formulation=formulation,
        order=2,
        conditions=conds,
    )
    sol = prob.solve()
    dt = time.perf_counter() - t0
    tip = -float(prob.displacement(sol)[prob.point_dof((pb.L, 0.0), 1)])
    ref = tip_deflection(pb)
    err, norm = prob.l2_error(sol, u)
    return FemRung(
        float(size), int(prob.ndofs), tip, abs(tip - ref) / ref, err / norm, dt, sol.iterations
    )
