"""``pigfem bench fem-peer``: the disk sweep of pigfem beside the same model in FElupe.

The peer is FElupe (https://github.com/adtzlr/felupe, GPL-3), an independent hyperelastic
FEM code on numpy and scipy. It is an optional dependency (``pip install 'pigfem[peer]'``),
imported only here and called as an external library: its assembly evaluates the residual and
the tangent, nothing of it is copied into pigfem. Both codes get the same problem:

- the Baker Hughes disk ``get_disk("bh-53")`` (53.25 % clamping) on the same gmsh mesh:
  FElupe's mesh is built from the points and triangles of pigfem's
  :func:`pigfem.mesh.geometry.disk_mesh`, with a mid-edge point per mesh edge (6-node
  quadratic triangles, the same P2 space, so the DOF counts are equal). FElupe 11.3.0's
  ``QuadraticTriangle`` differentiates quadratic fields wrongly (see
  :func:`pigfem.bench.felupe_disk.stock_gradient_error`); while it does, FElupe gets the P2
  element of :func:`pigfem.bench.felupe_disk.p2_triangle` as a user element instead, and the
  Fcirc of the stock element is reported beside;
- the same quadrature (scikit-fem's degree-4 triangle rule, which pigfem uses for P2,
  passed to FElupe as a quadrature scheme; FElupe's default for quadratic triangles is the
  3-point degree-2 rule);
- compressible neo-Hooke, ``psi = mu/2 (J^(-2/3) I1 - 3) + K/2 (J - 1)^2``, with the
  small-strain moduli of ``E = 12.25 MPa``, ``nu = 0.45`` (FElupe's ``NeoHooke`` and pigfem's
  :class:`pigfem.core.materials.NeoHooke` are this energy; FElupe has no Hencky material
  without an automatic-differentiation backend);
- axisymmetry (FElupe's axial coordinate first, radial second), the clamp faces fixed
  axially only, the dead corner-ramp traction of
  ``TipLoad(mu=0.3, patch="corner", corner_fraction=0.3)`` on the rim face, integrated with
  the same 3-point Gauss rule per rim edge as pigfem's facet forms;
- displacement control of the radial displacement of the rim-centre DOF
  (``measure="load_point"``) through 28 targets, 0.25 % to 7 % oversize, with the load factor
  as extra unknown.

pigfem runs its own :meth:`pigfem.fem.disk.tip.DiskModel.sweep`. FElupe's Newton solver has
no load-factor unknown, so the FElupe side is driven by the bordered Newton of this module
with pigfem's linear solver (the block elimination of the bordered system with the LDL^T
of the symmetric tangent), pigfem's convergence test and pigfem's step schedule; the times
therefore compare the assembly of residual and tangent, which is where the two codes
differ. A third sweep runs FElupe with its default solver (SuperLU on the assembled
bordered matrix), the comparison a FElupe user would see. The codes are timed alternately
in one process and medians are reported.
"""

from __future__ import annotations

import statistics
import time

import numpy as np

from pigfem.bench.felupe_disk import (
    FELUPE_MISSING,
    FelupeDisk,
    _felupe,
    stock_gradient_error,
)
from pigfem.core.constants import E_THESIS, NU_THESIS

__all__ = ["PEER_SIZES", "REPEAT", "REPORT_AT_PCT", "TARGETS_PCT", "bench", "compare"]

#: element sizes [m] of the two meshes: 2494 and 10086 DOFs with ``refine=2``
PEER_SIZES = (0.0037, 0.0014)
#: the oversize targets [%]: 0.25 % steps to 7 %
TARGETS_PCT = tuple(0.25 * k for k in range(1, 29))
#: oversizes [%] at which the Fcirc of the two codes is compared
REPORT_AT_PCT = (1.0, 2.0, 3.0, 4.0, 5.0, 6.0)
#: timed repetitions per code and mesh, alternating pigfem and FElupe
REPEAT = 3
#: the disk material: small-strain Young's modulus [Pa] and Poisson ratio [-]
E_DISK, NU_DISK = E_THESIS, NU_THESIS


