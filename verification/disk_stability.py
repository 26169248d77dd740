"""Disk FEM stability: near-incompressible, high clamping, large oversize, friction, thickness.

Each entry runs a :class:`pigfem.fem.disk.tip.DiskModel` sweep (displacement control at the rim
centre, oversize at the outermost rim point) and must converge with sane output (positive
Fcirc rising with oversize, the outermost point on the pipe) or stop with a named pigfem
error (``ConvergenceError`` naming the last converged oversize):

- nu 0.45 (P2 displacement), 0.49, 0.499, 0.4999 (Taylor-Hood, chosen automatically);
- the 76 % disk through its limit point to 7 % (Hencky and Mooney-Rivlin; full: also SVK);
- 30 % oversize (the thesis's Fig. 3.7b range; Mooney-Rivlin, full: also SVK and Hencky);
- mu 0 and 0.9 (at mu 0 the problem is symmetric in z: the disk may bend either way);
- thickness 5 and 30 mm.

The quick level uses a coarser mesh (t/2) and fewer entries; the full level the default mesh.
Besides the matrix, two checks: Fcirc at nu 0.4999 lies within the nu trend (it must not lock:
the mixed form keeps it within a few percent of nu 0.499), and the 76 % Hencky disk reaches 7 %.
"""

from __future__ import annotations

import numpy as np

from pigfem.verify import Case, compare, probe

NAME = "disk_stability"
E = 12.25e6  # [Pa]
MU = 0.3
#: nu 0.499 -> 0.4999 changes the bulk modulus 10x but Fcirc of a bending disk by less than
#: the 0.49 -> 0.499 step; a locking element would stiffen it by orders of magnitude
LOCKING_TOL = 0.05
SIZE_T = {"quick": 1 / 2, "full": 1 / 3}
NUS = {"quick": (0.45, 0.499, 0.4999), "full": (0.45, 0.49, 0.499, 0.4999)}
OVERSIZES = {"quick": (1.0, 3.0), "full": (1.0, 3.0, 5.0, 7.0)}
TO_7 = (1.0, 3.0, 5.0, 7.0)
TO_30 = (3.0, 7.0, 15.0, 30.0)


def _sane(sw) -> bool:
    """Positive Fcirc rising with oversize; with friction the rim bends back (+rotation).

    Without friction the problem is symmetric in z and either bending direction is an
    equilibrium, so the sign of the rotation is not checked at mu = 0.
    """
    fc = sw.column("fcirc")
    rising = bool(fc.size and np.all(fc > 0) and np.all(np.diff(fc) > 0))
    with_friction = sw.points[0].ffriction > 0
    return rising and (not with_friction or bool(np.all(sw.column("rim_rotation") > 0)))


def _describe(sw) -> str:
    p = sw.points[-1]
    return (
        f"reached {p.oversize_pct:.3g} % at Fcirc {p.fcirc:.4g} N/rad, rim rotation "
        f"{p.rim_rotation:.3f} rad, {sw.dofs} dofs"
    )


def _iterations(sw) -> int:
    return int(sum(p.newton_iterations for p in sw.points))


def _sweep(disk, material, mu, oversizes, size_t):
    from pigfem.fem.disk.tip import DiskModel, TipLoad

    return DiskModel(disk, material, TipLoad(mu), size=size_t * disk.t).sweep(list(oversizes))


