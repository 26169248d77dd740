"""The correction factor between the analytical wall force model and the disk FEM.

The thesis (Ch. 3.3) found that the analytical model underpredicts its linear-material FEM
by a constant factor ``Cor = 1.45`` over 1-6 % oversize, for all clamping rates and
thicknesses it tried. pigfem derives the factor from its own FEM, honestly: the analytical
model is evaluated at the oversize the FEM reached (measured at the outermost rim point,
where the pipe touches), the pointwise ratios FEM / analytical are reported, and the
least-squares constant factor with its spread.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from concurrent.futures import Executor, as_completed
from dataclasses import dataclass, field

import numpy as np

from pigfem.core.constants import E_THESIS, NU_THESIS
from pigfem.core.errors import InputError
from pigfem.core.inputs import DEFAULT_MATERIAL, material_from

__all__ = [
    "CASES",
    "DERIVED_FACTORS",
    "CorrectionCase",
    "CorrectionStudy",
    "correction_study",
    "derived_factor",
    "run_case",
]

#: (clamping [-], thickness [m]) of the thesis's study: three clamping rates at 15 mm and
#: thickness variations at 53.25 % (thesis Ch. 3.2)
CASES = (
    (0.5325, 0.015),
    (0.6228, 0.015),
    (0.76, 0.015),
    (0.5325, 0.010),
    (0.5325, 0.013),
    (0.5325, 0.020),
)
OVERSIZES_PCT = (1.0, 2.0, 3.0, 4.0, 5.0, 6.0)
#: thesis material of the linear FEM and the analytical model
E_LINEAR, NU_LINEAR, MU = E_THESIS, NU_THESIS, 0.3
#: a factor counts as constant when every pointwise ratio lies within this band of it:
#: about the accuracy with which the thesis's Fig. 3.9/3.10 can be read
CONSTANT_BAND = 0.05
#: pigfem's own factor per disk (clamping [-], thickness [m]): the least-squares C of
#: :func:`correction_study` with Hencky, 1-6 % oversize, the default mesh (measured with
#: ``pigfem correction --material hencky``; the verification case ``correction_factor``
#: checks them against its own run). The thesis used 1.45 for every disk.
DERIVED_FACTORS = {
    (0.5325, 0.015): 1.451,
    (0.6228, 0.015): 1.460,
    (0.76, 0.015): 1.256,
    (0.5325, 0.010): 1.322,
    (0.5325, 0.013): 1.412,
    (0.5325, 0.020): 1.498,
}
#: a disk matches a :data:`DERIVED_FACTORS` entry within this (the thesis prints clamping
#: rates to four digits and thicknesses to the millimetre)
_MATCH = 1e-6


@dataclass(frozen=True)
class CorrectionCase:
    """FEM and analytical Fcirc [N/rad] of one disk at the oversizes the FEM reached."""

    clamping: float
    thickness: float
    oversize_pct: tuple[float, ...]
    fcirc_fem: tuple[float, ...]
    fcirc_analytical: tuple[float, ...]
    beta_analytical: tuple[float, ...]
    rim_rotation_fem: tuple[float, ...]
    dofs: int
    runtime_s: float
    failure: str | None = None

    @property
    def ratio(self) -> np.ndarray:
        return np.asarray(self.fcirc_fem) / np.asarray(self.fcirc_analytical)

    def to_dict(self) -> dict:
        d = {k: v for k, v in self.__dict__.items()}
        d["ratio"] = self.ratio.tolist()
        return d


@dataclass(frozen=True)
class CorrectionStudy:
    """The derived correction factor and how constant it is."""

    material: str
    measure: str
    correction_factor: float
    spread: dict
    constant: bool
    cases: tuple[CorrectionCase, ...] = field(repr=False)
    runtime_s: float = 0.0

    def to_dict(self) -> dict:
        return {
            "material": self.material,
            "measure": self.measure,
            "correction_factor": self.correction_factor,
            "spread": self.spread,
            "constant": self.constant,
            "constant_band": CONSTANT_BAND,
            "runtime_s": self.runtime_s,
            "cases": [c.to_dict() for c in self.cases],
        }


def run_case(
    clamping: float,
    thickness: float,
    material: str = DEFAULT_MATERIAL,
    oversizes_pct: Sequence[float] = OVERSIZES_PCT,
    size: float | None = None,
    measure: str = "outermost",
) -> CorrectionCase:
    """One disk of the study: FEM sweep (partial on failure) and the analytical model.

    Parameters
    ----------
    clamping : float
        ``rp / rs`` [-] of the Baker Hughes disk.
    thickness : float
        ``t`` [m].
    material : str
        See :func:`pigfem.core.inputs.material_from`.
    oversizes_pct : sequence of float
        Target oversizes [%].
    size : float, optional
        Element size [m] (default of :class:`~pigfem.fem.disk.tip.DiskModel`).
    measure : {"outermost", "load_point"}
        Where the FEM's oversize is measured; the analytical model is evaluated there.

    Returns
    -------
    CorrectionCase

    Notes
    -----
    Thesis Ch. 3.3: the pointwise ratio :math:`F_{circ}^{FEM} / F_{circ}^{an}` at the
    oversize the FEM reached (thesis: about 1.45 for 1-6 % oversize).

    Examples
    --------
    The Baker Hughes disk at 1 % oversize on a coarse mesh (element size ``t``):

    >>> from pigfem.studies.correction import run_case
    >>> case = run_case(0.5325, 0.015, oversizes_pct=[1.0], size=0.015)
    >>> case.failure, round(float(case.ratio[0]), 2)
    (None, 1.49)
    """
    from pigfem.analytical.wall import wall_force
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.disk.tip import DiskModel, TipLoad

    t0 = time.perf_counter()
    disk = get_disk("bh-53", clamping=clamping, t=thickness)
    model = DiskModel(disk, material_from(material), TipLoad(MU), size=size)
    sw = model.sweep(oversizes_pct, measure=measure, partial=True)
    ov = sw.column("oversize_pct")
    if ov.size:
        an = wall_force(disk, ov, E=E_LINEAR, nu=NU_LINEAR, mu=MU)
        fa, ba = tuple(np.atleast_1d(an.fcirc)), tuple(np.atleast_1d(an.beta))
    else:
        fa = ba = ()
    return CorrectionCase(
        clamping=clamping,
        thickness=thickness,
        oversize_pct=tuple(ov.tolist()),
        fcirc_fem=tuple(sw.column("fcirc").tolist()),
        fcirc_analytical=fa,
        beta_analytical=ba,
        rim_rotation_fem=tuple(sw.column("rim_rotation").tolist()),
        dofs=model.dofs,
        runtime_s=time.perf_counter() - t0,
        failure=sw.failure,
    )


def derived_factor(clamping: float, thickness: float) -> float:
    """pigfem's derived correction factor for a Baker Hughes disk of the thesis's study.

    Parameters
    ----------
    clamping : float
        ``rp / rs`` [-].
    thickness : float
        ``t`` [m].

    Returns
    -------
    float
        :data:`DERIVED_FACTORS` of that disk [-].

    Raises
    ------
    InputError
        For a disk the study did not run (run ``pigfem correction`` for it instead).

    Notes
    -----
    Thesis Ch. 3.3 and Table 4.1: the analytical model's corrected modulus is
    :math:`E_{fit} = C\\,E`; the thesis's :math:`C = 1.45`, pigfem's the least-squares
    factor of its Hencky FEM over 1-6 % oversize.

    Examples
    --------
    >>> from pigfem.studies.correction import derived_factor
    >>> derived_factor(0.5325, 0.015), derived_factor(0.76, 0.015)
    (1.451, 1.256)
    """
    for (c, t), value in DERIVED_FACTORS.items():
        if abs(c - clamping) <= _MATCH and abs(t - thickness) <= _MATCH:
            return value
    known = ", ".join(f"{100 * c:.2f} % / {1000 * t:g} mm" for c, t in DERIVED_FACTORS)
    raise InputError(
        f"no derived correction factor for clamping {clamping:.4f}, t {thickness} m "
        f"(known: {known}); run 'pigfem correction' for this disk and give the factor"
    )


def _run(args):
    return run_case(*args)


def correction_study(
    material: str = DEFAULT_MATERIAL,
    *,
    cases=CASES,
    oversizes_pct=OVERSIZES_PCT,
    size: float | None = None,
    measure: str = "outermost",
    executor: Executor | None = None,
    progress=None,
) -> CorrectionStudy:
    """Derive the correction factor FEM / analytical over the thesis's cases.

    Parameters
    ----------
    material : str
        FEM material (:func:`pigfem.core.inputs.material_from`); the thesis's
        "linear material".
    cases : sequence of (clamping, thickness)
        Disks to run (default :data:`CASES`).
    oversizes_pct : sequence of float
        Oversizes [%] of each sweep.
    size : float, optional
        FEM element size [m].
    measure : {"outermost", "load_point"}
        Where oversize is measured in the FEM.
    executor : concurrent.futures.Executor, optional
        Runs the cases in parallel (a process pool, a Dask executor); serial by default.
    progress : callable, optional
        ``progress(case)`` after each finished case, in the order they finish.

    Notes
    -----
    The constant factor is the least-squares fit of :math:`F_{FEM} = C F_{an}` over every
    converged point,

    .. math:: C = \\frac{\\sum F_{FEM} F_{an}}{\\sum F_{an}^2},

    and it is called constant when every ratio lies within :data:`CONSTANT_BAND` of C.

    Examples
    --------
    The thesis's six disks (clamping [-], thickness [m]), and a one-point study of the
    first on a coarse mesh (the full study takes minutes):

    >>> from pigfem.studies.correction import CASES, correction_study
    >>> len(CASES), CASES[0]
    (6, (0.5325, 0.015))
    >>> study = correction_study(cases=CASES[:1], oversizes_pct=[1.0], size=0.015)
    >>> round(study.correction_factor, 2), study.constant
    (1.49, True)
    """
    material_from(material)  # validate before any work
    t0 = time.perf_counter()
    jobs = [(c, t, material, tuple(oversizes_pct), size, measure) for c, t in cases]
    if executor is None:
        results = []
        for j in jobs:
            results.append(_run(j))
            if progress is not None:
                progress(results[-1])
    else:
        futures = {executor.submit(_run, j): i for i, j in enumerate(jobs)}
        done: dict[int, CorrectionCase] = {}
        for fut in as_completed(futures):
            done[futures[fut]] = fut.result()
            if progress is not None:
                progress(done[futures[fut]])
        results = [done[i] for i in range(len(jobs))]
    fem = np.concatenate([np.asarray(c.fcirc_fem) for c in results])
    an = np.concatenate([np.asarray(c.fcirc_analytical) for c in results])
    if fem.size == 0:
        raise InputError("no FEM point converged in the correction study")
    cfac = float(fem @ an / (an @ an))
    ratio = fem / an
    per_case = [
        {
            "clamping": c.clamping,
            "thickness": c.thickness,
            "least_squares": float(
                np.dot(c.fcirc_fem, c.fcirc_analytical)
                / np.dot(c.fcirc_analytical, c.fcirc_analytical)
            )
            if c.fcirc_fem
            else None,
            "min": float(c.ratio.min()) if c.fcirc_fem else None,
            "max": float(c.ratio.max()) if c.fcirc_fem else None,
            "points": len(c.fcirc_fem),
            "failure": c.failure,
        }
        for c in results
    ]
    spread = {
        "min": float(ratio.min()),
        "max": float(ratio.max()),
        "cv": float(ratio.std() / ratio.mean()),
        "max_deviation": float(np.max(np.abs(ratio / cfac - 1.0))),
        "points": int(ratio.size),
        "per_case": per_case,
    }
    return CorrectionStudy(
        material=material,
        measure=measure,
        correction_factor=cfac,
        spread=spread,
        constant=bool(spread["max_deviation"] <= CONSTANT_BAND),
        cases=tuple(results),
        runtime_s=time.perf_counter() - t0,
    )
