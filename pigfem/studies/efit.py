"""The thesis's E-fit: the linear-material modulus that matches a non-linear disk (Ch. 3.2.1).

The thesis chose the linear material's Young's modulus (12.25 MPa at ``nu = 0.45``) so that
the linear-material disk FEM gives the Fcirc of the Mooney-Rivlin disk FEM at 3 % oversize
and 53.25 % clamping. For St.Venant-Kirchhoff and Hencky the stress is ``E`` times a function
of the deformation gradient and ``nu``, so at a fixed displacement field Fcirc is exactly
proportional to ``E``: one solve per material gives the fit, no iteration.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from pigfem.core.constants import E_THESIS, NU_THESIS
from pigfem.core.errors import InputError
from pigfem.core.sealing_disk import SealingDisk

__all__ = ["EFit", "fit_linear_E", "linear_material"]


@dataclass(frozen=True)
class EFit:
    """Result of :func:`fit_linear_E` (SI units; Fcirc per radian).

    Attributes
    ----------
    E : fitted Young's modulus [Pa]
    form : ``"svk"`` or ``"hencky"``
    nu : Poisson's ratio of the linear material [-]
    oversize_pct : oversize of the match [%]
    fcirc_target : Fcirc of the non-linear disk [N/rad]
    fcirc_trial : Fcirc of the linear disk at ``E_trial`` [N/rad]
    E_trial : modulus of the trial solve [Pa]
    dofs : unknowns of each solve
    runtime_s : wall time of both solves [s]
    """

    E: float
    form: str
    nu: float
    oversize_pct: float
    fcirc_target: float
    fcirc_trial: float
    E_trial: float
    dofs: int
    runtime_s: float

    def row(self) -> dict:
        return {
            k: (v if isinstance(v, (str, int)) else float(v)) for k, v in self.__dict__.items()
        }


def linear_material(form: str, E: float, nu: float):
    """The large-deformation "linear" material of a form.

    Parameters
    ----------
    form : {"svk", "hencky"}
        St.Venant-Kirchhoff (Green-Lagrange strain) or Hencky (logarithmic strain).
    E : float
        Young's modulus [Pa].
    nu : float
        Poisson's ratio [-].

    Examples
    --------
    >>> from pigfem.studies.efit import linear_material
    >>> type(linear_material("hencky", 12.25e6, 0.45)).__name__
    'Hencky'
    """
    from pigfem.core.inputs import material_from

    if form not in ("svk", "hencky"):
        raise InputError(f"form must be 'svk' or 'hencky', got {form!r}")
    return material_from(form, E, nu)


def fit_linear_E(
    disk: SealingDisk,
    mr_material,
    oversize_pct: float = 3.0,
    form: str = "svk",
    *,
    nu: float = NU_THESIS,
    mu: float = 0.3,
    E_trial: float = E_THESIS,
    measure: str = "outermost",
    size: float | None = None,
    refine: int = 2,
) -> EFit:
    """The linear modulus whose disk FEM gives the non-linear disk's Fcirc at one oversize.

    Parameters
    ----------
    disk : SealingDisk
        Geometry (the thesis: Baker Hughes, 53.25 % clamping).
    mr_material : pigfem.core.materials object
        The non-linear reference material (Mooney-Rivlin, neo-Hooke, ...).
    oversize_pct : float
        Oversize of the match [%] (thesis: 3).
    form : {"svk", "hencky"}
        Large-deformation form of the linear material.
    nu : float
        Poisson's ratio of the linear material [-] (thesis: 0.45).
    mu : float
        Friction coefficient of the rim load [-] (thesis FEM: 0.3).
    E_trial : float
        Modulus of the one linear solve [Pa]; the answer does not depend on it.
    measure : {"outermost", "load_point"}
        Where the oversize is measured (see :meth:`pigfem.fem.disk.tip.DiskModel.sweep`).
    size : float, optional
        Element size [m] (default ``t / 3``).
    refine : int
        Mesh refinement levels at the rim and the spacer edge.

    Returns
    -------
    EFit

    Raises
    ------
    InputError
        Bad oversize, modulus or form.
    ConvergenceError
        When either disk does not reach the oversize.

    Notes
    -----
    Thesis Ch. 3.2.1. With :math:`S = E\\,\\hat S(\\mathbf F, \\nu)` the discrete equilibrium
    :math:`E\\,\\hat f_{int}(u) = \\lambda f_1` has, for every ``E``, the same solution path
    ``u`` with :math:`\\lambda \\propto E`, so Fcirc at a fixed oversize scales with ``E``:

    .. math:: E_{fit} = E_{trial}\\,F_{circ}^{MR}(\\delta) / F_{circ}^{lin}(\\delta; E_{trial})

    Examples
    --------
    pigfem's assumed Mooney-Rivlin disk material at the thesis's 3 % oversize, on a coarse
    mesh (the thesis found 12.25 MPa for its own, unpublished constants):

    >>> from pigfem.core import get_disk
    >>> from pigfem.core.materials import default_mooney_rivlin
    >>> from pigfem.studies.efit import fit_linear_E
    >>> fit = fit_linear_E(get_disk("bh-53"), default_mooney_rivlin(), size=0.015, refine=0)
    >>> fit.form, round(fit.E / 1e6, 1)
    ('svk', 13.2)
    """
    from pigfem.fem.disk.tip import DiskModel, TipLoad

    if not np.isfinite(oversize_pct) or oversize_pct <= 0:
        raise InputError(f"oversize_pct must be finite and > 0, got {oversize_pct}")
    if not np.isfinite(E_trial) or E_trial <= 0:
        raise InputError(f"E_trial must be finite and > 0, got {E_trial}")
    linear = linear_material(form, E_trial, nu)
    load = TipLoad(mu)
    t0 = time.perf_counter()
    fc = []
    dofs = 0
    for mat in (mr_material, linear):
        model = DiskModel(disk, mat, load, size=size, refine=refine)
        sw = model.sweep([float(oversize_pct)], measure=measure)
        fc.append(float(sw.points[-1].fcirc))
        dofs = model.dofs
    return EFit(
        E=E_trial * fc[0] / fc[1],
        form=form,
        nu=float(nu),
        oversize_pct=float(oversize_pct),
        fcirc_target=fc[0],
        fcirc_trial=fc[1],
        E_trial=float(E_trial),
        dofs=dofs,
        runtime_s=time.perf_counter() - t0,
    )