def entries(level: str):
    """(label, thunk) of every stability entry at a level."""
    from pigfem.core.materials import Hencky, StVenantKirchhoff, default_mooney_rivlin
    from pigfem.core.sealing_disk import get_disk

    h = SIZE_T[level]
    ov = OVERSIZES[level]
    bh53, bh76 = get_disk("bh-53"), get_disk("bh-76")
    out = []
    for nu in NUS[level]:
        out.append(
            (
                f"Hencky nu {nu:g}, bh-53, {ov[-1]:g} %",
                lambda nu=nu: _sweep(bh53, Hencky(E, nu), MU, ov, h),
            )
        )
    out.append(("Hencky bh-76 to 7 %", lambda: _sweep(bh76, Hencky(E, 0.45), MU, TO_7, h)))
    out.append(
        (
            "Mooney-Rivlin bh-76 to 7 %",
            lambda: _sweep(bh76, default_mooney_rivlin(), MU, TO_7, h),
        )
    )
    out.append(
        (
            "Mooney-Rivlin bh-53 to 30 %",
            lambda: _sweep(bh53, default_mooney_rivlin(), MU, TO_30, h),
        )
    )
    if level == "full":
        out.append(
            ("SVK bh-76 to 7 %", lambda: _sweep(bh76, StVenantKirchhoff(E, 0.45), MU, TO_7, h))
        )
        for mat in (StVenantKirchhoff(E, 0.45), Hencky(E, 0.45)):
            out.append(
                (
                    f"{type(mat).__name__} bh-53 to 30 %",
                    lambda mat=mat: _sweep(bh53, mat, MU, TO_30, h),
                )
            )
        out.append(
            (
                "Mooney-Rivlin nu 0.4999 bh-53",
                lambda: _sweep(bh53, default_mooney_rivlin(nu=0.4999), MU, ov, h),
            )
        )
    for mu in (0.0, 0.9):
        out.append(
            (
                f"Hencky mu {mu:g}, bh-53, {ov[-1]:g} %",
                lambda mu=mu: _sweep(bh53, Hencky(E, 0.45), mu, ov, h),
            )
        )
    for t in (0.005, 0.030):
        disk = get_disk("bh-53", t=t)
        out.append(
            (
                f"Hencky t {t * 1e3:g} mm, bh-53, {ov[-1]:g} %",
                lambda disk=disk: _sweep(disk, Hencky(E, 0.45), MU, ov, h),
            )
        )
    return out


def compute(level: str):
    results, stability, kept = [], [], {}

    for label, fn in entries(level):

        def run(fn=fn, label=label):
            sw = fn()
            kept[label] = sw
            return sw

        stability.append(
            probe("disk_fem", label, run, sane=_sane, describe=_describe, iterations=_iterations)
        )
    nus = NUS[level]
    a, b = (kept.get(f"Hencky nu {nu:g}, bh-53, {OVERSIZES[level][-1]:g} %") for nu in nus[-2:])
    if a is not None and b is not None:
        results.append(
            compare(
                NAME,
                f"Fcirc nu {nus[-1]:g} / nu {nus[-2]:g} - 1 at {OVERSIZES[level][-1]:g} % [-]",
                b.points[-1].fcirc / a.points[-1].fcirc - 1.0,
                0.0,
                LOCKING_TOL,
                kind="abs",
                dofs=b.dofs,
                runtime_s=b.runtime_s,
                source="pigfem: Taylor-Hood does not lock",
            )
        )
    s76 = kept.get("Hencky bh-76 to 7 %")
    results.append(
        compare(
            NAME,
            "oversize reached by the 76 % Hencky disk [%]",
            s76.points[-1].oversize_pct if s76 is not None else 0.0,
            TO_7[-1],
            1e-5,
            kind="abs",
            runtime_s=s76.runtime_s if s76 is not None else 0.0,
            source="pigfem stability matrix: the 76 % sweep passes its limit point",
        )
    )
    series = {
        label: {"x": sw.column("oversize_pct").tolist(), "y": sw.column("fcirc").tolist()}
        for label, sw in kept.items()
    }
    return {"results": results, "stability": stability, "series": series}


CASE = Case(
    name=NAME,
    title="Disk FEM stability: near-incompressible, 76 % clamping, 30 % oversize, mu, t",
    source="pigfem stability matrix",
    description=(
        "Extreme inputs of the disk FEM: Poisson's ratio up to 0.4999 (mixed u/p), the 76 % "
        "disk through its limit point to 7 % (Hencky, Mooney-Rivlin; full level also SVK), "
        "30 % oversize (Mooney-Rivlin; full level also SVK, Hencky), friction 0 and 0.9, "
        "thickness 5 and 30 mm. Each entry "
        "converges with positive, rising Fcirc or raises a named error."
    ),
    tolerance_reason=(
        "Fcirc changes by < 5 % from nu 0.499 to 0.4999 unless the element locks; the 76 % "
        "Hencky disk must reach 7 % to the sweep's oversize tolerance."
    ),
    compute=compute,
    ladders={k: [v] for k, v in SIZE_T.items()},
)