def _pigfem_stats(sweep) -> dict:
    its = [p.newton_iterations for p in sweep.points]
    return {"iterations": its, "steps": [p.steps for p in sweep.points]}


def _stats(times, iterations, steps) -> dict:
    total = statistics.median(times)
    n_it = sum(iterations)
    return {
        "sweep_s": total,
        "iterations_per_target_mean": n_it / len(iterations),
        "iterations_per_target_max": max(iterations),
        "steps_total": sum(steps),
        "s_per_iteration": total / n_it,
    }


def _compare_mesh(size, targets, report_at, repeat, refine, stock_check) -> dict:
    from pigfem.core.materials import NeoHooke
    from pigfem.core.sealing_disk import get_disk
    from pigfem.fem.disk.tip import DiskModel, TipLoad

    disk = get_disk("bh-53")
    material = NeoHooke.from_E_nu(E_DISK, NU_DISK)
    load = TipLoad(mu=0.3, patch="corner", corner_fraction=0.3)
    setup = {"pigfem": [], "felupe": []}
    times = {"pigfem": [], "felupe": [], "felupe_superlu": []}
    pig = fel = None
    for _ in range(repeat):
        # alternate the codes, so drifts of the machine's speed hit both alike
        t0 = time.perf_counter()
        model = DiskModel(disk, material, load, size=size, refine=refine)
        setup["pigfem"].append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        pig = model.sweep(targets, measure="load_point")
        times["pigfem"].append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        peer = FelupeDisk(disk, material, load, size=size, refine=refine)
        setup["felupe"].append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        fel = peer.sweep(targets)
        times["felupe"].append(time.perf_counter() - t0)
        # FElupe with its own default linear solver on the assembled bordered matrix
        lu = FelupeDisk(disk, material, load, size=size, refine=refine, solver="superlu")
        t0 = time.perf_counter()
        fel_lu = lu.sweep(targets)
        times["felupe_superlu"].append(time.perf_counter() - t0)
    ps = _pigfem_stats(pig)
    out_p = _stats(times["pigfem"], ps["iterations"], ps["steps"])
    out_f = _stats(times["felupe"], fel.newton_iterations, fel.steps)
    out_lu = _stats(times["felupe_superlu"], fel_lu.newton_iterations, fel_lu.steps)
    fc_p = np.array([p.fcirc for p in pig.points])
    fc_f = np.array(fel.fcirc)
    idx = [int(np.argmin(np.abs(np.asarray(targets) - a))) for a in report_at]
    # the discretizations are the same: both codes' residuals at one state must agree
    x_pig = peer.to_pigfem(model, fel.x)
    fint_p, _, _ = model.problem.full_residual(x_pig, 0.0, tangent=False)
    fint_f = peer.internal_force(fel.x).reshape(-1, 2) / (2.0 * np.pi)
    fint_f = peer.to_pigfem(model, fint_f)
    fext_p = -model.problem.full_residual(np.zeros_like(x_pig), 1.0, tangent=False)[0]
    fext_f = peer.to_pigfem(model, peer.fext.reshape(-1, 2) / (2.0 * np.pi))
    stock = None
    if stock_check and peer.element != "stock":
        # what FElupe's own quadratic triangle gives on the same problem (untimed)
        alt = FelupeDisk(disk, material, load, size=size, refine=refine, element="stock")
        fc_s = np.array(alt.sweep(targets).fcirc)
        stock = ((fc_s[idx] - fc_p[idx]) / fc_p[idx]).tolist()
    return {
        "element": peer.element,
        "fcirc_rel_diff_stock": stock,
        "dofs": (model.dofs, peer.ndofs),
        "setup_s": (statistics.median(setup["pigfem"]), statistics.median(setup["felupe"])),
        "pigfem": out_p,
        "felupe": out_f,
        "felupe_superlu": out_lu,
        "superlu_fcirc_rel_diff": float(np.max(np.abs(np.array(fel_lu.fcirc) - fc_f) / fc_f)),
        "fcirc_pigfem": fc_p[idx].tolist(),
        "fcirc_rel_diff": ((fc_f[idx] - fc_p[idx]) / fc_p[idx]).tolist(),
        "fcirc_max_rel_diff_all_targets": float(np.max(np.abs(fc_f - fc_p) / fc_p)),
        "internal_force_rel_diff": float(np.abs(fint_f - fint_p).max() / np.abs(fint_p).max()),
        "load_vector_rel_diff": float(np.abs(fext_f - fext_p).max() / np.abs(fext_p).max()),
    }


def compare(
    sizes=PEER_SIZES,
    targets=TARGETS_PCT,
    report_at=REPORT_AT_PCT,
    repeat: int = REPEAT,
    refine: int = 2,
    stock_check: bool = True,
) -> dict:
    """Time the load-point disk sweep in pigfem and in FElupe and compare their Fcirc.

    Parameters
    ----------
    sizes : sequence of float
        Element sizes [m] of :func:`pigfem.mesh.geometry.disk_mesh`, one comparison each.
    targets : sequence of float
        Increasing oversizes [%] (at the rim centre).
    report_at : sequence of float
        Oversizes [%] among ``targets`` where the relative Fcirc difference is reported.
    repeat : int
        Sweeps per code and mesh, alternating the codes; medians are reported.
    refine : int
        Mesh refinement levels (as ``DiskModel``).
    stock_check : bool
        When FElupe's ``QuadraticTriangle`` fails
        :func:`pigfem.bench.felupe_disk.stock_gradient_error`, also sweep the first mesh once
        with it (untimed) and report its Fcirc difference.

    Returns
    -------
    dict
        ``{"skipped": FELUPE_MISSING}`` without FElupe. Otherwise, per mesh (lists in the
        order of ``sizes``): ``dofs`` (equal in both codes), per code ``*_sweep_s`` (median
        wall time of the sweep [s]), ``*_setup_s`` (mesh, spaces, load vector [s]),
        ``*_iterations_per_target_mean`` / ``_max``, ``*_steps_total``,
        ``*_s_per_iteration`` [s]; ``felupe_over_pigfem_sweep`` (time ratio) and
        ``felupe_over_pigfem_per_iteration``; the same FElupe sweep with SuperLU on the
        assembled bordered matrix (FElupe's default solver): ``felupe_superlu_sweep_s``,
        ``felupe_superlu_s_per_iteration``, ``felupe_superlu_over_pigfem_sweep`` and
        ``felupe_superlu_fcirc_rel_diff`` (against the LDL^T sweep [-]);
        ``fcirc_pigfem_N_per_rad_<dofs>`` and
        ``fcirc_rel_diff_<dofs>`` (FElupe minus pigfem over pigfem [-]) at ``report_at``;
        ``internal_force_rel_diff`` and ``load_vector_rel_diff``: max-norm differences [-]
        of the two codes' internal forces at FElupe's last state and of their load
        vectors, which are round-off if the discretizations are the same;
        ``felupe_element``, ``felupe_stock_gradient_error`` and, when the stock element
        is wrong, ``fcirc_rel_diff_<dofs>_stock_element`` on the first mesh.

    Notes
    -----
    FElupe's ``newtonrhapson`` drives loads, not displacements, so the FElupe sweep solves
    the bordered system of displacement control (Crisfield, Non-linear Finite Element
    Analysis of Solids and Structures, Vol. 1, 1991, Sec. 9.2) with the load factor
    :math:`\\lambda` as unknown, on FElupe's internal forces :math:`f_{int}`, tangent
    :math:`K` and the dead load pattern :math:`f_{ext}`, controlling the radial displacement
    :math:`q_k` of the rim centre:

    .. math:: \\begin{bmatrix} K & -f_{ext} \\\\ e_k^T & 0 \\end{bmatrix}
              \\begin{bmatrix} \\Delta q \\\\ \\Delta\\lambda \\end{bmatrix}
              = -\\begin{bmatrix} f_{int}(q) - \\lambda f_{ext} \\\\ q_k - \\bar u
              \\end{bmatrix}

    solved by pigfem's :class:`pigfem.fem.control.BorderedMatrix` (one LDL^T of the
    symmetric tangent, two back-substitutions), as in pigfem. A state converges
    when :math:`\\|r\\| \\le 10^{-9} (\\|f_{int}\\| + \\lambda \\|f_{ext}\\| + f_0)` and
    :math:`|\\Delta q_{k-1} \\cdot r_k| \\le 10^{-8} |\\Delta q_0 \\cdot r_0|`, pigfem's
    criteria (:func:`pigfem.fem.newton.newton`). There is no line search: where a full
    Newton step does not reduce the residual, pigfem backtracks while this driver fails the
    step and halves it, which costs a few iterations (on the 10k-DOF mesh at the first
    target). The steps follow ``DiskModel``: the whole move per target, predicted along
    the secant of the last two converged targets (from the first one, the tangent step);
    a failed step is halved.
    """
    if _felupe() is None:
        return {"skipped": FELUPE_MISSING}
    targets = tuple(float(t) for t in targets)
    if not all(np.isclose(targets, a).any() for a in report_at):
        from pigfem.core.errors import InputError

        raise InputError("every report_at oversize must be one of the targets")
    rows = [
        _compare_mesh(float(s), targets, report_at, int(repeat), refine, stock_check and i == 0)
        for i, s in enumerate(sizes)
    ]
    fem = _felupe()
    used = rows[0]["element"]
    out: dict = {
        "felupe_version": fem.__version__,
        "element": "6-node quadratic triangles (P2), displacement only, the same 6-point "
        "degree-4 rule in both codes",
        "felupe_element": "felupe.QuadraticTriangle"
        if used == "stock"
        else "a P2 user element of this bench (felupe.Element subclass)",
        "felupe_stock_gradient_error": stock_gradient_error(fem),
        "material": f"neo-Hooke from E = {E_DISK:g} Pa, nu = {NU_DISK:g}",
        "targets_pct": f"{targets[0]:g} .. {targets[-1]:g} ({len(targets)} targets)",
        "repeat": int(repeat),
        "dofs": [r["dofs"][0] for r in rows],
        "dofs_felupe": [r["dofs"][1] for r in rows],
    }
    for code, j in (("pigfem", 0), ("felupe", 1)):
        out[f"{code}_setup_s"] = [r["setup_s"][j] for r in rows]
        for key in rows[0][code]:
            out[f"{code}_{key}"] = [r[code][key] for r in rows]
    out["felupe_over_pigfem_sweep"] = [
        r["felupe"]["sweep_s"] / r["pigfem"]["sweep_s"] for r in rows
    ]
    out["felupe_over_pigfem_per_iteration"] = [
        r["felupe"]["s_per_iteration"] / r["pigfem"]["s_per_iteration"] for r in rows
    ]
    for key in ("sweep_s", "s_per_iteration"):
        out[f"felupe_superlu_{key}"] = [r["felupe_superlu"][key] for r in rows]
    out["felupe_superlu_over_pigfem_sweep"] = [
        r["felupe_superlu"]["sweep_s"] / r["pigfem"]["sweep_s"] for r in rows
    ]
    out["felupe_superlu_fcirc_rel_diff"] = [r["superlu_fcirc_rel_diff"] for r in rows]
    out["fcirc_at_pct"] = list(report_at)
    for r in rows:
        n = r["dofs"][0]
        out[f"fcirc_pigfem_N_per_rad_{n}"] = r["fcirc_pigfem"]
        out[f"fcirc_rel_diff_{n}"] = r["fcirc_rel_diff"]
    out["fcirc_max_rel_diff_all_targets"] = [r["fcirc_max_rel_diff_all_targets"] for r in rows]
    out["internal_force_rel_diff"] = [r["internal_force_rel_diff"] for r in rows]
    out["load_vector_rel_diff"] = [r["load_vector_rel_diff"] for r in rows]
    if rows[0]["fcirc_rel_diff_stock"] is not None:
        n = rows[0]["dofs"][0]
        out[f"fcirc_rel_diff_{n}_stock_element"] = rows[0]["fcirc_rel_diff_stock"]
    return out


def bench() -> dict:
    """The ``fem-peer`` bench: :func:`compare` at about 2.5k and 10k DOFs (minutes)."""
    return compare()
